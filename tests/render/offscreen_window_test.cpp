// Off-screen contexts: each backend makes a window with DISPLAY unset, renders, and reads back
// the colour it was asked to clear to.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <stdexcept>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include "render/offscreen_window.h"

using grainflow::render::GlBackend;

namespace {

void check_background(GlBackend backend) {
  unsetenv("DISPLAY");
  auto window = grainflow::render::make_offscreen_window(backend, 64, 48);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 0.0, 0.0);
  window->window()->AddRenderer(renderer);
  const auto image = window->read_pixels();
  REQUIRE(image.width == 64);
  REQUIRE(image.height == 48);
  const auto centre = image.at(32, 24);
  CHECK(int(centre[0]) == 255);
  CHECK(int(centre[1]) == 0);
  CHECK(int(centre[2]) == 0);
}

}  // namespace

TEST_CASE("OSMesa window renders with DISPLAY unset", "[render][context]") { check_background(GlBackend::osmesa); }

TEST_CASE("EGL surfaceless window renders with DISPLAY unset", "[render][context]") {
  check_background(GlBackend::egl);
}

TEST_CASE("both backends in one process", "[render][context]") {
  check_background(GlBackend::osmesa);
  check_background(GlBackend::egl);
  check_background(GlBackend::osmesa);
}

TEST_CASE("backend names round-trip and bad sizes are rejected", "[render][context]") {
  using grainflow::render::parse_gl_backend;
  CHECK(parse_gl_backend("egl") == GlBackend::egl);
  CHECK(parse_gl_backend("osmesa") == GlBackend::osmesa);
  CHECK_THROWS_AS(parse_gl_backend("glx"), std::invalid_argument);
  CHECK_THROWS_AS(grainflow::render::make_offscreen_window(GlBackend::osmesa, 0, 10), std::invalid_argument);
}
