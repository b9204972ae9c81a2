#include "param/detail/pass_worker.h"

namespace hcut::detail {
namespace {

// Spins this many times before sleeping: long enough to stay awake through the serial work between
// one solve's passes (a futex wake takes longer than the caller waits, so a sleeping worker would
// never take a pass), short enough that an idle worker sleeps within milliseconds.
constexpr int kSpins = 200000;
// How long the calling thread waits for a spinning worker to take a pass before running it alone.
constexpr int kClaimSpins = 4000;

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

PassWorker::PassWorker(bool always_split, bool alternate_whole)
    : always_split_(always_split), alternate_whole_(alternate_whole), thread_([this] { loop(); }) {}

PassWorker::~PassWorker() {
  stop_.store(true, std::memory_order_relaxed);
  post();
  thread_.join();
}

std::uint64_t PassWorker::post() {
  const std::uint64_t pass = posted_.fetch_add(1, std::memory_order_release) + 1;
  posted_.notify_one();
  return pass;
}

bool PassWorker::taken_soon(std::uint64_t pass) const {
  for (int i = 0; i < kClaimSpins; ++i) {
    if (claimed_.load(std::memory_order_acquire) == pass) return true;
    pause();
  }
  return false;
}

// Every pass is taken by one thread before the next is posted, so claimed_ is pass - 1 until then.
bool PassWorker::claim(std::uint64_t pass) {
  std::uint64_t previous = pass - 1;
  return claimed_.compare_exchange_strong(previous, pass, std::memory_order_acq_rel);
}

void PassWorker::wait_done(std::uint64_t pass) {
  std::uint64_t seen = finished_.load(std::memory_order_acquire);
  while (seen != pass) {
    wait_change(finished_, seen);
    seen = finished_.load(std::memory_order_acquire);
  }
}

void PassWorker::loop() {
  std::uint64_t seen = 0;
  while (true) {
    wait_change(posted_, seen);
    seen = posted_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_relaxed)) return;
    if (!claim(seen)) continue;  // the calling thread ran it
    call_(task_, 1);
    finished_.store(seen, std::memory_order_release);
    finished_.notify_one();
  }
}

}  // namespace hcut::detail
