#include "analysis/flux_law_jackknife.h"

#include <cmath>

#include "analysis/statistics.h"

namespace grainflow::analysis {

void apply_jackknife(FluxLawComparison& fits, const FluxLawReplicates& replicates, double collinearity_threshold) {
  if (replicates.size() < 2) return;
  std::vector<double> fourier_k, two_k, two_mu;
  for (const FluxLawData& r : replicates) {
    fourier_k.push_back(fit_fourier_law(r).conductivity);
    const TwoCoefficientFit two = fit_two_coefficient_law(r, collinearity_threshold);
    two_k.push_back(two.conductivity);
    two_mu.push_back(two.diffusive_heat);
  }
  FourierFit& f = fits.fourier;
  f.conductivity_error = jackknife_standard_error(fourier_k);
  f.error_method = ErrorMethod::block_jackknife;
  TwoCoefficientFit& t = fits.two_coefficient;
  t.conductivity_error = jackknife_standard_error(two_k);
  t.diffusive_heat_error = jackknife_standard_error(two_mu);
  const double scale = t.conductivity_error * t.diffusive_heat_error;
  // A replicate spread of exactly zero (noise-free input) leaves the correlation undefined: keep the formal one.
  if (scale > 0.0) t.correlation = jackknife_covariance(two_k, two_mu) / scale;
  t.error_method = ErrorMethod::block_jackknife;
}

void apply_jackknife(PointCoefficient& c, PointKind kind, const FluxLawReplicates& replicates) {
  if (replicates.size() < 2) return;
  std::vector<double> positions, values;
  for (const FluxLawData& r : replicates) {
    const std::optional<PointCoefficient> p = kind == PointKind::diffusive_heat_at_zero_temperature_gradient
                                                  ? diffusive_heat_at_zero_temperature_gradient(r, c.position)
                                                  : conductivity_at_zero_density_gradient(r, c.position);
    if (!p) {
      c.position_error = c.propagated_position_error;
      c.standard_error = c.propagated_standard_error;
      c.error_method = ErrorMethod::formal_jackknife_impossible;
      return;
    }
    positions.push_back(p->position);
    values.push_back(p->value);
  }
  c.position_error = jackknife_standard_error(positions);
  c.standard_error = jackknife_standard_error(values);
  c.error_method = ErrorMethod::block_jackknife;
}

}  // namespace grainflow::analysis
