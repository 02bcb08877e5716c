#pragma once
// Dense initial states. Random sequential insertion is fast only well below its jamming point, and
// a lattice at φ ≥ 0.49 (3D) does not melt in any affordable time (the hard-sphere crystal is
// stable or metastable there). So: insert at a low packing fraction with smaller diameters, then
// grow the diameters at constant box size by Lubachevsky–Stillinger EDMD until σ is reached, with
// the temperature reset at every growth stage; a short elastic run at fixed σ then relaxes the
// velocities. The lattice remains the fallback.
#include <cmath>
#include <functional>

#include "engine/initial_state.h"
#include "engine/simulation.h"

namespace grainflow {

struct PreparationReport {
  PlacementMethod method = PlacementMethod::random_insertion;
  bool compressed = false;        ///< Lubachevsky–Stillinger growth was used
  double start_packing = 0.0;     ///< packing fraction of the inserted configuration
  std::uint64_t collisions = 0;   ///< collisions spent in growth and relaxation
};

/// Growth per stage (fraction of σ) and rate in σ per thermal time σ√(m/T): fast enough to take a
/// few collisions per particle per stage, slow enough to stay far from jamming (φ_J ≈ 0.64).
inline constexpr double growth_stage_fraction = 0.02;
inline constexpr double growth_rate = 0.1;
/// Elastic collisions per particle that relax the velocities after growth (or melt a lattice).
inline constexpr double relaxation_collisions_per_particle = 10.0;

/// Makes n non-overlapping particles in `box` (diameter σ) with Maxwellian velocities at
/// `temperature`. `make_boundary()` gives the boundary the preparation runs in (periodic, or walls).
template <int D, class Boundary>
ParticleStore<D> prepare_particles(std::size_t n, const Vec<D>& box, double diameter, PlacementRegion region,
                                   double temperature, Rng& rng, const std::function<Boundary()>& make_boundary,
                                   PreparationReport& report) {
  const auto no_flow = [](const Vec<D>&) { return Vec<D>::Zero().eval(); };
  const double phi = static_cast<double>(n) * particle_volume<D>(diameter) / box.prod();
  const double start_phi = std::min(phi, insertion_limit<D>());
  double sigma = diameter * std::pow(start_phi / phi, 1.0 / D);
  Placement<D> placed = place_particles<D>(n, box, sigma, region, rng);
  report.method = placed.method;
  report.start_packing = start_phi;
  ParticleStore<D> p = std::move(placed.particles);
  assign_maxwellian_velocities<D>(p, temperature, 1.0, rng, no_flow);
  const double thermal_speed = std::sqrt(temperature);
  double t = 0.0;
  while (sigma < diameter) {
    report.compressed = true;
    const double next = std::min(diameter, sigma + growth_stage_fraction * diameter);
    SimulationSettings<D> s;
    s.diameter = sigma;
    s.min_cell_side = diameter;
    s.diameter_growth_rate = growth_rate * thermal_speed;
    const double stage_end = t + (next - sigma) / s.diameter_growth_rate;
    Simulation<D, Boundary> sim(make_boundary(), std::move(p), s, t);
    sim.set_time_trigger(stage_end);
    sim.run([](auto&) { return false; });
    sim.synchronize();  // the state at the stage's end, every particle at one clock
    report.collisions += sim.collisions();
    p = sim.particles();
    t = stage_end;
    sigma = next;
    set_temperature<D>(p, temperature, 1.0, no_flow);
  }
  if (report.compressed || placed.method == PlacementMethod::lattice) {
    SimulationSettings<D> s;
    s.diameter = diameter;
    s.min_cell_side = diameter;
    Simulation<D, Boundary> sim(make_boundary(), std::move(p), s, t);
    sim.set_collision_trigger(static_cast<std::uint64_t>(relaxation_collisions_per_particle * n / 2));
    sim.run([](auto&) { return false; });
    sim.synchronize();  // the state at the stage's end, every particle at one clock
    report.collisions += sim.collisions();
    p = sim.particles();
    set_temperature<D>(p, temperature, 1.0, no_flow);
  }
  // Label particles along a space-filling curve of their cells, so that neighbours in space are
  // neighbours in memory (benchmark: +25% collisions/s at N = 10^5). Safe here: nothing has seen
  // the particle order yet.
  p.permute(spatial_order<D>(
      p.size(), [&](std::size_t i) -> const Vec<D>& { return p.position(i); }, box, diameter));
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.local_time(i) = 0.0;
    p.counter(i) = 0;
    p.last_collision[i] = -never;
  }
  return p;
}

}  // namespace grainflow
