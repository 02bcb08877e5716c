#include "tests/analysis/synthetic_strips.h"

#include <cmath>
#include <random>

namespace grainflow::analysis::testing {

StripSeries synthetic_conduction(const SyntheticConduction& c, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  const std::size_t n = c.strips, planes = c.strips + 1;
  const double length = c.width * static_cast<double>(n), middle = c.origin + 0.5 * length;
  const double gradient = (c.hot_temperature - c.cold_temperature) / length;
  const double rho = std::exp(-1.0 / c.correlation_time), kick = std::sqrt(1.0 - rho * rho);
  StripSeries s;
  s.dimension = 3;
  s.restitution = 1.0;
  s.origin = c.origin;
  s.width = c.width;
  s.strips = n;
  double tilt = g(rng), shift = g(rng);  // stationary start: no transient
  for (std::size_t r = 0; r < c.rows; ++r) {
    tilt = rho * tilt + kick * g(rng);
    shift = rho * shift + kick * g(rng);
    s.tau.push_back(10.0 * static_cast<double>(r));
    for (std::size_t k = 0; k < n; ++k) {
      const double x = c.origin + (static_cast<double>(k) + 0.5) * c.width;
      const double t = c.cold_temperature + gradient * (x - c.origin) +
                       c.tilt_amplitude * tilt * (x - middle) / length + c.temperature_noise * g(rng);
      s.temperature.push_back(t);
      s.number_density.push_back(c.pressure / t);
      s.dissipation_rate.push_back(0.0);
      s.force_work.push_back(0.0);
    }
    for (std::size_t p = 0; p < planes; ++p) {
      s.heat_flux_kinetic.push_back(-c.conductivity * gradient + c.flux_mode_amplitude * shift +
                                    c.flux_noise * g(rng));
      s.heat_flux_collisional.push_back(0.0);
      s.pressure_xx_kinetic.push_back(c.pressure);
      s.pressure_xx_collisional.push_back(0.0);
    }
  }
  return s;
}

}  // namespace grainflow::analysis::testing
