// Thermal walls re-emit from the flux-weighted Maxwellian (physics.md §6.1): exact moments.
#include <catch2/catch.hpp>

#include "engine/boundary_thermal_walls.h"

using namespace grainflow;

namespace {
template <int D>
void check_moments(double wall_temperature) {
  ThermalWallBoundary<D> walls(Vec<D>::Constant(10.0), 1.0, wall_temperature, 2.0 * wall_temperature, 1.0, Rng(4));
  constexpr int samples = 400000;
  double vn = 0, vn2 = 0, energy = 0, tangential = 0;
  for (int s = 0; s < samples; ++s) {
    Vec<D> v = Vec<D>::Zero();
    walls.wall_collide(-1, v);  // the cold wall at x = 0 emits into +x
    REQUIRE(v[0] > 0.0);
    vn += v[0];
    vn2 += v[0] * v[0];
    energy += 0.5 * v.squaredNorm();
    for (int k = 1; k < D; ++k) tangential += v[k];
  }
  // 400000 samples: relative standard errors ≈ 0.1–0.2%, so 1% is ≥ 5 standard errors
  CHECK(vn / samples == Approx(std::sqrt(pi * wall_temperature / 2.0)).epsilon(0.01));
  CHECK(vn2 / samples == Approx(2.0 * wall_temperature).epsilon(0.01));
  CHECK(energy / samples == Approx((D == 3 ? 2.0 : 1.5) * wall_temperature).epsilon(0.01));
  CHECK(std::abs(tangential / samples) < 0.01 * std::sqrt(wall_temperature));
  Vec<D> v = Vec<D>::Zero();
  walls.wall_collide(+1, v);  // the hot wall at x = L_x emits into −x
  CHECK(v[0] < 0.0);
}
}  // namespace

TEST_CASE("thermal walls re-emit with the flux-weighted Maxwellian moments", "[unit][walls]") {
  check_moments<3>(1.0);
  check_moments<3>(4.0);
  check_moments<2>(1.5);
}

TEST_CASE("wall contact is predicted at half a diameter, also under a body force", "[unit][walls]") {
  ThermalWallBoundary<3> walls(Vec<3>(10.0, 5.0, 5.0), 1.0, 1.0, 1.0, 1.0, Rng(1));
  auto hit = walls.wall_delay(Vec<3>(2.0, 1, 1), Vec<3>(-1.5, 0, 0), Vec<3>::Zero());
  CHECK(hit.direction == -1);
  CHECK(hit.delay == Approx(1.0));
  // thrown towards the hot wall but pulled back by F = −1: x = 2 + s − s²/2 = 0.5 at s = 1 + √4
  hit = walls.wall_delay(Vec<3>(2.0, 1, 1), Vec<3>(1.0, 0, 0), Vec<3>(-1.0, 0, 0));
  CHECK(hit.direction == -1);
  CHECK(hit.delay == Approx(1.0 + 2.0));
}
