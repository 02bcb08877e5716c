#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "render/gl_context.h"

namespace grainflow::render {
namespace {

std::runtime_error egl_error(const std::string& what) {
  std::ostringstream message;
  message << "EGL (surfaceless): " << what << " failed, eglGetError() = 0x" << std::hex << eglGetError();
  return std::runtime_error(message.str());
}

/// Mesa's surfaceless platform needs no display server and no GPU: with libegl-mesa0 and
/// libgl1-mesa-dri it runs on llvmpipe. A pbuffer gives VTK a default framebuffer to blit into.
class EglContext final : public GlContext {
 public:
  EglContext(int width, int height) {
    const auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr) {
      throw std::runtime_error("EGL (surfaceless): eglGetPlatformDisplayEXT is missing (install libegl-mesa0)");
    }
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) throw egl_error("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)");
    EGLint major = 0;
    EGLint minor = 0;
    if (!eglInitialize(display_, &major, &minor)) {
      throw egl_error("eglInitialize on the surfaceless platform (are libegl-mesa0 and libgl1-mesa-dri installed?)");
    }
    try {
      const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                                          EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24,
                                          EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLConfig config = nullptr;
      EGLint configs = 0;
      if (!eglChooseConfig(display_, config_attributes, &config, 1, &configs) || configs < 1) {
        throw egl_error("eglChooseConfig (RGBA8, depth 24, pbuffer, desktop GL)");
      }
      const EGLint surface_attributes[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
      surface_ = eglCreatePbufferSurface(display_, config, surface_attributes);
      if (surface_ == EGL_NO_SURFACE) throw egl_error("eglCreatePbufferSurface");
      if (!eglBindAPI(EGL_OPENGL_API)) throw egl_error("eglBindAPI(EGL_OPENGL_API)");
      const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
                                           EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                           EGL_NONE};
      context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attributes);
      if (context_ == EGL_NO_CONTEXT) throw egl_error("eglCreateContext (GL 3.2 core)");
      make_current();
    } catch (...) {
      release();
      throw;
    }
  }

  ~EglContext() override { release(); }

  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void make_current() override {
    if (!eglMakeCurrent(display_, surface_, surface_, context_)) throw egl_error("eglMakeCurrent");
    note_current_backend(GlBackend::egl);
  }

  bool is_current() const override { return context_ != EGL_NO_CONTEXT && eglGetCurrentContext() == context_; }

 private:
  void release() {
    if (display_ == EGL_NO_DISPLAY) return;
    if (is_current()) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
    // eglTerminate is not called: the surfaceless display is shared by every context in the
    // process, and terminating it would invalidate the other windows' contexts.
    context_ = EGL_NO_CONTEXT;
    surface_ = EGL_NO_SURFACE;
    display_ = EGL_NO_DISPLAY;
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLSurface surface_ = EGL_NO_SURFACE;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> make_egl_context(int width, int height) { return std::make_unique<EglContext>(width, height); }

}  // namespace grainflow::render
