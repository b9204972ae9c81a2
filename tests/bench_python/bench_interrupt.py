#!/usr/bin/python3
"""How fast Ctrl-C stops hcut.cut: sends SIGINT at several moments of the call and prints, per
moment, the step that was running and the time from the signal to KeyboardInterrupt.

usage: PYTHONPATH=build/python /usr/bin/python3 tests/bench_python/bench_interrupt.py MESH [--source V]
       (e.g. a ~110K-face mesh: build/hcut generate genus --genus 2 --resolution 60 --out g60.off)
"""
import argparse
import os
import signal
import threading
import time

import hcut


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mesh")
    ap.add_argument("--source", type=int, default=0)
    ap.add_argument("--points", type=int, default=8, help="signal moments, spread over one full call")
    a = ap.parse_args()
    V, F = hcut.load(a.mesh)
    steps = []
    start = time.monotonic()
    hcut.cut(V, F, a.source, progress=lambda step, f: steps.append((time.monotonic() - start, step)))
    full = time.monotonic() - start
    print(f"{a.mesh}: {len(F)} faces, full call {full:.2f} s")
    print("| signal at (s) | running step | stopped after (s) |")
    print("|---|---|---|")
    worst = 0.0
    for i in range(a.points):
        delay = full * (i + 0.5) / a.points
        sent = []
        threading.Timer(delay, lambda: (sent.append(time.monotonic()), os.kill(os.getpid(), signal.SIGINT))).start()
        try:
            hcut.cut(V, F, a.source)
            print(f"| {delay:.2f} | (finished first) | - |")
            continue
        except KeyboardInterrupt:
            latency = time.monotonic() - sent[0]
        step = [s for t, s in steps if t <= delay]
        worst = max(worst, latency)
        print(f"| {delay:.2f} | {step[-1] if step else '?'} | {latency:.3f} |")
    print(f"worst: {worst:.3f} s")


if __name__ == "__main__":
    main()
