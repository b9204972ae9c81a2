#!/usr/bin/env python3
"""How far the approximate geodesic's edge classes and cuts are from the exact ones.

For each model in MODELS_DIR (default ../shared/models; closed or not, genus >= 1) and sources 0,
V/3, 2V/3, runs `hcut cut --method crossing --param square --classes-out` once exact and once with
`--approximate T`, and prints per case the Jaccard index |A & B| / |A | B| of the green, blue and
red edge sets and of the cut edges, the square L2 of both, and the geodesic times; then the
medians and minima. Issue 15 item 4's class agreement.

Usage: scripts/approximate-agreement.py HCUT [--tolerance T] [--rule paper|locus] [--models DIR]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile


def run_cut(hcut, path, source, rule, classes_out, tolerance=None):
    cmd = [hcut, "cut", path, "--source", str(source), "--method", "crossing", "--param", "square",
           "--classes", rule, "--classes-out", classes_out, "--json"]
    if tolerance is not None:
        cmd += ["--approximate", str(tolerance)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(r.stderr.strip().splitlines()[-1] if r.stderr.strip() else f"exit {r.returncode}")
    with open(classes_out) as f:
        classes = {k: {tuple(e) for e in v} for k, v in json.load(f).items()}
    return json.loads(r.stdout), classes


def jaccard(a, b):
    return 1.0 if not a and not b else len(a & b) / len(a | b)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hcut")
    ap.add_argument("--tolerance", type=float, default=1e-4)
    ap.add_argument("--rule", default="paper", choices=["paper", "locus"])
    ap.add_argument("--models", default=os.path.join(os.path.dirname(__file__), "..", "..", "shared", "models"))
    args = ap.parse_args()
    if not os.path.isdir(args.models):
        print(f"skipped: models folder {args.models} not found", file=sys.stderr)
        return 77
    cols = ["green", "blue", "red", "cut"]
    print(f"crossing, square, --classes {args.rule}; exact against --approximate {args.tolerance:g}")
    print("| model | v_s | J green | J blue | J red | J cut | L2 exact | L2 approx | geodesic s exact | approx |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    table = {c: [] for c in cols}
    speedups = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in sorted(os.listdir(args.models)):
            path = os.path.join(args.models, name)
            if not name.endswith((".off", ".obj", ".ply", ".stl")):
                continue
            info = subprocess.run([args.hcut, "info", path, "--json"], capture_output=True, text=True)
            if info.returncode != 0 or json.loads(info.stdout).get("genus", 0) < 1:
                continue
            nv = json.loads(info.stdout)["vertices"]
            for source in (0, nv // 3, 2 * nv // 3):
                try:
                    e, ce = run_cut(args.hcut, path, source, args.rule, os.path.join(tmp, "e.json"))
                    a, ca = run_cut(args.hcut, path, source, args.rule, os.path.join(tmp, "a.json"), args.tolerance)
                except RuntimeError as err:
                    print(f"| {name} | {source} | error: {err} |||||||")
                    continue
                j = {c: jaccard(ce[c], ca[c]) for c in cols[:3]}
                j["cut"] = jaccard({tuple(x) for x in e["cut_edges"]}, {tuple(x) for x in a["cut_edges"]})
                for c in cols:
                    table[c].append(j[c])
                ge, ga = e["time_s"]["geodesic"], a["time_s"]["geodesic"]
                if ga > 0:
                    speedups.append(ge / ga)
                print(f"| {name} | {source} | " + " | ".join(f"{j[c]:.3f}" for c in cols) +
                      f" | {e['stretch']['l2']:.4g} | {a['stretch']['l2']:.4g} | {ge:.4f} | {ga:.4f} |")
    if table["green"]:
        print("| median | | " + " | ".join(f"{statistics.median(table[c]):.3f}" for c in cols) + " | | | | |")
        print("| min | | " + " | ".join(f"{min(table[c]):.3f}" for c in cols) + " | | | | |")
        print(f"\nGeodesic time exact / approximate: median {statistics.median(speedups):.2f} over {len(speedups)} cases")
    return 0


if __name__ == "__main__":
    sys.exit(main())
