#pragma once
// Internal: one off-screen OpenGL context (GL ≥ 3.2 core) with a default framebuffer of a fixed
// size. OffscreenWindow hands it to VTK; nothing else should need it.
#include <memory>

#include "render/gl_backend.h"

namespace grainflow::render {

/// A made, owned GL context. Implementations release everything in their destructor.
class GlContext {
 public:
  virtual ~GlContext() = default;
  /// Makes this context current on the calling thread; throws std::runtime_error on failure.
  virtual void make_current() = 0;
  /// True when this context is the calling thread's current one.
  virtual bool is_current() const = 0;
};

/// OSMesa context rendering into a client buffer of width × height RGBA pixels.
std::unique_ptr<GlContext> make_osmesa_context(int width, int height);

/// EGL context on Mesa's surfaceless platform with a width × height pbuffer surface.
std::unique_ptr<GlContext> make_egl_context(int width, int height);

/// Dispatches on backend; throws std::runtime_error naming the backend and the reason.
std::unique_ptr<GlContext> make_gl_context(GlBackend backend, int width, int height);

/// Records which library owns the context just made current on this thread, so that the
/// executable's glXGetProcAddress shim (gl_shims.cpp) asks that library for GL entry points.
void note_current_backend(GlBackend backend);

}  // namespace grainflow::render

/// Entry point lookup for the current thread's context (OSMesaGetProcAddress or eglGetProcAddress);
/// called by the executable's glXGetProcAddress[ARB] shims. C linkage so the shim needs no C++ header.
extern "C" void (*grainflow_render_proc_address(const char* name))();
