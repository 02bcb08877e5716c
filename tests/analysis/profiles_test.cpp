// Strip-profile operations: finite-difference gradients, zero crossings, Knudsen-layer mask.
#include "analysis/profiles.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "analysis/kinetic_theory.h"

using namespace grainflow::analysis;

namespace {
constexpr double round_off = 1e-12;

Profile sampled(double (*f)(double), int strips, double width, double error) {
  Profile p;
  for (int i = 0; i < strips; ++i) {
    const double x = (i + 0.5) * width;
    p.position.push_back(x);
    p.value.push_back(f(x));
    p.standard_error.push_back(error);
  }
  return p;
}
double quadratic(double x) { return 1.0 + 0.5 * x - 0.1 * x * x; }
}  // namespace

TEST_CASE("central gradient is exact for quadratics in the interior", "[profiles]") {
  const Profile p = sampled(quadratic, 20, 0.5, 0.01);
  const Profile g = central_gradient(p);
  for (std::size_t i = 1; i + 1 < p.position.size(); ++i) {
    CHECK(g.value[i] == Approx(0.5 - 0.2 * p.position[i]).epsilon(round_off));
    // σ' = √2 σ/(2Δx)
    CHECK(g.standard_error[i] == Approx(std::sqrt(2.0) * 0.01 / 1.0).epsilon(round_off));
  }
  // one-sided ends give the derivative at the midpoint of the first/last pair
  CHECK(g.value[0] == Approx(0.5 - 0.2 * 0.5).epsilon(round_off));
  CHECK(g.standard_error[0] == Approx(std::sqrt(2.0) * 0.01 / 0.5).epsilon(round_off));
}

TEST_CASE("zero crossings by linear interpolation with propagated error", "[profiles]") {
  // y = 0.5 − 0.2x − ... zero of the gradient of the quadratic at x = 2.5
  const Profile g = central_gradient(sampled(quadratic, 20, 0.5, 0.0));
  const auto zeros = zero_crossings(g);
  REQUIRE(zeros.size() == 1);
  CHECK(zeros[0].position == Approx(2.5).epsilon(round_off));  // linear profile → exact
  CHECK(zeros[0].direction == -1);
  CHECK(zeros[0].standard_error == 0.0);

  Profile p{{0.0, 1.0, 2.0, 3.0}, {-1.0, -0.5, 1.5, 2.0}, {0.1, 0.1, 0.1, 0.1}};
  const auto z = zero_crossings(p);
  REQUIRE(z.size() == 1);
  CHECK(z[0].left_index == 1);
  CHECK(z[0].position == Approx(1.25));
  // Δ√(y1²σ0² + y0²σ1²)/(y0 − y1)² = √(1.5²·0.01 + 0.5²·0.01)/4
  CHECK(z[0].standard_error == Approx(std::sqrt(2.25 * 0.01 + 0.25 * 0.01) / 4.0).epsilon(round_off));
  CHECK(z[0].direction == 1);

  Profile exact{{0.0, 1.0, 2.0}, {-1.0, 0.0, 1.0}, {0.1, 0.1, 0.1}};
  const auto e = zero_crossings(exact);
  REQUIRE(e.size() == 1);
  CHECK(e[0].position == 1.0);
  CHECK(e[0].standard_error == Approx(0.1));
  CHECK(zero_crossings(Profile{{0.0, 1.0}, {1.0, 2.0}, {0.0, 0.0}}).empty());
}

TEST_CASE("Knudsen-layer mask excludes 2.5 local mean free paths at each wall", "[profiles]") {
  std::vector<double> x, n;
  for (int i = 0; i < 40; ++i) {
    x.push_back(i + 0.5);
    n.push_back(number_density(3, i < 20 ? 0.05 : 0.3));  // dilute near the low wall, dense near the high one
  }
  const std::vector<double> lambda = local_mean_free_path(3, n);
  CHECK(lambda[0] == Approx(mean_free_path(3, 0.05)).epsilon(round_off));
  const auto mask = knudsen_bulk_mask(x, lambda, 0.0, 40.0);
  // φ = 0.05: 2.5λ = 5.18σ → strips at 0.5 … 4.5 excluded, 5.5 kept.
  CHECK_FALSE(mask[4]);
  CHECK(mask[5]);
  // φ = 0.3: 2.5λ = 0.40σ → only centres closer than 0.40 are excluded; 39.5 is 0.5 away: kept.
  CHECK(mask[39]);
  const auto strict = knudsen_bulk_mask(x, lambda, 0.0, 40.0, 4.0);  // 4λ = 0.63σ at φ = 0.3
  CHECK_FALSE(strict[39]);
  CHECK_THROWS_AS(knudsen_bulk_mask(x, lambda, 40.0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(knudsen_bulk_mask(x, std::vector<double>(3, 1.0), 0.0, 40.0), std::invalid_argument);
}

TEST_CASE("profile input checks", "[profiles]") {
  CHECK_THROWS_AS(central_gradient(Profile{{0.0}, {1.0}, {0.0}}), std::invalid_argument);
  CHECK_THROWS_AS(central_gradient(Profile{{1.0, 0.0}, {1.0, 2.0}, {0.0, 0.0}}), std::invalid_argument);
  CHECK_THROWS_WITH(central_gradient(Profile{{0.0, 1.0}, {1.0, 2.0}, {0.0, -1.0}}),
                    Catch::Contains("standard_error"));
}

TEST_CASE("windowed gradient is exact for quadratics and quieter than central differences", "[unit][profiles]") {
  using namespace grainflow::analysis;
  Profile p;
  for (int k = 0; k < 20; ++k) {
    const double x = 0.5 * k;
    p.position.push_back(x);
    p.value.push_back(1.0 + 2.0 * x - 0.3 * x * x);
    p.standard_error.push_back(0.1);
  }
  const Profile g = windowed_gradient(p, 2);
  for (std::size_t k = 2; k + 2 < 20; ++k) CHECK(g.value[k] == Approx(2.0 - 0.6 * p.position[k]).epsilon(1e-12));
  // ends: the window shifts inward, so the slope is that of the shifted window's centre
  CHECK(g.value[0] == Approx(2.0 - 0.6 * p.position[2]).epsilon(1e-12));
  // noise: √(3/(h(h+1)(2h+1)))σ/Δx = √(1/10)·0.1/0.5 for h = 2, against √2σ/(2Δx) for central differences
  CHECK(g.standard_error[5] == Approx(std::sqrt(0.1) * 0.1 / 0.5).epsilon(1e-12));
  CHECK(g.standard_error[5] < central_gradient(p).standard_error[5]);
  CHECK_THROWS_AS(windowed_gradient(p, 0), std::invalid_argument);
}
