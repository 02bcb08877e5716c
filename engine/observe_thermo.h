#pragma once
// Instantaneous thermodynamic state of a synchronised system: temperature, peculiar kinetic
// energy, the velocity kurtosis a2 and the mean peculiar velocity.
#include "engine/kinematics.h"
#include "engine/observer.h"

namespace grainflow {

template <int D>
struct ThermoSample {
  double temperature = 0.0;     ///< T = m⟨c²⟩/D (energy units; k_B = 1)
  double kinetic_energy = 0.0;  ///< K = ½ m Σ c² (peculiar)
  /// First Sonine coefficient a2 = D⟨c⁴⟩/((D+2)⟨c²⟩²) − 1, corrected for the finite sample: for a
  /// Maxwellian with zero total momentum the plain estimator averages −2/(M+2), M = D(N−1) degrees
  /// of freedom (Dirichlet moments of χ² variables), i.e. −0.006 at N = 108 in 3D, as large as the
  /// a2 being measured; the estimator below, (1 + raw)(M+2)/M − 1, has no such bias.
  double kurtosis = 0.0;
  Vec<D> mean_velocity = Vec<D>::Zero();  ///< ⟨c⟩
};

template <int D>
ThermoSample<D> measure_thermo(const SystemView<D>& s, const Kinematics<D>& kin) {
  ThermoSample<D> out;
  const std::size_t n = s.size();
  double c2 = 0.0, c4 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> c = kin.peculiar(s.position(i), s.velocity(i));
    const double q = c.squaredNorm();
    c2 += q;
    c4 += q * q;
    out.mean_velocity += c;
  }
  const double nn = static_cast<double>(n);
  out.mean_velocity /= nn;
  out.kinetic_energy = 0.5 * s.mass * c2;
  out.temperature = temperature_from_kinetic_energy<D>(out.kinetic_energy, nn);
  const double m2 = c2 / nn, m4 = c4 / nn;
  const double dof = D * (nn - 1.0);
  out.kurtosis = m2 > 0.0 ? (D * m4 / ((D + 2.0) * m2 * m2)) * (dof + 2.0) / dof - 1.0 : 0.0;
  return out;
}

}  // namespace grainflow
