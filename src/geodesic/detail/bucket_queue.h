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
// Layout: `buckets` consecutive buckets of `width` from `base`, each a stack of entries kept in
// chunks of kChunk consecutive entries (a chunk links to the one below it; chunks come from one
// pool with a free list); keys beyond the last bucket wait in an exact heap (far_) and are moved
// into the buckets when no bucket holds an entry (the buckets are then rebased at the smallest far
// key). Within a bucket the order is last in, first out; the whole order is deterministic. Chunks,
// not a node per entry: popping a bucket reads its entries one after the other in memory instead
// of following links through a pool that stale entries spread over many megabytes.
//
// Cost: a two-level occupancy bitmap (a bit per bucket, a bit per 64-bucket word) finds the next
// non-empty bucket in at most 2 + buckets / 4096 word reads, however sparse the keys are, and every
// entry passes through the far heap at most once. So the queue's work per entry is bounded for any
// spread of the keys: when the distances span 1e5 bucket widths (one far vertex on a mesh), popping
// costs what it costs when they span ten.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "geodesic/bulk_memory.h"
#include "geodesic/queue_work_stats.h"
#include "geodesic/detail/window_queue.h"

namespace hcut {

class BucketQueue {
 public:
  // width: bucket width in key units (must be > 0 and finite, else 1 is used); buckets: at least 1.
  explicit BucketQueue(double width, std::size_t buckets = std::size_t(1) << 16)
      : inv_width_(width > 0 && std::isfinite(width) ? 1 / width : 1.0), head_(buckets > 0 ? buckets : 1, kNil),
        occupied_((head_.size() + 63) / 64, 0), occupied_words_((occupied_.size() + 63) / 64, 0),
        buckets_(double(head_.size())) {}

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  std::size_t capacity_bytes() const {
    return chunks_.capacity() * sizeof(Chunk) + head_.capacity() * sizeof(uint32_t) +
           (occupied_.capacity() + occupied_words_.capacity()) * sizeof(uint64_t) + far_.capacity_bytes();
  }
  // Every queued key is at least this (up to round-off): the start of the current bucket.
  double lower_bound() const { return base_ + cur_key_ / inv_width_; }

  const QueueWorkStats& work() const { return work_; }

  [[gnu::always_inline]] void push(const QueueEntry& e) {
    ++work_.pushes;
    ++size_;
    const double b = (e.key - base_) * inv_width_;
    if (!(b < buckets_)) {  // beyond the buckets (or NaN)
      far_.push(e);
      return;
    }
    // 0 <= cur_ < b < buckets_ where b is converted: a signed conversion is exact (and cheaper
    // than the unsigned one).
    link(e, b > cur_key_ ? std::size_t(int64_t(b)) : cur_);
  }

  // Removes and returns an entry of the smallest non-empty bucket. Precondition: !empty().
  QueueEntry pop() {
    ++work_.pops;
    if (head_[cur_] == kNil) {
      cur_ = next_occupied(cur_);
      if (cur_ == kNone) rebase();
      cur_key_ = double(cur_);
    }
    const uint32_t id = head_[cur_];
    Chunk& c = chunks_[id];
    const QueueEntry e = c.entry[--c.count];
    // The chunk below is popped soon after, and it was written long before: fetch its lines now.
    if (c.count == kFetchBelowAt && c.below != kNil) {
      const char* below = reinterpret_cast<const char*>(&chunks_[c.below]);
      for (std::size_t line = 0; line < sizeof(Chunk); line += 64) __builtin_prefetch(below + line);
    }
    if (c.count == 0) {
      head_[cur_] = c.below;
      if (c.below == kNil) clear_occupied(cur_);
      c.below = free_;
      free_ = id;
    }
    --size_;
    return e;
  }

  // The entry pop() will return next, if it is already in the current bucket (else nullptr): lets
  // the caller prefetch what it points to.
  const QueueEntry* peek() const {
    const uint32_t id = head_[cur_];
    return id == kNil ? nullptr : &chunks_[id].entry[chunks_[id].count - 1];
  }

 private:
  static constexpr uint32_t kNil = 0xffffffffu;
  static constexpr std::size_t kNone = ~std::size_t(0);
  // 15 entries and the links fill four cache lines.
  static constexpr uint32_t kChunk = 15;
  static constexpr uint32_t kFetchBelowAt = 4;
  struct alignas(64) Chunk {
    QueueEntry entry[kChunk];
    uint32_t below;  // the chunk under this one in its bucket's stack, or kNil
    uint32_t count;  // entries in use, from entry[0]
  };

  void link(const QueueEntry& e, std::size_t bucket) {
    uint32_t id = head_[bucket];
    if (id == kNil || chunks_[id].count == kChunk) {
      const uint32_t below = id;
      if (free_ != kNil) {
        id = free_;
        free_ = chunks_[id].below;
      } else {
        id = uint32_t(chunks_.size());
        chunks_.emplace_back();
      }
      chunks_[id].below = below;
      chunks_[id].count = 0;
      if (below == kNil) set_occupied(bucket);
      head_[bucket] = id;
    }
    Chunk& c = chunks_[id];
    c.entry[c.count++] = e;
  }

  void set_occupied(std::size_t bucket) {
    const std::size_t w = bucket >> 6;
    if (occupied_[w] == 0) occupied_words_[w >> 6] |= uint64_t(1) << (w & 63);
    occupied_[w] |= uint64_t(1) << (bucket & 63);
  }
  void clear_occupied(std::size_t bucket) {
    const std::size_t w = bucket >> 6;
    occupied_[w] &= ~(uint64_t(1) << (bucket & 63));
    if (occupied_[w] == 0) occupied_words_[w >> 6] &= ~(uint64_t(1) << (w & 63));
  }

  // The first non-empty bucket after `bucket`, or kNone.
  std::size_t next_occupied(std::size_t bucket) {
    std::size_t w = bucket >> 6;
    ++work_.buckets_scanned;
    const uint64_t rest = (bucket & 63) == 63 ? 0 : occupied_[w] & (~uint64_t(0) << ((bucket & 63) + 1));
    if (rest) return (w << 6) | std::size_t(__builtin_ctzll(rest));
    // The next non-empty word after w, through the word-level bits.
    std::size_t s = w >> 6;
    uint64_t words = (w & 63) == 63 ? 0 : occupied_words_[s] & (~uint64_t(0) << ((w & 63) + 1));
    while (words == 0) {
      ++work_.buckets_scanned;
      if (++s == occupied_words_.size()) return kNone;
      words = occupied_words_[s];
    }
    w = (s << 6) | std::size_t(__builtin_ctzll(words));
    return (w << 6) | std::size_t(__builtin_ctzll(occupied_[w]));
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
  double cur_key_ = 0;  // double(cur_), for push()
  std::size_t size_ = 0;
  BulkVector<uint32_t> head_;
  BulkVector<uint64_t> occupied_;        // bit b of word b / 64: bucket b is not empty
  BulkVector<uint64_t> occupied_words_;  // bit w of word w / 64: occupied_[w] != 0
  BulkVector<Chunk> chunks_;
  uint32_t free_ = kNil;  // free list of chunks (through below)
  WindowQueue far_;
  double buckets_;  // double(head_.size()), for push()
  QueueWorkStats work_;
};

}  // namespace hcut
