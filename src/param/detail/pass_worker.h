// A second thread for the passes of one parameterization, kept for its whole life and woken for
// each pass (no thread is created per pass). A pass is split in two parts that touch disjoint data:
// part 0 runs on the calling thread, part 1 on the worker, and run() returns when both are done.
// When the worker does not take the pass within a few microseconds (asleep, or no free core to
// run on), the calling thread runs the whole pass itself, unsplit, instead of waiting. The parts
// and the whole pass compute every value the same way, so the result is the same bits whichever
// thread runs what.
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <thread>

namespace hcut::detail {

class PassWorker {
 public:
  // Starts the thread (std::system_error when none can be had). always_split: every pass waits
  // for the worker to run part 1, never runs whole on the calling thread (for tests). With
  // alternate_whole as well, every other pass (the first, the third, ...) runs whole instead: for
  // tests of code whose consecutive passes must not depend on being split alike.
  explicit PassWorker(bool always_split = false, bool alternate_whole = false);
  ~PassWorker();
  PassWorker(const PassWorker&) = delete;
  PassWorker& operator=(const PassWorker&) = delete;

  // part(0) here and part(1) on the worker, or whole() here when the worker does not take the
  // pass in time; none may throw. One run() at a time.
  template <class Part, class Whole>
  void run(const Part& part, const Whole& whole) {
    if (alternate_whole_) {
      last_ran_whole_ = !last_ran_whole_;
      if (last_ran_whole_) {
        whole();
        return;
      }
    }
    call_ = [](const void* p, int which) { (*static_cast<const Part*>(p))(which); };
    task_ = &part;
    const std::uint64_t pass = post();
    if (!always_split_ && !taken_soon(pass) && claim(pass)) {
      whole();
      return;
    }
    part(0);
    wait_done(pass);
  }

 private:
  std::uint64_t post();                       // the new pass's number
  bool taken_soon(std::uint64_t pass) const;  // whether the worker takes `pass` within a short spin
  bool claim(std::uint64_t pass);             // true for the one thread that takes part 1 of `pass`
  void wait_done(std::uint64_t pass);         // until the worker has run part 1 of `pass`
  void loop();

  void (*call_)(const void*, int) = nullptr;
  const void* task_ = nullptr;
  // Passes posted, the last pass whose part 1 was taken, the last one the worker finished.
  std::atomic<std::uint64_t> posted_{0}, claimed_{0}, finished_{0};
  std::atomic<bool> stop_{false};
  bool always_split_;
  bool alternate_whole_;
  bool last_ran_whole_ = false;  // with alternate_whole: whether the last pass ran whole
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

// part(0) and part(1): on two threads when `threads` splits `rows` (part 1 on the worker), else one
// after the other on the calling thread. The parts must touch disjoint data and not throw.
template <class Part>
void for_two_parts(long rows, const Part& part, const PassThreads& threads) {
  if (!threads.split(rows)) {
    part(0);
    part(1);
    return;
  }
  threads.worker->run(part, [&] {
    part(0);
    part(1);
  });
}

// range_pass(begin, end) over [0, n): at once, or, when `threads` splits n, [0, n / 2) on the
// calling thread and [n / 2, n) on the worker. The parts must touch disjoint data and not throw.
template <class RangePass>
void for_halves(long n, const RangePass& range_pass, const PassThreads& threads) {
  if (!threads.split(n)) {
    range_pass(0L, n);
    return;
  }
  threads.worker->run([&](int part) { part == 0 ? range_pass(0L, n / 2) : range_pass(n / 2, n); },
                      [&] { range_pass(0L, n); });
}

}  // namespace hcut::detail
