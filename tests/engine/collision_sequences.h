#pragma once
// Test helper: two runs' collision sequences as (smaller label, larger label, time) must name the
// same pairs in the same order at the same times to a relative 1e-9 (chaotic trajectories that
// differ by round-off stay far below that over a few collisions per particle).
#include <catch2/catch.hpp>

#include <cstdint>
#include <tuple>
#include <vector>

namespace grainflow::testing {

using CollisionEvent = std::tuple<std::uint32_t, std::uint32_t, double>;

inline void require_same_collisions(const std::vector<CollisionEvent>& a, const std::vector<CollisionEvent>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    INFO("collision " << k);
    REQUIRE(std::get<0>(a[k]) == std::get<0>(b[k]));
    REQUIRE(std::get<1>(a[k]) == std::get<1>(b[k]));
    REQUIRE(std::get<2>(a[k]) == Approx(std::get<2>(b[k])).epsilon(1e-9));
  }
}

}  // namespace grainflow::testing
