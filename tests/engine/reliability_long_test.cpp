// Numerical robustness over a long elastic run (physics_long: minutes, not in CI): 10^8 collisions
// of N = 2000 hard spheres at φ = 0.5 (3D, Lubachevsky–Stillinger-prepared, e = 1), with the
// event-order assertion mode on. Checked at four points (after synchronize()) and at the end:
//  - no overlap: min |r_ij| ≥ σ (1 − 10⁻⁹) over all pairs (brute force, minimum image);
//  - energy drift: |K(t) − K(0)| / K(0) small. An elastic collision conserves K exactly in exact
//    arithmetic; each one rounds the two velocities (relative error ~10⁻¹⁶), and the errors of
//    independent collisions add like a random walk: ~10⁻¹⁶ √(10⁸ × 2/N·N) ≈ 10⁻¹², so 10⁻⁹ leaves
//    three orders of magnitude for systematic bias before the test fails;
//  - total momentum is conserved to the same round-off.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>

#include "engine/boundary_periodic.h"
#include "engine/simulation.h"
#include "tests/engine/system_fixture.h"

using namespace grainflow;

namespace {

template <class Sim>
double minimum_separation(const Sim& sim) {
  const auto& p = sim.particles();
  double best = 1e300;
  Vec<3> r, v;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      sim.boundary().pair(p.position(i), p.velocity(i), p.position(j), p.velocity(j), sim.time(), r, v);
      best = std::min(best, r.squaredNorm());
    }
  return std::sqrt(best);
}

template <class Sim>
double kinetic_energy(const Sim& sim) {
  double k = 0.0;
  for (const auto& v : sim.particles().velocities()) k += 0.5 * v.squaredNorm();
  return k;
}

}  // namespace

TEST_CASE("10^8 elastic collisions at phi = 0.5: no overlap, bounded energy drift, events in order",
          "[physics_long][reliability]") {
  constexpr std::size_t n = 2000;
  constexpr double phi = 0.5;
  const Vec<3> box = testing::cubic_box<3>(n, phi);
  SimulationSettings<3> settings;
  settings.rule.restitution = 1.0;
  settings.check_event_order = true;
  Simulation<3, PeriodicBoundary<3>> sim(PeriodicBoundary<3>(box), testing::prepared_periodic<3>(n, phi, 2024),
                                         settings);
  REQUIRE(minimum_separation(sim) >= 1.0 - 1e-9);
  const double k0 = kinetic_energy(sim);
  Vec<3> p0 = Vec<3>::Zero();
  for (const auto& v : sim.particles().velocities()) p0 += v;
  const std::uint64_t total = 100'000'000, chunk = total / 4;
  const auto t0 = std::chrono::steady_clock::now();
  double worst_drift = 0.0;
  for (int c = 1; c <= 4; ++c) {
    testing::run_collisions(sim, chunk);
    sim.synchronize();
    const double separation = minimum_separation(sim);
    const double drift = std::abs(kinetic_energy(sim) - k0) / k0;
    worst_drift = std::max(worst_drift, drift);
    Vec<3> momentum = Vec<3>::Zero();
    for (const auto& v : sim.particles().velocities()) momentum += v;
    momentum -= p0;
    std::printf("reliability_long: %llu collisions, t = %.6g, min separation − σ = %.3e, |ΔK|/K = %.3e, |ΔP| = %.2e\n",
                static_cast<unsigned long long>(sim.collisions()), sim.time(), separation - 1.0, drift,
                momentum.norm());
    CHECK(separation >= 1.0 - 1e-9);
    CHECK(drift < 1e-9);
    CHECK(momentum.norm() < 1e-8 * std::sqrt(2.0 * k0));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("reliability_long: 1e8 collisions in %.1f s (%.3g collisions/s), worst |ΔK|/K = %.3e\n", seconds,
              static_cast<double>(sim.collisions()) / seconds, worst_drift);
  CHECK(sim.collisions() >= total);
}
