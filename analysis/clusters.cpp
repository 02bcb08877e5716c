#include "analysis/clusters.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "analysis/argument_checks.h"
#include "analysis/kinetic_theory.h"

namespace grainflow::analysis {
namespace {

/// Relative tolerance for deciding that the Lees–Edwards offset is a whole number of cells.
constexpr double offset_cell_tolerance = 1e-9;

struct DisjointSets {
  std::vector<std::size_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t{0}); }
  std::size_t find(std::size_t x) {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

double particle_volume(int dimension, double diameter) {
  return solid_fraction(dimension, 1.0, diameter);  // φ of unit number density = v_p
}

}  // namespace

ClusterResult detect_clusters(const Frame& frame, const DensityField& field, const ClusterOptions& options) {
  validate_frame(frame);
  detail::require_non_negative(options.threshold_sigmas, "options.threshold_sigmas");
  if (field.particle_cell.size() != frame.size() || field.dimension != frame.dimension) {
    throw std::invalid_argument("field must be built from frame (particle count or dimension differ)");
  }
  const int dim = frame.dimension;
  const std::size_t m = field.cell_count();
  const double n_total = static_cast<double>(frame.size());
  double box_volume = 1.0;
  for (int k = 0; k < dim; ++k) box_volume *= frame.box[static_cast<std::size_t>(k)];

  ClusterResult out;
  if (options.density_fluctuation) {
    detail::require_positive(*options.density_fluctuation, "options.density_fluctuation");
    out.density_fluctuation = *options.density_fluctuation;
  } else {
    const double phi = n_total * particle_volume(dim, frame.diameter) / box_volume;
    out.density_fluctuation = density_fluctuation_level(dim, phi);
  }
  const double mean = n_total / static_cast<double>(m);
  double variance = 0.0;
  for (int c : field.counts) variance += (c - mean) * (c - mean);
  variance /= static_cast<double>(m);
  detail::require_non_negative(options.surface_excess, "options.surface_excess");
  double surface_to_volume = 0.0;  // A_c/V_c = 2 Σ_k 1/h_k
  for (int k = 0; k < dim; ++k) surface_to_volume += 2.0 / field.cell_size[static_cast<std::size_t>(k)];
  const double bulk_variance = out.density_fluctuation * mean;
  const double noise_variance =
      (out.density_fluctuation + options.surface_excess * frame.diameter * surface_to_volume) * mean;
  out.homogeneous_variance = noise_variance;
  out.inhomogeneity_index = noise_variance > 0.0 ? variance / noise_variance : 0.0;
  out.inhomogeneity_index_bulk = bulk_variance > 0.0 ? variance / bulk_variance : 0.0;
  out.count_threshold = mean + options.threshold_sigmas * std::sqrt(noise_variance);

  std::vector<char> dense(m, 0);
  for (std::size_t c = 0; c < m; ++c) dense[c] = field.counts[c] > out.count_threshold ? 1 : 0;

  DisjointSets sets(m);
  const std::array<int, 3>& nc = field.cells;
  const bool le = frame.geometry == FrameGeometry::lees_edwards;
  const double offset_cells = le ? frame.shear_offset / field.cell_size[0] : 0.0;
  for (int iz = 0; iz < nc[2]; ++iz) {
    for (int iy = 0; iy < nc[1]; ++iy) {
      for (int ix = 0; ix < nc[0]; ++ix) {
        const std::size_t c = field.index(ix, iy, iz);
        if (!dense[c]) continue;
        auto link = [&](int jx, int jy, int jz) {
          const std::size_t o = field.index(jx, jy, jz);
          if (dense[o]) sets.unite(c, o);
        };
        // +x neighbour
        if (ix + 1 < nc[0]) link(ix + 1, iy, iz);
        else if (frame.geometry != FrameGeometry::walls_x && nc[0] > 1) link(0, iy, iz);
        // +y neighbour (Lees–Edwards: the image above is shifted by δx)
        if (iy + 1 < nc[1]) {
          link(ix, iy + 1, iz);
        } else if (nc[1] > 1) {
          if (!le) {
            link(ix, 0, iz);
          } else {
            const double start = ix - offset_cells;
            const double first = std::floor(start);
            const int j0 = static_cast<int>(((static_cast<long>(first) % nc[0]) + nc[0]) % nc[0]);
            link(j0, 0, iz);
            if (start - first > offset_cell_tolerance && 1.0 - (start - first) > offset_cell_tolerance) {
              link((j0 + 1) % nc[0], 0, iz);
            }
          }
        }
        // +z neighbour (3D only, always periodic)
        if (dim == 3) {
          if (iz + 1 < nc[2]) link(ix, iy, iz + 1);
          else if (nc[2] > 1) link(ix, iy, 0);
        }
      }
    }
  }

  // Gather components, drop the small ones, order by particle count.
  std::vector<std::size_t> root_cells(m, 0), root_particles(m, 0);
  for (std::size_t c = 0; c < m; ++c) {
    if (!dense[c]) continue;
    const std::size_t r = sets.find(c);
    root_cells[r] += 1;
    root_particles[r] += static_cast<std::size_t>(field.counts[c]);
  }
  std::vector<std::size_t> roots;
  for (std::size_t c = 0; c < m; ++c) {
    if (dense[c] && sets.find(c) == c && root_cells[c] >= options.minimum_cells) roots.push_back(c);
  }
  std::stable_sort(roots.begin(), roots.end(),
                   [&](std::size_t a, std::size_t b) { return root_particles[a] > root_particles[b]; });
  std::vector<int> id_of_root(m, no_cluster);
  for (std::size_t k = 0; k < roots.size(); ++k) {
    id_of_root[roots[k]] = static_cast<int>(k);
    out.cells_per_cluster.push_back(root_cells[roots[k]]);
    out.particles_per_cluster.push_back(root_particles[roots[k]]);
  }
  out.cluster_count = roots.size();
  out.largest_cluster_fraction =
      roots.empty() || frame.size() == 0 ? 0.0 : static_cast<double>(out.particles_per_cluster[0]) / n_total;
  out.cell_cluster.assign(m, no_cluster);
  for (std::size_t c = 0; c < m; ++c) {
    if (dense[c]) out.cell_cluster[c] = id_of_root[sets.find(c)];
  }
  out.particle_cluster.resize(frame.size());
  for (std::size_t i = 0; i < frame.size(); ++i) {
    out.particle_cluster[i] = out.cell_cluster[static_cast<std::size_t>(field.particle_cell[i])];
  }
  return out;
}

}  // namespace grainflow::analysis
