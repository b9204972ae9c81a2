#include "heap_counter.h"

#include <atomic>
#include <cstdlib>
#include <malloc.h>
#include <new>

namespace {

std::atomic<std::ptrdiff_t> live_bytes{0};
std::atomic<std::ptrdiff_t> peak_bytes{0};
std::atomic<std::ptrdiff_t> allocated_bytes{0};

void* counted_allocate(std::size_t size) {
  void* p = std::malloc(size ? size : 1);
  if (!p) throw std::bad_alloc();
  // The usable size, so that delete (which is not always told the size) subtracts the same amount.
  const auto n = static_cast<std::ptrdiff_t>(malloc_usable_size(p));
  allocated_bytes.fetch_add(n);
  const std::ptrdiff_t now = live_bytes.fetch_add(n) + n;
  std::ptrdiff_t peak = peak_bytes.load();
  while (now > peak && !peak_bytes.compare_exchange_weak(peak, now)) {}
  return p;
}

void counted_free(void* p) {
  if (!p) return;
  live_bytes.fetch_sub(static_cast<std::ptrdiff_t>(malloc_usable_size(p)));
  std::free(p);
}

}  // namespace

void* operator new(std::size_t size) { return counted_allocate(size); }
void* operator new[](std::size_t size) { return counted_allocate(size); }
void operator delete(void* p) noexcept { counted_free(p); }
void operator delete[](void* p) noexcept { counted_free(p); }
void operator delete(void* p, std::size_t) noexcept { counted_free(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_free(p); }
// The nothrow forms too (std::stable_sort's buffer uses them): every new and delete of the unaligned
// kinds must come from this pair, or a sanitizer sees memory freed by the wrong allocator.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p, const std::nothrow_t&) noexcept { counted_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { counted_free(p); }

namespace hcut::testing {

HeapPeak::HeapPeak() : start_(live_bytes.load()), start_allocated_(allocated_bytes.load()) { peak_bytes.store(start_); }
HeapPeak::~HeapPeak() = default;
std::ptrdiff_t HeapPeak::live() const { return live_bytes.load() - start_; }
std::ptrdiff_t HeapPeak::peak() const { return peak_bytes.load() - start_; }
std::ptrdiff_t HeapPeak::allocated() const { return allocated_bytes.load() - start_allocated_; }

}  // namespace hcut::testing
