#pragma once
// Strip profiles for bounded conduction (physics.md §5.2–5.3): the range of particle centres,
// [σ/2, L_x − σ/2] between the walls at x = 0 and L_x, is cut into strips of width w. (Momentum and
// energy pass between gas and wall at the centre's contact plane x = σ/2, so the walls' fluxes
// belong to the first and last strip edges; a strip reaching into 0 ≤ x < σ/2 would be empty.) Per strip, time-averaged over a sample interval:
//   n_k   = ∫ N_k dt / (V_k Δt)                          number density
//   T_k   = ∫ Σ_{i∈k} m c_i² dt / (D ∫ N_k dt)           temperature (u = 0 here)
//   Γ_k   = Σ_{contacts in k} |ΔK| / (V_k Δt)           collisional dissipation per volume
//   ω_k   = (collisions of particles in k) / ∫ N_k dt    collision frequency per particle
//   W_k   = Σ F (x_out − x_in) / (V_k Δt)                work of the body force per volume
// and at every strip edge (plane x_p, including the walls), by the method of planes:
//   q_x(x_p)   = (1/(AΔt)) [Σ_crossings ½ m v² sgn v_x + Σ_collisions across x_p (energy carried)]
//   P_xx(x_p)  = (1/(AΔt)) [Σ_crossings m |v_x|       + Σ_collisions across x_p Δp_x sgn(x_i − x_j)]
// The collisional energy is carried piecewise: the energy −ΔE_j moves from j to the contact point,
// where the loss ΔK is deposited, and ΔE_i from there to i. With that choice the balances
//   q(x_{k+1}) − q(x_k) = (W_k − Γ_k) w   and   P_xx(x_{k+1}) − P_xx(x_k) = F n_k w
// hold strip by strip up to the change of stored energy and momentum over the interval, which
// vanishes in the steady state. At the walls, q is the energy the wall puts into the gas.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "engine/observer.h"

namespace grainflow {

template <int D>
class StripProfileObserver : public Observer<D> {
 public:
  /// `strips` strips over [lo, hi) (the centre range); `force` is F_x per particle (acceleration × mass).
  StripProfileObserver(const Vec<D>& box, double lo, double hi, int strips, double force)
      : box_(box), lo_(lo), strips_(strips), width_((hi - lo) / strips), force_(force) {
    area_ = box.prod() / box[0];
    reset_sums();
  }

  bool wants_collisions() const override { return true; }
  bool wants_walls() const override { return true; }

  int strips() const { return strips_; }
  double width() const { return width_; }
  double origin() const { return lo_; }  ///< x of plane 0

  void on_start(const SystemView<D>& s) override {
    flushed_.assign(s.size(), s.time);
    mass_ = s.mass;
    start_ = s.time;
    reset_sums();
  }

  void on_collision(const CollisionRecord<D>& c) override {
    flush(c.i, c.time, c.position_i, c.velocity_i);
    flush(c.j, c.time, c.position_j, c.velocity_j);
    const double xi = c.position_i[0], xj = c.position_j[0];
    const double xc = 0.5 * (xi + xj);
    const Vec<D>& dp = c.impulse_i;
    const double de_i = dp.dot(c.velocity_i) + 0.5 * dp.squaredNorm() / mass_;
    const double de_j = -dp.dot(c.velocity_j) + 0.5 * dp.squaredNorm() / mass_;
    const double direction = xi > xj ? 1.0 : -1.0;
    // planes strictly between j and the contact carry −ΔE_j; between the contact and i, ΔE_i
    add_across(xj, xc, -de_j * direction, heat_collisional_);
    add_across(xc, xi, de_i * direction, heat_collisional_);
    add_across(xj, xi, dp[0] * direction, pressure_collisional_);
    dissipation_[strip_of(xc)] -= c.energy_change;
    collisions_[strip_of(xi)] += 1.0;
    collisions_[strip_of(xj)] += 1.0;
  }

  void on_wall(const WallRecord<D>& w) override {
    flush(w.i, w.time, w.position, w.velocity_before);
    const double gain = 0.5 * mass_ * (w.velocity_after.squaredNorm() - w.velocity_before.squaredNorm());
    // flux in +x at the cold wall (x = 0) is the energy it gives; at the hot wall it is minus that
    heat_kinetic_[w.wall == 0 ? 0 : strips_] += w.wall == 0 ? gain : -gain;
    // momentum given to the wall: the x-momentum flux through the wall plane
    const double dpx = mass_ * (w.velocity_after[0] - w.velocity_before[0]);
    pressure_kinetic_[w.wall == 0 ? 0 : strips_] += w.wall == 0 ? dpx : -dpx;
  }

  /// Per-strip and per-plane values of one sample interval (densities, fluxes per area and time).
  struct Interval {
    double duration = 0.0;
    std::vector<double> number_density, temperature, dissipation_rate, collision_frequency, force_work;  // strips
    std::vector<double> heat_flux_kinetic, heat_flux_collisional, pressure_xx_kinetic,
        pressure_xx_collisional;  // planes x_p = p w, p = 0 … strips
  };

  Interval close_interval(const SystemView<D>& s) {
    for (std::size_t i = 0; i < s.size(); ++i) flush(i, s.time, s.position(i), s.velocity(i));
    Interval out;
    out.duration = s.time - start_;
    const double dt = out.duration > 0.0 ? out.duration : 1.0;
    const double strip_volume = area_ * width_;
    out.number_density.resize(strips_);
    out.temperature.resize(strips_);
    out.dissipation_rate.resize(strips_);
    out.collision_frequency.resize(strips_);
    out.force_work.resize(strips_);
    for (int k = 0; k < strips_; ++k) {
      out.number_density[k] = occupancy_[k] / (strip_volume * dt);
      out.temperature[k] = occupancy_[k] > 0.0 ? mass_ * speed2_[k] / (D * occupancy_[k]) : 0.0;
      out.dissipation_rate[k] = dissipation_[k] / (strip_volume * dt);
      out.collision_frequency[k] = occupancy_[k] > 0.0 ? collisions_[k] / occupancy_[k] : 0.0;
      out.force_work[k] = work_[k] / (strip_volume * dt);
    }
    auto per_area = [&](const std::vector<double>& v) {
      std::vector<double> o(v.size());
      for (std::size_t p = 0; p < v.size(); ++p) o[p] = v[p] / (area_ * dt);
      return o;
    };
    out.heat_flux_kinetic = per_area(heat_kinetic_);
    out.heat_flux_collisional = per_area(heat_collisional_);
    out.pressure_xx_kinetic = per_area(pressure_kinetic_);
    out.pressure_xx_collisional = per_area(pressure_collisional_);
    on_start(s);
    return out;
  }

  std::vector<double> saved_state() const override {
    std::vector<double> out{start_};
    for (const std::vector<double>* v : sums_of(*this)) out.insert(out.end(), v->begin(), v->end());
    return out;
  }
  void restore_state(const std::vector<double>& state) override {
    SavedStateReader in(state);
    start_ = in.next();
    for (std::vector<double>* v : sums_of(*this)) in.fill(*v);
    in.finish();
  }

 private:
  int strip_of(double x) const {
    const int k = static_cast<int>(std::floor((x - lo_) / width_));
    return k < 0 ? 0 : (k >= strips_ ? strips_ - 1 : k);
  }

  /// Adds `amount` to every interior plane strictly between a and b.
  void add_across(double a, double b, double amount, std::vector<double>& planes) const {
    const double lo = std::min(a, b) - lo_, hi = std::max(a, b) - lo_;
    const int first = static_cast<int>(std::floor(lo / width_)) + 1;
    const int last = static_cast<int>(std::ceil(hi / width_)) - 1;
    for (int p = std::max(first, 1); p <= std::min(last, strips_ - 1); ++p) {
      const double x = p * width_;
      if (x > lo && x < hi) planes[p] += amount;
    }
  }

  /// Integrates particle i's flight from its last flush to t (state (x, v) given at t, before any
  /// velocity change): occupancy and ∫ m c² per strip, plane crossings, and the force's work.
  void flush(std::size_t i, double t, const Vec<D>& x_end, const Vec<D>& v_end) {
    const double duration = t - flushed_[i];
    if (duration <= 0.0) return;
    flushed_[i] = t;
    const double g = force_ / mass_;
    // flight parametrised from its start: x(s) = x0 + u s + ½ g s², s ∈ [0, duration]
    const double u = v_end[0] - g * duration;
    const double x0 = x_end[0] - u * duration - 0.5 * g * duration * duration;
    double transverse2 = 0.0;
    for (int k = 1; k < D; ++k) transverse2 += v_end[k] * v_end[k];
    // plane crossings, in time order
    crossing_times_.clear();
    double x_min = std::min(x0, x_end[0]), x_max = std::max(x0, x_end[0]);
    if (g != 0.0) {
      const double turn = -u / g;
      if (turn > 0.0 && turn < duration) {
        const double xt = x0 + 0.5 * u * turn;
        x_min = std::min(x_min, xt);
        x_max = std::max(x_max, xt);
      }
    }
    const int p_first = std::max(1, static_cast<int>(std::floor((x_min - lo_) / width_)) + 1);
    const int p_last = std::min(strips_ - 1, static_cast<int>(std::ceil((x_max - lo_) / width_)) - 1);
    for (int p = p_first; p <= p_last; ++p) add_plane_roots(lo_ + p * width_, x0, u, g, duration);
    std::sort(crossing_times_.begin(), crossing_times_.end());
    double s_prev = 0.0;
    for (std::size_t q = 0; q <= crossing_times_.size(); ++q) {
      const double s_next = q < crossing_times_.size() ? crossing_times_[q] : duration;
      const double ds = s_next - s_prev;
      if (ds > 0.0) {
        const double s_mid = 0.5 * (s_prev + s_next);
        const double x_mid = x0 + u * s_mid + 0.5 * g * s_mid * s_mid;
        const int k = strip_of(x_mid);
        const double vx_mid = u + g * s_mid;
        occupancy_[k] += ds;
        speed2_[k] += ds * (vx_mid * vx_mid + transverse2 + g * g * ds * ds / 12.0);
        const double x_prev = x0 + u * s_prev + 0.5 * g * s_prev * s_prev;
        const double x_next = x0 + u * s_next + 0.5 * g * s_next * s_next;
        work_[k] += force_ * (x_next - x_prev);
      }
      if (q < crossing_times_.size()) {
        const double s = crossing_times_[q];
        const double vx = u + g * s;
        const double xs = x0 + u * s + 0.5 * g * s * s;
        const int p = static_cast<int>(std::lround((xs - lo_) / width_));
        if (p >= 1 && p <= strips_ - 1) {
          const double energy = 0.5 * mass_ * (vx * vx + transverse2);
          heat_kinetic_[p] += vx > 0.0 ? energy : -energy;
          pressure_kinetic_[p] += mass_ * std::abs(vx);
        }
      }
      s_prev = s_next;
    }
  }

  /// Times s ∈ (0, duration) at which x(s) = plane.
  void add_plane_roots(double plane, double x0, double u, double g, double duration) {
    const double d = x0 - plane;
    if (g == 0.0) {
      if (u != 0.0) {
        const double s = -d / u;
        if (s > 0.0 && s < duration) crossing_times_.push_back(s);
      }
      return;
    }
    const double disc = u * u - 2.0 * g * d;
    if (disc < 0.0) return;
    const double root = std::sqrt(disc);
    const double q = -0.5 * (u + (u >= 0.0 ? root : -root));
    const double candidates[2] = {q != 0.0 ? d / q : -1.0, 2.0 * q / g};
    for (double s : candidates)
      if (s > 0.0 && s < duration) crossing_times_.push_back(s);
  }

  /// Every per-particle and per-strip sum of the open interval, in one order for saving and restoring.
  /// (Self is this class, const or not.)
  template <class Self>
  static auto sums_of(Self& self) {
    return std::array{&self.flushed_, &self.occupancy_, &self.speed2_, &self.dissipation_, &self.collisions_,
                      &self.work_, &self.heat_kinetic_, &self.heat_collisional_, &self.pressure_kinetic_,
                      &self.pressure_collisional_};
  }

  void reset_sums() {
    occupancy_.assign(strips_, 0.0);
    speed2_.assign(strips_, 0.0);
    dissipation_.assign(strips_, 0.0);
    collisions_.assign(strips_, 0.0);
    work_.assign(strips_, 0.0);
    heat_kinetic_.assign(strips_ + 1, 0.0);
    heat_collisional_.assign(strips_ + 1, 0.0);
    pressure_kinetic_.assign(strips_ + 1, 0.0);
    pressure_collisional_.assign(strips_ + 1, 0.0);
  }

  Vec<D> box_;
  double lo_;
  int strips_;
  double width_, force_, area_ = 1.0, mass_ = 1.0, start_ = 0.0;
  std::vector<double> flushed_, crossing_times_;
  std::vector<double> occupancy_, speed2_, dissipation_, collisions_, work_;
  std::vector<double> heat_kinetic_, heat_collisional_, pressure_kinetic_, pressure_collisional_;
};

}  // namespace grainflow
