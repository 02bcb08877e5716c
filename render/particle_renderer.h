#pragma once
// Off-screen particle snapshots: spheres (3D, impostors) or flat disks (2D) coloured by a
// per-particle scalar, with the box outline, a colour bar and a title, written as PNG.
// SnapshotRenderer keeps one window and pipeline alive so a sequence of frames pays the context,
// shader and font set-up only once.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "render/particle_scene.h"

namespace grainflow::render {

/// Maps world coordinates to PNG pixels (y counted from the BOTTOM row) for the camera used.
struct SnapshotResult {
  std::array<double, 16> world_to_ndc{};  ///< row-major 4×4, world → normalised device coordinates
  int viewport_origin_x = 0;              ///< pixels: where the particle view starts
  int viewport_width = 0;
  int viewport_height = 0;

  /// Pixel of world point (x, y, z).
  std::array<double, 2> to_pixel(double x, double y, double z = 0.0) const;
};

class SnapshotRenderer {
 public:
  /// Makes the off-screen window (size, DPI and backend from output; output.png_path unused).
  explicit SnapshotRenderer(const SnapshotOutput& output);
  ~SnapshotRenderer();
  SnapshotRenderer(const SnapshotRenderer&) = delete;
  SnapshotRenderer& operator=(const SnapshotRenderer&) = delete;

  /// Renders scene to png_path. The camera is fitted on the first frame and whenever the box
  /// shape, dimension or preset changes, so movies keep a steady view.
  SnapshotResult render(const ParticleScene& scene, const std::string& png_path);

 private:
  struct Pipeline;
  std::unique_ptr<Pipeline> pipeline_;
};

/// One snapshot: validate, render, write output.png_path.
SnapshotResult render_particles(const ParticleScene& scene, const SnapshotOutput& output);

/// Renders scenes[i] to png_paths[i] reusing one window and pipeline.
void render_frame_sequence(const std::vector<ParticleScene>& scenes, const std::vector<std::string>& png_paths,
                           const SnapshotOutput& output);

}  // namespace grainflow::render
