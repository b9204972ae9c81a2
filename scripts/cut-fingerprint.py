#!/usr/bin/env python3
"""Fingerprint of every cut and map hcut makes on the shared models.

For each model in MODELS_DIR (default ../shared/models), sources 0, V/3, 2V/3, methods gu2002 and
crossing, params square and circle: one line with the SHA-1 of the cut's edge list, the cut length
and the normalized L2 / Linf stretch, from `hcut cut --json`. Run it before and after a change that
must not change results, then `diff` the two outputs (or pass --compare OLD.tsv: exit 1 when a
cut or its length differs, or a stretch by more than 1e-9 relative). Exit 77 (skipped) when the
models folder is absent. tests/cli/cut-fingerprint.tsv is the reference that ctest compares with;
regenerate it (--out) only for a change that is meant to change cuts or maps, and say so.

Usage: scripts/cut-fingerprint.py HCUT [--models DIR] [--out FILE.tsv] [--compare OLD.tsv]
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys


def mesh_vertex_count(hcut, path):
    r = subprocess.run([hcut, "info", path, "--json"], capture_output=True, text=True)
    if r.returncode != 0:
        return None
    info = json.loads(r.stdout)
    return info.get("vertices")


def rows(hcut, models):
    for name in sorted(os.listdir(models)):
        path = os.path.join(models, name)
        if not name.endswith((".off", ".obj", ".ply", ".stl")):
            continue
        nv = mesh_vertex_count(hcut, path)
        if not nv:
            continue
        for source in sorted({0, nv // 3, 2 * nv // 3}):
            for method in ("gu2002", "crossing"):
                for param in ("square", "circle"):
                    cmd = [hcut, "cut", path, "--source", str(source), "--method", method,
                           "--param", param, "--json"]
                    r = subprocess.run(cmd, capture_output=True, text=True)
                    key = f"{name}\t{source}\t{method}\t{param}"
                    if r.returncode != 0:
                        yield key, f"exit {r.returncode}"
                        continue
                    d = json.loads(r.stdout)
                    edges = json.dumps(d["cut_edges"], separators=(",", ":"))
                    sha = hashlib.sha1(edges.encode()).hexdigest()[:16]
                    s = d.get("stretch") or {}
                    yield key, f"{sha}\t{d['cut_length']:.12g}\t{s.get('l2', 0):.12g}\t{s.get('linf', 0):.12g}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hcut")
    ap.add_argument("--models", default=os.path.join(os.path.dirname(__file__), "..", "..", "shared", "models"))
    ap.add_argument("--out")
    ap.add_argument("--compare")
    a = ap.parse_args()
    if not os.path.isdir(a.models):
        print(f"cut-fingerprint: skipped: no models folder at {a.models}", file=sys.stderr)
        return 77
    result = dict(rows(a.hcut, a.models))
    text = "".join(f"{k}\t{v}\n" for k, v in result.items())
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    if a.compare:
        bad = 0
        with open(a.compare) as f:
            for line in f:
                parts = line.rstrip("\n").split("\t")
                key, old = "\t".join(parts[:4]), parts[4:]
                new = result.get(key, "missing").split("\t")
                same = old[:2] == new[:2] if len(old) > 1 and len(new) > 1 else old == new
                if same and len(old) > 2:
                    for o, n in zip(old[2:], new[2:]):
                        if abs(float(o) - float(n)) > 1e-9 * max(1.0, abs(float(o))):
                            same = False
                if not same:
                    bad += 1
                    print(f"DIFF {key}: {old} -> {new}", file=sys.stderr)
        print(f"{len(result)} cases, {bad} differ", file=sys.stderr)
        return 1 if bad else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
