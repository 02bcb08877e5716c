#pragma once
// Per-snapshot structure diagnostics (physics.md §3.3): coarse-grained density statistics, clusters
// from the density field, transverse velocity modes and S(k) at the smallest wavevectors, and the
// flow-energy fraction. Shared by `grainflow analyze clusters|fields` and `grainflow onset`.
#include <cstddef>

#include "analysis/clusters.h"
#include "analysis/density_field.h"
#include "analysis/modes.h"
#include "apps/analyze_output.h"
#include "engine/frame.h"

namespace grainflow::cli {

/// Default vortex criterion: the transverse-mode relative energy at the smallest k (1 = noise level)
/// must exceed 10 along some axis. For a homogeneous gas the relative energy of one axis is
/// χ²_{2(d−1)}/(2(d−1)) (mean 1): P(> 10) = e⁻²⁰(1 + 20) ≈ 4·10⁻⁸ in 3D and e⁻¹⁰ ≈ 5·10⁻⁵ in 2D per
/// axis and frame, so a few hundred frames give no false vortex; a vortex carrying a fraction f of
/// the kinetic energy in the mode reaches ≈ f N d/(d − 1) ≫ 10 for N ≳ 10³.
inline constexpr double default_vortex_threshold = 10.0;

struct FrameDiagnosticsOptions {
  analysis::DensityFieldOptions field;     ///< cell side (default 2σ)
  analysis::ClusterOptions clusters;       ///< threshold in noise units (default 4)
};

struct FrameDiagnostics {
  double time = 0.0;
  double tau = 0.0;
  double temperature = 0.0;          ///< T of the peculiar velocities (global mean removed)
  std::size_t cell_count = 0;
  double cell_side = 0.0;            ///< geometric mean of the cell sides, σ
  double density_mean = 0.0;         ///< ⟨n_c⟩, σ^−d
  double density_std = 0.0;          ///< std of n_c over cells
  double density_max = 0.0;          ///< max n_c
  double solid_fraction_max = 0.0;   ///< max n_c × particle volume
  analysis::ClusterResult clusters;
  double clustered_fraction = 0.0;   ///< particles in any cluster / N
  analysis::TransverseModes modes;
  double transverse_energy_max = 0.0;  ///< max over axes of the relative energy
  analysis::StructureFactor structure;
  double structure_factor_max = 0.0;
  double flow_energy_fraction = 0.0;
  double flow_energy_noise = 0.0;    ///< homogeneous floor M_occupied/N
};

/// Throws std::invalid_argument for frames the analysis cannot handle (no particles, T = 0).
FrameDiagnostics diagnose_frame(const Frame& frame, const FrameDiagnosticsOptions& options = {});

/// Per-frame table (one row per snapshot) with the columns documented in `grainflow analyze --help`.
Table make_frame_table(const std::string& name);
void add_frame_row(Table& table, std::size_t frame_index, const FrameDiagnostics& d);

}  // namespace grainflow::cli
