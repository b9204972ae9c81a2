// memory_budget_arg, memory_budget_message: see memory_budget_arg.h.
#include "cli/memory_budget_arg.h"

#include <cmath>

namespace hcut::cli {

std::size_t memory_budget_arg(const Args& args) {
  if (!args.has("--memory-budget")) return 0;
  const double mb = args.get_double("--memory-budget", 0);
  if (!(mb > 0) || !std::isfinite(mb) || mb > 1e12)
    throw UsageError("--memory-budget needs a size in MB > 0 (got '" + args.get("--memory-budget") + "')");
  return std::max<std::size_t>(1, static_cast<std::size_t>(mb * double(1 << 20)));
}

InputError memory_budget_message(const std::string& path, const MemoryBudgetError& e, const std::string& advice) {
  return InputError(path + ": " + e.what() + "; " + advice);
}

}  // namespace hcut::cli
