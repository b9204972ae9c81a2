// bulk_alloc / bulk_free: see bulk_memory.h.
#include "geodesic/bulk_memory.h"

#include <cstdlib>
#include <mutex>

#include "geodesic/detail/address_sanitizer.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace hcut {
namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;

// Sizes are rounded up to a power of two (at least 4 KB): untouched pages cost no memory (a huge
// page, though, is backed whole once touched: the engine's pool blocks are whole huge pages), and
// blocks of one class can be handed from one computation to the next (with classes of whole huge
// pages, fields of slightly different sizes would miss the cache and clear fresh pages each run).
std::size_t size_class(std::size_t bytes) {
  std::size_t c = 4096;
  while (c < bytes && c <= (std::size_t(-1) >> 1)) c <<= 1;
  return c < bytes ? bytes : c;
}

// Recently freed blocks, kept for the next computation (a batch over sources, the viewer's next
// click): a fresh block costs the kernel's page faults and zeroing again, a large part of a whole
// geodesic run on small meshes. Bounded, so memory is given back when the fields get big.
class BlockCache {
 public:
  void* take(std::size_t bytes) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (int i = 0; i < count_; ++i) {
      if (blocks_[i].bytes != bytes) continue;
      void* p = blocks_[i].ptr;
      total_ -= bytes;
      blocks_[i] = blocks_[--count_];
      return p;
    }
    return nullptr;
  }
  bool keep(void* ptr, std::size_t bytes) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (count_ == kMaxBlocks || total_ + bytes > kMaxBytes) return false;
    blocks_[count_++] = Block{ptr, bytes};
    total_ += bytes;
    return true;
  }

 private:
  static constexpr int kMaxBlocks = 64;
  static constexpr std::size_t kMaxBytes = std::size_t(64) << 20;
  struct Block {
    void* ptr;
    std::size_t bytes;
  };
  std::mutex mutex_;
  Block blocks_[kMaxBlocks];
  int count_ = 0;
  std::size_t total_ = 0;
};

// Never destroyed: a field freed during static destruction must still find it.
BlockCache& cache() {
  static BlockCache* c = new BlockCache;
  return *c;
}

// Under AddressSanitizer blocks are really freed, so that a use after free is still caught.
constexpr bool kUseCache = !geodesic_detail::kAddressSanitizer;

}  // namespace

void* bulk_alloc(std::size_t bytes) {
  bytes = size_class(bytes == 0 ? 1 : bytes);
  if (kUseCache)
    if (void* p = cache().take(bytes)) return p;
  if (bytes < kHugePage) {
    // Cache-line aligned, so that a 64-byte pool window is one line, not two.
    void* p = std::aligned_alloc(64, bytes);
    if (!p) throw std::bad_alloc();
    return p;
  }
  // aligned_alloc wants a multiple of the alignment (a power of two >= 2 MB is one).
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure just means 4 KB pages
#endif
  return p;
}

void bulk_free(void* ptr, std::size_t bytes, bool keep) noexcept {
  if (!ptr) return;
  if (!kUseCache || !keep || !cache().keep(ptr, size_class(bytes == 0 ? 1 : bytes))) std::free(ptr);
}

}  // namespace hcut
