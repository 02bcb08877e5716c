#pragma once
// Observers: measurement never lives in the collision kernel. The event loop hands each subscribed
// observer an event record; observers accumulate whatever they measure (stress, heat flux,
// dissipation, profiles) and are read out when a sample is taken.
#include <cstdint>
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

/// Read-only view of the whole system with every particle advanced to `time`.
template <int D>
struct SystemView {
  double time;
  std::uint64_t collisions;  ///< binary collisions since the start of the run
  const ParticleStore<D>& particles;
  Vec<D> box;
  double mass;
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
  /// Called once when the run (or a resumed run) starts, and after each sample with the synchronised state.
  virtual void on_start(const SystemView<D>&) {}
};

}  // namespace grainflow
