#pragma once
// Synthetic particle configurations for the analysis tests: ideal-gas (uncorrelated) frames and
// hard-sphere/disk configurations by random sequential addition (RSA) followed by Metropolis
// displacement sweeps, which relax the RSA structure toward the equilibrium hard-sphere fluid.
#include <array>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "engine/frame.h"

namespace grainflow::analysis::testing {

/// Frame with periodic box `box`, N uniformly random positions and Maxwellian velocities of
/// temperature `temperature` (m = 1), seeded deterministically.
Frame ideal_gas_frame(int dimension, std::size_t count, const std::array<double, 3>& box, std::uint64_t seed,
                      double temperature = 1.0);

/// Non-overlapping spheres (σ = 1) in a periodic box. Candidate centres for particle k come from
/// `sampler(rng)`; RSA rejects overlaps. Throws if a particle cannot be placed in many attempts.
class HardSpherePacker {
 public:
  HardSpherePacker(int dimension, const std::array<double, 3>& box, std::uint64_t seed);
  /// Adds `count` particles by RSA from the sampler (default: uniform in the box).
  void add(std::size_t count, const std::function<std::array<double, 3>(std::mt19937_64&)>& sampler = {});
  /// Metropolis sweeps of hard-sphere displacements (max step `step` σ per axis). If `confine` is set,
  /// a move is also rejected when it changes confine(old) — keeps particles inside their region.
  void relax(int sweeps, double step, const std::function<int(const std::array<double, 3>&)>& confine = {});
  /// Frame with Maxwellian velocities at temperature T.
  Frame frame(double temperature = 1.0);
  std::mt19937_64& rng() { return rng_; }
  const std::vector<std::array<double, 3>>& positions() const { return r_; }

 private:
  bool overlaps(const std::array<double, 3>& p, std::size_t skip) const;
  std::size_t cell_of(const std::array<double, 3>& p) const;
  void insert(std::size_t i);
  void erase(std::size_t i);

  int d_;
  std::array<double, 3> box_;
  std::array<int, 3> cells_{{1, 1, 1}};
  std::array<double, 3> side_{{1.0, 1.0, 1.0}};
  std::vector<std::vector<std::size_t>> members_;
  std::vector<std::array<double, 3>> r_;
  std::mt19937_64 rng_;
};

/// Homogeneous hard-sphere (3D) or hard-disk (2D) frame at solid fraction φ in a periodic cubic
/// (square) box of side L: RSA + `sweeps` Metropolis sweeps.
Frame hard_sphere_frame(int dimension, double solid_fraction, double box_side, std::uint64_t seed, int sweeps = 10);

}  // namespace grainflow::analysis::testing
