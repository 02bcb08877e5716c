#pragma once
// Which library makes the off-screen OpenGL context. Debian's VTK 9.1 is built for X11 only, so
// grainflow makes the context itself and hands it to a vtkGenericOpenGLRenderWindow (design.md §4).
#include <string>

namespace grainflow::render {

/// Off-screen OpenGL context provider; neither needs an X server or DISPLAY.
enum class GlBackend {
  osmesa,  ///< Mesa's software off-screen library (libOSMesa, llvmpipe); the default
  egl,     ///< EGL on Mesa's surfaceless platform (EGL_PLATFORM_SURFACELESS_MESA) with a pbuffer
};

/// "osmesa" or "egl".
const char* to_string(GlBackend backend);

/// Parses "osmesa" or "egl"; throws std::invalid_argument for anything else.
GlBackend parse_gl_backend(const std::string& name);

}  // namespace grainflow::render
