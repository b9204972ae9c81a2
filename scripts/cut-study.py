#!/usr/bin/env python3
"""The four-method cut study of the README: cut length before / after loop shortening and square L2
for gu2002, crossing, tree-cotree and greedy-basis on the closed shared models of genus >= 1,
3 sources each (0, V/3, 2V/3), from `hcut bench --methods ... --csv`.

usage: scripts/cut-study.py [--hcut build/hcut] [--models ../shared/models] [--distances graph|exact]
"""
import argparse
import csv
import io
import statistics
import subprocess
import sys

MODELS = ["knot", "rotor", "eight", "helmet", "anchor", "double-torus-example", "mpi", "3torus"]
METHODS = ["gu2002", "crossing", "tree-cotree", "greedy-basis"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--hcut", default="build/hcut")
    ap.add_argument("--models", default="../shared/models")
    ap.add_argument("--distances", choices=["graph", "exact"])
    a = ap.parse_args()
    cmd = [a.hcut, "bench"] + [f"{a.models}/{m}.off" for m in MODELS] + ["--methods", ",".join(METHODS), "--csv"]
    if a.distances:
        cmd += ["--distances", a.distances]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    if any(r["error"] for r in rows):
        sys.exit("hcut bench reported errors:\n" + out)
    cases = {}
    for r in rows:
        cases.setdefault((r["case"], r["model"], r["source"], r["genus"]), {})[r["method"]] = r
    head = "| model | g | v_s | " + " | ".join(f"{m} length | {m} L2" for m in METHODS) + " |"
    print(head)
    print("|" + "---|" * (3 + 2 * len(METHODS)))
    for (case, model, source, genus), by in cases.items():
        cells = []
        for m in METHODS:
            r = by[m]
            cells.append(f"{float(r['cut_length_before']):.2f} → {float(r['cut_length']):.2f}")
            cells.append(f"{float(r['l2_square']):.2f}")
        print(f"| {model.removesuffix('.off')} | {genus} | {source} | " + " | ".join(cells) + " |")
    cells = []
    for m in METHODS:
        mine = [by[m] for by in cases.values()]
        before = statistics.median(float(r["cut_length_before"]) for r in mine)
        after = statistics.median(float(r["cut_length"]) for r in mine)
        l2 = statistics.median(float(r["l2_square"]) for r in mine)
        cells.append(f"**{before:.2f} → {after:.2f}**")
        cells.append(f"**{l2:.2f}**")
    print(f"| **median** ({len(cases)} cases) | | | " + " | ".join(cells) + " |")
    # Per-case winners of the square L2 and of the final length.
    for key, label in (("l2_square", "lowest square L2"), ("cut_length", "shortest final cut")):
        wins = {m: 0 for m in METHODS}
        for by in cases.values():
            wins[min(METHODS, key=lambda m: float(by[m][key]))] += 1
        print(f"\n{label}: " + ", ".join(f"{m} {n}" for m, n in wins.items()), end="")
    print()


if __name__ == "__main__":
    main()
