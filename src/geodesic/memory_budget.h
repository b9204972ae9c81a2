// The exact geodesic's memory budget (ExactGeodesicOptions::memory_budget): what "automatic" means,
// and the error thrown when a computation would need more.
#pragma once

#include <cstddef>
#include <string>

#include "mesh/errors.h"

namespace hcut {

// The budget in bytes: `requested` when > 0, else the automatic budget, three quarters of the
// machine's physical memory (sysconf(_SC_PHYS_PAGES) * page size; no limit when that is unknown).
std::size_t resolve_memory_budget(std::size_t requested);

// The geodesic would need more than needed_bytes, past budget_bytes. Bad input for the CLI (exit 1:
// this mesh at this setting does not fit), never a crash: thrown before the memory is taken.
struct MemoryBudgetError : InputError {
  MemoryBudgetError(std::size_t needed, std::size_t budget);
  std::size_t needed_bytes, budget_bytes;
};

// The bytes one computation holds against its budget when a caller keeps memory of its own while
// the exact geodesic propagates (ExactGeodesicOptions::budget_share; the windows
// compute_geodesic_with_spaced_isolines keeps): the engine writes what its window pool and arrays
// commit (`engine`, at each new pool block), the caller what it holds (`caller`), and each side
// checks the sum before taking more, so that together they stay within the one budget.
struct MemoryBudgetShare {
  std::size_t budget = 0;  // resolved (resolve_memory_budget)
  std::size_t engine = 0, caller = 0;
  // Throws MemoryBudgetError (nothing changed) when the caller's `bytes` would pass the budget
  // with the engine's; else caller = bytes.
  void hold(std::size_t bytes);
};

// "12.5 MB": bytes in MB (2^20 bytes), three significant digits.
std::string megabytes_text(std::size_t bytes);

}  // namespace hcut
