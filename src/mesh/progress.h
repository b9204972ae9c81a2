// Progress reporting and cooperative cancellation, passed to every long-running algorithm.
#pragma once

#include <atomic>
#include <functional>
#include <string_view>

#include "mesh/errors.h"

namespace hcut {

// Shared flag a caller sets to ask a running algorithm to stop; algorithms poll it and throw
// hcut::Cancelled, so a cancelled computation can never be mistaken for a complete one.
class CancelToken {
 public:
  void cancel() { flag_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return flag_.load(std::memory_order_relaxed); }
  void throw_if_cancelled() const {
    if (cancelled()) throw Cancelled();
  }

 private:
  std::atomic<bool> flag_{false};
};

// step: short human name of the current step ("geodesic", "peeling", ...); fraction in [0, 1].
using ProgressCallback = std::function<void(std::string_view step, double fraction)>;

// Convenience: both optional. Algorithms take `const Progress&` and call poll() in their loops.
struct Progress {
  ProgressCallback callback;
  const CancelToken* cancel = nullptr;

  void report(std::string_view step, double fraction) const {
    if (callback) callback(step, fraction);
  }
  void poll() const {
    if (cancel) cancel->throw_if_cancelled();
  }
};

}  // namespace hcut
