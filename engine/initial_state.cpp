#include "engine/initial_state.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/boundary_periodic.h"
#include "engine/cell_grid.h"

namespace grainflow {
namespace {

/// Relative slack in the overlap test, so that lattice neighbours at exactly σ count as touching.
constexpr double overlap_tolerance = 1e-12;
/// Random insertion gives up after this many failed attempts per particle and falls back to a lattice.
constexpr std::size_t insertion_attempts_per_particle = 200;

template <int D>
double separation_component(double r, int axis, const Vec<D>& box, PlacementRegion region) {
  if (axis == 0 && region.walls_along_x) return r;
  return minimum_image(r, box[axis]);
}

/// Visits the cells around c (periodic wrap, or clipped along a wall axis); cells are distinct
/// because a grid with fewer than 3 cells on an axis is visited once per distinct cell.
template <int D, class F>
void for_each_nearby_cell(const CellGrid<D>& grid, const typename CellGrid<D>::Coords& c, PlacementRegion region,
                          F&& visit) {
  std::array<std::array<int, 3>, D> choices{};
  std::array<int, D> counts{};
  for (int k = 0; k < D; ++k) {
    const int n = grid.count(k);
    int m = 0;
    for (int d = -1; d <= 1; ++d) {
      int ck = c[k] + d;
      if (k == 0 && region.walls_along_x) {
        if (ck < 0 || ck >= n) continue;
      } else {
        ck = wrap_cell(((ck % n) + n) % n, n);
      }
      bool seen = false;
      for (int q = 0; q < m; ++q) seen = seen || choices[k][q] == ck;
      if (!seen) choices[k][m++] = ck;
    }
    counts[k] = m;
  }
  std::array<int, D> idx{};
  for (;;) {
    typename CellGrid<D>::Coords cell{};
    for (int k = 0; k < D; ++k) cell[k] = choices[k][idx[k]];
    visit(grid.linear(cell));
    int k = 0;
    while (k < D && ++idx[k] == counts[k]) {  // odometer over the per-axis choices
      idx[k] = 0;
      ++k;
    }
    if (k == D) break;
  }
}

template <int D>
bool try_random_insertion(std::size_t n, const Vec<D>& box, double sigma, PlacementRegion region, Rng& rng,
                          ParticleStore<D>& out) {
  CellGrid<D> grid(box, sigma, n);
  out.resize(n);
  std::size_t placed = 0, attempts = 0;
  const std::size_t budget = insertion_attempts_per_particle * n;
  const double min2 = sigma * sigma * (1.0 - overlap_tolerance);
  while (placed < n) {
    if (++attempts > budget) return false;
    Vec<D> x;
    for (int k = 0; k < D; ++k) {
      if (k == 0 && region.walls_along_x)
        x[k] = 0.5 * sigma + rng.uniform() * (box[k] - sigma);
      else
        x[k] = rng.uniform() * box[k];
    }
    const auto c = grid.coords_of(x);
    bool overlap = false;
    for_each_nearby_cell<D>(grid, c, region, [&](std::int32_t cell) {
      for (std::int32_t j = grid.first(cell); j != CellGrid<D>::none && !overlap; j = grid.next(j)) {
        double r2 = 0.0;
        for (int k = 0; k < D; ++k) {
          const double r = separation_component<D>(x[k] - out.position(j)[k], k, box, region);
          r2 += r * r;
        }
        overlap = r2 < min2;
      }
    });
    if (overlap) continue;
    out.position(placed) = x;
    grid.insert(static_cast<std::int32_t>(placed), grid.linear(c));
    ++placed;
  }
  return true;
}

/// Basis of the lattice cell in units of the cell edges: FCC (4 sites) in 3D, centred
/// rectangular (2 sites; hexagonal when a_y = √3 a_x) in 2D.
template <int D>
std::vector<Vec<D>> lattice_basis() {
  std::vector<Vec<D>> basis;
  if constexpr (D == 3) {
    basis = {Vec<D>(0, 0, 0), Vec<D>(0.5, 0.5, 0), Vec<D>(0.5, 0, 0.5), Vec<D>(0, 0.5, 0.5)};
  } else {
    basis = {Vec<D>(0, 0), Vec<D>(0.5, 0.5)};
  }
  return basis;
}

/// Nearest-neighbour distance of the lattice with cell edges a (periodic images included).
template <int D>
double lattice_nearest_distance(const Vec<D>& a) {
  const auto basis = lattice_basis<D>();
  double best = a.minCoeff();
  for (std::size_t p = 0; p < basis.size(); ++p)
    for (std::size_t q = p + 1; q < basis.size(); ++q) {
      Vec<D> d = (basis[p] - basis[q]).cwiseProduct(a);
      best = std::min(best, d.norm());
    }
  return best;
}

template <int D>
bool place_on_lattice(std::size_t n, const Vec<D>& box, double sigma, PlacementRegion region, Rng& rng,
                      ParticleStore<D>& out) {
  const auto basis = lattice_basis<D>();
  Vec<D> usable = box;
  if (region.walls_along_x) usable[0] -= sigma;
  const double volume = usable.prod();
  const double cell_edge = std::pow(volume * static_cast<double>(basis.size()) / static_cast<double>(n), 1.0 / D);
  // Search cell counts near the ideal, keeping enough sites, for the largest nearest distance.
  std::array<int, D> best_m{};
  double best_nn = -1.0;
  std::array<int, D> lo{}, hi{};
  for (int k = 0; k < D; ++k) {
    const int ideal = std::max(1, static_cast<int>(std::round(usable[k] / cell_edge)));
    lo[k] = std::max(1, ideal - 2);
    hi[k] = ideal + 2;
  }
  std::array<int, D> m = lo;
  for (;;) {
    std::size_t sites = basis.size();
    Vec<D> a;
    for (int k = 0; k < D; ++k) {
      sites *= static_cast<std::size_t>(m[k]);
      a[k] = usable[k] / m[k];
    }
    if (sites >= n) {
      const double nn = lattice_nearest_distance<D>(a);
      if (nn > best_nn) {
        best_nn = nn;
        best_m = m;
      }
    }
    int k = 0;
    while (k < D && ++m[k] > hi[k]) {  // odometer over the cell counts
      m[k] = lo[k];
      ++k;
    }
    if (k == D) break;
  }
  if (best_nn < sigma) return false;
  Vec<D> a;
  std::size_t sites = basis.size();
  for (int k = 0; k < D; ++k) {
    a[k] = usable[k] / best_m[k];
    sites *= static_cast<std::size_t>(best_m[k]);
  }
  std::vector<std::size_t> order(sites);
  std::iota(order.begin(), order.end(), 0);
  // Fisher–Yates with our own generator, so vacancies are reproducible across platforms.
  for (std::size_t s = sites - 1; s > 0; --s) {
    const std::size_t r = static_cast<std::size_t>(rng.uniform() * static_cast<double>(s + 1));
    std::swap(order[s], order[std::min(r, s)]);
  }
  out.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    std::size_t site = order[p];
    const std::size_t b = site % basis.size();
    site /= basis.size();
    Vec<D> x;
    for (int k = 0; k < D; ++k) {
      const int ck = static_cast<int>(site % static_cast<std::size_t>(best_m[k]));
      site /= static_cast<std::size_t>(best_m[k]);
      // a quarter-cell shift keeps sites off the box faces
      x[k] = (ck + basis[b][k] + 0.25) * a[k];
    }
    if (region.walls_along_x) x[0] += 0.5 * sigma;
    out.position(p) = x;
  }
  return true;
}

}  // namespace

template <int D>
Placement<D> place_particles(std::size_t n, const Vec<D>& box, double diameter, PlacementRegion region, Rng& rng) {
  Placement<D> result{ParticleStore<D>{}, PlacementMethod::random_insertion};
  const double solid = static_cast<double>(n) * particle_volume<D>(diameter);
  const double phi = solid / box.prod();
  if (phi <= insertion_limit<D>() && try_random_insertion<D>(n, box, diameter, region, rng, result.particles))
    return result;
  result.method = PlacementMethod::lattice;
  if (!place_on_lattice<D>(n, box, diameter, region, rng, result.particles))
    throw std::invalid_argument("cannot place " + std::to_string(n) + " particles at packing fraction " +
                                std::to_string(phi) + " in this box without overlap (lattice spacing < σ)");
  return result;
}

template <int D>
void set_temperature(ParticleStore<D>& p, double temperature, double mass,
                     const std::function<Vec<D>(const Vec<D>&)>& streaming_velocity) {
  const std::size_t n = p.size();
  Vec<D> mean = Vec<D>::Zero();
  for (std::size_t i = 0; i < n; ++i) mean += p.velocity(i) - streaming_velocity(p.position(i));
  mean /= static_cast<double>(n);
  double c2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) c2 += (p.velocity(i) - streaming_velocity(p.position(i)) - mean).squaredNorm();
  const double current = mass * c2 / (D * static_cast<double>(n));
  const double scale = current > 0.0 ? std::sqrt(temperature / current) : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> u = streaming_velocity(p.position(i));
    p.velocity(i) = u + (p.velocity(i) - u - mean) * scale;
  }
}

template <int D>
void assign_maxwellian_velocities(ParticleStore<D>& p, double temperature, double mass, Rng& rng,
                                  const std::function<Vec<D>(const Vec<D>&)>& streaming_velocity) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    Vec<D> c;
    for (int k = 0; k < D; ++k) c[k] = rng.normal();
    p.velocity(i) = streaming_velocity(p.position(i)) + c;
  }
  set_temperature<D>(p, temperature, mass, streaming_velocity);
}

template <int D>
double minimum_separation(const ParticleStore<D>& p, const Vec<D>& box, PlacementRegion region, double diameter) {
  const std::size_t n = p.size();
  if (n < 2) return never;
  CellGrid<D> grid(box, diameter, n);
  for (std::size_t i = 0; i < n; ++i) grid.insert(static_cast<std::int32_t>(i), grid.linear(grid.coords_of(p.position(i))));
  double best2 = never;
  for (std::size_t i = 0; i < n; ++i) {
    for_each_nearby_cell<D>(grid, grid.coords_of(p.position(i)), region, [&](std::int32_t cell) {
      for (std::int32_t j = grid.first(cell); j != CellGrid<D>::none; j = grid.next(j)) {
        if (static_cast<std::size_t>(j) <= i) continue;
        double r2 = 0.0;
        for (int k = 0; k < D; ++k) {
          const double r = separation_component<D>(p.position(i)[k] - p.position(j)[k], k, box, region);
          r2 += r * r;
        }
        best2 = std::min(best2, r2);
      }
    });
  }
  return std::sqrt(best2);
}

#define GRAINFLOW_INSTANTIATE(D)                                                                                   \
  template Placement<D> place_particles<D>(std::size_t, const Vec<D>&, double, PlacementRegion, Rng&);             \
  template void assign_maxwellian_velocities<D>(ParticleStore<D>&, double, double, Rng&,                           \
                                                const std::function<Vec<D>(const Vec<D>&)>&);                      \
  template void set_temperature<D>(ParticleStore<D>&, double, double, const std::function<Vec<D>(const Vec<D>&)>&); \
  template double minimum_separation<D>(const ParticleStore<D>&, const Vec<D>&, PlacementRegion, double);
GRAINFLOW_INSTANTIATE(2)
GRAINFLOW_INSTANTIATE(3)
#undef GRAINFLOW_INSTANTIATE

}  // namespace grainflow
