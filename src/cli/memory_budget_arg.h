// --memory-budget MB of hcut geodesic and hcut cut (ExactGeodesicOptions::memory_budget), and the
// message when a mesh does not fit in it.
#pragma once

#include <cstddef>
#include <string>

#include "cli/cli_args.h"
#include "geodesic/memory_budget.h"

namespace hcut::cli {

inline constexpr const char* kMemoryBudgetHelp =
    "  --memory-budget MB  stop with an error (exit 1) instead of taking more than MB megabytes\n"
    "                 (2^20 bytes) for the geodesic's windows and field (MB > 0; default: three\n"
    "                 quarters of the machine's physical memory)\n";

// The budget in bytes (0: automatic, when the flag is absent). Throws UsageError on a value that
// is not a number > 0.
std::size_t memory_budget_arg(const Args& args);

// The error to report for mesh `path`: "<path>: the geodesic needs more than N MB (budget M MB);
// <advice>".
InputError memory_budget_message(const std::string& path, const MemoryBudgetError& e, const std::string& advice);

}  // namespace hcut::cli
