// resolve_memory_budget, MemoryBudgetShare, MemoryBudgetError: see memory_budget.h.
#include "geodesic/memory_budget.h"

#include <unistd.h>

#include <cstdio>
#include <limits>

namespace hcut {

std::size_t resolve_memory_budget(std::size_t requested) {
  if (requested > 0) return requested;
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page_size = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page_size <= 0) return std::numeric_limits<std::size_t>::max();
  return std::size_t(pages) / 4 * 3 * std::size_t(page_size);
}

std::string megabytes_text(std::size_t bytes) {
  char buf[32];
  const double mb = double(bytes) / double(1 << 20);
  std::snprintf(buf, sizeof buf, mb >= 100 ? "%.0f MB" : "%.3g MB", mb);
  return buf;
}

void MemoryBudgetShare::hold(std::size_t bytes) {
  if (const std::size_t need = engine + bytes; need > budget) throw MemoryBudgetError(need, budget);
  caller = bytes;
}

MemoryBudgetError::MemoryBudgetError(std::size_t needed, std::size_t budget)
    : InputError("the geodesic needs more than " + megabytes_text(needed) + " (budget " + megabytes_text(budget) + ")"),
      needed_bytes(needed), budget_bytes(budget) {}

}  // namespace hcut
