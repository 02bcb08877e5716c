// One shared test body for both event queues: random schedules, updates and removals checked
// against a std::set reference, including ties, event rates that change by 10^4 and renamings of
// the slots (permute, as Simulation::relabel_spatially does mid-run).
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <set>

#include "engine/event_queue_calendar.h"
#include "engine/event_queue_heap.h"
#include "engine/permutation.h"
#include "engine/random.h"

using namespace grainflow;

namespace {

/// A queue beside its reference: every slot's time and the (time, slot) set the queue must pop in
/// order. schedule() changes both alike, as Simulation does through update().
template <class Queue>
struct ReferencedQueue {
  Queue queue;
  std::vector<double> when;
  std::set<std::pair<double, std::uint32_t>> reference;

  ReferencedQueue(std::uint32_t slots, double event_spacing_hint) : when(slots, never) {
    queue.reset(slots, event_spacing_hint);
  }
  void schedule(std::uint32_t s, double t) {
    if (when[s] != never) reference.erase({when[s], s});
    when[s] = t;
    if (t != never) reference.insert({t, s});
    queue.update(s, t);
  }
};

}  // namespace

TEMPLATE_TEST_CASE("event queue pops in (time, slot) order under random updates", "[unit][queue]", BinaryHeapQueue,
                   CalendarQueue) {
  constexpr std::uint32_t slots = 500;
  ReferencedQueue<TestType> q(slots, 0.01);
  auto& [queue, when, reference] = q;
  Rng rng(3);
  double now = 0.0;
  auto schedule = [&](std::uint32_t s, double t) { q.schedule(s, t); };
  // Renames every slot but the last (the Simulation's system slot keeps its place) in the queue
  // and in the reference: from then on the queue must pop the renamed sequence, ties included.
  auto rename = [&] {
    std::vector<std::uint32_t> order(slots - 1);
    std::iota(order.begin(), order.end(), 0u);
    for (std::size_t k = order.size() - 1; k > 0; --k)
      std::swap(order[k], order[static_cast<std::size_t>(rng.uniform() * static_cast<double>(k + 1))]);
    queue.permute(order);
    const std::vector<std::uint32_t> new_slot = inverse_permutation(order);
    std::vector<double> renamed(slots, never);
    std::set<std::pair<double, std::uint32_t>> renamed_reference;
    for (std::uint32_t s = 0; s < slots; ++s) {
      const std::uint32_t to = s < slots - 1 ? new_slot[s] : s;
      renamed[to] = when[s];
      if (when[s] != never) renamed_reference.insert({when[s], to});
    }
    when = renamed;
    reference = renamed_reference;
  };
  for (std::uint32_t s = 0; s < slots; ++s) schedule(s, now + rng.uniform() * 5.0);
  for (int step = 0; step < 200000; ++step) {
    if (step % 50000 == 25000) rename();  // in both event-rate regimes, with the calendar mid-year
    REQUIRE(queue.size() == reference.size());
    if (reference.empty()) break;
    const auto expected = *reference.begin();
    REQUIRE(queue.top_time() == expected.first);
    REQUIRE(queue.top() == expected.second);
    now = expected.first;
    // the rate changes by 10^4 over the run: stress the calendar's adaptive width
    const double scale = step < 100000 ? 1.0 : 1e-4;
    const double u = rng.uniform();
    if (u < 0.02) {
      schedule(expected.second, never);  // removal
    } else if (u < 0.05) {
      schedule(expected.second, now);  // tie at the current time
    } else {
      schedule(expected.second, now + rng.uniform() * scale);
    }
    if (rng.uniform() < 0.3) {  // update some other slot, earlier or later
      const auto other = static_cast<std::uint32_t>(rng.uniform() * slots);
      schedule(other, now + rng.uniform() * scale * (rng.uniform() < 0.01 ? 1000.0 : 1.0));
    }
  }
}

// The calendar does not store which list a slot is in: remove() derives it from the slot's time,
// the current bucket and the year. Events far beyond the year sit in the overflow list, are
// removed from it and re-filed when the queue jumps to them and when the year rolls over; any slot
// removed on the way must come out of the list it is really in, or the pops go wrong.
TEMPLATE_TEST_CASE("events beyond the year are removed from the right list and popped in order", "[unit][queue]",
                   BinaryHeapQueue, CalendarQueue) {
  constexpr std::uint32_t slots = 200;
  ReferencedQueue<TestType> q(slots, 1e-3);  // a year of 512 buckets of 2·10^-3: 1.024 time units
  auto& [queue, when, reference] = q;
  Rng rng(11);
  auto schedule = [&](std::uint32_t s, double t) { q.schedule(s, t); };
  // three clusters, each far beyond the year of the one before: every slot starts in the overflow
  for (std::uint32_t s = 0; s < slots; ++s) schedule(s, 100.0 * (1 + s % 3) + rng.uniform());
  schedule(slots - 1, never);  // the overflow list's head (filed last)
  for (std::uint32_t s = 0; s < slots; s += 7) schedule(s, never);  // and others from inside it
  while (!reference.empty()) {
    REQUIRE(queue.size() == reference.size());
    const auto expected = *reference.begin();
    REQUIRE(queue.top_time() == expected.first);
    REQUIRE(queue.top() == expected.second);
    schedule(expected.second, never);
    // after each jump, move a later slot (in a bucket, the heap or the overflow list) or drop it
    if (rng.uniform() < 0.3) {
      const auto other = static_cast<std::uint32_t>(rng.uniform() * slots);
      if (rng.uniform() < 0.5) {
        schedule(other, never);
      } else {
        schedule(other, expected.first + rng.uniform() * (rng.uniform() < 0.5 ? 0.5 : 150.0));
      }
    }
  }
  CHECK(queue.empty());
}

TEMPLATE_TEST_CASE("equal times are broken by slot number", "[unit][queue]", BinaryHeapQueue, CalendarQueue) {
  TestType queue;
  queue.reset(10, 1.0);
  for (std::uint32_t s : {7u, 3u, 9u, 1u}) queue.update(s, 2.5);
  std::vector<std::uint32_t> order;
  while (!queue.empty()) {
    order.push_back(queue.top());
    queue.remove(order.back());
  }
  CHECK(order == std::vector<std::uint32_t>{1, 3, 7, 9});
}

TEST_CASE("apply_permutation reorders in place as an out-of-place copy would", "[unit][queue]") {
  Rng rng(11);
  for (std::size_t n : {0u, 1u, 2u, 7u, 1000u}) {
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<std::uint32_t> order(n);
      std::iota(order.begin(), order.end(), 0u);
      if (trial == 1 && n > 1) std::rotate(order.begin(), order.begin() + 1, order.end());  // one long cycle
      if (trial >= 2)
        for (std::size_t k = n; k > 1; --k)
          std::swap(order[k - 1], order[static_cast<std::size_t>(rng.uniform() * static_cast<double>(k))]);
      std::vector<int> values(n + 3);  // three slots past the permutation stay put
      std::iota(values.begin(), values.end(), 100);
      std::vector<int> expected = values;
      for (std::size_t k = 0; k < n; ++k) expected[k] = values[order[k]];
      apply_permutation(order, [&](std::size_t a, std::size_t b) { std::swap(values[a], values[b]); });
      CHECK(values == expected);
      const std::vector<std::uint32_t> inverse = inverse_permutation(order);
      for (std::size_t k = 0; k < n; ++k) REQUIRE(inverse[order[k]] == k);
    }
  }
}
