// An exact priority queue of (key, id, version) entries: a 4-ary min-heap. The engine's main queue
// is a bucket queue (bucket_queue.h); this heap holds the entries beyond its last bucket.
//
// Why 4-ary: most of the engine's queue time is the sift-down of pop, whose cost is the depth of the
// heap times a cache miss per level; four children per node halve the depth and the four keys sit in
// one cache line (entries are 16 bytes, the heap is 64-byte aligned in bulk memory). Ties on the key
// are broken by id so that the order, and so the whole field, is deterministic.
#pragma once

#include <cstdint>

#include "geodesic/bulk_memory.h"

namespace hcut {

struct QueueEntry {
  double key;
  uint32_t id;       // window index, or a vertex tagged by the caller
  uint32_t version;  // the window's version when queued (lazy deletion)
};

class WindowQueue {
 public:
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  std::size_t capacity_bytes() const { return heap_.capacity() * sizeof(QueueEntry); }
  void reserve(std::size_t n) { heap_.reserve(n); }
  const QueueEntry& top() const { return heap_[0]; }  // precondition: !empty()

  void push(const QueueEntry& e) {
    std::size_t i = heap_.size();
    heap_.push_back(e);
    QueueEntry* h = heap_.data();
    while (i > 0) {
      const std::size_t parent = (i - 1) >> 2;
      if (!less(e, h[parent])) break;
      h[i] = h[parent];
      i = parent;
    }
    h[i] = e;
  }

  // Removes and returns the smallest entry. Precondition: !empty().
  QueueEntry pop() {
    QueueEntry* h = heap_.data();
    const QueueEntry top = h[0];
    const QueueEntry last = h[heap_.size() - 1];
    heap_.pop_back();
    const std::size_t n = heap_.size();
    if (n == 0) return top;
    std::size_t i = 0;
    for (;;) {
      const std::size_t c = 4 * i + 1;
      if (c >= n) break;
      std::size_t best = c;
      const std::size_t end = c + 4 < n ? c + 4 : n;
      for (std::size_t k = c + 1; k < end; ++k)
        if (less(h[k], h[best])) best = k;
      if (!less(h[best], last)) break;
      h[i] = h[best];
      i = best;
    }
    h[i] = last;
    return top;
  }

 private:
  static bool less(const QueueEntry& a, const QueueEntry& b) {
    return a.key < b.key || (a.key == b.key && a.id < b.id);
  }
  BulkVector<QueueEntry> heap_;
};

}  // namespace hcut
