#pragma once
// Lees–Edwards "sliding brick" boundaries for simple shear (physics.md §6.2; Lees & Edwards,
// J. Phys. C 5, 1921, 1972): shear along x, gradient along y, periodic in z. The image box above
// y = L_y is displaced by δ(t) = γ̇ L_y t (mod L_x) along x and moves with +γ̇ L_y. Particles keep
// lab-frame velocities; the streaming velocity is u_x = γ̇ (y − L_y/2).
//
// Sheared cells. Cells are a regular lattice in the sheared coordinate ξ = x − s(t)(y − L_y/2)
// (and y, z), with the tilt s(t) = γ̇ (t − t_m) running from −s_e/2 to s_e/2 over epoch m
// (t_m = m s_e/γ̇). The cell faces normal to x move and tilt with the flow, so particles cross them
// at their peculiar speed: lab-frame cells are crossed at up to γ̇ L_y/2 more, which made a shear
// run at N = 10^4 cost 3.2 events per collision against 1.75 at rest. Two points in cells that are
// not neighbours in ξ are ≥ w_x/√(1 + s²) apart, so the 3^D neighbourhood is complete when
// w_x ≥ σ √(1 + (s_e/2)²). In ξ the Lees–Edwards image of the opposite layer is displaced by
// δ(t) − s(t) L_y = δ(t_m), constant in an epoch: a particle in the first or last layer scans
// 4 cells of that image row, and nothing has to be re-scanned while the offset moves. At the end
// of an epoch the tilt is set back by s_e and every particle is placed and predicted afresh
// (Simulation's epoch change); positions are kept as the images with ξ ∈ [0, L_x), so that the
// cell walk's image shifts hold (observers and run files see x outside [0, L_x) by up to
// s_e L_y / 4: frames wrap them).
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "engine/boundary_cells.h"
#include "engine/boundary_periodic.h"

namespace grainflow {

template <int D>
class LeesEdwardsBoundary {
  static_assert(D >= 2, "Lees–Edwards needs a gradient axis");

 public:
  using Coords = typename CellGrid<D>::Coords;

  /// The smallest epoch strain s_e the cells are made for: w_x ≥ σ √(1 + (s_e/2)²) = 1.077 σ.
  /// Larger cells allow larger epochs (attach_grid): fewer epoch changes, more pairs per scan.
  /// 0.8 rather than 0.5 (w_x ≥ 1.031 σ): at N = 10^4 (φ = 0.3) 24 x cells instead of 25 and epochs
  /// of strain 0.82 instead of 0.55; the epoch changes' N predictions cost more than the 4% more
  /// pairs per scan (callgrind, shear N = 10^4: −2.8% instructions; bench/RESULTS.md).
  static constexpr double minimum_epoch_strain = 0.8;

  /// The offset is δ(t) = γ̇ L_y t mod L_x: the images slide from δ = 0 at t = 0.
  LeesEdwardsBoundary(const Vec<D>& box, double shear_rate) : box_(box), shear_rate_(shear_rate) {}

  const Vec<D>& box() const { return box_; }
  double shear_rate() const { return shear_rate_; }

  /// δ(t) ∈ [0, L_x).
  double offset(double t) const {
    const double d = shear_rate_ * box_[1] * t;
    return d - box_[0] * std::floor(d / box_[0]);
  }

  /// s(t): the cells' tilt dx/dy at time t in the current epoch.
  double tilt(double t) const { return shear_rate_ == 0.0 ? 0.0 : shear_rate_ * (t - epoch_ * epoch_length_); }
  double epoch_strain() const { return epoch_strain_; }

  Vec<D> cell_sides(double min_side) const {
    Vec<D> sides = Vec<D>::Constant(min_side);
    sides[0] *= std::sqrt(1.0 + 0.25 * minimum_epoch_strain * minimum_epoch_strain);
    return sides;
  }

  /// Checks the grid (built from cell_sides(min_side)) and sets the epoch strain its x side allows.
  void attach_grid(const CellGrid<D>& grid, double min_side) {
    nx_ = grid.count(0);
    ny_ = grid.count(1);
    width_x_ = grid.width(0);
    if (grid.count(0) < 4) {
      const double side = cell_sides(min_side)[0];
      throw std::invalid_argument("box edge L_x = " + std::to_string(box_[0]) +
                                  " σ is too short for Lees–Edwards cells: need ≥ 4 cells of side ≥ " +
                                  std::to_string(side) + " σ (L_x ≥ " + std::to_string(4.0 * side) + " σ)");
    }
    for (int k = 1; k < D; ++k)
      if (grid.count(k) < 3)
        throw std::invalid_argument("box edge " + std::to_string(box_[k]) +
                                    " σ is too short: need ≥ 3 cells of side ≥ σ (edge ≥ 3σ)");
    const double ratio = width_x_ / min_side;
    // 1 − 1e-12: the tilt at an epoch's end carries round-off; the bound must hold with it
    epoch_strain_ = std::min(1.0, 2.0 * std::sqrt(std::max(ratio * ratio - 1.0, 0.0)) * (1.0 - 1e-12));
    epoch_length_ = shear_rate_ == 0.0 ? never : epoch_strain_ / std::abs(shear_rate_);
  }

  /// The epoch containing t (construction). A function of t only, so that a
  /// run and its resumption from a checkpoint at t use the same cells.
  void start_epoch(double t) {
    epoch_ = shear_rate_ == 0.0 ? 0.0 : std::floor(t / epoch_length_ + 0.5);
  }
  void next_epoch() { epoch_ += 1.0; }
  /// The current epoch m, for a checkpoint: start_epoch(t) recomputes it from t, which at an
  /// epoch's end may round to the neighbouring epoch; the saved m does not.
  std::string saved_state() const {
    char text[40];
    std::snprintf(text, sizeof text, "epoch %a", epoch_);
    return text;
  }
  void restore_state(const std::string& state) {
    double m = 0.0;
    if (std::sscanf(state.c_str(), "epoch %la", &m) != 1 || !std::isfinite(m))
      throw std::invalid_argument("the saved Lees–Edwards state '" + state + "' is not 'epoch M'");
    epoch_ = m;
  }
  /// When the tilt reaches s_e/2 and the cells must be set back.
  double epoch_end() const { return shear_rate_ == 0.0 ? never : (epoch_ + 0.5) * epoch_length_; }

  /// The cell of x at time t; x is moved by whole periods of L_x to the image with ξ ∈ [0, L_x).
  Coords place(const CellGrid<D>& grid, Vec<D>& x, double t) const {
    Coords c = grid.coords_of(x);
    c[0] = wrap_sheared(x, tilt(t));
    return c;
  }

  /// As AxisAlignedCells::cell_exit. An exit through the moving x faces later than `horizon` is
  /// reported as never without its roots (stays_inside_until): in a sheared run the collision
  /// candidate is usually earlier, and the quadratic exit was 5% of the instructions (callgrind).
  ExitPrediction cell_exit(const CellGrid<D>& grid, const Coords& c, int axis, const Vec<D>& x, const Vec<D>& v,
                           const Vec<D>& g, bool forced, double t, double horizon) const {
    if (forced) throw std::logic_error("Lees–Edwards cells do not support a body force");
    if (axis != 0) return axis_aligned_exit<D>(grid, c, axis, x, v, g, false);
    // ξ(t + τ) = ξ + (v_x − s v_y − γ̇ (y − L_y/2)) τ − γ̇ v_y τ²: the faces tilt while y changes
    const double s = tilt(t), height = x[1] - 0.5 * box_[1];
    const double xi = x[0] - s * height, u = v[0] - s * v[1] - shear_rate_ * height, a = -2.0 * shear_rate_ * v[1];
    const double lo = grid.lower(0, c[0]), hi = grid.upper(0, c[0]);
    if (horizon != never && stays_inside_until(xi, u, a, lo, hi, horizon)) return {};
    return interval_exit(xi, u, a, lo, hi);
  }

  void pair(const Vec<D>& ri, const Vec<D>& vi, const Vec<D>& rj, const Vec<D>& vj, double t, Vec<D>& r,
            Vec<D>& v) const {
    r = ri - rj;
    v = vi - vj;
    const double ly = box_[1];
    if (r[1] > 0.5 * ly) {  // j's nearest image is the one above
      r[1] -= ly;
      r[0] -= offset(t);
      v[0] -= shear_rate_ * ly;
    } else if (r[1] < -0.5 * ly) {  // ... the one below
      r[1] += ly;
      r[0] += offset(t);
      v[0] += shear_rate_ * ly;
    }
    // positions lie up to s_e L_y/4 outside [0, L_x): |r_x| may exceed 2 L_x in tall boxes
    r[0] -= box_[0] * std::floor(r[0] / box_[0] + 0.5);
    for (int k = 2; k < D; ++k) r[k] = minimum_image(r[k], box_[k]);
  }

  /// Visits c's neighbour cells as visit(cell, shift, shift_vx), as PeriodicBoundary does; across
  /// the y faces the images are displaced by ±δ(t) along x and move with ±γ̇ L_y (the pair images
  /// of `pair`), and the 4 cells of the opposite layer whose images overlap c's neighbourhood in ξ
  /// are visited instead of 3.
  template <class F>
  void for_each_neighbour_cell(const CellGrid<D>& grid, const Coords& c, double t, F&& visit) const {
    const WalkRows rows = neighbourhood_rows<D>(grid, c, false, box_);
    for (int dy = 0; dy < 3; ++dy) {
      AxisRow y;
      y.add(rows.axis[1].part[dy], rows.axis[1].shift[dy]);
      const int cy = c[1] + dy - 1;
      if (cy >= 0 && cy < ny_) {
        visit_row_product<D, 3, 1, 3>(rows.axis[0], y, rows.axis[2], 0.0, visit);
        continue;
      }
      // image above: bottom-layer particles appear at x + δ (in ξ: + δ − s L_y); below: at x − δ
      const double sign = cy >= ny_ ? 1.0 : -1.0;
      const double lab = sign * offset(t), sheared = lab - sign * tilt(t) * box_[1];
      const int first_x = static_cast<int>(std::floor(((c[0] - 1) * width_x_ - sheared) / width_x_));
      AxisRow x;
      image_row(x, grid, first_x, lab);
      visit_row_product<D, 4, 1, 3>(x, y, rows.axis[2], sign * shear_rate_ * box_[1], visit);
    }
  }

  /// The far layer of c's neighbourhood after entering c along `axis`, as for a periodic box (the
  /// cells are a regular lattice in ξ), when neither the old nor the new cell touches the y faces;
  /// otherwise false (the caller scans every neighbour cell).
  template <class F>
  bool for_each_entered_cell(const CellGrid<D>& grid, const Coords& c, int axis, int direction, double /*t*/,
                             F&& visit) const {
    const int old_y = axis == 1 ? c[1] - direction : c[1];
    if (c[1] < 1 || c[1] > ny_ - 2 || old_y < 1 || old_y > ny_ - 2) return false;
    for_each_layer_cell<D>(grid, c, axis, direction, false, box_, visit);
    return true;
  }

  void cross_face(const CellGrid<D>& grid, Coords& c, int axis, int direction, Vec<D>& x, Vec<D>& v,
                  double t) const {
    const int target = c[axis] + direction;
    if (axis == 1 && (target < 0 || target >= grid.count(1))) {
      const double sign = target < 0 ? -1.0 : 1.0;  // +1: left through the top face
      c[1] = target < 0 ? grid.count(1) - 1 : 0;
      x[1] -= sign * box_[1];
      x[0] -= sign * offset(t);
      v[0] -= sign * shear_rate_ * box_[1];
      c[0] = wrap_sheared(x, tilt(t));
      return;
    }
    // along x the cells wrap with ξ, by whole periods; along y ξ is continuous inside the box
    cross_periodic_face<D>(grid, c, axis, direction, x, box_);
  }

  ExitPrediction wall_delay(const Vec<D>&, const Vec<D>&, const Vec<D>&) const { return {}; }
  void wall_collide(int, Vec<D>&) {}

  Vec<D> streaming_velocity(const Vec<D>& x) const {
    Vec<D> u = Vec<D>::Zero();
    u[0] = shear_rate_ * (x[1] - 0.5 * box_[1]);
    return u;
  }

 private:
  /// Moves x by whole periods of L_x so that ξ = x − s (y − L_y/2) ∈ [0, L_x); returns ξ's cell.
  int wrap_sheared(Vec<D>& x, double s) const {
    double xi = x[0] - s * (x[1] - 0.5 * box_[1]);
    const double periods = std::floor(xi / box_[0]);
    x[0] -= periods * box_[0];
    xi -= periods * box_[0];
    const int cx = static_cast<int>(std::floor(xi / width_x_));
    return cx < 0 ? 0 : (cx >= nx_ ? nx_ - 1 : cx);  // round-off at ξ = L_x
  }

  /// The 4 cells first_x … first_x + 3 of an image row with their lab-frame shifts `lab` + whole
  /// periods of L_x (first_x may lie several periods outside the grid in tall boxes).
  void image_row(AxisRow& row, const CellGrid<D>& grid, int first_x, double lab) const {
    int periods = 0;  // a few branches: an integer division per cell cost 10% of a shear run (callgrind)
    while (first_x + nx_ * periods < 0) ++periods;
    while (first_x + nx_ * periods >= nx_) --periods;
    row.size = 0;
    for (int q = 0; q < 4; ++q) {
      int wrapped = first_x + q + nx_ * periods, whole = -periods;
      if (wrapped >= nx_) {
        wrapped -= nx_;
        ++whole;
      }
      row.add(wrapped * grid.stride(0), lab + whole * box_[0]);
    }
  }

  Vec<D> box_;
  double shear_rate_;
  int nx_ = 0, ny_ = 0;
  double width_x_ = 1.0;
  double epoch_strain_ = minimum_epoch_strain;
  double epoch_length_ = never;
  double epoch_ = 0.0;  ///< m, as a double: t_m = m·epoch_length_ without an integer conversion
};

}  // namespace grainflow
