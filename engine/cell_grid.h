#pragma once
// Regular cell grid with intrusive doubly linked cell lists. Cell sides are ≥ σ so that any two
// particles that can touch before either leaves its cell sit in neighbouring cells.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/vector_math.h"

namespace grainflow {

template <int D>
class CellGrid {
 public:
  using Coords = std::array<int, D>;
  static constexpr std::int32_t none = -1;

  CellGrid() = default;

  /// Grid of floor(L_k / min_side) cells per axis over the box [0, L_k).
  CellGrid(const Vec<D>& box, double min_side, std::size_t particles) : box_(box) {
    total_ = 1;
    for (int k = 0; k < D; ++k) {
      count_[k] = static_cast<int>(std::floor(box[k] / min_side));
      if (count_[k] < 1) count_[k] = 1;
      width_[k] = box[k] / count_[k];
      total_ *= static_cast<std::size_t>(count_[k]);
    }
    head_.assign(total_, none);
    next_.assign(particles, none);
    prev_.assign(particles, none);
  }

  int count(int axis) const { return count_[axis]; }
  double width(int axis) const { return width_[axis]; }
  std::size_t size() const { return total_; }

  std::int32_t linear(const Coords& c) const {
    std::int32_t index = 0;
    for (int k = D - 1; k >= 0; --k) index = index * count_[k] + c[k];
    return index;
  }

  Coords coords(std::int32_t index) const {
    Coords c{};
    for (int k = 0; k < D; ++k) {
      c[k] = index % count_[k];
      index /= count_[k];
    }
    return c;
  }

  /// Cell containing position x (clamped into the grid against round-off at the box faces).
  Coords coords_of(const Vec<D>& x) const {
    Coords c{};
    for (int k = 0; k < D; ++k) {
      int ck = static_cast<int>(std::floor(x[k] / width_[k]));
      c[k] = ck < 0 ? 0 : (ck >= count_[k] ? count_[k] - 1 : ck);
    }
    return c;
  }

  double lower(int axis, int c) const { return c * width_[axis]; }
  double upper(int axis, int c) const { return c + 1 == count_[axis] ? box_[axis] : (c + 1) * width_[axis]; }

  std::int32_t first(std::int32_t cell) const { return head_[cell]; }
  std::int32_t next(std::int32_t particle) const { return next_[particle]; }

  void insert(std::int32_t particle, std::int32_t cell) {
    prev_[particle] = none;
    next_[particle] = head_[cell];
    if (head_[cell] != none) prev_[head_[cell]] = particle;
    head_[cell] = particle;
  }

  void remove(std::int32_t particle, std::int32_t cell) {
    if (prev_[particle] != none) next_[prev_[particle]] = next_[particle]; else head_[cell] = next_[particle];
    if (next_[particle] != none) prev_[next_[particle]] = prev_[particle];
  }

 private:
  Vec<D> box_ = Vec<D>::Ones();
  std::array<int, D> count_{};
  std::array<double, D> width_{};
  std::size_t total_ = 0;
  std::vector<std::int32_t> head_, next_, prev_;
};

/// Labels for a fresh configuration in which neighbours in space are neighbours in memory: the
/// particles sorted by the Morton (Z-order) index of their cell, ties kept in label order. A
/// prediction reads every particle of 3^D cells; with random labels each read misses the cache
/// once N·(bytes per particle) exceeds it (N ≳ 10^4). Use it only where labels carry no meaning
/// yet (a prepared initial state, before any observer or output has seen them): it relabels.
template <int D>
std::vector<std::uint32_t> spatial_order(const std::vector<Vec<D>>& positions, const Vec<D>& box, double min_side) {
  const CellGrid<D> grid(box, min_side, 0);
  auto spread = [](std::uint64_t x) {  // bit b of x goes to bit D·b
    std::uint64_t out = 0;
    for (int b = 0; b < 64 / D; ++b) out |= ((x >> b) & 1u) << (D * b);
    return out;
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const auto c = grid.coords_of(positions[i]);
    std::uint64_t key = 0;
    for (int k = 0; k < D; ++k) key |= spread(static_cast<std::uint64_t>(c[k])) << k;
    keyed[i] = {key, static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> order(positions.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = keyed[i].second;
  return order;
}

}  // namespace grainflow
