#pragma once
// Indexed binary min-heap over event slots: the simple O(log S) reference queue, and the
// current-bucket store of the calendar queue. Keys are (time, slot), so ties between equal times
// are broken by slot number and every queue pops the same sequence.
#include <cstdint>
#include <vector>

#include "engine/vector_math.h"

namespace grainflow {

class BinaryHeapQueue {
 public:
  using Slot = std::uint32_t;
  static constexpr std::uint32_t absent = 0xFFFFFFFFu;

  void reset(std::size_t slots, double /*event_spacing_hint*/ = 0.0) {
    heap_.clear();
    heap_.reserve(slots);
    time_.assign(slots, never);
    position_.assign(slots, absent);
  }

  std::size_t slots() const { return time_.size(); }
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  Slot top() const { return heap_.front(); }
  double top_time() const { return heap_.empty() ? never : time_[heap_.front()]; }
  double time_of(Slot s) const { return time_[s]; }
  bool contains(Slot s) const { return position_[s] != absent; }

  /// Schedules slot s at time t, replacing any earlier entry; t = never removes it.
  void update(Slot s, double t) {
    if (t == never) {
      remove(s);
      return;
    }
    const double old = time_[s];
    time_[s] = t;
    if (position_[s] == absent) {
      position_[s] = static_cast<std::uint32_t>(heap_.size());
      heap_.push_back(s);
      sift_up(position_[s]);
    } else if (t < old || (t == old)) {
      sift_up(position_[s]);
    } else {
      sift_down(position_[s]);
    }
  }

  void remove(Slot s) {
    const std::uint32_t p = position_[s];
    if (p == absent) return;
    const Slot last = heap_.back();
    heap_.pop_back();
    position_[s] = absent;
    time_[s] = never;
    if (last != s) {
      heap_[p] = last;
      position_[last] = p;
      sift_up(p);
      sift_down(position_[last]);
    }
  }

 private:
  bool before(Slot a, Slot b) const { return time_[a] < time_[b] || (time_[a] == time_[b] && a < b); }

  void sift_up(std::uint32_t p) {
    const Slot s = heap_[p];
    while (p > 0) {
      const std::uint32_t parent = (p - 1) / 2;
      if (!before(s, heap_[parent])) break;
      heap_[p] = heap_[parent];
      position_[heap_[p]] = p;
      p = parent;
    }
    heap_[p] = s;
    position_[s] = p;
  }

  void sift_down(std::uint32_t p) {
    const Slot s = heap_[p];
    const std::uint32_t n = static_cast<std::uint32_t>(heap_.size());
    for (;;) {
      std::uint32_t child = 2 * p + 1;
      if (child >= n) break;
      if (child + 1 < n && before(heap_[child + 1], heap_[child])) ++child;
      if (!before(heap_[child], s)) break;
      heap_[p] = heap_[child];
      position_[heap_[p]] = p;
      p = child;
    }
    heap_[p] = s;
    position_[s] = p;
  }

  std::vector<Slot> heap_;
  std::vector<double> time_;
  std::vector<std::uint32_t> position_;
};

}  // namespace grainflow
