#pragma once
// Delete-one-block jackknife errors of the flux-law results (flux_law.h). The formal errors treat
// the strips as independent, but strip profiles averaged from one simulation are not: slow
// hydrodynamic modes move the whole n, T and q profiles together, and windowed gradients share
// strips, so the least-squares errors of k and μ came out 4–10× smaller than the run-to-run scatter.
// Refitting the profiles averaged with one block of samples left out measures the error of the
// whole estimator, whatever correlates the strips. It errs on the safe side for fluxes: the flux
// through a plane contains the rate of change of the energy stored beside it, which telescopes over
// the run, so block means anticorrelate and the block (and jackknife) variance overstates the error
// of the mean while blocks are not much longer than the box's thermal relaxation (measured on
// elastic conduction, N = 3056, 2000 collisions per particle, seeds 2–13: 10 blocks give 4.7–8.9%,
// mean 6.1%, for k against a seed scatter of 3.3%; the error grows with the block count, from 4.6%
// with 4 blocks to 12% with 40, measured before the elastic transient was cut). On the inelastic
// paper-quality runs the jackknife error does not depend on the block count (4–40).
#include <vector>

#include "analysis/flux_law.h"

namespace grainflow::analysis {

/// The flux-law inputs recomputed from the samples with block b left out, one per block. Each must
/// have the full data's strips, bulk mask and heat-flux standard errors, so that every replicate is
/// fitted with the same weights, i.e. by the same estimator (analyse_conduction builds them). The
/// price: the variance that the noise of the estimated weights adds to the fit is not seen, so the
/// jackknife error is a few % low (measured 4–6% on synthetic series, conduction_jackknife_test).
using FluxLawReplicates = std::vector<FluxLawData>;

/// Refits both laws on every replicate and replaces conductivity_error, diffusive_heat_error and
/// correlation by their jackknife values (jackknife_standard_error, statistics.h); the coefficients
/// stay the full-data fits and the formal errors stay in *_fit_error. No-op for < 2 replicates.
void apply_jackknife(FluxLawComparison& fits, const FluxLawReplicates& replicates,
                     double collinearity_threshold = default_collinearity_threshold);

/// Which point coefficient of flux_law.h.
enum class PointKind { diffusive_heat_at_zero_temperature_gradient, conductivity_at_zero_density_gradient };

/// Re-extracts the point coefficient on every replicate at the bulk zero nearest to the full data's
/// x* and replaces position_error and standard_error by jackknife values. If some replicate has no
/// such zero the formal errors stay and error_method says formal_jackknife_impossible (the zero is
/// then not robust enough for its error to be measured). No-op for < 2 replicates.
void apply_jackknife(PointCoefficient& coefficient, PointKind kind, const FluxLawReplicates& replicates);

}  // namespace grainflow::analysis
