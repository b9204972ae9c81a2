// Memory for the geodesic engine's big arrays (the window pool and the field's windows).
//
// Why not plain new / std::vector: a field on a 100K-face mesh holds millions of windows, written
// once. Value-initialising them first (std::vector::resize) doubles the memory traffic, and on this
// kind of virtual machine the 4 KB page faults of a fresh multi-megabyte buffer cost as much as the
// writes themselves (docs/performance.md). So buffers of
// at least one huge page are 2 MB aligned and advised as transparent huge pages (MADV_HUGEPAGE;
// ignored where the kernel does not offer them), and elements are default-initialised, not
// zeroed: every field of a window is written by the engine before it is read. Sizes are rounded up
// to powers of two, and up to 64 MB of freed blocks are kept for reuse by the next computation (not
// under AddressSanitizer), so repeated fields on one mesh do not fault their pages in again.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace hcut {

// Raw storage of `bytes` bytes, uninitialised; large blocks on huge pages when possible.
// Throws std::bad_alloc. Release with bulk_free(ptr, bytes); with keep = false the block goes back
// to the system at once instead of waiting in the cache for the next computation (for memory freed
// to lower a peak).
void* bulk_alloc(std::size_t bytes);
void bulk_free(void* ptr, std::size_t bytes, bool keep = true) noexcept;

// Standard allocator over bulk_alloc whose construct() default-initialises (no zeroing).
template <class T>
struct BulkAllocator {
  using value_type = T;
  BulkAllocator() noexcept = default;
  template <class U>
  BulkAllocator(const BulkAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_alloc();
    return static_cast<T*>(bulk_alloc(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { bulk_free(p, n * sizeof(T)); }
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(static_cast<Args&&>(args)...);
  }
  template <class U>
  bool operator==(const BulkAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using BulkVector = std::vector<T, BulkAllocator<T>>;

}  // namespace hcut
