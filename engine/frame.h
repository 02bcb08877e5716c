#pragma once
// A plain-data particle snapshot: the one type that engine/, analysis/ and render/ all use for
// "the particles at one instant". It carries no engine internals, so analysis and rendering can be
// fed either from a run file or from memory.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace grainflow {

/// Geometry tag of a frame; decides which images are periodic.
enum class FrameGeometry {
  periodic,      ///< periodic in every direction (homogeneous cooling)
  lees_edwards,  ///< periodic in x and z; y images shifted by shear_offset along x (simple shear)
  walls_x,       ///< walls at x = 0 and x = box[0]; periodic in the other directions (conduction)
};

/// Particles at one instant. Lengths in particle diameters σ, velocities in the run's unit
/// (√(T_ref/m)), time in σ√(m/T_ref). Positions lie in [0, box[k]) along each periodic axis.
struct Frame {
  int dimension = 3;                        ///< 2 or 3
  FrameGeometry geometry = FrameGeometry::periodic;
  std::array<double, 3> box{{1.0, 1.0, 1.0}};  ///< box edge lengths L_x, L_y, L_z (L_z unused in 2D)
  double diameter = 1.0;                    ///< particle diameter σ
  double time = 0.0;                        ///< simulation time t
  double collisions_per_particle = 0.0;     ///< τ = 2 × binary collisions / N at this instant
  double shear_rate = 0.0;                  ///< γ̇ (Lees–Edwards only); streaming velocity u_x = γ̇ (y − L_y/2)
  double shear_offset = 0.0;                ///< Lees–Edwards image offset δx ∈ [0, L_x)
  std::vector<double> positions;            ///< N × dimension, row-major
  std::vector<double> velocities;           ///< N × dimension, row-major, lab frame

  std::size_t size() const { return dimension > 0 ? positions.size() / static_cast<std::size_t>(dimension) : 0; }
};

}  // namespace grainflow
