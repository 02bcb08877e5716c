#pragma once
// Fully periodic box (homogeneous cooling). Every boundary answers the same questions of the event
// loop: pair separation (minimum image), neighbour cells, what happens when a particle crosses a
// cell face, walls, prediction horizon and streaming velocity. Nobody asks a boundary what it is.
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "engine/cell_grid.h"
#include "engine/predict.h"
#include "engine/random.h"

namespace grainflow {

/// Wraps coordinate `c` of a periodic axis with n cells.
inline int wrap_cell(int c, int n) { return c < 0 ? c + n : (c >= n ? c - n : c); }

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

/// Visits the cells of the entered layer: n holds the entered coordinate along `axis`; the other
/// axes take c ± 1 (wrapped; with `walls_along_x`, axis 0 is clipped to the grid instead). The
/// twin of the periodic stride walk for boundaries whose neighbourhood is not fully periodic.
template <int D, class F>
void for_each_layer_cell(const CellGrid<D>& grid, const typename CellGrid<D>::Coords& c,
                         typename CellGrid<D>::Coords n, int axis, bool walls_along_x, F&& visit) {
  const int a = axis == 0 ? 1 : 0, b = axis == D - 1 ? D - 2 : D - 1;  // the axes across the layer
  for (int da = -1; da <= 1; ++da) {
    if (a == 0 && walls_along_x) {
      n[0] = c[0] + da;
      if (n[0] < 0 || n[0] >= grid.count(0)) continue;
    } else {
      n[a] = wrap_cell(c[a] + da, grid.count(a));
    }
    if constexpr (D == 3) {
      for (int db = -1; db <= 1; ++db) {
        n[b] = wrap_cell(c[b] + db, grid.count(b));
        visit(grid.linear(n));
      }
    } else {
      (void)b;
      visit(grid.linear(n));
    }
  }
}

template <int D>
class PeriodicBoundary {
 public:
  using Coords = typename CellGrid<D>::Coords;

  explicit PeriodicBoundary(const Vec<D>& box) : box_(box) {}

  const Vec<D>& box() const { return box_; }

  /// The grid must have ≥ 3 cells per axis so that the 3^D neighbour cells are distinct.
  void attach_grid(const CellGrid<D>& grid) const {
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

  template <class F>
  void for_each_neighbour_cell(const CellGrid<D>& grid, const Coords& c, double /*t*/, F&& visit) const {
    // Each axis contributes wrapped coordinate × stride to the linear index (CellGrid::linear),
    // computed once per axis rather than once per cell: this walk runs for every prediction.
    std::array<std::array<std::int32_t, 3>, D> part{};
    std::int32_t stride = 1;
    for (int k = 0; k < D; ++k) {
      for (int d = -1; d <= 1; ++d) part[k][d + 1] = wrap_cell(c[k] + d, grid.count(k)) * stride;
      stride *= grid.count(k);
    }
    for_each_offset_sum<0>(part, 0, visit);
  }

  /// After a particle has entered cell c through a face along `axis` in `direction`: visits the
  /// cells that have just become neighbours, the far layer of c's neighbourhood (3^(D−1) cells),
  /// and returns true. A boundary that cannot tell returns false and the caller scans every
  /// neighbour cell.
  template <class F>
  bool for_each_entered_cell(const CellGrid<D>& grid, const Coords& c, int axis, int direction, double /*t*/,
                             F&& visit) const {
    Coords n{};
    n[axis] = wrap_cell(c[axis] + direction, grid.count(axis));
    for_each_layer_offset<0>(grid, c, axis, n, visit);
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

  double rescan_delay(const Coords& /*c*/, double /*t*/) const { return never; }

  Vec<D> streaming_velocity(const Vec<D>& /*x*/) const { return Vec<D>::Zero(); }

 private:
  /// Visits the 3^D sums of one entry per axis, axis 0 outermost (the order of the old coordinate walk).
  template <int K, class F>
  static void for_each_offset_sum(const std::array<std::array<std::int32_t, 3>, D>& part, std::int32_t base,
                                  F& visit) {
    if constexpr (K == D) {
      visit(base);
    } else {
      for (int d = 0; d < 3; ++d) for_each_offset_sum<K + 1>(part, base + part[K][d], visit);
    }
  }

  template <int K, class F>
  void for_each_layer_offset(const CellGrid<D>& grid, const Coords& c, int axis, Coords& n, F& visit) const {
    if constexpr (K == D) {
      visit(grid.linear(n));
    } else if (K == axis) {
      for_each_layer_offset<K + 1>(grid, c, axis, n, visit);
    } else {
      for (int d = -1; d <= 1; ++d) {
        n[K] = wrap_cell(c[K] + d, grid.count(K));
        for_each_layer_offset<K + 1>(grid, c, axis, n, visit);
      }
    }
  }

  Vec<D> box_;
};

}  // namespace grainflow
