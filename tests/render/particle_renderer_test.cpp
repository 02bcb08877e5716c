// Particle snapshots: a known 2D configuration seen from the top has the particles' colour at
// their positions and background elsewhere (both backends); 3D impostors draw; sequences reuse
// the pipeline; bad input fails clearly.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <stdexcept>

#include "render/particle_renderer.h"
#include "tests/render/pixel_checks.h"

using namespace grainflow::render;
using grainflow::render::test::close_to;
using grainflow::render::test::count_non_white;

namespace {

constexpr Color white{255, 255, 255};

/// Three disks of diameter 2 in a 10 × 10 box, all cluster id 1.
grainflow::Frame three_disks() {
  grainflow::Frame f;
  f.dimension = 2;
  f.box = {10.0, 10.0, 1.0};
  f.diameter = 2.0;
  f.positions = {2.0, 2.0, 5.0, 5.0, 8.0, 3.0};
  f.velocities = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  return f;
}

}  // namespace

TEST_CASE("2D disks appear at their positions in the expected colour on both backends", "[render][snapshot]") {
  unsetenv("DISPLAY");
  const grainflow::Frame frame = three_disks();
  ParticleScene scene;
  scene.frame = &frame;
  scene.scalars = {1.0, 1.0, 1.0};
  scene.color_map = ColorMap::categorical;
  scene.title = "three disks";
  const Color expected = palette[1];
  for (GlBackend backend : {GlBackend::osmesa, GlBackend::egl}) {
    INFO("backend " << to_string(backend));
    SnapshotOutput out;
    out.png_path = std::string("snapshot_disks_") + to_string(backend) + ".png";
    out.width = 400;
    out.height = 400;
    out.backend = backend;
    const SnapshotResult result = render_particles(scene, out);
    const RgbImage image = read_png(out.png_path);
    REQUIRE(image.width == 400);
    for (std::size_t i = 0; i < 3; ++i) {
      const double x = frame.positions[2 * i];
      const double y = frame.positions[2 * i + 1];
      const auto c = result.to_pixel(x, y);
      INFO("particle " << i << " at pixel " << c[0] << ", " << c[1]);
      CHECK(close_to(image.at(int(c[0]), int(c[1])), expected, 6));
      // Inside the disk (0.6 radius) still the colour; outside (1.4 radius) background.
      const auto inside = result.to_pixel(x + 0.6, y);
      CHECK(close_to(image.at(int(inside[0]), int(inside[1])), expected, 6));
      const auto outside = result.to_pixel(x + 1.4, y + 0.0);
      CHECK(close_to(image.at(int(outside[0]), int(outside[1])), white, 3));
    }
    const auto empty = result.to_pixel(7.5, 7.5);
    CHECK(close_to(image.at(int(empty[0]), int(empty[1])), white, 3));
    // The box outline passes through the corner (0, 0).
    const auto corner = result.to_pixel(0.0, 5.0);
    CHECK(grainflow::render::test::colour_near(image, corner[0], corner[1], {0, 0, 0}, 2, 60));
  }
}

TEST_CASE("categorical map paints unclustered particles grey", "[render][snapshot]") {
  unsetenv("DISPLAY");
  const grainflow::Frame frame = three_disks();
  ParticleScene scene;
  scene.frame = &frame;
  scene.scalars = {-1.0, 0.0, 2.0};
  scene.color_map = ColorMap::categorical;
  SnapshotOutput out;
  out.png_path = "snapshot_clusters.png";
  out.width = 300;
  out.height = 300;
  const SnapshotResult result = render_particles(scene, out);
  const RgbImage image = read_png(out.png_path);
  const Color expected[] = {unclustered_grey, palette[0], palette[2]};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto c = result.to_pixel(frame.positions[2 * i], frame.positions[2 * i + 1]);
    CHECK(close_to(image.at(int(c[0]), int(c[1])), expected[i], 6));
  }
}

TEST_CASE("3D sphere impostors draw with both mappers, with a colour bar", "[render][snapshot]") {
  unsetenv("DISPLAY");
  grainflow::Frame frame;
  frame.dimension = 3;
  frame.box = {6.0, 6.0, 6.0};
  frame.diameter = 2.0;
  frame.positions = {3.0, 3.0, 3.0, 1.5, 1.5, 1.5};
  ParticleScene scene;
  scene.frame = &frame;
  scene.scalars = {0.0, 1.0};
  scene.scalar_name = "kinetic energy ε/T";
  scene.camera = CameraPreset::top;
  for (SphereImpostor impostor : {SphereImpostor::sphere_mapper, SphereImpostor::point_gaussian}) {
    scene.impostor = impostor;
    SnapshotOutput out;
    out.png_path = impostor == SphereImpostor::sphere_mapper ? "snapshot_sphere_mapper.png" : "snapshot_point_gaussian.png";
    out.width = 480;
    out.height = 360;
    const SnapshotResult result = render_particles(scene, out);
    const RgbImage image = read_png(out.png_path);
    const auto c = result.to_pixel(3.0, 3.0, 6.0);
    const auto centre = image.at(int(c[0]), int(c[1]));
    INFO("centre pixel " << int(centre[0]) << " " << int(centre[1]) << " " << int(centre[2]));
    // viridis(0) is dark purple: blue dominates red and green, and it is far from white.
    CHECK(int(centre[2]) > int(centre[1]));
    CHECK(int(centre[0]) + int(centre[1]) + int(centre[2]) < 450);
    const auto far = result.to_pixel(5.3, 0.7, 6.0);
    CHECK(close_to(image.at(int(far[0]), int(far[1])), white, 3));
    // The colour bar on the right holds viridis yellow somewhere.
    bool yellow = false;
    for (int y = 0; y < image.height && !yellow; ++y) {
      for (int x = image.width * 82 / 100; x < image.width && !yellow; ++x) {
        yellow = close_to(image.at(x, y), viridis(1.0), 12);
      }
    }
    CHECK(yellow);
  }
  scene.camera = CameraPreset::iso;
  SnapshotOutput out;
  out.png_path = "snapshot_iso.png";
  out.width = 320;
  out.height = 240;
  render_particles(scene, out);
  CHECK(count_non_white(read_png(out.png_path)) > 500);
}

TEST_CASE("a frame sequence reuses one pipeline and follows the particles", "[render][snapshot]") {
  unsetenv("DISPLAY");
  grainflow::Frame a = three_disks();
  grainflow::Frame b = a;
  b.positions[0] = 2.0;
  b.positions[1] = 8.0;  // particle 0 moves from (2, 2) to (2, 8)
  b.geometry = grainflow::FrameGeometry::lees_edwards;
  b.shear_offset = 1.25;
  ParticleScene sa;
  sa.frame = &a;
  sa.scalars = {1.0, 1.0, 1.0};
  sa.color_map = ColorMap::categorical;
  ParticleScene sb = sa;
  sb.frame = &b;
  SnapshotOutput out;
  out.width = 300;
  out.height = 300;
  SnapshotRenderer renderer(out);
  const SnapshotResult ra = renderer.render(sa, "sequence_0.png");
  const SnapshotResult rb = renderer.render(sb, "sequence_1.png");
  const RgbImage ia = read_png("sequence_0.png");
  const RgbImage ib = read_png("sequence_1.png");
  const auto old_place = ra.to_pixel(2.0, 2.0);
  const auto new_place = rb.to_pixel(2.0, 8.0);
  CHECK(close_to(ia.at(int(old_place[0]), int(old_place[1])), palette[1], 6));
  CHECK(close_to(ib.at(int(old_place[0]), int(old_place[1])), white, 3));
  CHECK(close_to(ib.at(int(new_place[0]), int(new_place[1])), palette[1], 6));

  render_frame_sequence({sa, sb}, {"sequence_a.png", "sequence_b.png"}, out);
  CHECK(count_non_white(read_png("sequence_b.png")) > 1000);
  CHECK_THROWS_AS(render_frame_sequence({sa}, {"x.png", "y.png"}, out), std::invalid_argument);
}

TEST_CASE("bad snapshot input fails with clear exceptions", "[render][snapshot]") {
  unsetenv("DISPLAY");
  SnapshotOutput out;
  out.png_path = "snapshot_bad.png";
  out.width = 64;
  out.height = 64;
  ParticleScene scene;
  CHECK_THROWS_AS(render_particles(scene, out), std::invalid_argument);  // no frame
  grainflow::Frame empty;
  empty.dimension = 3;
  scene.frame = &empty;
  CHECK_THROWS_WITH(render_particles(scene, out), Catch::Contains("no particles"));
  const grainflow::Frame frame = three_disks();
  scene.frame = &frame;
  scene.scalars = {1.0, 2.0};
  CHECK_THROWS_WITH(render_particles(scene, out), Catch::Contains("2 values for 3 particles"));
  scene.scalars = {1.0, 2.0, 3.0};
  out.png_path = "/nonexistent-directory/snapshot.png";
  CHECK_THROWS_AS(render_particles(scene, out), std::runtime_error);
}
