// Event-time predictors against closed forms and round-off edge cases.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/collision_rule.h"
#include "engine/predict.h"
#include "engine/random.h"

using namespace grainflow;

TEST_CASE("head-on pair contact time is (distance - sigma) / closing speed", "[unit][predict]") {
  const Vec<3> r(3.0, 0.0, 0.0), v(-2.0, 0.0, 0.0);
  CHECK(pair_contact_delay<3>(r, v, 1.0) == Approx(1.0));
}

TEST_CASE("oblique pair contact matches the quadratic root", "[unit][predict]") {
  const Vec<2> r(2.0, 0.5), v(-1.0, 0.0);
  // |r + v s| = 1 → (2 − s)² + 0.25 = 1 → s = 2 − √0.75
  CHECK(pair_contact_delay<2>(r, v, 1.0) == Approx(2.0 - std::sqrt(0.75)));
}

TEST_CASE("receding, missing and overlapping pairs", "[unit][predict]") {
  CHECK(pair_contact_delay<3>(Vec<3>(2, 0, 0), Vec<3>(1, 0, 0), 1.0) == never);      // receding
  CHECK(pair_contact_delay<3>(Vec<3>(2, 2, 0), Vec<3>(-1, 0, 0), 1.0) == never);     // misses
  CHECK(pair_contact_delay<3>(Vec<3>(0.999999999, 0, 0), Vec<3>(-1, 0, 0), 1.0) == 0.0);  // overlapped, approaching: now
  CHECK(pair_contact_delay<3>(Vec<3>(0.999999999, 0, 0), Vec<3>(1, 0, 0), 1.0) == never);  // overlapped, receding: never
  CHECK(pair_contact_delay<3>(Vec<3>(1.0, 0, 0), Vec<3>(0, 1, 0), 1.0) == never);          // sliding contact
}

TEST_CASE("ballistic and accelerated interval exits", "[unit][predict]") {
  auto e = interval_exit(0.5, 2.0, 0.0, 0.0, 1.0);
  CHECK(e.direction == +1);
  CHECK(e.delay == Approx(0.25));
  e = interval_exit(0.5, -1.0, 0.0, 0.0, 1.0);
  CHECK(e.direction == -1);
  CHECK(e.delay == Approx(0.5));
  // Thrown upward from the floor of the cell under gravity g = −2: returns after 2v/|g|.
  e = interval_exit(0.0, 1.0, -2.0, 0.0, 10.0);
  CHECK(e.direction == -1);
  CHECK(e.delay == Approx(1.0));
  // Reaches the ceiling before turning: x = 0.5 + 3s − s² = 1 at s = (3 − √7)/2.
  e = interval_exit(0.5, 3.0, -2.0, 0.0, 1.0);
  CHECK(e.direction == +1);
  CHECK(e.delay == Approx((3.0 - std::sqrt(7.0)) / 2.0));
  // At rest under gravity towards lo: x = 0.5 − s² = 0 at s = √0.5.
  e = interval_exit(0.5, 0.0, -2.0, 0.0, 1.0);
  CHECK(e.direction == -1);
  CHECK(e.delay == Approx(std::sqrt(0.5)));
  // At rest without force: never leaves.
  CHECK(interval_exit(0.5, 0.0, 0.0, 0.0, 1.0).delay == never);
  // Slightly outside by round-off and moving out: leaves now, never with a negative time.
  e = interval_exit(1.0 + 1e-15, 1.0, 0.0, 0.0, 1.0);
  CHECK(e.delay == 0.0);
}

// stays_inside_until lets Simulation::schedule skip exits later than the collision candidate; a
// wrong "stays inside" would drop an exit that should have been the event. Random flights and
// near-tangent ones (the turning point within 1e-15 … 1e-6 of a face, where the roots are least
// accurate), with horizons around the exit time and within 1e-15 … 0.1 of it: whenever it says "inside until h", interval_exit's
// delay must be later than h. It must also say so often, or the shortcut would be useless.
TEST_CASE("a flight said to stay inside until the horizon leaves after it", "[unit][predict]") {
  Rng rng(42);
  const double lo = 2.0, hi = 3.037;  // an interior cell of side 1.037
  std::size_t inside = 0, tangent_inside = 0;
  const std::size_t draws = 200000;
  for (std::size_t k = 0; k < draws; ++k) {
    double x = lo + (hi - lo) * rng.uniform(), v = rng.normal(), g = k % 4 == 0 ? 0.0 : 0.5 * rng.normal();
    const bool tangent = k % 2 == 1;
    if (tangent) {  // turns back at hi − (hi − x)(1 + η), |η| ≤ 1e-6: v > 0, g = −v²/(2 (hi − x)(1 + η))
      v = std::abs(v) + 1e-3;
      const double eta = (rng.uniform() < 0.5 ? -1.0 : 1.0) * std::pow(10.0, -15.0 + 9.0 * rng.uniform());
      g = -v * v / (2.0 * (hi - x) * (1.0 + eta));
    }
    const double exact = interval_exit(x, v, g, lo, hi).delay;
    const double turn = g != 0.0 ? std::abs(v / g) : (hi - lo) / std::max(std::abs(v), 1e-3);
    const double scale = exact != never ? exact : turn;
    // every third horizon within 1e-15 … 0.1 of the exit itself, where a bound without its margins fails
    const double horizon = k % 3 == 0 && exact != never
                               ? exact * (1.0 + (rng.uniform() < 0.5 ? -1.0 : 1.0) * std::pow(10.0, -15.0 + 14.0 * rng.uniform()))
                               : scale * std::pow(10.0, -3.0 + 3.1 * rng.uniform());  // 1e-3 … 1.26 × the exit
    if (!stays_inside_until(x, v, g, lo, hi, horizon)) continue;
    ++inside;
    if (tangent) ++tangent_inside;
    INFO("x = " << x << ", v = " << v << ", g = " << g << ", horizon = " << horizon << ", exit = " << exact);
    REQUIRE(exact > horizon);
  }
  CHECK(inside > draws / 4);
  CHECK(tangent_inside > draws / 10);
  // on a face (or outside by round-off) nothing is certain
  CHECK_FALSE(stays_inside_until(lo, 0.0, 0.0, lo, hi, 1e-12));
  CHECK_FALSE(stays_inside_until(hi + 1e-15, -1.0, 0.0, lo, hi, 1e-12));
}

TEST_CASE("growing contact distance (Lubachevsky-Stillinger)", "[unit][predict]") {
  // At rest, separation 2, σ = 1 growing at 0.5: contact when 1 + 0.5 s = 2 → s = 2.
  CHECK(growing_contact_delay<3>(Vec<3>(2, 0, 0), Vec<3>::Zero(), 1.0, 0.5) == Approx(2.0));
  // Receding slower than the growth: caught up; (2 + 0.1 s) = 1 + 0.5 s → s = 2.5.
  CHECK(growing_contact_delay<3>(Vec<3>(2, 0, 0), Vec<3>(0.1, 0, 0), 1.0, 0.5) == Approx(2.5));
  // At contact and opening faster than the growth: never (while A ≥ 0).
  CHECK(growing_contact_delay<3>(Vec<3>(1, 0, 0), Vec<3>(1, 0, 0), 1.0, 0.5) == never);
}

TEST_CASE("collision rule conserves momentum and dissipates (1 - e^2) of the normal energy", "[unit][collide]") {
  const Vec<3> r(1.0, 0.0, 0.0), v(-2.0, 1.0, 0.0);
  const auto out = resolve_collision<3>(r, v, 0.8, 1.0);
  // normal relative velocity −2 → +1.6; Δp_i = (m/2)(1.6 + 2) x̂
  CHECK(out.impulse_on_i[0] == Approx(1.8));
  CHECK(out.impulse_on_i[1] == 0.0);
  CHECK(out.energy_change == Approx(-0.25 * (1 - 0.64) * 4.0));
  const auto elastic = resolve_collision<3>(r, v, 1.0, 1.0);
  CHECK(elastic.energy_change == Approx(0.0).margin(1e-15));
}

TEST_CASE("TC model switches to elastic within t_c of a previous collision", "[unit][collide]") {
  CollisionRule rule{0.5, 0.01, 1.0};
  CHECK(rule.effective_restitution(1.0, 0.995, 0.0) == 1.0);
  CHECK(rule.effective_restitution(1.0, 0.0, 0.995) == 1.0);
  CHECK(rule.effective_restitution(1.0, 0.98, 0.98) == 0.5);
  rule.tc_time = 0.0;
  CHECK(rule.effective_restitution(1.0, 1.0, 1.0) == 0.5);
}
