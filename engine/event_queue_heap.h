#pragma once
// Indexed binary min-heap over event slots: the simple O(log S) reference queue, and the
// current-bucket store of the calendar queue. Keys are (time, slot), so ties between equal times
// are broken by slot number and every queue pops the same sequence.
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/permutation.h"
#include "engine/vector_math.h"

namespace grainflow {

/// A slot's entry in a queue: its event time and where it sits. In a heap, `link` is the slot's
/// position in the heap; in a calendar bucket's list, `link` and `prev` are its neighbours. One
/// 16-byte entry per slot instead of separate arrays of times, positions and links: at N ≥ 10^5
/// each of those was a cache miss of its own at every queue update (cachegrind, bench/RESULTS.md).
struct QueueNode {
  static constexpr std::uint32_t none = 0xFFFFFFFFu;  ///< no neighbour; not in the heap
  double time = never;
  std::uint32_t link = none;
  std::uint32_t prev = none;
};
static_assert(sizeof(QueueNode) == 16, "four queue entries to a cache line");

class BinaryHeapQueue {
 public:
  using Slot = std::uint32_t;
  static constexpr std::uint32_t absent = QueueNode::none;

  void reset(std::size_t slots, double /*event_spacing_hint*/ = 0.0) {
    own_.assign(slots, QueueNode{});  // every link absent
    reset_indices(slots, own_.data());
  }

  /// As reset, but the slots' entries live in `nodes` (size ≥ slots), owned by the caller: the
  /// calendar queue's current-bucket heap reads the calendar's own times and keeps each slot's heap
  /// position in the slot's link, which a slot in the heap does not need for a list (the heap sets a
  /// slot's link when the slot enters it and reads only the links of its own slots). Only insert,
  /// remove, top and top_time may be used then, and a queued slot's time must not change while it
  /// is queued.
  void reset_shared(std::vector<QueueNode>& nodes) {
    own_.clear();
    own_.shrink_to_fit();
    reset_indices(nodes.size(), nodes.data());
  }

  std::size_t slots() const { return slots_; }
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  Slot top() const { return heap_.front(); }
  double top_time() const { return heap_.empty() ? never : nodes_[heap_.front()].time; }
  double time_of(Slot s) const { return nodes_[s].time; }
  /// Own entries only (a shared slot's link is a list link while it is outside the heap).
  bool contains(Slot s) const { return nodes_[s].link != absent; }

  /// Renames the slots (own entries only): afterwards slot k holds the event slot order[k] held;
  /// slots ≥ order.size() keep theirs. The pop sequence is that of the renamed slots.
  void permute(const std::vector<Slot>& order) {
    apply_permutation(order, [&](std::size_t a, std::size_t b) { std::swap(own_[a].time, own_[b].time); });
    for (QueueNode& node : own_) node.link = absent;  // the old heap positions
    reset_indices(own_.size(), own_.data());
    for (Slot s = 0; s < own_.size(); ++s)
      if (own_[s].time != never) insert(s);
  }

  /// Queues slot s, which must not be queued, at its current time.
  void insert(Slot s) {
    nodes_[s].link = static_cast<std::uint32_t>(heap_.size());
    heap_.push_back(s);
    sift_up(nodes_[s].link);
  }

  /// Schedules slot s at time t, replacing any earlier entry; t = never removes it.
  void update(Slot s, double t) {
    if (t == never) {
      remove(s);
      return;
    }
    const double old = own_[s].time;
    own_[s].time = t;
    if (own_[s].link == absent) {
      insert(s);
    } else if (t < old || (t == old)) {
      sift_up(own_[s].link);
    } else {
      sift_down(own_[s].link);
    }
  }

  /// Removes slot s, which must be queued in the heap when the entries are shared.
  void remove(Slot s) {
    const std::uint32_t p = nodes_[s].link;
    if (p == absent) return;
    const Slot last = heap_.back();
    heap_.pop_back();
    nodes_[s].link = absent;
    if (!own_.empty()) own_[s].time = never;
    if (last != s) {
      heap_[p] = last;
      nodes_[last].link = p;
      sift_up(p);
      sift_down(nodes_[last].link);
    }
  }

 private:
  void reset_indices(std::size_t slots, QueueNode* nodes) {
    heap_.clear();
    heap_.reserve(slots);  // address space only: pages are touched as the heap grows
    slots_ = slots;
    nodes_ = nodes;
  }

  bool before(Slot a, Slot b) const {
    const double ta = nodes_[a].time, tb = nodes_[b].time;
    return ta < tb || (ta == tb && a < b);
  }

  void sift_up(std::uint32_t p) {
    const Slot s = heap_[p];
    while (p > 0) {
      const std::uint32_t parent = (p - 1) / 2;
      if (!before(s, heap_[parent])) break;
      heap_[p] = heap_[parent];
      nodes_[heap_[p]].link = p;
      p = parent;
    }
    heap_[p] = s;
    nodes_[s].link = p;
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
      nodes_[heap_[p]].link = p;
      p = child;
    }
    heap_[p] = s;
    nodes_[s].link = p;
  }

  std::vector<Slot> heap_;
  std::vector<QueueNode> own_;  ///< own entries (empty when shared)
  QueueNode* nodes_ = nullptr;  ///< own_.data() or the caller's entries
  std::size_t slots_ = 0;
};

}  // namespace grainflow
