#pragma once
// Regular cell grid with intrusive singly linked cell lists. Cell sides are ≥ σ so that any two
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
  CellGrid(const Vec<D>& box, double min_side, std::size_t particles)
      : CellGrid(box, Vec<D>::Constant(min_side), particles) {}

  /// Grid of floor(L_k / min_side_k) cells along each axis k.
  CellGrid(const Vec<D>& box, const Vec<D>& min_side, std::size_t particles) : box_(box) {
    total_ = 1;
    for (int k = 0; k < D; ++k) {
      count_[k] = static_cast<int>(std::floor(box[k] / min_side[k]));
      if (count_[k] < 1) count_[k] = 1;
      width_[k] = box[k] / count_[k];
      stride_[k] = static_cast<std::int32_t>(total_);
      total_ *= static_cast<std::size_t>(count_[k]);
    }
    head_.assign(total_, none);
    next_.assign(particles, none);
  }

  int count(int axis) const { return count_[axis]; }
  /// What one step along `axis` adds to the linear index (linear() is Σ c[k]·stride(k)).
  std::int32_t stride(int axis) const { return stride_[axis]; }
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

  /// Visits every cell once, in Morton (Z) order: the bits of the cell coordinates interleaved
  /// round-robin over the axes that still have bits, so that anisotropic grids (a conduction box)
  /// enumerate at most 2^D codes per cell.
  template <class F>
  void for_each_cell_in_morton_order(F&& visit) const {
    std::array<int, D> bits{};
    int total_bits = 0;
    for (int k = 0; k < D; ++k) {
      while ((1 << bits[k]) < count_[k]) ++bits[k];
      total_bits += bits[k];
    }
    const std::uint64_t codes = std::uint64_t{1} << total_bits;
    for (std::uint64_t code = 0; code < codes; ++code) {
      Coords c{};
      int used = 0;
      for (int b = 0; used < total_bits; ++b)
        for (int k = 0; k < D; ++k)
          if (b < bits[k]) c[k] |= static_cast<int>((code >> used++) & 1u) << b;
      bool inside = true;
      for (int k = 0; k < D; ++k) inside = inside && c[k] < count_[k];
      if (inside) visit(linear(c));
    }
  }

  /// Empties every cell (the geometry stays): for refilling without a second grid in memory.
  void clear() { std::fill(head_.begin(), head_.end(), none); }

  void insert(std::int32_t particle, std::int32_t cell) {
    next_[particle] = head_[cell];
    head_[cell] = particle;
  }

  /// Unlinks `particle` from `cell` by walking the cell's list: a cell holds ~1 particle at the
  /// densities of interest (cell side ≈ σ), so the walk is as cheap as a back pointer and saves its
  /// 4 bytes per particle.
  void remove(std::int32_t particle, std::int32_t cell) {
    std::int32_t* link = &head_[cell];
    while (*link != particle) link = &next_[*link];
    *link = next_[particle];
  }

 private:
  Vec<D> box_ = Vec<D>::Ones();
  std::array<int, D> count_{};
  std::array<double, D> width_{};
  std::array<std::int32_t, D> stride_{};
  std::size_t total_ = 0;
  std::vector<std::int32_t> head_, next_;
};

/// Labels for a configuration in which neighbours in space are neighbours in memory: the particles
/// sorted by the Morton (Z-order) index of their cell, ties kept in label order. A prediction reads
/// every particle of 3^D cells; with labels that are random in space each read misses the cache
/// once N·(bytes per particle) exceeds it (N ≳ 10^4). `position_of(i)` gives particle i's position.
/// Memory: one 8-byte key per particle (cell key and label packed into one integer when they fit,
/// as they do for N ≤ 10^8 in boxes of ≤ 2^14 cells per axis), besides the returned order.
template <int D, class PositionOf>
std::vector<std::uint32_t> spatial_order(std::size_t n, PositionOf&& position_of, const Vec<D>& box, double min_side) {
  const CellGrid<D> grid(box, min_side, 0);
  auto spread = [](std::uint64_t x) {  // bit b of x goes to bit D·b
    std::uint64_t out = 0;
    for (int b = 0; b < 64 / D; ++b) out |= ((x >> b) & 1u) << (D * b);
    return out;
  };
  auto key_of = [&](std::size_t i) {
    const auto c = grid.coords_of(position_of(i));
    std::uint64_t key = 0;
    for (int k = 0; k < D; ++k) key |= spread(static_cast<std::uint64_t>(c[k])) << k;
    return key;
  };
  int cell_bits = 0, label_bits = 0;
  for (int k = 0; k < D; ++k)
    while ((1 << cell_bits) < grid.count(k)) ++cell_bits;
  while (label_bits < 63 && (std::uint64_t{1} << label_bits) < n) ++label_bits;
  std::vector<std::uint32_t> order(n);
  if (D * cell_bits + label_bits <= 64) {
    std::vector<std::uint64_t> keyed(n);
    for (std::size_t i = 0; i < n; ++i) keyed[i] = (key_of(i) << label_bits) | i;
    std::sort(keyed.begin(), keyed.end());
    const std::uint64_t mask = label_bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << label_bits) - 1;
    for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(keyed[i] & mask);
  } else {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
    for (std::size_t i = 0; i < n; ++i) keyed[i] = {key_of(i), static_cast<std::uint32_t>(i)};
    std::sort(keyed.begin(), keyed.end());
    for (std::size_t i = 0; i < n; ++i) order[i] = keyed[i].second;
  }
  return order;
}

template <int D>
std::vector<std::uint32_t> spatial_order(const std::vector<Vec<D>>& positions, const Vec<D>& box, double min_side) {
  return spatial_order<D>(positions.size(), [&](std::size_t i) -> const Vec<D>& { return positions[i]; }, box,
                          min_side);
}

}  // namespace grainflow
