#pragma once
// Fully periodic box (homogeneous cooling). Every boundary answers the same questions of the event
// loop: pair separation (minimum image), neighbour cells, what happens when a particle crosses a
// cell face, walls, prediction horizon and streaming velocity. Nobody asks a boundary what it is.
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "engine/boundary_cells.h"
#include "engine/cell_grid.h"
#include "engine/cell_stencil.h"
#include "engine/predict.h"
#include "engine/random.h"

namespace grainflow {

/// Minimum-image component for |r| < L (particles are kept inside the box): a branch, not remainder().
inline double minimum_image(double r, double length) {
  const double half = 0.5 * length;
  return r > half ? r - length : (r < -half ? r + length : r);
}

/// Moves cell coordinate `axis` of c by `direction` (±1) and, where that leaves the grid, wraps it
/// and the position to the opposite face: the periodic part of every boundary's cross_face.
template <int D>
void cross_periodic_face(const CellGrid<D>& grid, typename CellGrid<D>::Coords& c, int axis, int direction,
                         Vec<D>& x, const Vec<D>& box) {
  c[axis] += direction;
  if (c[axis] < 0) {
    c[axis] = grid.count(axis) - 1;
    x[axis] += box[axis];
  } else if (c[axis] >= grid.count(axis)) {
    c[axis] = 0;
    x[axis] -= box[axis];
  }
}

template <int D>
class PeriodicBoundary : public AxisAlignedCells<D> {
 public:
  using Coords = typename CellGrid<D>::Coords;

  explicit PeriodicBoundary(const Vec<D>& box) : box_(box) {}

  const Vec<D>& box() const { return box_; }

  /// The grid must have ≥ 3 cells per axis so that the 3^D neighbour cells are distinct.
  void attach_grid(const CellGrid<D>& grid, double /*min_side*/) const {
    for (int k = 0; k < D; ++k)
      if (grid.count(k) < 3)
        throw std::invalid_argument("box edge " + std::to_string(box_[k]) +
                                    " σ is too short: periodic axes need ≥ 3 cells of side ≥ σ (edge ≥ 3σ)");
  }

  /// Separation r = r_i − r_j (minimum image) and relative velocity v = v_i − v_j at time t.
  void pair(const Vec<D>& ri, const Vec<D>& vi, const Vec<D>& rj, const Vec<D>& vj, double /*t*/, Vec<D>& r,
            Vec<D>& v) const {
    for (int k = 0; k < D; ++k) r[k] = minimum_image(ri[k] - rj[k], box_[k]);
    v = vi - vj;
  }

  /// Visits the 3^D neighbour cells of c, axis 0 outermost, each as visit(cell, shift, shift_vx):
  /// the particles of `cell` have their image next to c at x + shift, moving with v + shift_vx ê_x
  /// (0 here; Lees–Edwards images move). One image per cell instead of a minimum image per pair:
  /// with ≥ 3 cells per axis the two agree for every pair close enough to touch.
  template <class F>
  void for_each_neighbour_cell(const CellGrid<D>& grid, const Coords& c, double /*t*/, F&& visit) const {
    const WalkRows rows = neighbourhood_rows<D>(grid, c, false, box_);
    visit_row_product<D, 3, 3, 3>(rows.axis[0], rows.axis[1], rows.axis[2], 0.0, visit);
  }

  /// After a particle has entered cell c through a face along `axis` in `direction`: visits the
  /// cells that have just become neighbours, the far layer of c's neighbourhood (3^(D−1) cells),
  /// as for_each_neighbour_cell does, and returns true. A boundary that cannot tell returns false
  /// and the caller scans every neighbour cell.
  template <class F>
  bool for_each_entered_cell(const CellGrid<D>& grid, const Coords& c, int axis, int direction, double /*t*/,
                             F&& visit) const {
    for_each_layer_cell<D>(grid, c, axis, direction, false, box_, visit);
    return true;
  }

  /// Particle crosses the face of its cell along `axis` in direction `direction` (±1).
  void cross_face(const CellGrid<D>& grid, Coords& c, int axis, int direction, Vec<D>& x, Vec<D>& /*v*/,
                  double /*t*/) const {
    cross_periodic_face<D>(grid, c, axis, direction, x, box_);
  }

  ExitPrediction wall_delay(const Vec<D>& /*x*/, const Vec<D>& /*v*/, const Vec<D>& /*acceleration*/) const {
    return {};
  }
  void wall_collide(int /*direction*/, Vec<D>& /*v*/) {}

  Vec<D> streaming_velocity(const Vec<D>& /*x*/) const { return Vec<D>::Zero(); }

 private:
  Vec<D> box_;
};

}  // namespace grainflow
