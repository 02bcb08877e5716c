#pragma once
// How a boundary's cells lie in space. The event loop asks the boundary, not the grid, which cell
// a position belongs to, when a flight leaves its cell and when the cell geometry changes, because
// Lees–Edwards cells are sheared with the flow (boundary_lees_edwards.h). Every other boundary
// uses the fixed, axis-aligned cells below; it inherits these members.
#include <stdexcept>
#include <string>

#include "engine/cell_grid.h"
#include "engine/predict.h"

namespace grainflow {

/// When the flight x + v s + ½ g s² leaves the axis-aligned cell c through a face normal to
/// `axis` (forced: g ≠ 0 anywhere; otherwise the ballistic formula, which costs no square root).
/// Inlined: GCC kept it out of line in the Lees–Edwards exits (y and z faces), where its 2.4 M
/// calls per quick shear run at N = 10^3 were 1.5% of the instructions (callgrind).
template <int D>
[[gnu::always_inline]] inline ExitPrediction axis_aligned_exit(const CellGrid<D>& grid,
                                                               const typename CellGrid<D>::Coords& c, int axis,
                                                               const Vec<D>& x, const Vec<D>& v, const Vec<D>& g,
                                                               bool forced) {
  const double lo = grid.lower(axis, c[axis]), hi = grid.upper(axis, c[axis]);
  return forced ? interval_exit(x[axis], v[axis], g[axis], lo, hi) : ballistic_exit(x[axis], v[axis], lo, hi);
}

template <int D>
struct AxisAlignedCells {
  using Coords = typename CellGrid<D>::Coords;

  /// The boundary's own state for a checkpoint (fixed cells and plain walls have none).
  std::string saved_state() const { return {}; }
  void restore_state(const std::string& state) {
    if (!state.empty()) throw std::invalid_argument("this boundary keeps no state, the checkpoint holds some");
  }

  /// Smallest cell side per axis for particles of contact distance ≤ min_side.
  Vec<D> cell_sides(double min_side) const { return Vec<D>::Constant(min_side); }

  /// The cell of position x at time t (x may be moved to an equivalent image; here it stays).
  Coords place(const CellGrid<D>& grid, Vec<D>& x, double /*t*/) const { return grid.coords_of(x); }

  /// When the flight from x, v (at time t) under g leaves cell c through a face normal to `axis`.
  /// An exit later than `horizon` (a delay) may be reported as never: the caller only needs the
  /// exits before it. These compute every exit: a ballistic one is a division; under a body force
  /// (conduction) the quadratic could use the horizon as Lees–Edwards does, not measured yet.
  ExitPrediction cell_exit(const CellGrid<D>& grid, const Coords& c, int axis, const Vec<D>& x, const Vec<D>& v,
                           const Vec<D>& g, bool forced, double /*t*/, double /*horizon*/) const {
    return axis_aligned_exit<D>(grid, c, axis, x, v, g, forced);
  }

  /// Fixed cells never change: no epoch ends.
  double epoch_end() const { return never; }
  void start_epoch(double /*t*/) {}
  void next_epoch() {}
};

}  // namespace grainflow
