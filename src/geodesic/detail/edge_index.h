// Per edge, the ids of its pool windows in order along the edge with their right ends b1, in one
// contiguous span: what an insertion's walk and an edge's finalization read, kept beside the
// windows' own linked list (window_store.h), which holds the same windows in the same order.
//
// Why: on big meshes the window pool does not fit in cache, and walking a linked list costs a
// cache miss per window before the insertion even reaches the windows it overlaps. Here the walk
// reads one or two cache lines, and the windows it then needs are known at once, so they can be
// fetched together instead of one after the other.
//
// Storage: spans of 4 << k entries (k = 0, 1, ...) in one slab, with a free list per size; a span
// that outgrows its size moves to the next one.
#pragma once

#include <cstdint>
#include <vector>

#include "geodesic/bulk_memory.h"

namespace hcut::geodesic_detail {

class EdgeIndex {
 public:
  struct Entry {
    double b1;    // the window's right end
    uint32_t id;  // its pool id
  };

  EdgeIndex() = default;
  explicit EdgeIndex(int n_edges) : span_(std::size_t(n_edges)) {}

  bool enabled() const { return !span_.empty(); }
  // Edge e's entries, valid until the next replace() or clear() of any edge.
  const Entry* begin(int e) const { return slab_.data() + span_[e].offset; }
  uint32_t size(int e) const { return span_[e].size; }

  // Replaces entries [i, i + m) of edge e with the k entries `with` (not inside this index).
  // Inline, with element loops instead of memcpy and memmove: most calls move a handful of
  // entries, for which a libc call costs more than the move.
  void replace(int e, uint32_t i, uint32_t m, const Entry* with, uint32_t k) {
    Span& s = span_[e];
    const uint32_t n = s.size - m + k;
    if (s.size_class == kNone || n > capacity(s.size_class)) [[unlikely]] {
      regrow(s, n, i, m, with, k);
      return;
    }
    Entry* a = slab_.data() + s.offset;
    const uint32_t tail = s.size - i - m;  // entries after the stretch, moved by k - m
    if (k > m) {
      Entry* d = a + i + k;
      const Entry* f = a + i + m;
      for (uint32_t j = tail; j-- > 0;) {
        d[j] = f[j];
        opaque(d);
      }
    } else if (k < m) {
      Entry* d = a + i + k;
      const Entry* f = a + i + m;
      for (uint32_t j = 0; j < tail; ++j) {
        d[j] = f[j];
        opaque(d);
      }
    }
    for (uint32_t j = 0; j < k; ++j) a[i + j] = with[j];
    s.size = n;
  }

  // Edge e has no windows any more; its span goes back to the free list.
  void clear(int e) {
    Span& s = span_[e];
    if (s.size_class != kNone) free_[s.size_class].push_back(s.offset);
    s = Span{};
  }

  std::size_t bytes() const {
    std::size_t b = slab_.capacity() * sizeof(Entry) + span_.capacity() * sizeof(Span);
    for (const auto& f : free_) b += f.capacity() * 4;
    return b;
  }

 private:
  static constexpr uint8_t kNone = 0xff;
  static constexpr int kClasses = 28;
  // The smallest span an edge gets: most edges end up with a dozen windows or more, and each
  // regrowth copies the span.
  static constexpr uint8_t kFirstClass = 2;
  struct Span {
    uint32_t offset = 0;
    uint32_t size = 0;
    uint8_t size_class = kNone;
  };
  static uint32_t capacity(uint8_t cls) { return uint32_t(4) << cls; }
  // An empty asm that hides p's value from the optimizer: GCC would turn the element loops of
  // replace() back into memmove calls.
  static void opaque(Entry*& p) { asm("" : "+r"(p)); }

  // replace() when span s has no room for its n entries: they move to a span of the next size that
  // holds them.
  [[gnu::noinline]] void regrow(Span& s, uint32_t n, uint32_t i, uint32_t m, const Entry* with, uint32_t k) {
    uint8_t cls = kFirstClass;
    while (capacity(cls) < n) ++cls;
    const uint32_t off = take(cls);
    Entry* dst = slab_.data() + off;
    if (s.size_class != kNone) {
      const Entry* src = slab_.data() + s.offset;
      for (uint32_t j = 0; j < i; ++j) dst[j] = src[j];
      for (uint32_t j = i + m; j < s.size; ++j) dst[j - m + k] = src[j];
      free_[s.size_class].push_back(s.offset);
    }
    for (uint32_t j = 0; j < k; ++j) dst[i + j] = with[j];
    s.offset = off;
    s.size_class = cls;
    s.size = n;
  }

  uint32_t take(uint8_t cls) {
    if (!free_[cls].empty()) {
      const uint32_t off = free_[cls].back();
      free_[cls].pop_back();
      return off;
    }
    const uint32_t off = uint32_t(slab_.size());
    slab_.resize(slab_.size() + capacity(cls));
    return off;
  }

  BulkVector<Entry> slab_;
  std::vector<uint32_t> free_[kClasses];
  std::vector<Span> span_;
};

}  // namespace hcut::geodesic_detail
