// Running a long engine call from Python: off the GIL, with progress, Ctrl-C and cancellation.
//
// The work runs on a worker thread while the calling thread waits without the GIL (other Python
// threads run meanwhile), waking every 50 ms to: pass the latest progress to the Python callback
// (in the calling thread, with the GIL), check for signals (Ctrl-C raises KeyboardInterrupt) and
// the caller's CancelToken. A signal, an exception raised by the callback or a cancelled token
// cancels the work through its Progress (the engine polls it and throws hcut::Cancelled), the
// worker is joined, and the Python exception is raised (hcut.Cancelled for the token). An
// exception of the work itself is rethrown in the calling thread. Nothing is returned from a
// cancelled call.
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
