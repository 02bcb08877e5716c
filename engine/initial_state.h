#pragma once
// Initial configurations: non-overlapping positions (random sequential insertion where it is fast,
// otherwise a lattice with random vacancies that an elastic run then melts) and Maxwellian
// velocities with zero total momentum and exactly the requested temperature.
#include <cstddef>
#include <functional>

#include "engine/particle_store.h"
#include "engine/random.h"

namespace grainflow {

/// Where particles may sit: periodic on every axis, or between walls at x = 0 and x = L_x.
struct PlacementRegion {
  bool walls_along_x = false;  ///< centres restricted to [σ/2, L_x − σ/2]
};

/// How a configuration was made (recorded in the run file).
enum class PlacementMethod { random_insertion, lattice };

template <int D>
struct Placement {
  ParticleStore<D> particles;
  PlacementMethod method;
};

/// Packing fraction below which random sequential insertion is tried first (RSA jams at
/// φ ≈ 0.38 in 3D and 0.547 in 2D and slows long before; above these a lattice is used).
template <int D>
constexpr double insertion_limit() {
  return D == 3 ? 0.25 : 0.40;
}

/// Places n particles of diameter σ without overlap in the box.
template <int D>
Placement<D> place_particles(std::size_t n, const Vec<D>& box, double diameter, PlacementRegion region, Rng& rng);

/// Draws Maxwellian velocities (lab frame = streaming + peculiar), removes the mean peculiar
/// momentum and rescales so that T = m⟨c²⟩/D = temperature exactly.
template <int D>
void assign_maxwellian_velocities(ParticleStore<D>& p, double temperature, double mass, Rng& rng,
                                  const std::function<Vec<D>(const Vec<D>&)>& streaming_velocity);

/// Rescales peculiar velocities to temperature T exactly and zero mean peculiar momentum.
template <int D>
void set_temperature(ParticleStore<D>& p, double temperature, double mass,
                     const std::function<Vec<D>(const Vec<D>&)>& streaming_velocity);

/// Smallest centre–centre distance (minimum image on periodic axes), O(N) with a cell grid;
/// used to verify configurations. Returns +inf for fewer than two particles.
template <int D>
double minimum_separation(const ParticleStore<D>& p, const Vec<D>& box, PlacementRegion region, double diameter);

}  // namespace grainflow
