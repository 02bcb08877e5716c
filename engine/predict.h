#pragma once
// Event-time predictors: pure functions of the current state, robust to round-off.
// Conventions: every function returns a *delay* s ≥ 0 from "now", or `never`. Approaching pairs
// that already touch or overlap (by round-off) collide now (s = 0); receding pairs never do, which
// is what stops two nearly simultaneous events from re-ordering each other forever.
#include <algorithm>
#include <cmath>

#include "engine/vector_math.h"

namespace grainflow {

/// Delay until two spheres with separation r = r_i − r_j and relative velocity v = v_i − v_j first
/// reach contact distance σ: the smaller root of |r + v s|² = σ², in the stable form
/// s = (r² − σ²) / (−r·v + √((r·v)² − v²(r² − σ²))). A uniform external force cancels in r and v.
template <int D>
inline double pair_contact_delay(const Vec<D>& r, const Vec<D>& v, double contact_distance) {
  const double b = r.dot(v);
  if (b >= 0.0) return never;  // receding or sliding: no contact ahead
  const double c = r.squaredNorm() - contact_distance * contact_distance;
  if (c <= 0.0) return 0.0;  // touching (or overlapped by round-off) and approaching: now
  const double disc = b * b - v.squaredNorm() * c;
  if (disc <= 0.0) return never;  // misses
  return c / (-b + std::sqrt(disc));
}

/// As pair_contact_delay, for a contact distance that grows as σ + ġ s (Lubachevsky–Stillinger
/// compression, used only to prepare dense states): the earliest s ≥ 0 with
/// |r + v s|² = (σ + ġ s)², i.e. A s² + 2B s + C = 0 with A = v² − ġ², B = r·v − σġ, C = r² − σ².
/// B < 0 means the gap is closing. With A < 0 the growth always catches up.
template <int D>
inline double growing_contact_delay(const Vec<D>& r, const Vec<D>& v, double contact_distance, double growth_rate) {
  const double a = v.squaredNorm() - growth_rate * growth_rate;
  const double b = r.dot(v) - contact_distance * growth_rate;
  const double c = r.squaredNorm() - contact_distance * contact_distance;
  if (c <= 0.0) {  // at contact (round-off): now if closing, else when the growth catches up
    if (b < 0.0) return 0.0;
    return a < 0.0 ? -2.0 * b / a : never;
  }
  if (a >= 0.0 && b >= 0.0) return never;
  const double disc = b * b - a * c;
  if (disc < 0.0) return never;
  return c / (-b + std::sqrt(disc));
}

/// Delay until a one-dimensional flight x(s) = x + v s + ½ g s² crosses a plane at distance
/// d = x − x_plane, moving outward (`outward` = +1: crossing upward, requires d ≤ 0; −1: downward,
/// requires d ≥ 0; a d of the wrong sign by round-off counts as on the plane). Roots of
/// ½ g s² + v s + d = 0 come from the cancellation-free pair q = −½(v + sgn(v)√(v² − 2gd)),
/// s ∈ {d/q, 2q/g}; the earliest s ≥ 0 at which the velocity points outward wins, so a particle
/// thrown back by the force (it returns through the plane it just crossed) is not missed.
inline double plane_crossing_delay(double d, double v, double g, int outward) {
  d = outward > 0 ? std::min(d, 0.0) : std::max(d, 0.0);
  if (g == 0.0) return outward * v > 0.0 ? std::max(0.0, -d / v) : never;
  const double disc = v * v - 2.0 * g * d;
  if (disc < 0.0) return never;
  const double root = std::sqrt(disc);
  const double q = -0.5 * (v + (v >= 0.0 ? root : -root));
  auto leaves = [&](double s) {
    const double speed = outward * (v + g * s);
    return s >= 0.0 && (speed > 0.0 || (speed == 0.0 && outward * g > 0.0));
  };
  double best = never;
  const double s1 = q != 0.0 ? d / q : 0.0;
  if (leaves(s1)) best = s1;
  const double s2 = 2.0 * q / g;
  if (leaves(s2) && s2 < best) best = s2;
  return best;
}

/// Where a one-dimensional flight first leaves the interval [lo, hi].
struct ExitPrediction {
  double delay = never;  ///< s ≥ 0, or never if it stays inside forever
  int direction = 0;     ///< +1 through hi, −1 through lo
};

/// Exit from [lo, hi] under constant acceleration g (g = 0: ballistic). The face ahead is tried
/// first: a flight crosses it (if at all) while still moving towards it, i.e. before it can turn
/// back to the other face, so the other face's root (a second square root) is needed only when the
/// face ahead is never reached.
inline ExitPrediction interval_exit(double x, double v, double g, double lo, double hi) {
  const bool rising = v > 0.0 || (v == 0.0 && g > 0.0);
  if (rising) {
    const double up = plane_crossing_delay(x - hi, v, g, +1);
    if (up != never) return {up, +1};
    const double down = plane_crossing_delay(x - lo, v, g, -1);
    return down != never ? ExitPrediction{down, -1} : ExitPrediction{};
  }
  const double down = plane_crossing_delay(x - lo, v, g, -1);
  if (down != never) return {down, -1};
  const double up = plane_crossing_delay(x - hi, v, g, +1);
  return up != never ? ExitPrediction{up, +1} : ExitPrediction{};
}

/// True if the flight x + v s + ½ g s² certainly stays strictly inside (lo, hi) for 0 ≤ s ≤ horizon:
/// its displacement is at most (|v| + ½|g| s) s, checked against the nearer face with margins of
/// 1e-9 — far above the round-off of interval_exit's roots, even near a tangent flight, where a root
/// can be off by ~√ε relative but only where the displacement bound is within ~ε of the room. Then
/// interval_exit's delay is later than the horizon, and a caller that only needs exits before it
/// (Simulation::schedule: an exit later than the collision candidate never wins) can skip the roots.
inline bool stays_inside_until(double x, double v, double g, double lo, double hi, double horizon) {
  const double room = std::min(x - lo, hi - x);
  const double h = horizon * (1.0 + 1e-9);
  return (std::abs(v) + 0.5 * std::abs(g) * h) * h < room * (1.0 - 1e-9);
}

/// interval_exit for g = 0 without the general quadratic: the same arithmetic, so the same result.
inline ExitPrediction ballistic_exit(double x, double v, double lo, double hi) {
  if (v > 0.0) return {std::max(0.0, (hi - x) / v), +1};
  if (v < 0.0) return {std::max(0.0, (lo - x) / v), -1};
  return {};
}

}  // namespace grainflow
