// Running a long engine call from Python: off the GIL, with progress, Ctrl-C and cancellation.
//
// Without a CancelToken, and while Python's SIGINT handler is its default, the work runs on the
// calling thread without the GIL (other Python threads run meanwhile): Ctrl-C cancels it through a
// SIGINT handler of its own during the call, and KeyboardInterrupt is raised once it has stopped;
// the progress callback is called from the engine, taking the GIL, at most every 50 ms.
// Otherwise it runs on a kept worker thread while the calling thread waits without the GIL, waking
// every 50 ms to pass the latest progress to the callback, run Python's signal handlers and check
// the CancelToken.
// A signal whose handler raises, an exception raised by the callback or a cancelled token cancels
// the work through its Progress (the engine polls it and throws hcut::Cancelled), and the Python
// exception is raised (hcut.Cancelled for the token). An exception of the work itself is rethrown
// in the calling thread. Nothing is returned from a cancelled call.
#pragma once

#include <pybind11/pybind11.h>

#include <functional>

#include "mesh/progress.h"

namespace hcut::python {

namespace py = pybind11;

// `progress` is None or callable(step: str, fraction: float); `cancel` is None or a CancelToken.
// Must be called with the GIL held.
void run_interruptible(const std::function<void(const Progress&)>& work, const py::object& progress,
                       const py::object& cancel);

}  // namespace hcut::python
