#include "param/detail/pass_worker.h"

namespace hcut::detail {
namespace {

// Spins this many times before sleeping: a pass's two parts end close together, and the worker's
// next pass follows within microseconds; a futex sleep and wake would cost more than the wait.
constexpr int kSpins = 1000;

inline void pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Waits until `value` differs from `old`, spinning first.
void wait_change(const std::atomic<std::uint64_t>& value, std::uint64_t old) {
  for (int i = 0; i < kSpins; ++i) {
    if (value.load(std::memory_order_acquire) != old) return;
    pause();
  }
  while (value.load(std::memory_order_acquire) == old) value.wait(old, std::memory_order_acquire);
}

}  // namespace

PassWorker::PassWorker() : thread_([this] { loop(); }) {}

PassWorker::~PassWorker() {
  stop_.store(true, std::memory_order_relaxed);
  post();
  thread_.join();
}

void PassWorker::post() {
  posted_.fetch_add(1, std::memory_order_release);
  posted_.notify_one();
}

void PassWorker::wait_done() {
  const std::uint64_t target = posted_.load(std::memory_order_relaxed);
  std::uint64_t seen = finished_.load(std::memory_order_acquire);
  while (seen != target) {
    wait_change(finished_, seen);
    seen = finished_.load(std::memory_order_acquire);
  }
}

void PassWorker::loop() {
  std::uint64_t done = 0;
  while (true) {
    wait_change(posted_, done);
    done = posted_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_relaxed)) return;
    call_(task_, 1);
    finished_.store(done, std::memory_order_release);
    finished_.notify_one();
  }
}

}  // namespace hcut::detail
