#pragma once
// Calendar queue over event slots: O(1) amortised insert, update and pop.
//
// Time is cut into buckets of width w. A "year" of B buckets (B a power of two ≥ 2 × slots) holds
// the near future as unsorted doubly linked lists; later events wait in one overflow list that is
// redistributed when the year rolls over. Only the bucket containing the earliest events is kept
// sorted, in a small indexed binary heap (it reads the calendar's slot times, not a copy) with the
// same (time, slot) key as BinaryHeapQueue, so both queues pop identical sequences. The width
// adapts to the measured event rate (target: ~2 events per bucket), which matters in the
// homogeneous cooling state, whose event rate falls by orders of magnitude during a run. This is
// the structure of Smallenburg's EDMD queue and of Brown's calendar queue (Commun. ACM 31, 1220,
// 1988).
//
// Each slot has one 16-byte QueueNode: its time and its links (its heap position while in the
// heap). Which list holds a slot is not stored: it follows from the slot's bucket index
// ⌊t/w⌋ and the current bucket and year, exactly as insert() chose it (a ≤ current: the heap;
// a < year + B: bucket a mod B; else the overflow list), because a bucket is drained into the heap
// when it becomes the current one and the overflow list is re-filed when the year moves on.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/event_queue_heap.h"
#include "engine/permutation.h"

namespace grainflow {

class CalendarQueue {
 public:
  using Slot = std::uint32_t;

  /// `event_spacing_hint`: expected time between consecutive events (system-wide), used for the
  /// first bucket width; it adapts afterwards.
  void reset(std::size_t slots, double event_spacing_hint) {
    std::size_t buckets = 16;
    while (buckets < 2 * slots) buckets *= 2;
    mask_ = buckets - 1;
    head_.assign(buckets + 1, none);
    node_.assign(slots, QueueNode{});
    heap_.reset_shared(node_);
    count_ = 0;
    in_buckets_ = 0;
    in_overflow_ = 0;
    width_ = event_spacing_hint > 0.0 && std::isfinite(event_spacing_hint) ? 2.0 * event_spacing_hint : 1.0;
    current_ = 0;
    year_ = 0;
    opened_ = 0;
    moved_ = 0;
  }

  std::size_t slots() const { return node_.size(); }
  bool empty() const { return count_ == 0; }
  std::size_t size() const { return count_; }
  double time_of(Slot s) const { return node_[s].time; }
  bool contains(Slot s) const { return node_[s].time != never; }
  double bucket_width() const { return width_; }

  /// Schedules slot s at time t, replacing any earlier entry; t = never removes it.
  void update(Slot s, double t) {
    remove(s);
    if (t == never) return;
    node_[s].time = t;
    ++count_;
    insert(s);
  }

  void remove(Slot s) {
    const double t = node_[s].time;
    if (t == never) return;
    const std::uint32_t where = list_of(t);
    if (where == in_heap) {
      heap_.remove(s);
    } else {
      unlink(s, where);
    }
    node_[s].time = never;
    --count_;
  }

  /// Renames the slots: afterwards slot k holds the event slot order[k] held; slots ≥ order.size()
  /// keep theirs. Every queued slot is re-filed under the same width, bucket and year, so the pop
  /// sequence is that of the renamed slots.
  void permute(const std::vector<Slot>& order) {
    apply_permutation(order, [&](std::size_t a, std::size_t b) { std::swap(node_[a].time, node_[b].time); });
    refile_queued();
  }

  /// The earliest slot; the queue must not be empty.
  Slot top() {
    open_until_nonempty();
    return heap_.top();
  }
  double top_time() {
    if (count_ == 0) return never;
    open_until_nonempty();
    return heap_.top_time();
  }

 private:
  static constexpr std::uint32_t none = QueueNode::none;
  static constexpr std::uint32_t in_heap = 0xFFFFFFFEu;
  // Rebuild when a year's mean bucket load leaves [low, high] (target 2 events per bucket).
  static constexpr double load_low = 0.25, load_high = 8.0, load_target = 2.0;

  std::int64_t bucket_index(double t) const { return static_cast<std::int64_t>(std::floor(t / width_)); }
  std::uint32_t overflow() const { return static_cast<std::uint32_t>(mask_ + 1); }

  /// Where a slot queued at time t is: in_heap, a bucket, or overflow() (the rule of insert).
  std::uint32_t list_of(double t) const {
    const std::int64_t a = bucket_index(t);
    if (a <= current_) return in_heap;
    return a < year_ + static_cast<std::int64_t>(mask_ + 1)
               ? static_cast<std::uint32_t>(a & static_cast<std::int64_t>(mask_))
               : overflow();
  }

  void insert(Slot s) {
    const std::uint32_t where = list_of(node_[s].time);
    if (where == in_heap) {
      heap_.insert(s);
    } else {
      link(s, where);
    }
  }

  void link(Slot s, std::uint32_t where) {
    ++(where == overflow() ? in_overflow_ : in_buckets_);
    QueueNode& node = node_[s];
    node.prev = none;
    node.link = head_[where];
    if (node.link != none) node_[node.link].prev = s;
    head_[where] = s;
  }

  void unlink(Slot s, std::uint32_t where) {
    --(where == overflow() ? in_overflow_ : in_buckets_);
    const QueueNode& node = node_[s];
    if (node.prev != none) node_[node.prev].link = node.link; else head_[where] = node.link;
    if (node.link != none) node_[node.link].prev = node.prev;
  }

  /// Moves every slot of list `where` into the heap (its bucket has become the current one).
  std::size_t drain_into_heap(std::uint32_t where) {
    std::size_t n = 0;
    for (Slot s = head_[where]; s != none;) {
      const Slot nxt = node_[s].link;
      heap_.insert(s);  // overwrites the link with the heap position
      s = nxt;
      ++n;
    }
    head_[where] = none;
    in_buckets_ -= n;
    return n;
  }

  /// Re-files the overflow list against the current year.
  void redistribute_overflow() {
    Slot s = head_[overflow()];
    head_[overflow()] = none;
    in_overflow_ = 0;
    while (s != none) {
      const Slot nxt = node_[s].link;
      insert(s);
      s = nxt;
    }
  }

  void open_until_nonempty() {
    while (heap_.empty()) {
      if (in_buckets_ == 0) {  // nothing this year: jump straight to the earliest overflow event
        jump_to_overflow_minimum();
        continue;
      }
      ++current_;
      if (current_ >= year_ + static_cast<std::int64_t>(mask_ + 1)) {
        year_ = current_;
        redistribute_overflow();
      }
      const std::size_t n = drain_into_heap(static_cast<std::uint32_t>(current_ & static_cast<std::int64_t>(mask_)));
      note_bucket_load(n);
    }
  }

  void jump_to_overflow_minimum() {
    double t_min = never;
    for (Slot s = head_[overflow()]; s != none; s = node_[s].link) t_min = std::min(t_min, node_[s].time);
    current_ = bucket_index(t_min);
    year_ = current_;
    redistribute_overflow();
  }

  void note_bucket_load(std::size_t n) {
    ++opened_;
    moved_ += n;
    if (opened_ < mask_ + 1) return;
    const double load = static_cast<double>(moved_) / static_cast<double>(opened_);
    opened_ = 0;
    moved_ = 0;
    if (load > load_high || (load < load_low && load > 0.0)) rebuild(width_ * load_target / load);
  }

  /// Re-files every queued slot under a new bucket width.
  void rebuild(double new_width) {
    double t_min = never;
    for (const QueueNode& node : node_) t_min = std::min(t_min, node.time);
    width_ = new_width;
    current_ = bucket_index(t_min);
    year_ = current_;
    refile_queued();
  }

  /// Empties the heap and every list and files each queued slot again (in slot order) under the
  /// current width, bucket and year. The pop sequence does not depend on the order of filing: the
  /// heap orders by (time, slot), and a bucket's list is drained whole into it.
  void refile_queued() {
    heap_.reset_shared(node_);
    std::fill(head_.begin(), head_.end(), none);
    in_buckets_ = 0;
    in_overflow_ = 0;
    for (Slot s = 0; s < node_.size(); ++s)
      if (node_[s].time != never) insert(s);
  }

  std::size_t mask_ = 0;
  std::vector<std::uint32_t> head_;  // B bucket heads, then the overflow head
  std::vector<QueueNode> node_;      // per slot: time (never: not queued) and links
  BinaryHeapQueue heap_;             // the current bucket, sorted
  std::size_t count_ = 0, in_buckets_ = 0, in_overflow_ = 0;  // queued; in year buckets; in overflow
  double width_ = 1.0;
  std::int64_t current_ = 0, year_ = 0;
  std::size_t opened_ = 0, moved_ = 0;
};

}  // namespace grainflow
