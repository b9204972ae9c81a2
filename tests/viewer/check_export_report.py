#!/usr/bin/env python3
"""The viewer's export report against the CLI: `hcut-view MESH --source V --export-report OUT.png`
writes a PNG of four views (each method's surface and UV map, numbers beneath) and a JSON whose
numbers per method must equal those of `hcut cut MESH --source V --method M --param square --json`.

usage: check_export_report.py HCUT_VIEW HCUT PNG_CHECK MESH SOURCE OUT_PNG [--compare A,B] [--distances D]
(--compare: the two methods, default gu2002,crossing; --distances: given to both hcut-view and hcut cut)
"""
import json
import math
import os
import subprocess
import sys


def fail(msg):
    print("check_export_report: FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def close(a, b):
    return a == b or (isinstance(a, float) or isinstance(b, float)) and math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-12)


def main():
    view, hcut, png_check, mesh, source, out = sys.argv[1:7]
    extra = sys.argv[7:]
    expected = ["gu2002", "crossing"]
    cli_extra = []
    if "--compare" in extra:
        expected = extra[extra.index("--compare") + 1].split(",")
    if "--distances" in extra:
        cli_extra = ["--distances", extra[extra.index("--distances") + 1]]
    out_json = out[:-4] + ".json"
    for f in (out, out_json):
        if os.path.exists(f):
            os.remove(f)
    size = "1280x800"
    run = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1600x900x24 -noreset", view, mesh, "--source", source,
                          "--export-report", out, "--size", size] + extra, capture_output=True, text=True,
                         timeout=240)
    if run.returncode != 0:
        fail("hcut-view exited %d: %s" % (run.returncode, run.stderr))
    report = json.load(open(out_json))
    methods = [m["method"] for m in report["methods"]]
    if methods != expected:
        fail("report methods %s, expected %s" % (methods, expected))
    for m in report["methods"]:
        tree = cli_extra if m["method"] in ("tree-cotree", "greedy-basis") else []
        cli = subprocess.run([hcut, "cut", mesh, "--source", source, "--method", m["method"], "--param", "square",
                              "--json"] + tree, capture_output=True, text=True, timeout=240)
        if cli.returncode != 0:
            fail("hcut cut exited %d: %s" % (cli.returncode, cli.stderr))
        c = json.loads(cli.stdout)
        checks = [("cut_edges", m["cut_edges"], c["cut_edges"]), ("cut_length", m["cut_length"], c["cut_length"]),
                  ("cut_length_before_shortening", m["cut_length_before_shortening"],
                   c["cut_length_before_shortening"]), ("disk", m["disk"], c["disk"])]
        for k in ("l2", "linf", "flipped", "iterations"):
            checks.append(("stretch." + k, m["stretch"][k], c["stretch"][k]))
        for k in ("green", "blue", "red", "yellow", "h1_red", "h1_rho"):
            checks.append(("classes." + k, m["classes"][k], c["classes"][k]))
        for name, a, b in checks:
            same = a == b if not isinstance(a, (int, float)) else close(a, b)
            if not same:
                fail("%s %s: report %s, hcut cut %s" % (m["method"], name, a, b))
        print("check_export_report: %s: cut length %.6g, %d cut edges, L2 %.6g equal to hcut cut --json" %
              (m["method"], m["cut_length"], len(m["cut_edges"]), m["stretch"]["l2"]))
    pic = report["picture"]
    kinds = sorted((v[4], v[5]) for v in pic["views"])
    if kinds != sorted((k, m) for k in ("3d", "uv") for m in expected):
        fail("the picture's views are %s, expected each method's 3d and uv" % kinds)
    rects = ["%d,%d,%d,%d,%s" % tuple(v[:5]) for v in pic["views"]]
    chk = subprocess.run([png_check, out, size, "views"] + rects, capture_output=True, text=True)
    print(chk.stdout + chk.stderr)
    if chk.returncode != 0:
        fail("png_check views failed on the report's picture")
    print("check_export_report: PASS")


main()
