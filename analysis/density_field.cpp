#include "analysis/density_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "analysis/argument_checks.h"

namespace grainflow::analysis {
namespace {

bool axis_is_periodic(const Frame& frame, int axis) {
  return !(frame.geometry == FrameGeometry::walls_x && axis == 0);
}

/// Cell index along one axis of a coordinate already mapped into the box (clamped against round-off).
int cell_along(double coordinate, double cell_side, int cell_count) {
  const int c = static_cast<int>(std::floor(coordinate / cell_side));
  return std::clamp(c, 0, cell_count - 1);
}

}  // namespace

void validate_frame(const Frame& frame) {
  detail::require_dimension(frame.dimension, "frame.dimension");
  for (int k = 0; k < frame.dimension; ++k) detail::require_positive(frame.box[static_cast<std::size_t>(k)], "frame.box[k]");
  detail::require_positive(frame.diameter, "frame.diameter");
  const auto d = static_cast<std::size_t>(frame.dimension);
  if (frame.positions.size() % d != 0) {
    throw std::invalid_argument("frame.positions size must be a multiple of frame.dimension, got " +
                                std::to_string(frame.positions.size()));
  }
  detail::require_same_size(frame.positions.size(), frame.velocities.size(), "frame.positions", "frame.velocities");
}

std::array<double, 3> peculiar_velocity(const Frame& frame, std::size_t i) {
  const auto d = static_cast<std::size_t>(frame.dimension);
  std::array<double, 3> c{{0.0, 0.0, 0.0}};
  for (std::size_t k = 0; k < d; ++k) c[k] = frame.velocities[i * d + k];
  if (frame.geometry == FrameGeometry::lees_edwards) {
    c[0] -= frame.shear_rate * (frame.positions[i * d + 1] - 0.5 * frame.box[1]);
  }
  return c;
}

DensityField density_field(const Frame& frame, const DensityFieldOptions& options) {
  validate_frame(frame);
  detail::require_positive(options.cell_side, "options.cell_side");
  detail::require_positive(options.mass, "options.mass");
  const int dim = frame.dimension;
  const auto d = static_cast<std::size_t>(dim);
  DensityField field;
  field.dimension = dim;
  field.cell_volume = 1.0;
  for (int k = 0; k < dim; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    field.cells[kk] = std::max(1, static_cast<int>(std::floor(frame.box[kk] / options.cell_side)));
    field.cell_size[kk] = frame.box[kk] / field.cells[kk];
    field.cell_volume *= field.cell_size[kk];
  }
  const std::size_t m = static_cast<std::size_t>(field.cells[0]) * field.cells[1] * field.cells[2];
  const std::size_t n = frame.size();
  field.counts.assign(m, 0);
  field.number_density.assign(m, 0.0);
  field.mean_velocity.assign(m * d, 0.0);
  field.temperature.assign(m, std::numeric_limits<double>::quiet_NaN());
  field.particle_cell.assign(n, 0);

  std::vector<double> sum_sq(m, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    std::array<double, 3> r{{0.0, 0.0, 0.0}};
    for (std::size_t k = 0; k < d; ++k) r[k] = frame.positions[i * d + k];
    if (frame.geometry == FrameGeometry::lees_edwards) {
      // Crossing the y faces of the sliding brick shifts x by the image offset δx.
      const double images = std::floor(r[1] / frame.box[1]);
      r[1] -= images * frame.box[1];
      r[0] -= images * frame.shear_offset;
    }
    std::array<int, 3> cell{{0, 0, 0}};
    for (int k = 0; k < dim; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      double x = r[kk];
      if (axis_is_periodic(frame, k)) x -= std::floor(x / frame.box[kk]) * frame.box[kk];
      cell[kk] = cell_along(x, field.cell_size[kk], field.cells[kk]);
    }
    const std::size_t c = field.index(cell[0], cell[1], cell[2]);
    field.particle_cell[i] = static_cast<int>(c);
    field.counts[c] += 1;
    const std::array<double, 3> v = peculiar_velocity(frame, i);
    for (std::size_t k = 0; k < d; ++k) {
      field.mean_velocity[c * d + k] += v[k];
      sum_sq[c] += v[k] * v[k];
    }
  }
  for (std::size_t c = 0; c < m; ++c) {
    const int count = field.counts[c];
    field.number_density[c] = count / field.cell_volume;
    if (count == 0) continue;
    double u_sq = 0.0;
    for (std::size_t k = 0; k < d; ++k) {
      field.mean_velocity[c * d + k] /= count;
      u_sq += field.mean_velocity[c * d + k] * field.mean_velocity[c * d + k];
    }
    if (count >= 2) {
      // Σ|c − u|² = Σ|c|² − N|u|²
      const double scatter = std::max(0.0, sum_sq[c] - count * u_sq);
      field.temperature[c] = options.mass * scatter / (dim * (count - 1.0));
    }
  }
  return field;
}

std::vector<double> local_density_per_particle(const Frame& frame, const DensityField& field) {
  if (field.particle_cell.size() != frame.size()) {
    throw std::invalid_argument("field must be built from frame: field has " +
                                std::to_string(field.particle_cell.size()) + " particles, frame " +
                                std::to_string(frame.size()));
  }
  std::vector<double> density(frame.size());
  for (std::size_t i = 0; i < density.size(); ++i) {
    density[i] = field.number_density[static_cast<std::size_t>(field.particle_cell[i])];
  }
  return density;
}

}  // namespace grainflow::analysis
