// Fast implementation against slow references: the calendar queue against the binary heap
// (bit-identical event sequences) and the cell grid against an all-pairs neighbour scan. The
// batched pair test against the scalar one is in batched_pair_equivalence_test.cpp.
#include <catch2/catch.hpp>

#include <tuple>

#include "engine/boundary_periodic.h"
#include "engine/event_queue_heap.h"
#include "engine/simulation.h"
#include "tests/engine/collision_sequences.h"
#include "tests/engine/system_fixture.h"

using namespace grainflow;
using grainflow::testing::cubic_box;
using grainflow::testing::prepared_periodic;
using grainflow::testing::run_collisions;

namespace {

template <int D>
struct CollisionLog : Observer<D> {
  std::vector<std::tuple<std::uint32_t, std::uint32_t, double>> events;
  bool wants_collisions() const override { return true; }
  void on_collision(const CollisionRecord<D>& c) override {
    events.emplace_back(std::min(c.i, c.j), std::max(c.i, c.j), c.time);
  }
};

/// Periodic box whose "neighbour cells" are all cells: every pair is tested (O(N) per prediction),
/// each cell at the image whose centre is nearest to the scanning cell's (minimum image of cells).
template <int D>
struct AllPairsPeriodic : PeriodicBoundary<D> {
  using PeriodicBoundary<D>::PeriodicBoundary;
  template <class F>
  void for_each_neighbour_cell(const CellGrid<D>& grid, const typename CellGrid<D>::Coords& c, double, F&& visit) const {
    for (std::size_t cell = 0; cell < grid.size(); ++cell) {
      const auto n = grid.coords(static_cast<std::int32_t>(cell));
      Vec<D> shift = Vec<D>::Zero();
      for (int k = 0; k < D; ++k) {
        const int d = n[k] - c[k];
        if (2 * d > grid.count(k)) shift[k] = -this->box()[k];
        if (2 * d < -grid.count(k)) shift[k] = this->box()[k];
      }
      visit(static_cast<std::int32_t>(cell), shift, 0.0);
    }
  }
  template <class F>
  bool for_each_entered_cell(const CellGrid<D>&, const typename CellGrid<D>::Coords&, int, int, double, F&&) const {
    return false;  // always the full (all-pairs) scan
  }
};

template <int D, class Boundary, class Queue>
CollisionLog<D> record(std::size_t n, double phi, double e, std::uint64_t collisions) {
  const Vec<D> box = cubic_box<D>(n, phi);
  SimulationSettings<D> settings;
  settings.rule.restitution = e;
  settings.check_event_order = true;
  Simulation<D, Boundary, Queue> sim(Boundary(box), prepared_periodic<D>(n, phi, 21), settings);
  CollisionLog<D> log;
  sim.add_observer(log);
  run_collisions(sim, collisions);
  return log;
}

}  // namespace

TEST_CASE("calendar queue and binary heap give identical event sequences", "[unit][equivalence]") {
  const auto a = record<3, PeriodicBoundary<3>, CalendarQueue>(500, 0.3, 0.85, 100000);
  const auto b = record<3, PeriodicBoundary<3>, BinaryHeapQueue>(500, 0.3, 0.85, 100000);
  REQUIRE(a.events.size() == b.events.size());
  CHECK(a.events == b.events);  // bit-identical: same arithmetic, same (time, slot) order
  const auto c = record<2, PeriodicBoundary<2>, CalendarQueue>(500, 0.4, 0.9, 50000);
  const auto d = record<2, PeriodicBoundary<2>, BinaryHeapQueue>(500, 0.4, 0.9, 50000);
  CHECK(c.events == d.events);
}

// Trajectories are chaotic, so round-off differences (particles advanced in different steps)
// grow; over ~4 collisions per particle they stay far below 1e-9, which is the bar here.
TEST_CASE("cell grid finds the same collisions as an all-pairs scan", "[unit][equivalence]") {
  auto compare = [](const auto& fast, const auto& slow) {
    grainflow::testing::require_same_collisions(fast.events, slow.events);
  };
  compare(record<3, PeriodicBoundary<3>, CalendarQueue>(300, 0.3, 0.85, 600),
          record<3, AllPairsPeriodic<3>, CalendarQueue>(300, 0.3, 0.85, 600));
  compare(record<2, PeriodicBoundary<2>, CalendarQueue>(300, 0.5, 1.0, 600),
          record<2, AllPairsPeriodic<2>, CalendarQueue>(300, 0.5, 1.0, 600));
}
