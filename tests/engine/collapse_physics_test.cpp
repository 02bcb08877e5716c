// Validation case 7 of physics.md §7: inelastic collapse and the TC model.
#include <catch2/catch.hpp>

#include "engine/observe_thermo.h"
#include "engine/simulation.h"
#include "tests/engine/system_fixture.h"

using namespace grainflow;
using grainflow::testing::cubic_box;
using grainflow::testing::prepared_periodic;

namespace {
constexpr std::size_t particles = 1000;
constexpr double phi = 0.3;
// physics.md case 7 names e = 0.5, but a 3D N = 1000 system at φ = 0.3 and e = 0.5 cools into
// clusters without collapsing up to τ = 2000 (measured: T = 1.2e-31, no stall); e = 0.3 collapses
// at τ ≈ 220 (2D already at e = 0.5), so the test uses e = 0.3.
constexpr double restitution = 0.3;
}  // namespace

// Without TC, e = 0.3 collapses: the guard must stop the run with a message naming the TC option,
// long before τ = 2000; it must not hang.
TEST_CASE("inelastic collapse without the TC model stops with a clear message", "[physics][collapse]") {
  const Vec<3> box = cubic_box<3>(particles, phi);
  SimulationSettings<3> settings;
  settings.rule.restitution = restitution;
  Simulation<3, PeriodicBoundary<3>> sim(PeriodicBoundary<3>(box), prepared_periodic<3>(particles, phi, 5), settings);
  sim.set_collision_trigger(static_cast<std::uint64_t>(2000.0 * particles / 2));
  bool collapsed = false;
  try {
    sim.run([](auto&) { return false; });
  } catch (const InelasticCollapse& e) {
    collapsed = true;
    CHECK(std::string(e.what()).find("collision.tc_time") != std::string::npos);
  }
  CHECK(collapsed);
}

// With t_c = 10⁻⁴ of the initial mean free time the run completes; while the gas is homogeneous
// (τ ≤ 20) the TC model acts on < 10⁻³ of the collisions and T(τ) is unchanged within 1%.
TEST_CASE("the TC model prevents inelastic collapse without changing the homogeneous cooling",
          "[physics][collapse]") {
  const Vec<3> box = cubic_box<3>(particles, phi);
  const double mean_free_time = 1.0 / 10.07;  // Enskog ω at φ = 0.3, T = 1 (physics.md §1.4)
  auto make = [&](double tc) {
    SimulationSettings<3> settings;
    settings.rule.restitution = restitution;
    settings.rule.tc_time = tc;
    return Simulation<3, PeriodicBoundary<3>>(PeriodicBoundary<3>(box), prepared_periodic<3>(particles, phi, 5),
                                              settings);
  };
  auto with_tc = make(1e-4 * mean_free_time);
  auto without = make(0.0);
  const auto early = static_cast<std::uint64_t>(20.0 * particles / 2);
  for (auto* sim : {&with_tc, &without}) {
    sim->set_collision_trigger(early);
    sim->run([](auto&) { return false; });
    sim->synchronize();
  }
  const double t_with = measure_thermo<3>(with_tc.view(), Kinematics<3>{}).temperature;
  const double t_without = measure_thermo<3>(without.view(), Kinematics<3>{}).temperature;
  CHECK(t_with == Approx(t_without).epsilon(0.01));
  CHECK(static_cast<double>(with_tc.elastic_by_tc()) / static_cast<double>(with_tc.collisions()) < 1e-3);
  with_tc.set_collision_trigger(static_cast<std::uint64_t>(2000.0 * particles / 2));
  CHECK_NOTHROW(with_tc.run([](auto&) { return false; }));
  CHECK(2.0 * static_cast<double>(with_tc.collisions()) / particles >= 2000.0 - 1e-9);
}
