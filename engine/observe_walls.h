#pragma once
// Energy exchanged with each thermal wall: q_wall = (1/(A Δt)) Σ_hits (E_out − E_in), positive
// when the wall heats the gas (physics.md §5.2).
#include <array>

#include "engine/observer.h"

namespace grainflow {

template <int D>
class WallFluxObserver : public Observer<D> {
 public:
  bool wants_walls() const override { return true; }
  void on_start(const SystemView<D>& s) override {
    energy_ = {0.0, 0.0};
    hits_ = {0, 0};
    start_ = s.time;
    mass_ = s.mass;
  }
  void on_wall(const WallRecord<D>& w) override {
    energy_[w.wall] += 0.5 * mass_ * (w.velocity_after.squaredNorm() - w.velocity_before.squaredNorm());
    ++hits_[w.wall];
  }

  /// Energy per unit wall area and time put into the gas by wall 0 (x = 0) and wall 1 (x = L_x)
  /// since the last call; restarts the interval.
  std::array<double, 2> close_interval(const SystemView<D>& s, double wall_area) {
    const double dt = s.time - start_;
    std::array<double, 2> out{0.0, 0.0};
    if (dt > 0.0)
      for (int k = 0; k < 2; ++k) out[k] = energy_[k] / (wall_area * dt);
    on_start(s);
    return out;
  }

  std::vector<double> saved_state() const override {
    return {energy_[0], energy_[1], static_cast<double>(hits_[0]), static_cast<double>(hits_[1]), start_};
  }
  void restore_state(const std::vector<double>& state) override {
    SavedStateReader in(state);
    for (double& e : energy_) e = in.next();
    for (std::uint64_t& h : hits_) h = static_cast<std::uint64_t>(in.next());
    start_ = in.next();
    in.finish();
  }

 private:
  std::array<double, 2> energy_{0.0, 0.0};
  std::array<std::uint64_t, 2> hits_{0, 0};
  double start_ = 0.0, mass_ = 1.0;
};

}  // namespace grainflow
