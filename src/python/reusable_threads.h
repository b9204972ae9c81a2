// Worker threads kept for the next call: a thread that finished a call waits for another instead of
// exiting. A fresh thread per call would get its own malloc arena, trimmed when the thread exits,
// so every call would fault its memory in again; a kept thread reuses its arena. Calls from several
// Python threads at once each get a thread of their own (one is started when none is idle).
#pragma once

#include <functional>

namespace hcut::python {

// Runs `job` on an idle kept thread, or on a new one. Returns at once; `job` must not throw.
void run_on_reusable_thread(std::function<void()> job);

}  // namespace hcut::python
