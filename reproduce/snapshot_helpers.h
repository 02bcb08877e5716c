#pragma once
// Shared by the snapshot figures: per-frame clustering diagnostics and density-coloured renders.
#include <string>
#include <vector>

#include "engine/frame.h"
#include "reproduce/recipe.h"

namespace grainflow::reproduce {

struct FrameDiagnostics {
  double tau = 0.0;
  double inhomogeneity = 0.0;        ///< Var(N_cell)/Var_homogeneous (≈ 1 homogeneous)
  double largest_cluster_fraction = 0.0;
  double cluster_count = 0.0;
  double transverse_energy = 0.0;    ///< N m|u⊥(2π/L)|²/((d−1)T), 1 = noise
  double structure_factor = 0.0;     ///< S(k) at the smallest wavevectors (homogeneous: ≈ S(0) ≈ 0.1–0.4)
  double cell_side = 0.0;            ///< coarse-graining cell used for the cluster statistics
};

/// Cells holding this many particles on average: the homogeneous count noise is then
/// √(S(0)·15) ≈ 1.2–2.4 particles, so a cluster of twice the mean density stands 4–8 noise widths
/// out, while 2σ cells (~1.5 particles in 2D at φ = 0.3) cannot tell a cluster from noise.
inline constexpr double cluster_cell_occupancy = 15.0;
FrameDiagnostics diagnose(const Frame& frame);

/// Local solid fraction per particle from a coarse-grained density field (cells ≈ 2σ).
std::vector<double> local_solid_fraction(const Frame& frame);

/// The particles of a 3D frame with |z − L_z/2| < half_thickness (a slice, like the paper's
/// sketches); 2D frames are returned unchanged.
Frame slice(const Frame& frame, double half_thickness);

/// Renders a frame coloured by local solid fraction (range [0, max_phi]) to `png`.
void render_density_snapshot(const Frame& frame, const std::vector<double>& local_phi, double max_phi,
                             const std::string& title, const FigureContext& ctx, const std::string& png);

}  // namespace grainflow::reproduce
