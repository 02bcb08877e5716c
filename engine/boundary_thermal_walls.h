#pragma once
// Bounded conduction: stochastic thermal walls at x = 0 (temperature T_c) and x = L_x (T_h),
// periodic in the other directions. A particle hitting a wall (centre at σ/2 from it) leaves with
// a velocity drawn from the wall's flux-weighted Maxwellian, independent of how it arrived
// (physics.md §6.1; Tehver et al., PRE 57, R17, 1998): normal speed v_n = √(−2 (T_w/m) ln U),
// U ∈ (0, 1] (NOT a half-Gaussian, which carries the wrong energy flux), tangential components
// Gaussian with variance T_w/m.
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/boundary_periodic.h"

namespace grainflow {

template <int D>
class ThermalWallBoundary : public AxisAlignedCells<D> {
 public:
  using Coords = typename CellGrid<D>::Coords;

  ThermalWallBoundary(const Vec<D>& box, double diameter, double cold_temperature, double hot_temperature,
                      double mass, Rng rng)
      : box_(box), radius_(0.5 * diameter), cold_(cold_temperature), hot_(hot_temperature), mass_(mass),
        rng_(std::move(rng)) {}

  const Vec<D>& box() const { return box_; }
  Rng& rng() { return rng_; }
  const Rng& rng() const { return rng_; }
  /// The walls' random stream, for a checkpoint.
  std::string saved_state() const { return rng_.state(); }
  void restore_state(const std::string& state) { rng_.restore(state); }

  void attach_grid(const CellGrid<D>& grid, double /*min_side*/) {
    for (int k = 1; k < D; ++k)
      if (grid.count(k) < 3)
        throw std::invalid_argument("box edge " + std::to_string(box_[k]) +
                                    " σ is too short: periodic axes need ≥ 3 cells of side ≥ σ (edge ≥ 3σ)");
  }

  void pair(const Vec<D>& ri, const Vec<D>& vi, const Vec<D>& rj, const Vec<D>& vj, double /*t*/, Vec<D>& r,
            Vec<D>& v) const {
    r[0] = ri[0] - rj[0];
    for (int k = 1; k < D; ++k) r[k] = minimum_image(ri[k] - rj[k], box_[k]);
    v = vi - vj;
  }

  /// Visits c's neighbour cells as visit(cell, shift, shift_vx), as PeriodicBoundary does; along x
  /// there are no images (cells beyond the walls do not exist).
  template <class F>
  void for_each_neighbour_cell(const CellGrid<D>& grid, const Coords& c, double /*t*/, F&& visit) const {
    visit_rows<D>(neighbourhood_rows<D>(grid, c, true, box_), 0.0, visit);
  }

  /// The far layer of c's neighbourhood after entering c along `axis` (cells beyond the walls do
  /// not exist: along x the layer may be empty, across it it may be two cells wide instead of three).
  template <class F>
  bool for_each_entered_cell(const CellGrid<D>& grid, const Coords& c, int axis, int direction, double /*t*/,
                             F&& visit) const {
    if (axis == 0 && (c[0] + direction < 0 || c[0] + direction >= grid.count(0)))
      return true;  // the layer lies beyond a wall
    for_each_layer_cell<D>(grid, c, axis, direction, true, box_, visit);
    return true;
  }

  void cross_face(const CellGrid<D>& grid, Coords& c, int axis, int direction, Vec<D>& x, Vec<D>& /*v*/,
                  double /*t*/) const {
    if (axis == 0) {  // the walls stop every particle before it leaves the outer cells
      c[0] = std::min(std::max(c[0] + direction, 0), grid.count(0) - 1);
      return;
    }
    cross_periodic_face<D>(grid, c, axis, direction, x, box_);
  }

  /// Contact with a wall: the centre reaches σ/2 from it (direction −1: cold wall, +1: hot wall).
  ExitPrediction wall_delay(const Vec<D>& x, const Vec<D>& v, const Vec<D>& acceleration) const {
    return interval_exit(x[0], v[0], acceleration[0], radius_, box_[0] - radius_);
  }

  void wall_collide(int direction, Vec<D>& v) {
    const double t_wall = direction < 0 ? cold_ : hot_;
    const double scale = std::sqrt(t_wall / mass_);
    const double normal = scale * std::sqrt(-2.0 * std::log(rng_.uniform_open_zero()));
    v[0] = direction < 0 ? normal : -normal;
    for (int k = 1; k < D; ++k) v[k] = scale * rng_.normal();
  }

  Vec<D> streaming_velocity(const Vec<D>&) const { return Vec<D>::Zero(); }

 private:
  Vec<D> box_;
  double radius_, cold_, hot_, mass_;
  Rng rng_;
};

}  // namespace grainflow
