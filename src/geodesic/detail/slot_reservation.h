// Address space for the window pool: one contiguous reservation, made usable from its start as
// the pool grows, so that a window's id indexes it directly (one add, no block table).
//
// The reservation is virtual (PROT_NONE, MAP_NORESERVE): only the committed prefix is writable,
// and only the pages touched in it cost memory, so a small mesh faults in what it uses and no
// more. When the reservation is released with at most kCachedBytes committed (and not under
// AddressSanitizer), it waits for the next pool of the same kind, whose first windows then land on
// pages already faulted in (as bulk_memory.h's cache does for blocks: a batch over sources, the
// viewer's next click).
#pragma once

#include <cstddef>

namespace hcut::geodesic_detail {

class SlotReservation {
 public:
  SlotReservation() = default;
  SlotReservation(const SlotReservation&) = delete;
  SlotReservation& operator=(const SlotReservation&) = delete;
  SlotReservation(SlotReservation&& o) noexcept { swap(o); }
  SlotReservation& operator=(SlotReservation&& o) noexcept {
    SlotReservation t(static_cast<SlotReservation&&>(o));
    swap(t);
    return *this;
  }
  ~SlotReservation() { release(); }

  // A reservation of at least `bytes` (up to `bytes`, halved while the system refuses, never
  // below min_bytes), from the cache when one of the same kind is there. huge: committed ranges
  // are advised as transparent huge pages. Throws std::bad_alloc when even min_bytes is refused.
  static SlotReservation make(std::size_t bytes, std::size_t min_bytes, bool huge);

  char* base() const { return base_; }
  std::size_t reserved() const { return reserved_; }
  std::size_t committed() const { return committed_; }
  // Makes [0, end) usable (end <= reserved()). Throws std::bad_alloc when the system refuses.
  void commit(std::size_t end);
  // Gives the pages of [begin, end) back to the system: they must not be read again (under
  // AddressSanitizer they are made inaccessible), and the reservation is not cached after this.
  void discard(std::size_t begin, std::size_t end) noexcept;
  // Unmaps it, or hands it to the cache (see the top).
  void release() noexcept;

  static constexpr std::size_t kCachedBytes = std::size_t(64) << 20;

 private:
  void swap(SlotReservation& o) noexcept;

  char* base_ = nullptr;      // 2 MB aligned
  char* mapping_ = nullptr;   // what mmap returned (base_ rounded down)
  std::size_t mapped_ = 0;    // its length
  std::size_t reserved_ = 0;  // usable bytes from base_
  std::size_t committed_ = 0;
  bool huge_ = false;
  bool discarded_ = false;
};

}  // namespace hcut::geodesic_detail
