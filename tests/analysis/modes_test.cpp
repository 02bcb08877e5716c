// Structure factor, transverse velocity modes and flow-energy fraction against their homogeneous
// expectations (Monte Carlo) and planted fields with exact answers.
#include "analysis/modes.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "tests/analysis/synthetic_frames.h"

using namespace grainflow;
using namespace grainflow::analysis;

namespace {
constexpr double two_pi = 6.28318530717958647692;
constexpr double round_off = 1e-10;

/// Particles on a regular nx × ny × nz grid (cell-centred) with v_x = A sin(2πy/L_y).
Frame shear_wave_frame(double amplitude, int nx, int ny, int nz, double side) {
  Frame f;
  f.box = {{side, side, side}};
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        const double y = (j + 0.5) * side / ny;
        f.positions.insert(f.positions.end(), {(i + 0.5) * side / nx, y, (k + 0.5) * side / nz});
        f.velocities.insert(f.velocities.end(), {amplitude * std::sin(two_pi * y / side), 0.0, 0.0});
      }
  return f;
}
}  // namespace

TEST_CASE("S(k) of uncorrelated positions averages to 1", "[modes]") {
  const int seeds = 200;
  double mean = 0.0;
  for (int s = 0; s < seeds; ++s) {
    const StructureFactor sk = structure_factor(testing::ideal_gas_frame(3, 500, {{10, 10, 10}}, 1000 + s));
    REQUIRE(sk.per_axis.size() == 3);
    mean += sk.mean / seeds;
  }
  // |ρ_k|²/N is exponential with unit mean and unit standard deviation (N ≫ 1); 600 samples give a
  // standard error of 1/√600 = 0.041. 4σ = 0.16.
  CHECK(mean == Approx(1.0).margin(0.16));
}

TEST_CASE("S(k) of a regular lattice vanishes and of a hard-sphere fluid is below 1", "[modes]") {
  const Frame lattice = shear_wave_frame(1.0, 6, 6, 6, 9.0);
  CHECK(structure_factor(lattice).mean == Approx(0.0).margin(round_off));
  double mean = 0.0;
  for (int s = 0; s < 10; ++s) mean += structure_factor(testing::hard_sphere_frame(3, 0.3, 12.0, 40 + s)).mean / 10;
  // φ = 0.3: S(k → 0) = 0.098; at kσ = 0.52 the hard-sphere S(k) is still ≲ 0.2. Exponential noise
  // over 30 samples is ±0.2·0.18, so < 0.4 is a safe discriminating bound (ideal gas gives 1).
  CHECK(mean < 0.4);
}

TEST_CASE("Lees–Edwards S(k) uses the sheared reciprocal vector", "[modes]") {
  Frame f = testing::ideal_gas_frame(3, 300, {{10, 10, 10}}, 8);
  f.geometry = FrameGeometry::lees_edwards;
  f.shear_offset = 3.7;
  const auto ks = smallest_wavevectors(f);
  CHECK(ks[0][1] == Approx(-two_pi * 3.7 / 100.0));
  const StructureFactor before = structure_factor(f);
  // Replace particle 0 by its Lees–Edwards image one box up: (x + δx, y + L_y) must be equivalent.
  f.positions[0] += 3.7;
  f.positions[1] += 10.0;
  const StructureFactor after = structure_factor(f);
  for (int a = 0; a < 3; ++a) CHECK(after.per_axis[a] == Approx(before.per_axis[a]).epsilon(round_off));
}

TEST_CASE("transverse modes of uncorrelated velocities have the (d-1)T/N level", "[modes]") {
  const int seeds = 300;
  const std::size_t n = 200;
  double relative = 0.0, amplitude_ratio = 0.0;
  for (int s = 0; s < seeds; ++s) {
    const TransverseModes m = transverse_modes(testing::ideal_gas_frame(3, n, {{8, 8, 8}}, 3000 + s, 1.5));
    relative += m.mean_relative_energy / seeds;
    amplitude_ratio += m.squared_amplitude[0] * n / (2.0 * m.temperature) / seeds;
  }
  // Each relative energy is a χ² with 2(d − 1) = 4 degrees of freedom over 4 (variance 1/2);
  // 900 axis samples give a standard error 0.024 (the 3 axes of one frame are nearly independent).
  // 4σ ≈ 0.1; the O(1/N) = 0.005 bias of the mean subtraction is well inside.
  CHECK(relative == Approx(1.0).margin(0.1));
  // x-axis alone: 300 samples → standard error 0.041, 4σ ≈ 0.17
  CHECK(amplitude_ratio == Approx(1.0).margin(0.17));
}

TEST_CASE("planted shear wave v_x = A sin(2πy/L) gives |u⊥(k_y)|² = A²/4 exactly", "[modes]") {
  const double amplitude = 0.8;
  const TransverseModes m = transverse_modes(shear_wave_frame(amplitude, 4, 10, 4, 10.0));
  // On the regular grid Σ sin cos = 0 and Σ sin² = N/2 exactly.
  CHECK(m.squared_amplitude[1] == Approx(amplitude * amplitude / 4.0).epsilon(round_off));
  CHECK(m.squared_amplitude[0] == Approx(0.0).margin(round_off));  // k ∥ x: the flow is longitudinal
  CHECK(m.squared_amplitude[2] == Approx(0.0).margin(round_off));  // k ∥ z: no z structure
  // T = A²/(2d) (⟨sin²⟩ = ½ spread over d components) → relative energy N (A²/4)/(2 A²/6) = 3N/4
  CHECK(m.temperature == Approx(amplitude * amplitude / 6.0).epsilon(round_off));
  CHECK(m.relative_energy[1] == Approx(160.0 * 0.75).epsilon(round_off));
}

TEST_CASE("flow-energy fraction: noise floor and a resolved shear wave", "[modes]") {
  const std::size_t n = 2000;
  double fraction = 0.0, floor = 0.0;
  const int seeds = 10;
  for (int s = 0; s < seeds; ++s) {
    const Frame f = testing::ideal_gas_frame(3, n, {{10, 10, 10}}, 60 + s);
    DensityFieldOptions o;
    o.cell_side = 2.0;
    const DensityField field = density_field(f, o);
    std::size_t occupied = 0;
    for (int c : field.counts) occupied += c > 0 ? 1 : 0;
    fraction += flow_energy_fraction(f, o) / seeds;
    floor += (occupied - 1.0) / (n - 1.0) / seeds;
  }
  // The flow energy is a χ² with ≈ 3·125 degrees of freedom: relative scatter √(2/375) = 7% per frame,
  // 2.3% over 10 frames. 10% ≈ 4σ.
  CHECK(fraction == Approx(floor).epsilon(0.10));
  // Grid shear wave, cells of 2σ against a 20σ wavelength: cell averaging attenuates u² by
  // sinc²(πh/L) ≈ 0.97 (discrete version), so 0.95 < f ≤ 1.
  DensityFieldOptions o;
  o.cell_side = 2.0;
  const double wave = flow_energy_fraction(shear_wave_frame(1.0, 10, 20, 10, 20.0), o);
  CHECK(wave > 0.95);
  CHECK(wave <= 1.0 + round_off);
}

TEST_CASE("modes reject degenerate frames", "[modes]") {
  Frame f = shear_wave_frame(0.0, 2, 2, 2, 4.0);  // all velocities zero → T = 0
  CHECK_THROWS_AS(transverse_modes(f), std::invalid_argument);
  Frame empty;
  CHECK_THROWS_AS(structure_factor(empty), std::invalid_argument);
}
