#pragma once
// Structure-of-arrays particle store with per-particle clocks ("delayed states"): a particle's
// position is valid at its own time t_local and is advanced only when an event touches it.
#include <cstdint>
#include <vector>

#include "engine/vector_math.h"

namespace grainflow {

template <int D>
struct ParticleStore {
  std::vector<Vec<D>> position;        ///< r_i at t_local[i], in σ
  std::vector<Vec<D>> velocity;        ///< v_i (lab frame) at t_local[i]
  std::vector<double> local_time;      ///< t_local[i]: the time at which position/velocity hold
  std::vector<std::uint32_t> counter;  ///< bumped on every velocity change; invalidates stale events
  std::vector<double> last_collision;  ///< time of i's last collision (TC model), −∞ before the first
  std::vector<std::int32_t> cell;      ///< linear index of i's cell in the grid

  std::size_t size() const { return position.size(); }

  /// Relabels the particles: new particle k is old particle order[k] (order is a permutation).
  void permute(const std::vector<std::uint32_t>& order) {
    auto apply = [&](auto& field) {
      auto old = field;
      for (std::size_t k = 0; k < order.size(); ++k) field[k] = old[order[k]];
    };
    apply(position);
    apply(velocity);
    apply(local_time);
    apply(counter);
    apply(last_collision);
    apply(cell);
  }

  void resize(std::size_t n) {
    position.assign(n, Vec<D>::Zero());
    velocity.assign(n, Vec<D>::Zero());
    local_time.assign(n, 0.0);
    counter.assign(n, 0);
    last_collision.assign(n, -never);
    cell.assign(n, -1);
  }
};

}  // namespace grainflow
