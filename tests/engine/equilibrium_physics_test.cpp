// Validation case 1 of physics.md §1.4: elastic hard spheres and disks in equilibrium.
#include <catch2/catch.hpp>

#include "analysis/kinetic_theory.h"
#include "engine/observe_stress.h"
#include "engine/observe_thermo.h"
#include "engine/simulation.h"
#include "tests/engine/system_fixture.h"

using namespace grainflow;
using grainflow::testing::cubic_box;
using grainflow::testing::prepared_periodic;
using grainflow::testing::run_collisions;

namespace {

struct Equilibrium {
  double compressibility;  ///< Z = p/(nT)
  double frequency;        ///< ω = 2 N_coll/(N t), per particle
};

template <int D>
Equilibrium measure_equilibrium(std::size_t n, double phi, double discard_per_particle, double average_per_particle) {
  const Vec<D> box = cubic_box<D>(n, phi);
  SimulationSettings<D> settings;
  Simulation<D, PeriodicBoundary<D>> sim(PeriodicBoundary<D>(box), prepared_periodic<D>(n, phi, 7), settings);
  run_collisions(sim, static_cast<std::uint64_t>(discard_per_particle * n / 2));
  PressureTensorObserver<D> stress{Kinematics<D>{}};
  sim.add_observer(stress);
  const double t0 = sim.time();
  const std::uint64_t c0 = sim.collisions();
  run_collisions(sim, static_cast<std::uint64_t>(average_per_particle * n / 2));
  sim.synchronize();
  const auto interval = stress.close_interval(sim.view(), box.prod());
  const double temperature = measure_thermo<D>(sim.view(), Kinematics<D>{}).temperature;
  const double density = static_cast<double>(n) / box.prod();
  return {interval.pressure.trace() / D / (density * temperature),
          2.0 * static_cast<double>(sim.collisions() - c0) / static_cast<double>(n) / (sim.time() - t0)};
}

}  // namespace

// Tolerances (physics.md §1.4): Z within 1% of Carnahan–Starling (CS is ≤ 0.3% from the exact
// equation of state, plus O(1/N) and ≈ 0.2% statistics); ω within 2% of Enskog (the bar).
TEST_CASE("elastic 3D hard spheres reproduce Carnahan-Starling and the Enskog collision frequency",
          "[physics][equilibrium]") {
  for (double phi : {0.3, 0.5}) {
    const Equilibrium m = measure_equilibrium<3>(1372, phi, 200, 1500);
    const double z_cs = analysis::compressibility_factor(3, phi);
    const double omega = analysis::collision_frequency(3, phi, 1.0);
    INFO("phi = " << phi << ": Z = " << m.compressibility << " (CS " << z_cs << "), omega = " << m.frequency
                  << " (Enskog " << omega << ")");
    CHECK(m.compressibility == Approx(z_cs).epsilon(0.01));
    CHECK(m.frequency == Approx(omega).epsilon(0.02));
    // Identity (same collisions on both sides): Z − 1 = 4φ g0 with g0 measured from ω, to 0.3%.
    const double g0_measured = m.frequency / analysis::collision_frequency(3, phi, 1.0) * analysis::contact_value(3, phi);
    CHECK(m.compressibility - 1.0 == Approx(4.0 * phi * g0_measured).epsilon(0.003));
  }
}

// Henderson is less accurate than CS; physics.md allows 1.5% at φ = 0.3.
TEST_CASE("elastic hard disks reproduce the Henderson equation of state", "[physics][equilibrium]") {
  const Equilibrium m = measure_equilibrium<2>(2000, 0.3, 200, 2000);
  INFO("Z = " << m.compressibility << ", omega = " << m.frequency);
  CHECK(m.compressibility == Approx(analysis::compressibility_factor(2, 0.3)).epsilon(0.015));
  CHECK(m.frequency == Approx(analysis::collision_frequency(2, 0.3, 1.0)).epsilon(0.02));
}

// Lue (J. Chem. Phys. 122, 044513, 2005) via DynamO's regression test: mean free time
// 0.13031 σ√(m/T) at nσ³ = 0.5, within 1% (that test's own tolerance).
TEST_CASE("elastic mean free time at n sigma^3 = 0.5 matches Lue 2005", "[physics][equilibrium]") {
  const double phi = 0.5 * pi / 6.0;
  const Equilibrium m = measure_equilibrium<3>(1372, phi, 200, 1500);
  CHECK(1.0 / m.frequency == Approx(0.13031).epsilon(0.01));
}

// e = 1: energy conserved to 1e-9 relative over 10^6 collisions, momentum to round-off, and no
// pair closer than σ(1 − 1e-9) at φ = 0.5.
TEST_CASE("elastic dense run conserves energy and momentum and never overlaps", "[physics][conservation]") {
  constexpr std::size_t n = 2000;
  const double phi = 0.5;
  const Vec<3> box = cubic_box<3>(n, phi);
  SimulationSettings<3> settings;
  settings.check_event_order = true;
  Simulation<3, PeriodicBoundary<3>> sim(PeriodicBoundary<3>(box), prepared_periodic<3>(n, phi, 11), settings);
  sim.synchronize();
  auto totals = [&] {
    double e = 0.0;
    Vec<3> p = Vec<3>::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      e += 0.5 * sim.particles().velocity(i).squaredNorm();
      p += sim.particles().velocity(i);
    }
    return std::make_pair(e, p);
  };
  const auto [e0, p0] = totals();
  run_collisions(sim, 1000000);
  sim.synchronize();
  const auto [e1, p1] = totals();
  CHECK(std::abs(e1 - e0) / e0 < 1e-9);
  CHECK((p1 - p0).norm() < 1e-10 * std::sqrt(2.0 * e0 * n));
  CHECK(minimum_separation<3>(sim.particles(), box, {}, 1.0) > 1.0 - 1e-9);
}
