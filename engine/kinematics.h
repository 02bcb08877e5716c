#pragma once
// How peculiar velocities evolve during free flight, shared by every observer that integrates
// over time: c(t) = v(t) − u(r(t)) with streaming u = γ̇ (y − L_y/2) x̂ (simple shear) and
// v(t) = v + g t (uniform body force). Between events c is linear in time, c(t) = c_mid + w (t − t_mid),
// with w = g − γ̇ v_y x̂, so time integrals of c ⊗ c and of ½c²c are exact polynomials.
#include "engine/vector_math.h"

namespace grainflow {

template <int D>
struct Kinematics {
  double shear_rate = 0.0;               ///< γ̇ (simple shear along x, gradient along y)
  double shear_centre = 0.0;             ///< y at which the streaming velocity vanishes (L_y/2)
  Vec<D> acceleration = Vec<D>::Zero();  ///< g = F/m

  Vec<D> streaming_velocity(const Vec<D>& x) const {
    Vec<D> u = Vec<D>::Zero();
    if (shear_rate != 0.0) u[0] = shear_rate * (x[1] - shear_centre);
    return u;
  }
  Vec<D> peculiar(const Vec<D>& x, const Vec<D>& v) const { return v - streaming_velocity(x); }
  /// dc/dt during free flight with lab velocity v.
  Vec<D> peculiar_rate(const Vec<D>& v) const {
    Vec<D> w = acceleration;
    if (shear_rate != 0.0) w[0] -= shear_rate * v[1];
    return w;
  }
};

}  // namespace grainflow
