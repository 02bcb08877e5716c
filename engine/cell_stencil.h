#pragma once
// Neighbour-cell walks as products of per-axis rows. Each boundary describes, per axis, which cell
// coordinates a walk visits, each as its part of the linear cell index (wrapped coordinate × the
// axis' stride, CellGrid::linear) and the image shift of its particles; the walk adds the parts.
// Built once per axis per walk: computing a D-term linear index and a wrap per visited cell cost
// 11% of a shear run's instructions (callgrind), as much as the rest of the walk.
#include <array>
#include <cstdint>

#include "engine/cell_grid.h"

namespace grainflow {

/// Wraps coordinate `c` of a periodic axis with n cells (c ∈ [−n, 2n)).
inline int wrap_cell(int c, int n) { return c < 0 ? c + n : (c >= n ? c - n : c); }

/// Image shift of a neighbour cell along a periodic axis: the cell at raw coordinate `raw` (before
/// wrapping into [0, n)) holds particles whose image next to the scanning cell is x + shift.
inline double periodic_shift(int raw, int n, double length) { return raw < 0 ? -length : (raw >= n ? length : 0.0); }

/// The cells one walk visits along one axis (at most 4: Lees–Edwards' image rows).
struct AxisRow {
  static constexpr int capacity = 4;
  // not zero-initialised: a walk builds its rows on every prediction and reads only [0, size)
  std::array<std::int32_t, capacity> part;  ///< wrapped coordinate × stride
  std::array<double, capacity> shift;       ///< image shift along this axis
  int size = 0;

  void add(std::int32_t p, double s) {
    part[size] = p;
    shift[size] = s;
    ++size;
  }
};

/// Coordinates first, first + 1, …, first + count − 1 of a periodic axis, wrapped, with their shifts.
/// Inlined: GCC kept it out of line, and its three calls per walk were 4% of an elastic run's
/// instructions (callgrind).
template <int D>
[[gnu::always_inline]] inline void periodic_row(AxisRow& row, const CellGrid<D>& grid, int axis, int first, int count,
                                                double length) {
  row.size = 0;
  const int n = grid.count(axis);
  for (int q = 0; q < count; ++q)
    row.add(wrap_cell(first + q, n) * grid.stride(axis), periodic_shift(first + q, n, length));
}

/// Coordinates first … first + count − 1 of an axis bounded by walls: those outside the grid are
/// left out (no cells, no images beyond a wall).
template <int D>
void clipped_row(AxisRow& row, const CellGrid<D>& grid, int axis, int first, int count) {
  row.size = 0;
  for (int q = first; q < first + count; ++q)
    if (q >= 0 && q < grid.count(axis)) row.add(q * grid.stride(axis), 0.0);
}

/// Visits the product of the rows, axis 0 outermost, as visit(cell, shift, shift_vx). NX, NY, NZ
/// are the rows' lengths when known at compile time (0: the row's size), so that the plain 3^D
/// walk unrolls completely: with run-time lengths it executes 10% more instructions (callgrind).
template <int D, int NX, int NY, int NZ, class F>
[[gnu::always_inline]] inline void visit_row_product(const AxisRow& x, const AxisRow& y, const AxisRow& z,
                                                     double shift_vx, F&& visit) {
  const int cells_x = NX > 0 ? NX : x.size, cells_y = NY > 0 ? NY : y.size;
  Vec<D> shift;
  for (int a = 0; a < cells_x; ++a) {
    shift[0] = x.shift[a];
    for (int b = 0; b < cells_y; ++b) {
      shift[1] = y.shift[b];
      if constexpr (D == 3) {
        const int cells_z = NZ > 0 ? NZ : z.size;
        const std::int32_t xy = x.part[a] + y.part[b];
        for (int d = 0; d < cells_z; ++d) {
          shift[2] = z.shift[d];
          visit(xy + z.part[d], shift, shift_vx);
        }
      } else {
        (void)z;
        visit(x.part[a] + y.part[b], shift, shift_vx);
      }
    }
  }
}

/// The rows of every axis of a walk (axes beyond D stay empty).
struct WalkRows {
  AxisRow axis[3];
};

/// The rows of the plain 3^D neighbourhood of c: periodic axes, except axis 0 when `walls_along_x`.
template <int D>
[[gnu::always_inline]] inline WalkRows neighbourhood_rows(const CellGrid<D>& grid,
                                                          const typename CellGrid<D>::Coords& c, bool walls_along_x,
                                                          const Vec<D>& box) {
  WalkRows rows;
  for (int k = 0; k < D; ++k) {
    if (k == 0 && walls_along_x) {
      clipped_row<D>(rows.axis[0], grid, 0, c[0] - 1, 3);
    } else {
      periodic_row<D>(rows.axis[k], grid, k, c[k] - 1, 3, box[k]);
    }
  }
  return rows;
}

/// Visits every cell of the rows; the rows of axes 1 … D − 1 hold 3 cells (periodic), axis 0's
/// may be clipped by walls.
template <int D, class F>
[[gnu::always_inline]] inline void visit_rows(const WalkRows& rows, double shift_vx, F&& visit) {
  visit_row_product<D, 0, 3, 3>(rows.axis[0], rows.axis[1], rows.axis[2], shift_vx, visit);
}

/// Visits the cells of the layer entered after crossing into cell c along `axis` in `direction`
/// with their image shifts: the neighbourhood rows of c with `axis` reduced to the far coordinate
/// c[axis] + direction. Shared by every boundary whose entered layer is a plain slab.
template <int D, class F>
void for_each_layer_cell(const CellGrid<D>& grid, const typename CellGrid<D>::Coords& c, int axis, int direction,
                         bool walls_along_x, const Vec<D>& box, F&& visit) {
  WalkRows rows = neighbourhood_rows<D>(grid, c, walls_along_x, box);
  const int entered = c[axis] + direction;
  if (axis == 0 && walls_along_x) {
    clipped_row<D>(rows.axis[0], grid, 0, entered, 1);
  } else {
    periodic_row<D>(rows.axis[axis], grid, axis, entered, 1, box[axis]);
  }
  const AxisRow &x = rows.axis[0], &y = rows.axis[1], &z = rows.axis[2];
  if (axis == 0) {
    visit_row_product<D, 0, 3, 3>(x, y, z, 0.0, visit);  // x: 1 cell, or none beyond a wall
  } else if (axis == 1) {
    visit_row_product<D, 0, 1, 3>(x, y, z, 0.0, visit);
  } else {
    visit_row_product<D, 0, 3, 1>(x, y, z, 0.0, visit);
  }
}

}  // namespace grainflow
