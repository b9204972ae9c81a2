// SlotReservation: see detail/slot_reservation.h.
#include "geodesic/detail/slot_reservation.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <mutex>
#include <new>
#include <utility>

#include "geodesic/detail/address_sanitizer.h"

namespace hcut::geodesic_detail {
namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;

#ifdef MAP_NORESERVE
constexpr int kReserveFlags = MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE;
#else
constexpr int kReserveFlags = MAP_PRIVATE | MAP_ANONYMOUS;
#endif

// Under AddressSanitizer nothing is cached and discarded pages become inaccessible, so that a use
// after free is still caught.
constexpr bool kSanitized = kAddressSanitizer;

// The last reservation released with few pages committed, waiting for the next pool. Never
// destroyed: a pool released during static destruction must still find it.
struct Cache {
  std::mutex mutex;
  SlotReservation kept;
};
Cache& cache() {
  static Cache* c = new Cache;
  return *c;
}

}  // namespace

SlotReservation SlotReservation::make(std::size_t bytes, std::size_t min_bytes, bool huge) {
  if (!kSanitized) {
    std::lock_guard<std::mutex> lock(cache().mutex);
    SlotReservation& k = cache().kept;
    if (k.base_ && k.huge_ == huge && k.reserved_ >= bytes) return std::move(k);
  }
  for (std::size_t want = std::max(bytes, min_bytes);; want /= 2) {
    if (want < min_bytes) want = min_bytes;
    const std::size_t mapped = want + kHugePage;  // room to align the base to a huge page
    void* p = mmap(nullptr, mapped, PROT_NONE, kReserveFlags, -1, 0);
    if (p != MAP_FAILED) {
      SlotReservation r;
      r.mapping_ = static_cast<char*>(p);
      r.mapped_ = mapped;
      const std::uintptr_t a = (reinterpret_cast<std::uintptr_t>(p) + kHugePage - 1) & ~(kHugePage - 1);
      r.base_ = reinterpret_cast<char*>(a);
      r.reserved_ = want;
      r.huge_ = huge;
      return r;
    }
    if (want == min_bytes) throw std::bad_alloc();
  }
}

void SlotReservation::commit(std::size_t end) {
  if (end <= committed_) return;
  if (end > reserved_ || mprotect(base_ + committed_, end - committed_, PROT_READ | PROT_WRITE) != 0)
    throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  if (huge_) madvise(base_ + committed_, end - committed_, MADV_HUGEPAGE);  // advice only
#endif
  committed_ = end;
}

void SlotReservation::discard(std::size_t begin, std::size_t end) noexcept {
  if (end <= begin) return;
  discarded_ = true;
  if (kSanitized) {
    mprotect(base_ + begin, end - begin, PROT_NONE);
    return;
  }
  madvise(base_ + begin, end - begin, MADV_DONTNEED);
}

void SlotReservation::release() noexcept {
  if (!mapping_) return;
  if (!kSanitized && !discarded_ && committed_ <= kCachedBytes && this != &cache().kept) {
    std::lock_guard<std::mutex> lock(cache().mutex);
    swap(cache().kept);  // the one kept before, if any, is unmapped below
    if (!mapping_) return;
  }
  munmap(mapping_, mapped_);
  base_ = mapping_ = nullptr;
  mapped_ = reserved_ = committed_ = 0;
  huge_ = discarded_ = false;
}

void SlotReservation::swap(SlotReservation& o) noexcept {
  std::swap(base_, o.base_);
  std::swap(mapping_, o.mapping_);
  std::swap(mapped_, o.mapped_);
  std::swap(reserved_, o.reserved_);
  std::swap(committed_, o.committed_);
  std::swap(huge_, o.huge_);
  std::swap(discarded_, o.discarded_);
}

}  // namespace hcut::geodesic_detail
