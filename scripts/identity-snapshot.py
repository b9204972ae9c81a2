#!/usr/bin/env python3
"""Bit-for-bit snapshot of hcut's geodesic distances and edge classes on the shared models.

For each model in MODELS_DIR (default ../shared/models) and sources 0, V/3, 2V/3: the SHA-1 of
`hcut geodesic --out` (17 significant digits per vertex) and of the `--classes-out` JSON for the
paper and locus rules. Together with scripts/cut-fingerprint.py (cuts and stretch) it shows that
a refactoring changed nothing: run it before and after, then `diff` the two files.

Usage: scripts/identity-snapshot.py HCUT [--models DIR] > snapshot.tsv
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile


def sha_of(path):
    with open(path, "rb") as f:
        return hashlib.sha1(f.read()).hexdigest()[:16]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hcut")
    ap.add_argument("--models", default=os.path.join(os.path.dirname(__file__), "..", "..", "shared", "models"))
    args = ap.parse_args()
    if not os.path.isdir(args.models):
        print(f"skipped: models folder {args.models} not found", file=sys.stderr)
        return 77
    with tempfile.TemporaryDirectory() as tmp:
        for name in sorted(os.listdir(args.models)):
            path = os.path.join(args.models, name)
            if not name.endswith((".off", ".obj", ".ply", ".stl")):
                continue
            r = subprocess.run([args.hcut, "info", path, "--json"], capture_output=True, text=True)
            if r.returncode != 0:
                continue
            nv = json.loads(r.stdout).get("vertices")
            for source in sorted({0, nv // 3, 2 * nv // 3}):
                fields = []
                dist = os.path.join(tmp, "d.txt")
                r = subprocess.run([args.hcut, "geodesic", path, "--source", str(source), "--out", dist],
                                   capture_output=True, text=True)
                fields.append(sha_of(dist) if r.returncode == 0 else f"exit {r.returncode}")
                for rule in ("paper", "locus"):
                    classes = os.path.join(tmp, "c.json")
                    r = subprocess.run([args.hcut, "cut", path, "--source", str(source), "--method", "crossing",
                                        "--param", "none", "--classes", rule, "--classes-out", classes],
                                       capture_output=True, text=True)
                    fields.append(sha_of(classes) if r.returncode == 0 else f"exit {r.returncode}")
                print(f"{name}\t{source}\t" + "\t".join(fields), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
