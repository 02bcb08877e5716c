#pragma once
// A vtkGenericOpenGLRenderWindow bound to an off-screen context we made ourselves (OSMesa or EGL
// surfaceless), because Debian's VTK 9.1 can only make X11 contexts on its own. No X server,
// DISPLAY or Xvfb is involved.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "render/gl_backend.h"

class vtkGenericOpenGLRenderWindow;
class vtkImageData;

namespace grainflow::render {

class GlContext;

/// Pixels read back from a window: RGB, 8 bits per channel, row-major with row 0 at the BOTTOM
/// (VTK's and OpenGL's convention; vtkPNGReader returns PNGs the same way).
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;  ///< width × height × 3

  /// Pixel (x, y) with y counted from the bottom row; throws std::out_of_range outside the image.
  std::array<unsigned char, 3> at(int x, int y) const;
};

/// Owns the GL context and the VTK window that renders into it. Multi-sampling is off (MSAA
/// costs a lot on llvmpipe and breaks GL2PS). Not copyable; keep one per thread.
class OffscreenWindow {
 public:
  /// Makes the context and initialises VTK's OpenGL state from it; throws std::runtime_error
  /// naming the backend and the failing call when the context cannot be made.
  OffscreenWindow(GlBackend backend, int width, int height);
  ~OffscreenWindow();
  OffscreenWindow(const OffscreenWindow&) = delete;
  OffscreenWindow& operator=(const OffscreenWindow&) = delete;

  /// The VTK window: add renderers to it and call Render().
  vtkGenericOpenGLRenderWindow* window() const;
  GlBackend backend() const { return backend_; }
  int width() const { return width_; }
  int height() const { return height_; }

  /// Makes this window's context current (needed when several windows live in one thread).
  void make_current();

  /// Renders and reads the colour buffer back.
  RgbImage read_pixels();

  /// Renders and writes a PNG; throws std::runtime_error when the file cannot be written.
  void write_png(const std::string& path);

 private:
  GlBackend backend_;
  int width_;
  int height_;
  std::unique_ptr<GlContext> context_;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
};

/// A window ready to render at width × height with the chosen backend.
std::unique_ptr<OffscreenWindow> make_offscreen_window(GlBackend backend, int width, int height);

/// Reads a PNG (e.g. to check a figure's pixels) as RGB with row 0 at the bottom; alpha is dropped.
RgbImage read_png(const std::string& path);

/// Throws std::runtime_error unless a file can be created at path (checked before rendering,
/// because VTK's writers only print an error and carry on).
void require_writable(const std::string& path);

}  // namespace grainflow::render
