# Long calls: progress callback, cancellation, Ctrl-C, and the GIL released meanwhile.
import os
import signal
import threading
import time

import pytest

import hcut


@pytest.fixture(scope="module")
def big(generated_mesh):
    """A genus-2 mesh of ~72K faces: its cut runs for over a second, long enough to interrupt."""
    return hcut.load(generated_mesh(48))


def test_progress_reports_steps(double_torus):
    V, F = hcut.load(double_torus)
    seen = []
    hcut.cut(V, F, 0, progress=lambda step, fraction: seen.append((step, fraction)))
    steps = [s for s, _ in seen]
    assert steps[-1] == "done" and seen[-1][1] == 1.0
    assert all(0.0 <= f <= 1.0 for _, f in seen)
    assert len(seen) >= 2


def test_an_exception_in_the_callback_stops_the_call(big):
    V, F = big

    class Stop(Exception):
        pass

    def progress(step, fraction):
        raise Stop(step)

    start = time.monotonic()
    with pytest.raises(Stop):
        hcut.cut(V, F, 0, progress=progress)
    assert time.monotonic() - start < 5


def test_cancel_token_from_another_thread(big):
    V, F = big
    token = hcut.CancelToken()
    started = threading.Event()
    cancelled_at = []

    def cancel_once_started():  # cancels while the call runs, however fast the machine
        started.wait()
        time.sleep(0.05)
        cancelled_at.append(time.monotonic())
        token.cancel()

    threading.Thread(target=cancel_once_started).start()
    with pytest.raises(hcut.Cancelled):
        hcut.cut(V, F, 0, cancel=token, progress=lambda step, fraction: started.set())
    assert token.cancelled and cancelled_at
    assert time.monotonic() - cancelled_at[0] < 1.0


def test_keyboard_interrupt_within_a_second(big):
    V, F = big
    full = time.monotonic()
    hcut.cut(V, F, 0)
    full = time.monotonic() - full
    sent = []

    def interrupt():
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    for delay in (0.1, 0.5 * full):  # during the geodesic, and later in the pipeline
        sent.clear()
        threading.Timer(delay, interrupt).start()
        with pytest.raises(KeyboardInterrupt):
            hcut.cut(V, F, 0)
        assert sent and time.monotonic() - sent[0] < 1.0, f"stopped {time.monotonic() - sent[0]:.2f} s after Ctrl-C"


def test_other_threads_run_meanwhile(big):
    V, F = big
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.01)

    thread = threading.Thread(target=count)
    start = time.monotonic()
    thread.start()
    hcut.cut(V, F, 0)  # geodesic, cut and parameterization: long enough to count ticks during it
    end = time.monotonic()
    stop.set()
    thread.join()
    during = [t for t in ticks if start + 0.05 < t < end - 0.05]
    # Holding the GIL would leave the counter no tick at all; a tenth of the possible ticks is plenty.
    assert end - start > 0.2 and len(during) >= 0.1 * (end - start - 0.1) / 0.01


def test_a_sigint_handler_of_the_program_runs_during_the_call(big):
    V, F = big
    calls = []
    previous = signal.signal(signal.SIGINT, lambda signum, frame: calls.append(time.monotonic()))
    try:
        sent = []
        threading.Timer(0.1, lambda: (sent.append(time.monotonic()), os.kill(os.getpid(), signal.SIGINT))).start()
        r = hcut.cut(V, F, 0)  # the handler raises nothing: the call goes on to its result
        end = time.monotonic()
    finally:
        signal.signal(signal.SIGINT, previous)
    assert r.disk_euler == 1
    assert sent and calls and calls[0] - sent[0] < 1.0 and calls[0] < end, "the handler did not run during the call"
