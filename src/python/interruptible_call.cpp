#include "python/interruptible_call.h"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <string>

#include "mesh/errors.h"
#include "python/reusable_threads.h"

namespace hcut::python {
namespace {

// What the worker shares with the waiting thread.
struct CallState {
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::exception_ptr error;
  std::string step;       // latest progress report
  double fraction = 0;
  bool new_progress = false;
  CancelToken cancel;     // set by the waiting thread; the engine polls it
};

}  // namespace

void run_interruptible(const std::function<void(const Progress&)>& work, const py::object& progress,
                       const py::object& cancel) {
  if (!cancel.is_none() && !py::isinstance<CancelToken>(cancel))
    throw py::type_error("cancel must be None or an hcut.CancelToken");
  const CancelToken* user_cancel = cancel.is_none() ? nullptr : cancel.cast<const CancelToken*>();
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw py::type_error("progress must be None or a callable(step, fraction)");

  CallState state;
  Progress engine_progress;
  engine_progress.cancel = &state.cancel;
  engine_progress.callback = [&state](std::string_view step, double fraction) {
    std::lock_guard<std::mutex> lock(state.mutex);
    state.step.assign(step);
    state.fraction = fraction;
    state.new_progress = true;
  };

  std::optional<py::error_already_set> raised;  // the Python exception that stopped the work
  bool cancelled_by_token = false;
  {
    py::gil_scoped_release no_gil;
    run_on_reusable_thread([&state, &work, &engine_progress] {
      try {
        work(engine_progress);
      } catch (...) {
        std::lock_guard<std::mutex> lock(state.mutex);
        state.error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(state.mutex);
      state.done = true;
      state.finished.notify_all();
    });
  }
  for (;;) {
    bool done = false, report = false;
    std::string step;
    double fraction = 0;
    {
      py::gil_scoped_release no_gil;
      std::unique_lock<std::mutex> lock(state.mutex);
      state.finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return state.done; });
      done = state.done;
      if (state.new_progress) {
        report = true;
        step = state.step;
        fraction = state.fraction;
        state.new_progress = false;
      }
    }
    if (!raised && !cancelled_by_token) {
      if (PyErr_CheckSignals() != 0) {
        raised.emplace();  // fetches the pending exception (KeyboardInterrupt)
        state.cancel.cancel();
      } else if (user_cancel && user_cancel->cancelled()) {
        cancelled_by_token = true;
        state.cancel.cancel();
      } else if (report && !progress.is_none()) {
        try {
          progress(step, fraction);
        } catch (py::error_already_set& e) {
          raised.emplace(std::move(e));
          state.cancel.cancel();
        }
      }
    }
    if (done) break;
  }
  if (raised) throw std::move(*raised);
  if (cancelled_by_token) throw Cancelled();
  if (state.error) std::rethrow_exception(state.error);
}

}  // namespace hcut::python
