#include "viewer/worker.h"

namespace hcut::view {

void JobProgress::set(std::string_view step, double fraction) {
  fraction_.store(fraction, std::memory_order_relaxed);
  std::lock_guard lock(mutex_);
  if (step != step_) step_.assign(step);
}

void JobProgress::clear() {
  fraction_.store(0.0, std::memory_order_relaxed);
  std::lock_guard lock(mutex_);
  step_.clear();
}

std::string JobProgress::step() const {
  std::lock_guard lock(mutex_);
  return step_;
}

}  // namespace hcut::view
