#include "python/interruptible_call.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "mesh/errors.h"
#include "python/reusable_threads.h"

#include <pythread.h>

namespace hcut::python {
namespace {

// What the worker shares with the waiting thread.
struct CallState {
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::exception_ptr error;
  std::string step;  // latest progress report
  double fraction = 0;
  bool new_progress = false;
  CancelToken cancel;  // set by the waiting thread; the engine polls it
};

// The work on a kept worker thread; this thread waits without the GIL and wakes every 50 ms for
// signals, the caller's token and progress.
void run_on_worker(const std::function<void(const Progress&)>& work, const py::object& progress,
                   const CancelToken* user_cancel) {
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

// The SIGINT handler of a call running on the main thread: cancels the call's token (an atomic
// store, safe in a signal handler) and remembers that Ctrl-C came.
std::atomic<CancelToken*> interrupt_target{nullptr};
std::atomic<bool> interrupted{false};

extern "C" void cancel_on_sigint(int) {
  interrupted.store(true);
  if (CancelToken* token = interrupt_target.load()) token->cancel();
}

bool on_main_thread() {
  static const unsigned long main_ident =
      py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
  return PyThread_get_thread_ident() == main_ident;
}

// Whether Python's SIGINT handler is its default (KeyboardInterrupt), ignored or the system's:
// then stopping the work on Ctrl-C is all a handler would do.
bool sigint_is_pythons_default() {
  const py::module_ signal = py::module_::import("signal");
  const py::object handler = signal.attr("getsignal")(SIGINT);
  return handler.is_none() || handler.is(signal.attr("default_int_handler")) || handler.equal(signal.attr("SIG_IGN")) ||
         handler.equal(signal.attr("SIG_DFL"));
}

// While installed, Ctrl-C cancels `token` instead of reaching Python's handler, which restore()
// (or the destructor) puts back. Only on the main thread (where Python handles SIGINT) and only
// over Python's own handler (not SIG_IGN / SIG_DFL).
class SigintCancels {
 public:
  explicit SigintCancels(CancelToken& token) {
    if (!on_main_thread() || sigaction(SIGINT, nullptr, &previous_) != 0) return;
    if (previous_.sa_handler == SIG_IGN || previous_.sa_handler == SIG_DFL) return;
    previous_target_ = interrupt_target.exchange(&token);
    previous_interrupted_ = interrupted.exchange(false);
    struct sigaction ours {};
    ours.sa_handler = cancel_on_sigint;
    sigemptyset(&ours.sa_mask);
    ours.sa_flags = SA_ONSTACK;
    installed_ = sigaction(SIGINT, &ours, nullptr) == 0;
    if (!installed_) interrupt_target.store(previous_target_), interrupted.store(previous_interrupted_);
  }
  ~SigintCancels() { restore(); }
  // Puts Python's handler back; returns whether Ctrl-C came meanwhile.
  bool restore() {
    if (installed_) {
      sigaction(SIGINT, &previous_, nullptr);
      installed_ = false;
      interrupt_target.store(previous_target_);
      ctrl_c_ = interrupted.exchange(previous_interrupted_);
    }
    return ctrl_c_;
  }
  SigintCancels(const SigintCancels&) = delete;
  SigintCancels& operator=(const SigintCancels&) = delete;

 private:
  struct sigaction previous_ {};
  CancelToken* previous_target_ = nullptr;
  bool previous_interrupted_ = false;
  bool installed_ = false;
  bool ctrl_c_ = false;
};

// The work on this thread, without the GIL: no hand-off to another thread and back, which on a
// loaded machine waits for the scheduler twice. Ctrl-C cancels it through SigintCancels; progress
// reaches the Python callback from this thread, taking the GIL, at most every 50 ms (and the last
// report at the end).
void run_here(const std::function<void(const Progress&)>& work, const py::object& progress) {
  using Clock = std::chrono::steady_clock;
  CancelToken cancel;
  SigintCancels sigint(cancel);
  std::optional<py::error_already_set> raised;  // an exception of the progress callback
  std::string pending_step;
  double pending_fraction = 0;
  bool pending = false;
  Clock::time_point last_report = Clock::now();
  auto deliver = [&] {  // with the GIL
    pending = false;
    last_report = Clock::now();
    try {
      progress(pending_step, pending_fraction);
    } catch (py::error_already_set& e) {
      raised.emplace(std::move(e));
      cancel.cancel();
    }
  };
  Progress engine_progress;
  engine_progress.cancel = &cancel;
  if (!progress.is_none())
    engine_progress.callback = [&](std::string_view step, double fraction) {
      if (raised) return;
      pending_step.assign(step);
      pending_fraction = fraction;
      pending = true;
      if (Clock::now() - last_report < std::chrono::milliseconds(50)) return;
      py::gil_scoped_acquire gil;
      deliver();
    };

  std::exception_ptr error;
  {
    py::gil_scoped_release no_gil;
    try {
      work(engine_progress);
    } catch (...) {
      error = std::current_exception();
    }
  }
  if (sigint.restore()) {
    // Python's handler sees the Ctrl-C now (KeyboardInterrupt by default).
    PyErr_SetInterruptEx(SIGINT);
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
  if (pending && !raised) deliver();  // the last report ("done" after a complete call)
  if (raised) throw std::move(*raised);
  if (error) std::rethrow_exception(error);
}

}  // namespace

void run_interruptible(const std::function<void(const Progress&)>& work, const py::object& progress,
                       const py::object& cancel) {
  if (!cancel.is_none() && !py::isinstance<CancelToken>(cancel))
    throw py::type_error("cancel must be None or an hcut.CancelToken");
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw py::type_error("progress must be None or a callable(step, fraction)");
  // A CancelToken may be set from another thread at any time, and a SIGINT handler of the
  // program's own must run while the call goes on: the waiting thread of the worker path does
  // both. Otherwise the work runs here.
  if (!cancel.is_none() || !sigint_is_pythons_default())
    run_on_worker(work, progress, cancel.is_none() ? nullptr : cancel.cast<const CancelToken*>());
  else
    run_here(work, progress);
}

}  // namespace hcut::python
