#pragma once
// Coarse-grained fields on a regular grid from one Frame: number density, mean (peculiar) velocity
// and temperature per cell. Input to cluster detection (clusters.h) and vortex diagnostics (modes.h).
#include <array>
#include <cstddef>
#include <vector>

#include "engine/frame.h"

namespace grainflow::analysis {

/// Default target cell side: 2σ. Cells must be several σ so the count statistics are close to
/// the bulk S(0) scaling (Var N_cell ≈ S(0)⟨N_cell⟩ needs cells ≫ σ) yet smaller than the
/// clusters and vortices of interest (≳ 10σ at the HCS thresholds of physics.md §3.2).
inline constexpr double default_cell_side = 2.0;

/// Options of density_field.
struct DensityFieldOptions {
  /// Target cell side in units of σ; each axis gets n_k = max(1, floor(L_k/side)) cells, so the
  /// actual side L_k/n_k is ≥ the target (and < 2× the target when L_k ≥ side).
  double cell_side = default_cell_side;
  double mass = 1.0;  ///< particle mass m, for T = m⟨|c − u|²⟩/d
};

/// Fields per cell, row-major with x fastest: index = ix + n_x(iy + n_y iz). In 2D n_z = 1.
///
/// Geometry: cells tile the primary box [0, L_x) × [0, L_y) × [0, L_z). Positions on periodic axes
/// are wrapped into the box. For walls_x, x is not periodic: particles at x < 0 or x ≥ L_x (round-off
/// at the wall) are put in the first/last cell. For lees_edwards the cells are ordinary rectangular
/// cells of the sheared-brick primary box (the sliding images only matter for neighbour relations,
/// see clusters.h), and all velocities are peculiar, c = v − γ̇(y − L_y/2) x̂, so u is the deviation
/// from the imposed shear profile and T excludes the shear.
struct DensityField {
  int dimension = 3;
  std::array<int, 3> cells{{1, 1, 1}};          ///< n_x, n_y, n_z
  std::array<double, 3> cell_size{{1.0, 1.0, 1.0}};  ///< cell sides h_k = L_k/n_k (h_z unused in 2D)
  double cell_volume = 1.0;                      ///< Π h_k over the d axes (area in 2D)
  std::vector<int> counts;                       ///< particles per cell N_c
  std::vector<double> number_density;            ///< n_c = N_c/V_c, units σ^−d
  std::vector<double> mean_velocity;             ///< u_c (peculiar), cell-major × dimension; 0 if empty
  /// T_c = m Σ|c_i − u_c|²/(d(N_c − 1)) (unbiased: u_c is estimated from the same particles);
  /// NaN for cells with fewer than 2 particles.
  std::vector<double> temperature;
  std::vector<int> particle_cell;                ///< cell index of each particle

  std::size_t cell_count() const { return counts.size(); }
  /// Flat index of cell (ix, iy, iz); iz = 0 in 2D.
  std::size_t index(int ix, int iy, int iz) const {
    return static_cast<std::size_t>(ix + cells[0] * (iy + cells[1] * iz));
  }
};

/// Builds the coarse-grained fields of `frame` (see DensityField for geometry conventions).
/// Throws if the frame is malformed (dimension not 2/3, box ≤ 0, position/velocity sizes).
DensityField density_field(const Frame& frame, const DensityFieldOptions& options = {});

/// Peculiar velocity of particle i (lab velocity minus the Lees–Edwards streaming velocity
/// γ̇(y − L_y/2) x̂; the lab velocity for other geometries). Returned as `dimension` components.
std::array<double, 3> peculiar_velocity(const Frame& frame, std::size_t particle);

/// Number density of the cell each particle sits in (for colouring snapshots), units σ^−d.
/// `field` must have been built from `frame`.
std::vector<double> local_density_per_particle(const Frame& frame, const DensityField& field);

/// Throws std::invalid_argument if the frame is inconsistent (shared by the analysis routines).
void validate_frame(const Frame& frame);

}  // namespace grainflow::analysis
