#!/usr/bin/python3
"""Times hcut.cut(V, F, source) in Python against the same call in C++ (bench_pipeline_call):
the module's overhead (argument checks, the GIL-free worker thread, the result's arrays).

usage: PYTHONPATH=build/python /usr/bin/python3 tests/bench_python/bench_python.py [MESH...]
       [--source V] [--reps N]      (default: ../shared/models/eight.off, source 0, 30 reps)
Runs are interleaved (C++ batch, Python batch, ...) and the medians compared, of wall time and of
process CPU time (all threads; steadier than wall time on a shared machine).
"""
import argparse
import json
import statistics
import subprocess
import time
from pathlib import Path

import hcut

ROOT = Path(__file__).resolve().parents[2]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("meshes", nargs="*", default=[str(ROOT.parent / "shared" / "models" / "eight.off")])
    ap.add_argument("--source", type=int, default=0)
    ap.add_argument("--reps", type=int, default=30)
    ap.add_argument("--cpp", default=str(ROOT / "build" / "bench_pipeline_call"))
    a = ap.parse_args()
    print("| mesh | faces | C++ wall (s) | Python wall (s) | ratio | C++ CPU (s) | Python CPU (s) | ratio |")
    print("|---|---|---|---|---|---|---|---|")
    for mesh in a.meshes:
        V, F = hcut.load(mesh)
        hcut.cut(V, F, a.source)  # warm-up
        cpp, py, cpp_cpu, py_cpu = [], [], [], []
        for _ in range(3):
            out = subprocess.run([a.cpp, mesh, str(a.source), str(a.reps)], capture_output=True, text=True, check=True)
            times = json.loads(out.stdout)
            cpp += times["seconds"]
            cpp_cpu += times["cpu_seconds"]
            for _ in range(a.reps):
                start, start_cpu = time.perf_counter(), time.process_time()
                hcut.cut(V, F, a.source)
                py.append(time.perf_counter() - start)
                py_cpu.append(time.process_time() - start_cpu)
        c, p = statistics.median(cpp), statistics.median(py)
        cc, pc = statistics.median(cpp_cpu), statistics.median(py_cpu)
        print(f"| {Path(mesh).name} | {len(F)} | {c:.4f} | {p:.4f} | {p / c:.3f} | {cc:.4f} | {pc:.4f} | {pc / cc:.3f} |")


if __name__ == "__main__":
    main()
