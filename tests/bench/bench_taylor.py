#!/usr/bin/env python3
"""The 3D Taylor bar of issue 12 (15,552 hex8, OpenRadioss's deck) on two
builds of impact, run one after the other in the same session, alternating,
so that the ratio is measured on the same machine state.

    tests/bench/bench_taylor.py --baseline /path/to/old/impact \
        [--binary build/release/engine/impact] [--threads 1,2] [--reps 2] \
        [--end-time 80e-6] [--hourglass viscous,stiffness] \
        [--set materials.copper.formulation=hypoelastic]

Prints, per hourglass form and thread count: us per element-cycle of each
build (best of the repetitions), the ratio old / new, cycles, and the final
length L and impact-face radius with their relative difference (the issue's
"same final shape within 0.2%"; meaningful at the full 80 us). The --set
overrides go to the new build only (a formulation the old one lacks).
Absolute figures move by 2x between machines of this kind; the ratio is the
figure. Not a ctest test: it prints, it does not pass or fail.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

SCENE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "demos",
                     "taylor_bar", "taylor_3d.yaml")
FORMS = {"viscous": ["bodies.0.hourglass.model=viscous", "bodies.0.hourglass.coefficient=0.1"],
         "stiffness": ["bodies.0.hourglass.model=stiffness", "bodies.0.hourglass.coefficient=0.05"]}


def run(binary, threads, end_time, sets, out):
    cmd = [binary, "run", SCENE, "--threads", str(threads), "--out", out, "-q",
           "--set", "bodies.0.mesh.cells.axial=81", "--set", "output.frames=0",
           "--set", "end_time=%g" % end_time]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(out, "history.csv")) as f:
        last = list(csv.DictReader(f))[-1]
    length = float(last["bar.ymax"]) - float(last["bar.ymin"])
    radius = max(float(last["bar.xmax"]), -float(last["bar.xmin"]))
    return summary["us_per_element_cycle"], summary["steps"], length, radius


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--baseline", required=True, help="the old build's impact binary")
    ap.add_argument("--binary", default=os.path.join("build", "release", "engine", "impact"))
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--reps", type=int, default=2)
    ap.add_argument("--end-time", type=float, default=80e-6)
    ap.add_argument("--hourglass", default="viscous,stiffness")
    ap.add_argument("--set", action="append", default=[], dest="sets")
    a = ap.parse_args()
    print("# Taylor bar 15,552 hex8, end_time %g s, new build's extra --set: %s" %
          (a.end_time, " ".join(a.sets) or "none"))
    print("| hourglass | threads | old us/el-cycle | new us/el-cycle | old / new | old cycles "
          "| new cycles | L old (mm) | L new | radius old (mm) | radius new | dL | dR |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for form in a.hourglass.split(","):
            for t in [int(x) for x in a.threads.split(",")]:
                best = {}
                for rep in range(a.reps):
                    for name, binary, extra in (("old", a.baseline, []),
                                                ("new", a.binary, a.sets)):
                        r = run(binary, t, a.end_time, FORMS[form] + extra,
                                os.path.join(tmp, name))
                        if name not in best or r[0] < best[name][0]:
                            best[name] = r
                o, n = best["old"], best["new"]
                print("| %s | %d | %.3f | %.3f | %.2f | %d | %d | %.3f | %.3f | %.3f | %.3f "
                      "| %+.2f%% | %+.2f%% |" %
                      (form, t, o[0], n[0], o[0] / n[0], o[1], n[1], o[2] * 1e3, n[2] * 1e3,
                       o[3] * 1e3, n[3] * 1e3, 100 * (n[2] / o[2] - 1), 100 * (n[3] / o[3] - 1)))
                sys.stdout.flush()


if __name__ == "__main__":
    main()
