// Symbols that must live in the EXECUTABLE (exported with --export-dynamic) so that Debian's
// X11-only VTK 9.1 can render into an OSMesa or EGL context (design.md §4).
//
// Why each one exists:
// - VTK loads GL entry points through GLEW, and Debian's GLEW is built for GLX: it asks
//   glXGetProcAddressARB for every function. With an OSMesa context the GLX answer is unusable
//   (rendering segfaults), so the executable's own glXGetProcAddress[ARB] take precedence in the
//   global symbol scope and forward to the library that owns the current context.
// - GLEW's glewInit also initialises GLX extensions and fails with GLEW_ERROR_GLX_VERSION_11_ONLY
//   or GLEW_ERROR_NO_GLX_DISPLAY when there is no X display, although the GL part succeeded; VTK
//   would then refuse the context. The wrapper calls the real glewInit (the next definition in the
//   symbol scope) and reports those two GLX-only failures as success. Debian's libGLEW does not
//   export glewContextInit, so the GL-only initialiser cannot be called directly.
// - GLX entry points themselves (glX*) are answered with null: GLEW looks up glXGetCurrentDisplay
//   through glXGetProcAddressARB, and eglGetProcAddress returns a non-null stub for ANY name, on
//   which GLEW crashes inside glXQueryVersion. Null makes GLEW stop at
//   GLEW_ERROR_GLX_VERSION_11_ONLY, which the wrapper forgives. grainflow never uses GLX.
//
// This file is compiled into an OBJECT library that grainflow_render passes on to every executable
// that links it; it must not be put into a static archive, where nothing would pull it in.
#include <dlfcn.h>

#include "render/gl_context.h"

namespace {

using ProcAddress = void (*)();

ProcAddress current_context_proc_address(const unsigned char* name) {
  return grainflow_render_proc_address(reinterpret_cast<const char*>(name));
}

constexpr unsigned int glew_ok = 0;
constexpr unsigned int glew_error_glx_version_11_only = 3;
constexpr unsigned int glew_error_no_glx_display = 4;

}  // namespace

extern "C" {

__attribute__((visibility("default"))) ProcAddress glXGetProcAddressARB(const unsigned char* name) {
  return current_context_proc_address(name);
}

__attribute__((visibility("default"))) ProcAddress glXGetProcAddress(const unsigned char* name) {
  return current_context_proc_address(name);
}

__attribute__((visibility("default"))) unsigned int glewInit() {
  using GlewInit = unsigned int (*)();
  static const auto real_glew_init = reinterpret_cast<GlewInit>(dlsym(RTLD_NEXT, "glewInit"));
  if (real_glew_init == nullptr) return glew_error_no_glx_display;
  const unsigned int status = real_glew_init();
  if (status == glew_error_glx_version_11_only || status == glew_error_no_glx_display) return glew_ok;
  return status;
}

}  // extern "C"
