#pragma once
// Lees–Edwards "sliding brick" boundaries for simple shear (physics.md §6.2; Lees & Edwards,
// J. Phys. C 5, 1921, 1972): shear along x, gradient along y, periodic in z. The image box above
// y = L_y is displaced by δ(t) = γ̇ L_y t (mod L_x) along x and moves with +γ̇ L_y. Particles keep
// lab-frame velocities; the streaming velocity is u_x = γ̇ (y − L_y/2).
//
// Neighbour cells across the y faces slide: a particle in the top (bottom) cell layer scans 5 cells
// of the bottom (top) layer, chosen for the current δ, which covers every image position for the
// next w_x/(γ̇ L_y) of time; its prediction horizon is capped there (a "rescan" event), so no
// collision across the boundary is missed while the offset moves.
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/boundary_periodic.h"

namespace grainflow {

template <int D>
class LeesEdwardsBoundary {
  static_assert(D >= 2, "Lees–Edwards needs a gradient axis");

 public:
  using Coords = typename CellGrid<D>::Coords;

  /// `offset_at_start` is δ at `start_time` (0 for a new run; restored on resume).
  LeesEdwardsBoundary(const Vec<D>& box, double shear_rate, double start_time = 0.0, double offset_at_start = 0.0)
      : box_(box), shear_rate_(shear_rate), start_time_(start_time), start_offset_(offset_at_start) {}

  const Vec<D>& box() const { return box_; }
  double shear_rate() const { return shear_rate_; }

  /// δ(t) ∈ [0, L_x).
  double offset(double t) const {
    const double d = start_offset_ + shear_rate_ * box_[1] * (t - start_time_);
    return d - box_[0] * std::floor(d / box_[0]);
  }

  /// Checks the grid and keeps what the rescan horizon needs.
  void attach_grid(const CellGrid<D>& grid) {
    last_layer_ = grid.count(1) - 1;
    cell_width_x_ = grid.width(0);
    if (grid.count(0) < 5)
      throw std::invalid_argument("box edge L_x = " + std::to_string(box_[0]) +
                                  " σ is too short for Lees–Edwards cells: need ≥ 5 cells of side ≥ σ (L_x ≥ 5σ)");
    for (int k = 1; k < D; ++k)
      if (grid.count(k) < 3)
        throw std::invalid_argument("box edge " + std::to_string(box_[k]) +
                                    " σ is too short: need ≥ 3 cells of side ≥ σ (edge ≥ 3σ)");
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
    // after the image shift |r_x| < 2 L_x: two branch steps instead of floor() on the pair path
    r[0] = minimum_image(minimum_image(r[0], box_[0]), box_[0]);
    for (int k = 2; k < D; ++k) r[k] = minimum_image(r[k], box_[k]);
  }

  /// Visits c's neighbour cells as visit(cell, shift, shift_vx), as PeriodicBoundary does; across
  /// the y faces the images are displaced by ±δ(t) along x and move with ±γ̇ L_y (the pair images
  /// of `pair`), and 5 cells of the opposite layer are visited instead of 3.
  template <class F>
  void for_each_neighbour_cell(const CellGrid<D>& grid, const Coords& c, double t, F&& visit) const {
    const int nx = grid.count(0), ny = grid.count(1);
    const double w = grid.width(0);
    const WalkRows rows = neighbourhood_rows<D>(grid, c, false, box_);
    for (int dy = 0; dy < 3; ++dy) {
      AxisRow y;
      y.add(rows.axis[1].part[dy], rows.axis[1].shift[dy]);
      const int cy = c[1] + dy - 1;
      if (cy >= 0 && cy < ny) {
        visit_row_product<D, 3, 1, 3>(rows.axis[0], y, rows.axis[2], 0.0, visit);
        continue;
      }
      // image above: bottom-layer particles appear at x + δ; below: top-layer ones at x − δ
      const bool above = cy >= ny;
      const double base_x = above ? offset(t) : -offset(t);
      const int first_x = static_cast<int>(std::floor(((c[0] - 1) * w - base_x) / w)) - (above ? 1 : 0);
      const double shift_vx = above ? shear_rate_ * box_[1] : -shear_rate_ * box_[1];
      AxisRow x;
      sliding_row(x, grid, first_x, nx, base_x);
      visit_row_product<D, 5, 1, 3>(x, y, rows.axis[2], shift_vx, visit);
    }
  }

  /// The far layer of c's neighbourhood after entering c along `axis`, as for a periodic box, when
  /// neither the old nor the new cell touches the sliding faces; otherwise false (the caller scans
  /// every neighbour cell: the sliding rows do not shift with the particle).
  template <class F>
  bool for_each_entered_cell(const CellGrid<D>& grid, const Coords& c, int axis, int direction, double /*t*/,
                             F&& visit) const {
    const int ny = grid.count(1);
    const int old_y = axis == 1 ? c[1] - direction : c[1];
    if (c[1] < 1 || c[1] > ny - 2 || old_y < 1 || old_y > ny - 2) return false;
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
      x[0] -= box_[0] * std::floor(x[0] / box_[0]);
      if (x[0] >= box_[0]) x[0] = 0.0;  // floor round-off at the upper edge
      v[0] -= sign * shear_rate_ * box_[1];
      c[0] = grid.coords_of(x)[0];
      return;
    }
    cross_periodic_face<D>(grid, c, axis, direction, x, box_);
  }

  ExitPrediction wall_delay(const Vec<D>&, const Vec<D>&, const Vec<D>&) const { return {}; }
  void wall_collide(int, Vec<D>&) {}

  /// Particles in the first or last cell layer re-scan after the offset has slid by one cell.
  double rescan_delay(const Coords& c, double /*t*/) const {
    if (c[1] != 0 && c[1] != last_layer_) return never;
    return cell_width_x_ / (shear_rate_ * box_[1]);
  }

  Vec<D> streaming_velocity(const Vec<D>& x) const {
    Vec<D> u = Vec<D>::Zero();
    u[0] = shear_rate_ * (x[1] - 0.5 * box_[1]);
    return u;
  }

 private:
  /// The 5 cells first_x … first_x + 4 of a sliding row with their shifts base_x + whole periods
  /// of L_x. first_x ∈ [−nx − 2, 2 nx − 2] because δ ∈ [0, L_x): the raw index wraps with a few
  /// branches (an integer division per cell cost 10% of a shear run, callgrind).
  void sliding_row(AxisRow& row, const CellGrid<D>& grid, int first_x, int nx, double base_x) const {
    int periods = 0;
    while (first_x + nx * periods < 0) ++periods;
    while (first_x + nx * periods >= nx) --periods;
    row.size = 0;
    for (int q = 0; q < 5; ++q) {
      int wrapped = first_x + q + nx * periods, whole = -periods;
      if (wrapped >= nx) {
        wrapped -= nx;
        ++whole;
      }
      row.add(wrapped * grid.stride(0), base_x + whole * box_[0]);
    }
  }

  Vec<D> box_;
  double shear_rate_;
  double start_time_, start_offset_;
  int last_layer_ = -1;
  double cell_width_x_ = 1.0;
};

}  // namespace grainflow
