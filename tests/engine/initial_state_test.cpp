// Initial states: no overlap, exact temperature, zero momentum, determinism — on every path
// (random insertion, Lubachevsky–Stillinger compression, lattice).
#include <catch2/catch.hpp>

#include "engine/initial_state.h"
#include "tests/engine/system_fixture.h"

using namespace grainflow;
using grainflow::testing::cubic_box;
using grainflow::testing::prepared_periodic;

namespace {
template <int D>
void check_state(const ParticleStore<D>& p, const Vec<D>& box, double temperature) {
  CHECK(minimum_separation<D>(p, box, {}, 1.0) >= 1.0 - 1e-9);
  Vec<D> momentum = Vec<D>::Zero();
  double c2 = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    momentum += p.velocity(i);
    c2 += p.velocity(i).squaredNorm();
    for (int k = 0; k < D; ++k) {
      CHECK(p.position(i)[k] >= 0.0);
      CHECK(p.position(i)[k] < box[k]);
    }
  }
  CHECK(momentum.norm() < 1e-10 * static_cast<double>(p.size()));
  CHECK(c2 / (D * static_cast<double>(p.size())) == Approx(temperature).epsilon(1e-12));
}
}  // namespace

TEST_CASE("dilute, dense and densest states are overlap-free with T exactly T0", "[unit][initial]") {
  for (double phi : {0.1, 0.3, 0.45}) {
    INFO("3D phi = " << phi);
    check_state<3>(prepared_periodic<3>(2000, phi, 1, 1.5), cubic_box<3>(2000, phi), 1.5);
  }
  for (double phi : {0.2, 0.5, 0.6}) {
    INFO("2D phi = " << phi);
    check_state<2>(prepared_periodic<2>(2000, phi, 1, 0.7), cubic_box<2>(2000, phi), 0.7);
  }
}

TEST_CASE("the same seed gives the same state, another seed another", "[unit][initial]") {
  const auto a = prepared_periodic<3>(500, 0.4, 9);
  const auto b = prepared_periodic<3>(500, 0.4, 9);
  const auto c = prepared_periodic<3>(500, 0.4, 10);
  CHECK(a.positions() == b.positions());
  CHECK(a.velocities() == b.velocities());
  CHECK(a.positions() != c.positions());
}

TEST_CASE("particles between walls stay half a diameter from them", "[unit][initial]") {
  Vec<3> box(20.0, 8.0, 8.0);
  Rng rng(2);
  const auto placed = place_particles<3>(500, box, 1.0, PlacementRegion{true}, rng);
  for (const auto& x : placed.particles.positions()) {
    CHECK(x[0] >= 0.5);
    CHECK(x[0] <= box[0] - 0.5);
  }
  CHECK(minimum_separation<3>(placed.particles, box, PlacementRegion{true}, 1.0) >= 1.0 - 1e-12);
}

TEST_CASE("an impossible packing is refused with a clear message", "[unit][initial]") {
  Rng rng(1);
  // 3D φ = 0.8 exceeds close packing (0.7405)
  const Vec<3> box = cubic_box<3>(100, 0.8);
  CHECK_THROWS_WITH((place_particles<3>(100, box, 1.0, {}, rng)), Catch::Contains("without overlap"));
}
