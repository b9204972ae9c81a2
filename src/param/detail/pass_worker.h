// A second thread for the passes of one parameterization, kept for its whole life and woken for
// each pass (no thread is created per pass). A pass is split in two parts that touch disjoint data:
// part 0 runs on the calling thread, part 1 on the worker, and run() returns when both are done.
// Each part is computed exactly as it would be alone, so a split pass gives the same bits as the
// whole pass on one thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <thread>

namespace hcut::detail {

class PassWorker {
 public:
  // Starts the thread (std::system_error when none can be had).
  PassWorker();
  ~PassWorker();
  PassWorker(const PassWorker&) = delete;
  PassWorker& operator=(const PassWorker&) = delete;

  // part(0) here and part(1) on the worker; `part` must not throw. One run() at a time.
  template <class Part>
  void run(const Part& part) {
    call_ = [](const void* p, int which) { (*static_cast<const Part*>(p))(which); };
    task_ = &part;
    post();
    part(0);
    wait_done();
  }

 private:
  void post();
  void wait_done();
  void loop();

  void (*call_)(const void*, int) = nullptr;
  const void* task_ = nullptr;
  std::atomic<std::uint64_t> posted_{0}, finished_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Which passes use the worker: those over at least min_rows rows, when there is a worker.
struct PassThreads {
  PassWorker* worker = nullptr;
  long min_rows = std::numeric_limits<long>::max();
  bool split(long rows) const { return worker && rows >= min_rows; }
  // The same decision for a pass over another number of rows as for one over `rows` rows.
  PassThreads as_for(long rows) const { return split(rows) ? PassThreads{worker, 0} : PassThreads{}; }
};

// range_pass(begin, end) over [0, n): at once, or, when `threads` splits n, [0, n / 2) on the
// calling thread and [n / 2, n) on the worker. The parts must touch disjoint data and not throw.
template <class RangePass>
void for_halves(long n, const RangePass& range_pass, const PassThreads& threads) {
  if (!threads.split(n)) {
    range_pass(0L, n);
    return;
  }
  threads.worker->run([&](int part) { part == 0 ? range_pass(0L, n / 2) : range_pass(n / 2, n); });
}

}  // namespace hcut::detail
