// bulk_alloc / bulk_free: see bulk_memory.h.
#include "geodesic/bulk_memory.h"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace hcut {
namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;
}

void* bulk_alloc(std::size_t bytes) {
  if (bytes == 0) bytes = 1;
  if (bytes < kHugePage) {
    void* p = std::malloc(bytes);
    if (!p) throw std::bad_alloc();
    return p;
  }
  // aligned_alloc wants a multiple of the alignment.
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure just means 4 KB pages
#endif
  return p;
}

void bulk_free(void* ptr, std::size_t /*bytes*/) noexcept { std::free(ptr); }

}  // namespace hcut
