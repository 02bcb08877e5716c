#pragma once
// Steady-state samples of the conduction strip observables, their block-averaged profiles, and the
// same profiles with one block of samples left out: the replicates of a delete-one-block jackknife
// (statistics.h jackknife_standard_error, flux_law_jackknife.h), used by analyse_conduction.
#include <cstddef>
#include <vector>

#include "analysis/flux_law.h"
#include "analysis/profiles.h"
#include "analysis/statistics.h"

namespace grainflow::analysis {

/// One coarse-strip quantity over the steady rows: row-major rows × columns (strips or planes).
struct SteadySamples {
  std::size_t rows = 0, columns = 0;
  std::vector<double> values;
};

/// Block average (block_average) of every column: mean and standard error at `position`.
Profile block_averaged_profile(const SteadySamples& samples, const std::vector<double>& position,
                               std::size_t block_count = default_block_count);

/// Column means over the rows block_average uses (block_partition) except block b: out[b][column],
/// b = 0..block_count − 1, from the column totals minus each block's sum.
std::vector<std::vector<double>> leave_one_block_out_means(const SteadySamples& samples,
                                                           std::size_t block_count = default_block_count);

/// What the flux laws are computed from, on the analysis strips.
struct FluxProfiles {
  Profile number_density, temperature, heat_flux;  ///< strip centres (q: mean of the edge planes)
  Profile temperature_gradient, density_gradient;  ///< windowed_gradient
};

/// The steady samples the flux profiles are averaged from.
struct FluxSamples {
  SteadySamples number_density, temperature;  ///< strips
  SteadySamples heat_flux;                    ///< planes (strips + 1)
};

/// Replicate b = 0..block_count − 1: `full`'s profiles recomputed from the samples with block b left
/// out, gradients by windowed_gradient(·, gradient_half_window) as for the full data. Positions and
/// standard errors are the full data's, so fits and zero selection weight every replicate alike.
std::vector<FluxProfiles> leave_one_block_out_replicates(const FluxSamples& samples, const FluxProfiles& full,
                                                         std::size_t gradient_half_window,
                                                         std::size_t block_count = default_block_count);

/// The flux-law inputs of one set of profiles over the strips `bulk`.
FluxLawData flux_law_data(const FluxProfiles& profiles, const std::vector<bool>& bulk);

}  // namespace grainflow::analysis
