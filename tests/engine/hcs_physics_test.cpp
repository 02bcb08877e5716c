// Validation case 2 of physics.md §2 (homogeneous cooling, Haff's law) in 3D and 2D.
#include <catch2/catch.hpp>

#include <numeric>

#include "analysis/haff.h"
#include "analysis/kinetic_theory.h"
#include "engine/observe_thermo.h"
#include "engine/simulation.h"
#include "tests/engine/system_fixture.h"

using namespace grainflow;
using grainflow::testing::cubic_box;
using grainflow::testing::prepared_periodic;

namespace {

struct CoolingRun {
  double slope;          ///< fitted d ln T / dτ over τ ∈ [10, 150]
  double mean_kurtosis;  ///< a2 averaged over the same window
};

template <int D>
CoolingRun cool(std::size_t n, double phi, double e, std::uint64_t seed) {
  const Vec<D> box = cubic_box<D>(n, phi);
  SimulationSettings<D> settings;
  settings.rule.restitution = e;
  Simulation<D, PeriodicBoundary<D>> sim(PeriodicBoundary<D>(box), prepared_periodic<D>(n, phi, seed), settings);
  std::vector<double> tau, temperature, kurtosis;
  for (int k = 1; k <= 150; ++k) {
    sim.set_collision_trigger(static_cast<std::uint64_t>(std::llround(k * n / 2.0)));
    sim.run([](auto&) { return false; });
    sim.synchronize();
    const ThermoSample<D> th = measure_thermo<D>(sim.view(), Kinematics<D>{});
    tau.push_back(2.0 * static_cast<double>(sim.collisions()) / static_cast<double>(n));
    temperature.push_back(th.temperature);
    if (tau.back() >= 10.0) kurtosis.push_back(th.kurtosis);
  }
  const auto fit = analysis::fit_haff(tau, temperature, 10.0, 150.0);
  return {fit.slope, std::accumulate(kurtosis.begin(), kurtosis.end(), 0.0) / static_cast<double>(kurtosis.size())};
}

template <int D>
CoolingRun seed_average(std::size_t n, double phi, double e, int seeds) {
  CoolingRun sum{0.0, 0.0};
  for (int s = 0; s < seeds; ++s) {
    const CoolingRun r = cool<D>(n, phi, e, 100 + static_cast<std::uint64_t>(s));
    sum.slope += r.slope / seeds;
    sum.mean_kurtosis += r.mean_kurtosis / seeds;
  }
  return sum;
}

}  // namespace

// N = 108 at φ = 0.3 has L = 5.7σ, far below the vortex critical length 9.8σ (physics.md §3.2), so
// Haff's law with the Enskog + Sonine slope −0.0921 holds; ±3% covers pre-collisional velocity
// correlations at φ = 0.3 (the slope's seed-to-seed spread is only 0.0013). a2 = −0.0153 within
// 0.005: the time-averaged a2 of one N = 108 run scatters by 0.0106 from seed to seed (measured over
// 100 seeds: mean −0.0144 ± 0.0011), so the 40-seed mean has an error of 0.0017 and 0.005 is 3σ.
// (With 10 seeds, as before, 0.005 was 1.5σ: a round-off change of the trajectories moved the mean
// to −0.0082.)
TEST_CASE("3D homogeneous cooling follows Haff's law with the Enskog-Sonine slope", "[physics][hcs]") {
  const CoolingRun r = seed_average<3>(108, 0.3, 0.85, 40);
  const double expected = analysis::haff_slope(3, 0.85);
  INFO("slope " << r.slope << " (theory " << expected << "), a2 " << r.mean_kurtosis);
  CHECK(expected == Approx(-0.0921).epsilon(0.001));
  CHECK(r.slope == Approx(expected).epsilon(0.03));
  CHECK(r.mean_kurtosis == Approx(analysis::sonine_a2(3, 0.85)).margin(0.005));
}

// 2D: slope −0.1378 and a2 = −0.0274 at e = 0.85 (physics.md §2.2), same tolerances and seeds. Disks are
// unstable at much smaller boxes than spheres: at φ = 0.3 and e = 0.85, N = 108 (L = 16.8σ) already
// cools 10% slower and N = 400 clusters (slope −0.060), while N = 30 (L = 8.7σ) is on Haff
// (measured over 4 seeds). So the 2D check uses φ = 0.1, N = 108 (L = 29σ, 56 mean free paths),
// where the slope is independent of φ as Enskog theory says it must be.
TEST_CASE("2D homogeneous cooling follows Haff's law with the Enskog-Sonine slope", "[physics][hcs]") {
  const CoolingRun r = seed_average<2>(108, 0.1, 0.85, 40);
  const double expected = analysis::haff_slope(2, 0.85);
  INFO("slope " << r.slope << " (theory " << expected << "), a2 " << r.mean_kurtosis);
  CHECK(r.slope == Approx(expected).epsilon(0.03));
  CHECK(r.mean_kurtosis == Approx(analysis::sonine_a2(2, 0.85)).margin(0.005));
}

// Finite size: long-wavelength vortex fluctuations grow as L approaches the critical length, so
// the cooling per collision gets slower (an established code: 3% shallower at N = 256, 6% at 500).
TEST_CASE("the Haff slope flattens as the box approaches the vortex critical size", "[physics][hcs]") {
  const double s108 = seed_average<3>(108, 0.3, 0.85, 10).slope;
  const double s256 = seed_average<3>(256, 0.3, 0.85, 10).slope;
  const double s500 = seed_average<3>(500, 0.3, 0.85, 10).slope;
  INFO("slopes: N=108 " << s108 << ", N=256 " << s256 << ", N=500 " << s500);
  CHECK(std::abs(s256) < std::abs(s108));
  CHECK(std::abs(s500) < std::abs(s256));
}
