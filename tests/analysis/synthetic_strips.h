#pragma once
// Synthetic strip series of an elastic conduction run with known k (q = −k∇T, T linear, uniform
// p = nT) and the noise that defeats the formal flux-law errors: besides white noise per strip and
// per plane, two slow AR(1) modes that move whole profiles together — one tilts T (shifts ∇T
// everywhere), one shifts q uniformly — as slow hydrodynamic modes do in a simulation.
#include <cstdint>

#include "analysis/conduction_profiles.h"

namespace grainflow::analysis::testing {

struct SyntheticConduction {
  std::size_t rows = 1001;         ///< samples (row 0 is discarded by analyse_conduction)
  std::size_t strips = 40;         ///< recorded strips of `width` from `origin`
  double width = 0.5, origin = 0.5;
  double cold_temperature = 1.0, hot_temperature = 1.5;  ///< T at the two outer strip edges
  double conductivity = 1.0;       ///< k
  double pressure = 0.3;           ///< p = nT (n = 0.3 at T = 1: φ ≈ 0.16, λ ≈ 0.5σ)
  double correlation_time = 5.0;   ///< of both slow modes, in samples: ρ = exp(−1/τ)
  double tilt_amplitude = 0.05;    ///< T mode: T += a_r · amplitude · (x − x_mid)/L, a_r unit AR(1)
  double flux_mode_amplitude = 0.005;  ///< q mode: q += b_r · amplitude, b_r unit AR(1)
  double temperature_noise = 0.01; ///< white, per strip and sample
  double flux_noise = 0.01;        ///< white, per plane and sample
};

/// The strip series of one realisation (deterministic in `seed`); τ = 10 × row.
StripSeries synthetic_conduction(const SyntheticConduction& c, std::uint64_t seed);

}  // namespace grainflow::analysis::testing
