#pragma once
// Observers: measurement never lives in the collision kernel. The event loop hands each subscribed
// observer an event record; observers accumulate whatever they measure (stress, heat flux,
// dissipation, profiles) and are read out when a sample is taken.
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "engine/particle_store.h"
#include "engine/vector_math.h"

namespace grainflow {

/// One binary collision, as seen at contact time.
template <int D>
struct CollisionRecord {
  double time;
  std::uint32_t i, j;
  Vec<D> position_i, position_j;  ///< wrapped positions at contact
  Vec<D> separation;              ///< r_ij = r_i − r_j, minimum image (Lees–Edwards shift included), |r_ij| = σ
  Vec<D> velocity_i, velocity_j;  ///< lab-frame velocities just before the collision
  Vec<D> impulse_i;               ///< Δp_i; j receives −Δp_i
  double energy_change;           ///< ΔK ≤ 0 (kinetic energy lost)
  bool made_elastic;              ///< true when the TC model switched e to 1
};

/// One particle–wall collision.
template <int D>
struct WallRecord {
  double time;
  std::uint32_t i;
  int wall;  ///< 0: the wall at x = 0; 1: the wall at x = L_x
  Vec<D> position;
  Vec<D> velocity_before, velocity_after;
};

/// Read-only view of the whole system at `time`. The particles are stored at their own clocks;
/// position(i) and velocity(i) extrapolate particle i to `time` without writing it back, with the
/// arithmetic of Simulation::advance, so that observing a run (samples, snapshots, checkpoints)
/// never changes the round-off of what follows: the trajectory does not depend on the output keys.
template <int D>
struct SystemView {
  double time;
  std::uint64_t collisions;  ///< binary collisions since the start of the run
  const ParticleStore<D>& particles;
  Vec<D> box;
  double mass;
  Vec<D> acceleration = Vec<D>::Zero();  ///< uniform body force per unit mass (parabolic flights)
  bool forced = false;                   ///< acceleration ≠ 0

  std::size_t size() const { return particles.size(); }
  /// r_i(time) = r_i + v_i Δt (+ ½ g Δt² under a force), Δt = time − t_i.
  Vec<D> position(std::size_t i) const {
    const double dt = time - particles.local_time(i);
    if (dt == 0.0) return particles.position(i);
    // grouped as Simulation::advance's x += v Δt + ½ g Δt²
    if (forced) return particles.position(i) + (particles.velocity(i) * dt + (0.5 * dt * dt) * acceleration).eval();
    return particles.position(i) + particles.velocity(i) * dt;
  }
  /// v_i(time) = v_i (+ g Δt under a force).
  Vec<D> velocity(std::size_t i) const {
    if (!forced) return particles.velocity(i);
    const double dt = time - particles.local_time(i);
    if (dt == 0.0) return particles.velocity(i);
    return particles.velocity(i) + acceleration * dt;
  }
};

/// Reads back, in order and with the sizes the observer already knows, the numbers that its
/// saved_state() wrote; a checkpoint of another shape is an std::invalid_argument.
class SavedStateReader {
 public:
  explicit SavedStateReader(const std::vector<double>& state) : state_(state) {}
  double next() {
    require(1);
    return state_[at_++];
  }
  void fill(std::vector<double>& values) {
    require(values.size());
    for (double& v : values) v = state_[at_++];
  }
  /// Every number was read.
  void finish() const {
    if (at_ != state_.size()) throw std::invalid_argument("an observer's saved state is longer than expected");
  }

 private:
  void require(std::size_t count) const {
    if (state_.size() - at_ < count) throw std::invalid_argument("an observer's saved state is shorter than expected");
  }
  const std::vector<double>& state_;
  std::size_t at_ = 0;
};

enum class EventKind : std::uint8_t { none, collision, cell_crossing, wall };

template <int D>
class Observer {
 public:
  virtual ~Observer() = default;
  virtual bool wants_collisions() const { return false; }
  virtual bool wants_walls() const { return false; }
  virtual void on_collision(const CollisionRecord<D>&) {}
  virtual void on_wall(const WallRecord<D>&) {}
  /// Called once when the run (or a resumed run) starts, and after each sample.
  virtual void on_start(const SystemView<D>&) {}
  /// The observer's accumulated, not yet reported interval as plain numbers, so that a checkpoint
  /// can be taken between two samples (an interrupted run) and the resumed run reports the same
  /// rows. restore_state takes what saved_state gave, on an observer started on the same system.
  virtual std::vector<double> saved_state() const { return {}; }
  virtual void restore_state(const std::vector<double>& state) {
    if (!state.empty()) throw std::invalid_argument("this observer keeps no state, the checkpoint holds some");
  }
};

}  // namespace grainflow
