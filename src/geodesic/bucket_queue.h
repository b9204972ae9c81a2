// The queue of the window propagation: a monotone bucket queue (Dial's buckets) over (key, id,
// version) entries, in place of an exact priority queue.
//
// Why buckets: window propagation is a label-correcting method. The exact field does not depend on
// the order in which windows are propagated (a window propagated too early is trimmed by the better
// one that arrives later, and so are its children), only the work does, and the work hardly grows
// when the order is exact up to a small key width: such a window is trimmed only where a window less
// than `width` shorter reaches the same spot. In exchange push and pop are O(1) (an exact heap was
// a fifth of the engine's instructions). Keys never fall below the last popped key by more than
// round-off (a child's distances are at least its parent's, a trimmed window's smallest distance
// only grows), which is what a monotone bucket queue needs; a key below the current bucket goes
// into the current bucket.
//
// Layout: `buckets` consecutive buckets of `width` from `base`, each a singly linked stack of nodes in
// one pool (with a free list); keys beyond the last bucket wait in an exact heap (far_) and are moved
// into the buckets when the scan reaches the end (the buckets are then rebased at the smallest far
// key). Within a bucket the order is last in, first out; the whole order is deterministic.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "geodesic/bulk_memory.h"
#include "geodesic/queue_work_stats.h"
#include "geodesic/window_queue.h"

namespace hcut {

class BucketQueue {
 public:
  // width: bucket width in key units (must be > 0 and finite, else 1 is used); buckets: at least 1.
  explicit BucketQueue(double width, std::size_t buckets = std::size_t(1) << 16)
      : inv_width_(width > 0 && std::isfinite(width) ? 1 / width : 1.0), head_(buckets > 0 ? buckets : 1, kNil) {}

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  std::size_t capacity_bytes() const {
    return nodes_.capacity() * sizeof(Node) + head_.capacity() * sizeof(uint32_t) + far_.capacity_bytes();
  }
  // Every queued key is at least this (up to round-off): the start of the current bucket.
  double lower_bound() const { return base_ + double(cur_) / inv_width_; }

  const QueueWorkStats& work() const { return work_; }

  void push(const QueueEntry& e) {
    ++work_.pushes;
    ++size_;
    const double b = (e.key - base_) * inv_width_;
    if (!(b < double(head_.size()))) {  // beyond the buckets (or NaN)
      far_.push(e);
      return;
    }
    link(e, b > double(cur_) ? std::size_t(b) : cur_);
  }

  // Removes and returns an entry of the smallest non-empty bucket. Precondition: !empty().
  QueueEntry pop() {
    ++work_.pops;
    while (head_[cur_] == kNil) {
      ++work_.buckets_scanned;
      if (++cur_ == head_.size()) rebase();
    }
    const uint32_t id = head_[cur_];
    Node& n = nodes_[id];
    head_[cur_] = n.next;
    n.next = free_;
    free_ = id;
    --size_;
    return n.entry;
  }

  // The entry pop() will return next, if it is already in the current bucket (else nullptr): lets
  // the caller prefetch what it points to.
  const QueueEntry* peek() const {
    const uint32_t id = head_[cur_];
    return id == kNil ? nullptr : &nodes_[id].entry;
  }

 private:
  static constexpr uint32_t kNil = 0xffffffffu;
  struct Node {
    QueueEntry entry;
    uint32_t next;
  };

  void link(const QueueEntry& e, std::size_t bucket) {
    uint32_t id;
    if (free_ != kNil) {
      id = free_;
      free_ = nodes_[id].next;
    } else {
      id = uint32_t(nodes_.size());
      nodes_.emplace_back();
    }
    nodes_[id].entry = e;
    nodes_[id].next = head_[bucket];
    head_[bucket] = id;
  }

  // Every bucket is empty and entries remain: they are all in far_. Restart the buckets at the
  // smallest far key and move in what now fits (at least that entry, even if its key is not finite,
  // so that the scan always makes progress).
  void rebase() {
    ++work_.rebases;
    cur_ = 0;
    base_ = std::isfinite(far_.top().key) ? far_.top().key : 0;
    for (bool first = true; !far_.empty(); first = false) {
      const double b = (far_.top().key - base_) * inv_width_;
      const bool fits = b >= 0 && b < double(head_.size());
      if (!fits && !first) break;
      link(far_.pop(), fits ? std::size_t(b) : 0);
      ++work_.entries_moved;
    }
  }

  double base_ = 0;
  double inv_width_;
  std::size_t cur_ = 0;
  std::size_t size_ = 0;
  BulkVector<uint32_t> head_;
  BulkVector<Node> nodes_;
  uint32_t free_ = kNil;
  WindowQueue far_;
  QueueWorkStats work_;
};

}  // namespace hcut
