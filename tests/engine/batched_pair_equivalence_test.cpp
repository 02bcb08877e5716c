// The batched (AVX2) pair test against the scalar one: bit-identical trajectories. In a file of its
// own because it instantiates the simulation for three boundaries with both pair tests: with the
// queue and all-pairs tests in the same file it was the one translation unit that kept a core busy
// for minutes under ASan + UBSan, on CI's critical path.
#include <catch2/catch.hpp>

#include <algorithm>
#include <functional>

#include "engine/boundary_lees_edwards.h"
#include "engine/boundary_thermal_walls.h"
#include "engine/simulation.h"
#include "tests/engine/system_fixture.h"

using namespace grainflow;
using grainflow::testing::cubic_box;
using grainflow::testing::prepared_periodic;
using grainflow::testing::run_collisions;

namespace {

/// A run's end state: every position and velocity, bit for bit, and the totals.
template <int D>
struct EndState {
  std::vector<Vec<D>> positions, velocities;
  std::uint64_t collisions = 0, events = 0, wall_hits = 0;
  bool operator==(const EndState& o) const {
    return positions == o.positions && velocities == o.velocities && collisions == o.collisions &&
           events == o.events && wall_hits == o.wall_hits;
  }
};

template <class Boundary>
EndState<3> end_state(const std::function<Boundary()>& make_boundary, const ParticleStore<3>& start,
                      SimulationSettings<3> settings, bool batched, std::uint64_t collisions) {
  settings.batched_pair_test = batched;
  settings.check_event_order = true;
  Simulation<3, Boundary> sim(make_boundary(), start, settings);
  run_collisions(sim, collisions);
  sim.synchronize();
  const auto c = sim.counters();
  return {sim.particles().positions(), sim.particles().velocities(), c.collisions, c.events, c.wall_hits};
}

template <class Boundary>
void require_same_end_state(const std::function<Boundary()>& make_boundary, const ParticleStore<3>& start,
                            const SimulationSettings<3>& settings, std::uint64_t collisions) {
  const EndState<3> batched = end_state<Boundary>(make_boundary, start, settings, true, collisions);
  const EndState<3> scalar = end_state<Boundary>(make_boundary, start, settings, false, collisions);
  double worst = 0.0;
  for (std::size_t i = 0; i < batched.positions.size(); ++i)
    worst = std::max(worst, (batched.positions[i] - scalar.positions[i]).norm());
  INFO("largest position difference " << worst << " σ; events " << batched.events << " against " << scalar.events);
  CHECK(batched.events == scalar.events);
  CHECK(batched == scalar);
}

}  // namespace

// The batched (AVX2) pair test evaluates the scalar test's formulas in the same order, so the two
// give the same event sequence bit for bit. Chaos amplifies any round-off difference to O(1)
// within a few collisions per particle, so 40 collisions per particle with equal end states is a
// sharp test of the kernel — lanes, masks, ties, padding, image shifts, the force terms. In builds
// without AVX2 both runs take the scalar path and the test is trivially true (it says so).
TEST_CASE("batched and scalar pair tests give bit-identical trajectories", "[unit][equivalence]") {
  if (!GRAINFLOW_CONTACT_BATCH) WARN("this build has no AVX2 + FMA: both runs use the scalar pair test");
  const std::size_t n = 500;
  SECTION("periodic, elastic and inelastic, dilute and dense") {
    for (const double phi : {0.1, 0.3, 0.5}) {
      const Vec<3> box = cubic_box<3>(n, phi);
      const ParticleStore<3> start = prepared_periodic<3>(n, phi, 5);
      for (const double e : {1.0, 0.8}) {
        SimulationSettings<3> settings;
        settings.rule.restitution = e;
        require_same_end_state<PeriodicBoundary<3>>([&] { return PeriodicBoundary<3>(box); }, start, settings,
                                                    40 * n / 2);
      }
    }
  }
  SECTION("Lees–Edwards shear (image velocity shifts, sheared cells)") {
    const Vec<3> box = cubic_box<3>(n, 0.3);
    const ParticleStore<3> start = prepared_periodic<3>(n, 0.3, 6);
    SimulationSettings<3> settings;
    settings.rule.restitution = 0.9;
    require_same_end_state<LeesEdwardsBoundary<3>>([&] { return LeesEdwardsBoundary<3>(box, 0.5); }, start,
                                                   settings, 40 * n / 2);
  }
  SECTION("thermal walls under a body force (the forced extrapolation)") {
    const Vec<3> box(14.0, 6.0, 6.0);
    Rng rng(7);
    PreparationReport report;
    const auto walls = [&] { return ThermalWallBoundary<3>(box, 1.0, 1.0, 2.0, 1.0, Rng(8)); };
    const ParticleStore<3> start =
        prepare_particles<3, ThermalWallBoundary<3>>(n, box, 1.0, {true}, 1.0, rng, walls, report);
    SimulationSettings<3> settings;
    settings.rule.restitution = 0.9;
    settings.acceleration = Vec<3>(-0.3, 0.05, 0.0);
    require_same_end_state<ThermalWallBoundary<3>>(walls, start, settings, 40 * n / 2);
  }
}
