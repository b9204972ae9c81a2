#!/usr/bin/python3
"""Times hcut.cut(V, F, source) against the same call in C++, in the same process: the module's
overhead (argument checks, the GIL-free worker thread, the result's arrays).

usage: PYTHONPATH=build/python /usr/bin/python3 tests/bench_python/bench_python.py [MESH...]
       [--source V] [--reps N] [--lib build/libbench_pipeline_call.so]
       (default: ../shared/models/eight.off, source 0, 60 pairs)
The C++ call is libbench_pipeline_call.so's hcut_bench_cut (mesh_from_triangles as run_pipeline's
own mesh, crossing, square), called through ctypes on the same arrays. Each pair runs both calls,
in alternating order, and gives one ratio Python / C++ of wall time and of process CPU time (all
threads; steadier than wall time on a shared machine). Prints per mesh the medians of each side
and the median ratio with its quartiles and extremes.
"""
import argparse
import ctypes
import statistics
import time
from pathlib import Path

import numpy as np

import hcut

ROOT = Path(__file__).resolve().parents[2]


def load_cpp(path):
    lib = ctypes.CDLL(str(path))
    f = lib.hcut_bench_cut
    f.restype = ctypes.c_int
    f.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_void_p, ctypes.c_int, ctypes.c_int]
    return f


def timed(call):
    start, start_cpu = time.perf_counter(), time.process_time()
    call()
    return time.perf_counter() - start, time.process_time() - start_cpu


def spread(ratios):
    q = statistics.quantiles(ratios, n=4)
    return f"{statistics.median(ratios):.3f} [{q[0]:.3f}, {q[2]:.3f}] ({min(ratios):.3f}-{max(ratios):.3f})"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("meshes", nargs="*", default=[str(ROOT.parent / "shared" / "models" / "eight.off")])
    ap.add_argument("--source", type=int, default=0)
    ap.add_argument("--reps", type=int, default=60)
    ap.add_argument("--lib", default=str(ROOT / "build" / "libbench_pipeline_call.so"))
    a = ap.parse_args()
    cpp_cut = load_cpp(a.lib)
    print(f"{a.reps} pairs per mesh; ratio = Python / C++ per pair: median [quartiles] (extremes)")
    print()
    print("| mesh | faces | C++ wall (s) | Python wall (s) | wall ratio | C++ CPU (s) | Python CPU (s) | CPU ratio |")
    print("|---|---|---|---|---|---|---|---|")
    for mesh in a.meshes:
        V, F = hcut.load(mesh)
        V, F = np.ascontiguousarray(V, np.float64), np.ascontiguousarray(F, np.int32)

        def cpp():
            if cpp_cut(V.ctypes.data, len(V), F.ctypes.data, len(F), a.source) != 0:
                raise RuntimeError("hcut_bench_cut failed")

        def py():
            hcut.cut(V, F, a.source)

        cpp(), py()  # warm-up
        cpp_wall, py_wall, cpp_cpu, py_cpu = [], [], [], []
        for i in range(a.reps):
            for call in ((cpp, py) if i % 2 == 0 else (py, cpp)):
                wall, cpu = timed(call)
                (cpp_wall if call is cpp else py_wall).append(wall)
                (cpp_cpu if call is cpp else py_cpu).append(cpu)
        wall_ratios = [p / c for p, c in zip(py_wall, cpp_wall)]
        cpu_ratios = [p / c for p, c in zip(py_cpu, cpp_cpu)]
        med = statistics.median
        print(f"| {Path(mesh).name} | {len(F)} | {med(cpp_wall):.4f} | {med(py_wall):.4f} | {spread(wall_ratios)} "
              f"| {med(cpp_cpu):.4f} | {med(py_cpu):.4f} | {spread(cpu_ratios)} |")


if __name__ == "__main__":
    main()
