// Runs f(0) and f(1), the work of a parameterization's u and v columns, on two threads when the
// system is large enough for a thread's start to be negligible (and on the caller's thread
// otherwise). The two calls must touch disjoint data. An exception from either is rethrown on the
// caller's thread once both have ended.
#pragma once

#include <exception>
#include <thread>

namespace hcut::detail {

// Rows from which the two columns' passes over a matrix run on two threads.
constexpr long kParallelColumnRows = 100000;

template <class F>
void for_both_columns(long rows, const F& f) {
  static const bool two_cores = std::thread::hardware_concurrency() >= 2;
  if (rows < kParallelColumnRows || !two_cores) {
    f(0);
    f(1);
    return;
  }
  std::exception_ptr second_error;
  std::thread second([&f, &second_error] {
    try {
      f(1);
    } catch (...) {
      second_error = std::current_exception();
    }
  });
  try {
    f(0);
  } catch (...) {
    second.join();
    throw;
  }
  second.join();
  if (second_error) std::rethrow_exception(second_error);
}

}  // namespace hcut::detail
