#pragma once
// Test helper: a prepared periodic system of N particles at packing fraction φ, T = 1.
#include <cmath>

#include "engine/boundary_periodic.h"
#include "engine/prepare_state.h"

namespace grainflow::testing {

template <int D>
Vec<D> cubic_box(std::size_t n, double phi) {
  return Vec<D>::Constant(std::pow(static_cast<double>(n) * particle_volume<D>(1.0) / phi, 1.0 / D));
}

template <int D>
ParticleStore<D> prepared_periodic(std::size_t n, double phi, std::uint64_t seed, double temperature = 1.0) {
  const Vec<D> box = cubic_box<D>(n, phi);
  Rng rng(seed);
  PreparationReport report;
  return prepare_particles<D, PeriodicBoundary<D>>(
      n, box, 1.0, {}, temperature, rng, [&] { return PeriodicBoundary<D>(box); }, report);
}

/// Runs a simulation until `collisions` more binary collisions have happened.
template <class Sim>
void run_collisions(Sim& sim, std::uint64_t collisions) {
  sim.set_collision_trigger(sim.collisions() + collisions);
  sim.run([](auto&) { return false; });
}

}  // namespace grainflow::testing
