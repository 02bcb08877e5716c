#pragma once
// Pressure tensor over a sample interval (physics.md §1.3):
//   P_αβ = (1/(V Δt)) [ ∫ Σ_i m c_iα c_iβ dt  +  Σ_collisions r_ij,α Δp_i,β ],
// kinetic part integrated exactly along every free flight (not sampled), collisional virial with
// the minimum-image (Lees–Edwards-shifted) contact vector. Also accumulates the collisional energy
// loss, so that the dissipation rate Γ = (1/(V Δt)) Σ |ΔK| is reported on the same interval.
#include <vector>

#include "engine/kinematics.h"
#include "engine/observer.h"

namespace grainflow {

template <int D>
class PressureTensorObserver : public Observer<D> {
 public:
  using Tensor = Eigen::Matrix<double, D, D>;

  explicit PressureTensorObserver(Kinematics<D> kinematics) : kin_(kinematics) {}

  bool wants_collisions() const override { return true; }
  bool wants_walls() const override { return true; }

  void on_start(const SystemView<D>& s) override {
    flushed_.assign(s.size(), s.time);
    mass_ = s.mass;
    start_ = s.time;
    kinetic_.setZero();
    virial_.setZero();
    dissipated_ = 0.0;
    collisions_ = 0;
  }

  void on_collision(const CollisionRecord<D>& c) override {
    flush(c.i, c.time, c.position_i, c.velocity_i);
    flush(c.j, c.time, c.position_j, c.velocity_j);
    virial_ += c.separation * c.impulse_i.transpose();
    dissipated_ -= c.energy_change;
    ++collisions_;
  }

  void on_wall(const WallRecord<D>& w) override { flush(w.i, w.time, w.position, w.velocity_before); }

  struct Interval {
    double duration = 0.0;        ///< Δt
    Tensor pressure;              ///< P (kinetic + collisional), energy / volume
    Tensor kinetic;               ///< kinetic part alone
    double dissipation_rate = 0;  ///< Γ: energy lost per unit volume and time
    std::uint64_t collisions = 0;
  };

  /// Closes the interval at s.time (every particle advanced to it) and starts the next one.
  Interval close_interval(const SystemView<D>& s, double volume) {
    for (std::size_t i = 0; i < s.size(); ++i) flush(i, s.time, s.position(i), s.velocity(i));
    Interval out;
    out.duration = s.time - start_;
    const double norm = out.duration > 0.0 ? 1.0 / (volume * out.duration) : 0.0;
    out.kinetic = kinetic_ * norm;
    out.pressure = (kinetic_ + virial_) * norm;
    out.dissipation_rate = dissipated_ * norm;
    out.collisions = collisions_;
    on_start(s);
    return out;
  }

  std::vector<double> saved_state() const override {
    std::vector<double> out(flushed_);
    out.push_back(start_);
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) {
        out.push_back(kinetic_(a, b));
        out.push_back(virial_(a, b));
      }
    out.push_back(dissipated_);
    out.push_back(static_cast<double>(collisions_));  // exact below 2^53
    return out;
  }
  void restore_state(const std::vector<double>& state) override {
    SavedStateReader in(state);
    in.fill(flushed_);
    start_ = in.next();
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) {
        kinetic_(a, b) = in.next();
        virial_(a, b) = in.next();
      }
    dissipated_ = in.next();
    collisions_ = static_cast<std::uint64_t>(in.next());
    in.finish();
  }

 private:
  /// Adds ∫ m c⊗c dt over particle i's flight from its last flush to t (state given at t, before
  /// any velocity change at t): Δ c_mid c_midᵀ + w wᵀ Δ³/12.
  void flush(std::size_t i, double t, const Vec<D>& x, const Vec<D>& v) {
    const double dt = t - flushed_[i];
    if (dt <= 0.0) return;
    const Vec<D> w = kin_.peculiar_rate(v);
    const Vec<D> c_mid = kin_.peculiar(x, v) - 0.5 * dt * w;
    kinetic_ += mass_ * dt * (c_mid * c_mid.transpose()) + mass_ * (dt * dt * dt / 12.0) * (w * w.transpose());
    flushed_[i] = t;
  }

  Kinematics<D> kin_;
  std::vector<double> flushed_;
  double start_ = 0.0, mass_ = 1.0;
  Tensor kinetic_ = Tensor::Zero(), virial_ = Tensor::Zero();
  double dissipated_ = 0.0;
  std::uint64_t collisions_ = 0;
};

}  // namespace grainflow
