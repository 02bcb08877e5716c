// Coarse-grained fields: binning, periodic/wall/Lees–Edwards conventions, per-cell moments.
#include "analysis/density_field.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "tests/analysis/synthetic_frames.h"

using namespace grainflow;
using namespace grainflow::analysis;

namespace {
constexpr double round_off = 1e-12;

Frame two_particle_frame(FrameGeometry geometry) {
  Frame f;
  f.dimension = 3;
  f.geometry = geometry;
  f.box = {{8.0, 8.0, 8.0}};
  f.positions = {0.5, 0.5, 0.5, 1.5, 1.5, 1.5};
  f.velocities = {1.0, 0.0, 0.0, 3.0, 0.0, 0.0};
  return f;
}
}  // namespace

TEST_CASE("density field: grid from the target cell side and count conservation", "[density_field]") {
  const Frame f = testing::ideal_gas_frame(3, 1000, {{12.04, 12.04, 6.5}}, 3);
  const DensityField field = density_field(f);  // target 2σ
  CHECK(field.cells == std::array<int, 3>{{6, 6, 3}});
  CHECK(field.cell_size[0] == Approx(12.04 / 6));
  CHECK(field.cell_size[2] == Approx(6.5 / 3));
  CHECK(field.cell_volume == Approx(12.04 * 12.04 * 6.5 / 108.0).epsilon(round_off));
  CHECK(std::accumulate(field.counts.begin(), field.counts.end(), 0) == 1000);
  for (std::size_t c = 0; c < field.cell_count(); ++c) {
    CHECK(field.number_density[c] == Approx(field.counts[c] / field.cell_volume));
  }
  const auto local = local_density_per_particle(f, field);
  REQUIRE(local.size() == 1000);
  for (std::size_t i = 0; i < local.size(); ++i) {
    CHECK(local[i] == field.number_density[static_cast<std::size_t>(field.particle_cell[i])]);
  }
  DensityFieldOptions huge;
  huge.cell_side = 100.0;
  CHECK(density_field(f, huge).cells == std::array<int, 3>{{1, 1, 1}});
}

TEST_CASE("density field: mean velocity and unbiased cell temperature", "[density_field]") {
  DensityFieldOptions o;
  o.cell_side = 4.0;
  const DensityField field = density_field(two_particle_frame(FrameGeometry::periodic), o);
  const std::size_t c = field.index(0, 0, 0);
  CHECK(field.counts[c] == 2);
  CHECK(field.mean_velocity[3 * c] == Approx(2.0));
  // T = m Σ|c − u|²/(d(N − 1)) = (1 + 1)/(3·1)
  CHECK(field.temperature[c] == Approx(2.0 / 3.0));
  CHECK(std::isnan(field.temperature[field.index(1, 1, 1)]));
  // Large homogeneous Maxwellian: cell temperatures average to T = 2
  const Frame gas = testing::ideal_gas_frame(3, 20000, {{10, 10, 10}}, 9, 2.0);
  const DensityField g = density_field(gas, o);
  double mean_t = 0.0;
  for (double t : g.temperature) mean_t += t / static_cast<double>(g.cell_count());
  // 20000 particles: T estimate uncertain by √(2/(3·20000)) ≈ 0.6%; 3% margin
  CHECK(mean_t == Approx(2.0).epsilon(0.03));
}

TEST_CASE("density field: periodic wrap, walls and Lees–Edwards conventions", "[density_field]") {
  Frame f = two_particle_frame(FrameGeometry::periodic);
  f.positions = {-0.5, 8.2, 3.0, 8.0, -1e-12, 3.0};
  DensityFieldOptions o;
  o.cell_side = 2.0;
  DensityField field = density_field(f, o);
  CHECK(field.particle_cell[0] == static_cast<int>(field.index(3, 0, 1)));  // x wraps to 7.5, y to 0.2
  CHECK(field.particle_cell[1] == static_cast<int>(field.index(0, 3, 1)));

  f.geometry = FrameGeometry::walls_x;  // x not periodic: clamp into the first/last cell
  field = density_field(f, o);
  CHECK(field.particle_cell[0] == static_cast<int>(field.index(0, 0, 1)));
  CHECK(field.particle_cell[1] == static_cast<int>(field.index(3, 3, 1)));

  // Lees–Edwards: a particle above the top face is the image of (x − δx, y − L_y)
  f.geometry = FrameGeometry::lees_edwards;
  f.shear_rate = 0.5;
  f.shear_offset = 3.0;
  f.positions = {1.0, 8.5, 3.0, 5.0, 5.0, 3.0};
  field = density_field(f, o);
  CHECK(field.particle_cell[0] == static_cast<int>(field.index(3, 0, 1)));  // x = 1 − 3 → 6
  // Particles moving with the imposed shear have zero peculiar velocity and zero cell temperature.
  Frame streaming = testing::ideal_gas_frame(3, 4000, {{8, 8, 8}}, 4);
  streaming.geometry = FrameGeometry::lees_edwards;
  streaming.shear_rate = 0.7;
  for (std::size_t i = 0; i < streaming.size(); ++i) {
    streaming.velocities[3 * i] = 0.7 * (streaming.positions[3 * i + 1] - 4.0);
    streaming.velocities[3 * i + 1] = streaming.velocities[3 * i + 2] = 0.0;
  }
  field = density_field(streaming, o);
  for (std::size_t c = 0; c < field.cell_count(); ++c) {
    CHECK(field.mean_velocity[3 * c] == Approx(0.0).margin(round_off));
    if (field.counts[c] >= 2) CHECK(field.temperature[c] == Approx(0.0).margin(round_off));
  }
  CHECK(peculiar_velocity(streaming, 0)[0] == Approx(0.0).margin(round_off));
}

TEST_CASE("density field in 2D and input checks", "[density_field]") {
  const Frame f = testing::ideal_gas_frame(2, 500, {{10.0, 6.0, 1.0}}, 5);
  const DensityField field = density_field(f);
  CHECK(field.cells == std::array<int, 3>{{5, 3, 1}});
  CHECK(field.cell_volume == Approx(4.0));
  CHECK(field.mean_velocity.size() == 2 * field.cell_count());
  Frame bad = f;
  bad.dimension = 4;
  CHECK_THROWS_AS(density_field(bad), std::invalid_argument);
  bad = f;
  bad.velocities.pop_back();
  CHECK_THROWS_AS(density_field(bad), std::invalid_argument);
  DensityFieldOptions o;
  o.cell_side = 0.0;
  CHECK_THROWS_WITH(density_field(f, o), Catch::Contains("cell_side"));
  CHECK_THROWS_AS(local_density_per_particle(testing::ideal_gas_frame(2, 10, {{10, 6, 1}}, 1), field),
                  std::invalid_argument);
}
