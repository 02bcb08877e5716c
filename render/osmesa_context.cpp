#include <GL/osmesa.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "render/gl_context.h"

namespace grainflow::render {
namespace {

/// The client colour buffer OSMesa renders into. VTK renders into its own framebuffer objects
/// and only blits the final image here, so the buffer just has to exist at the window size.
class OsmesaContext final : public GlContext {
 public:
  OsmesaContext(int width, int height)
      : width_(width), height_(height), buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4U) {
    // A 3.2 core profile is what VTK 9.1's OpenGL2 backend asks for; Mesa's llvmpipe gives 4.5.
    const int attributes[] = {OSMESA_FORMAT,     OSMESA_RGBA, OSMESA_DEPTH_BITS,          24,
                              OSMESA_STENCIL_BITS, 8,         OSMESA_ACCUM_BITS,          0,
                              OSMESA_PROFILE,    OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                              OSMESA_CONTEXT_MINOR_VERSION, 2, 0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr) {
      throw std::runtime_error(
          "OSMesa: OSMesaCreateContextAttribs failed to make a GL 3.2 core context (is libosmesa6 "
          "installed and is this Mesa built with llvmpipe?)");
    }
    make_current();
  }

  ~OsmesaContext() override {
    if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
  }

  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  void make_current() override {
    constexpr unsigned int gl_unsigned_byte = 0x1401;  // GL_UNSIGNED_BYTE without including GL headers
    if (!OSMesaMakeCurrent(context_, buffer_.data(), gl_unsigned_byte, width_, height_)) {
      throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" +
                               std::to_string(height_) + " buffer");
    }
    note_current_backend(GlBackend::osmesa);
  }

  bool is_current() const override { return OSMesaGetCurrentContext() == context_; }

 private:
  int width_;
  int height_;
  std::vector<unsigned char> buffer_;
  OSMesaContext context_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> make_osmesa_context(int width, int height) {
  return std::make_unique<OsmesaContext>(width, height);
}

}  // namespace grainflow::render
