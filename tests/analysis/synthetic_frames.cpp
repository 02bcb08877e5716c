#include "tests/analysis/synthetic_frames.h"

#include <cmath>
#include <stdexcept>

namespace grainflow::analysis::testing {
namespace {
constexpr double pi = 3.14159265358979323846;
/// RSA attempts per particle before giving up (far above what φ ≤ 0.35 needs).
constexpr int max_attempts = 200000;
}  // namespace

Frame ideal_gas_frame(int dimension, std::size_t count, const std::array<double, 3>& box, std::uint64_t seed,
                      double temperature) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, std::sqrt(temperature));
  Frame f;
  f.dimension = dimension;
  f.box = box;
  const auto d = static_cast<std::size_t>(dimension);
  f.positions.resize(count * d);
  f.velocities.resize(count * d);
  for (std::size_t i = 0; i < count; ++i) {
    for (std::size_t k = 0; k < d; ++k) {
      f.positions[i * d + k] = u(rng) * box[k];
      f.velocities[i * d + k] = g(rng);
    }
  }
  return f;
}

HardSpherePacker::HardSpherePacker(int dimension, const std::array<double, 3>& box, std::uint64_t seed)
    : d_(dimension), box_(box), rng_(seed) {
  std::size_t total = 1;
  for (int k = 0; k < d_; ++k) {
    cells_[k] = std::max(1, static_cast<int>(std::floor(box_[k])));  // cell side ≥ σ = 1
    side_[k] = box_[k] / cells_[k];
    total *= static_cast<std::size_t>(cells_[k]);
  }
  members_.resize(total);
}

std::size_t HardSpherePacker::cell_of(const std::array<double, 3>& p) const {
  std::size_t index = 0;
  for (int k = d_ - 1; k >= 0; --k) {
    int c = static_cast<int>(std::floor(p[k] / side_[k]));
    c = std::min(std::max(c, 0), cells_[k] - 1);
    index = index * static_cast<std::size_t>(cells_[k]) + static_cast<std::size_t>(c);
  }
  return index;
}

bool HardSpherePacker::overlaps(const std::array<double, 3>& p, std::size_t skip) const {
  std::array<int, 3> c{{0, 0, 0}};
  for (int k = 0; k < d_; ++k) c[k] = std::min(cells_[k] - 1, static_cast<int>(std::floor(p[k] / side_[k])));
  const int zr = d_ == 3 ? 1 : 0;
  for (int dz = -zr; dz <= zr; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const std::array<int, 3> o{{dx, dy, dz}};
        std::size_t index = 0;
        for (int k = d_ - 1; k >= 0; --k) {
          const int ck = ((c[k] + o[k]) % cells_[k] + cells_[k]) % cells_[k];
          index = index * static_cast<std::size_t>(cells_[k]) + static_cast<std::size_t>(ck);
        }
        for (std::size_t j : members_[index]) {
          if (j == skip) continue;
          double r2 = 0.0;
          for (int k = 0; k < d_; ++k) {
            double dd = p[k] - r_[j][k];
            dd -= box_[k] * std::round(dd / box_[k]);
            r2 += dd * dd;
          }
          if (r2 < 1.0) return true;
        }
      }
    }
  }
  return false;
}

void HardSpherePacker::insert(std::size_t i) { members_[cell_of(r_[i])].push_back(i); }
void HardSpherePacker::erase(std::size_t i) {
  auto& m = members_[cell_of(r_[i])];
  for (auto& j : m) {
    if (j == i) {
      j = m.back();
      m.pop_back();
      return;
    }
  }
}

void HardSpherePacker::add(std::size_t count, const std::function<std::array<double, 3>(std::mt19937_64&)>& sampler) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t placed = 0; placed < count; ++placed) {
    int attempt = 0;
    for (;; ++attempt) {
      if (attempt > max_attempts) throw std::runtime_error("RSA failed: region too dense");
      std::array<double, 3> p{{0.0, 0.0, 0.0}};
      if (sampler) {
        p = sampler(rng_);
      } else {
        for (int k = 0; k < d_; ++k) p[k] = u(rng_) * box_[k];
      }
      for (int k = 0; k < d_; ++k) p[k] -= box_[k] * std::floor(p[k] / box_[k]);
      if (!overlaps(p, r_.size())) {
        r_.push_back(p);
        insert(r_.size() - 1);
        break;
      }
    }
  }
}

void HardSpherePacker::relax(int sweeps, double step, const std::function<int(const std::array<double, 3>&)>& confine) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int s = 0; s < sweeps; ++s) {
    for (std::size_t i = 0; i < r_.size(); ++i) {
      std::array<double, 3> p = r_[i];
      for (int k = 0; k < d_; ++k) {
        p[k] += step * u(rng_);
        p[k] -= box_[k] * std::floor(p[k] / box_[k]);
      }
      if (confine && confine(p) != confine(r_[i])) continue;
      if (overlaps(p, i)) continue;
      erase(i);
      r_[i] = p;
      insert(i);
    }
  }
}

Frame HardSpherePacker::frame(double temperature) {
  std::normal_distribution<double> g(0.0, std::sqrt(temperature));
  Frame f;
  f.dimension = d_;
  f.box = box_;
  const auto d = static_cast<std::size_t>(d_);
  for (const auto& p : r_) {
    for (std::size_t k = 0; k < d; ++k) {
      f.positions.push_back(p[k]);
      f.velocities.push_back(g(rng_));
    }
  }
  return f;
}

Frame hard_sphere_frame(int dimension, double solid_fraction, double box_side, std::uint64_t seed, int sweeps) {
  const std::array<double, 3> box{{box_side, box_side, dimension == 3 ? box_side : 1.0}};
  const double volume = dimension == 3 ? box_side * box_side * box_side : box_side * box_side;
  const double particle = dimension == 3 ? pi / 6.0 : pi / 4.0;
  const auto n = static_cast<std::size_t>(std::lround(solid_fraction * volume / particle));
  HardSpherePacker packer(dimension, box, seed);
  packer.add(n);
  // Step 0.3σ: acceptance ~30–60% at φ ≤ 0.3, efficient decorrelation of the RSA structure.
  constexpr double mc_step = 0.3;
  packer.relax(sweeps, mc_step);
  return packer.frame();
}

}  // namespace grainflow::analysis::testing
