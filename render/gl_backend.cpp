#include "render/gl_backend.h"

#include <EGL/egl.h>
#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

#include "render/gl_context.h"

namespace grainflow::render {
namespace {
thread_local GlBackend current_backend = GlBackend::osmesa;
}  // namespace

const char* to_string(GlBackend backend) {
  switch (backend) {
    case GlBackend::osmesa: return "osmesa";
    case GlBackend::egl: return "egl";
  }
  return "unknown";
}

GlBackend parse_gl_backend(const std::string& name) {
  if (name == "osmesa") return GlBackend::osmesa;
  if (name == "egl") return GlBackend::egl;
  throw std::invalid_argument("unknown GL backend '" + name + "' (expected 'osmesa' or 'egl')");
}

void note_current_backend(GlBackend backend) { current_backend = backend; }

std::unique_ptr<GlContext> make_gl_context(GlBackend backend, int width, int height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("off-screen window size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  switch (backend) {
    case GlBackend::osmesa: return make_osmesa_context(width, height);
    case GlBackend::egl: return make_egl_context(width, height);
  }
  throw std::invalid_argument("make_gl_context: unknown GlBackend value");
}

}  // namespace grainflow::render

extern "C" void (*grainflow_render_proc_address(const char* name))() {
  using grainflow::render::GlBackend;
  // GLX functions do not exist without an X display (see gl_shims.cpp for why this matters).
  if (name[0] == 'g' && name[1] == 'l' && name[2] == 'X') return nullptr;
  if (grainflow::render::current_backend == GlBackend::egl) return eglGetProcAddress(name);
  return OSMesaGetProcAddress(name);
}
