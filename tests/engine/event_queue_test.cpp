// One shared test body for both event queues: random schedules, updates and removals checked
// against a std::set reference, including ties and event rates that change by 10^4.
#include <catch2/catch.hpp>

#include <set>

#include "engine/event_queue_calendar.h"
#include "engine/event_queue_heap.h"
#include "engine/random.h"

using namespace grainflow;

TEMPLATE_TEST_CASE("event queue pops in (time, slot) order under random updates", "[unit][queue]", BinaryHeapQueue,
                   CalendarQueue) {
  constexpr std::uint32_t slots = 500;
  TestType queue;
  queue.reset(slots, 0.01);
  std::vector<double> when(slots, never);
  std::set<std::pair<double, std::uint32_t>> reference;
  Rng rng(3);
  double now = 0.0;
  auto schedule = [&](std::uint32_t s, double t) {
    if (when[s] != never) reference.erase({when[s], s});
    when[s] = t;
    if (t != never) reference.insert({t, s});
    queue.update(s, t);
  };
  for (std::uint32_t s = 0; s < slots; ++s) schedule(s, now + rng.uniform() * 5.0);
  for (int step = 0; step < 200000; ++step) {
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
