#!/usr/bin/env python3
"""What frames cost (issue 12: "100 frames of a 100k-element run cost <= 5%
of its wall time"): the elastic 97k block (tests/bench/scenes/block_100k.yaml)
run with no frames and with N frames, one run after the other in the same
session, alternating, so that the share is measured on one machine state.

    tests/bench/bench_output.py [--binary build/release/engine/impact]
        [--baseline OLD/impact] [--threads 1,2] [--frames 100]
        [--end-times 2e-5,1e-4] [--reps 2]

Prints, per build, end time and thread count: the steps, the wall time
without and with frames (best of the repetitions, summary.json's
wall_seconds), the frames' share of the wall time, (with - without) / with,
the time the frame thread spent writing (the new build: frames are written
on a thread of their own beside the steps) and the megabytes written.
The 2e-5 s run has 143 steps, so 100 frames are a frame every 1.4 steps:
the worst case; 1e-4 s (about 715 steps) is one every 7. Not a ctest test:
it prints, it does not pass or fail.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

SCENE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenes", "block_100k.yaml")


def run(binary, threads, end_time, frames, out):
    cmd = [binary, "run", SCENE, "--threads", str(threads), "--out", out,
           "--set", "output.frames=%d" % frames, "--set", "end_time=%g" % end_time]
    p = subprocess.run(cmd, check=True, stderr=subprocess.PIPE, text=True)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    m = re.search(r"frames written on their own thread: ([0-9.eE+-]+) s", p.stderr)
    size = 0
    for root, _, files in os.walk(out):
        size += sum(os.path.getsize(os.path.join(root, f)) for f in files)
    return summary["wall_seconds"], summary["steps"], float(m.group(1)) if m else None, size


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--binary", default=os.path.join("build", "release", "engine", "impact"))
    ap.add_argument("--baseline", help="an old build's impact binary, measured the same way")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--frames", type=int, default=100)
    ap.add_argument("--end-times", default="2e-5,1e-4")
    ap.add_argument("--reps", type=int, default=2)
    a = ap.parse_args()
    builds = [("new", a.binary)] + ([("old", a.baseline)] if a.baseline else [])
    print("# elastic block 97,336 hex8, %d frames against none" % a.frames)
    print("| build | end time | threads | steps | wall, no frames (s) | wall, %d frames | "
          "frames' share | frame thread (s) | MB written |" % a.frames)
    print("|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for end_time in [float(x) for x in a.end_times.split(",")]:
            for t in [int(x) for x in a.threads.split(",")]:
                best = {}
                for _ in range(a.reps):
                    for name, binary in builds:
                        for frames in (0, a.frames):
                            r = run(binary, t, end_time, frames, os.path.join(tmp, name))
                            key = (name, frames)
                            if key not in best or r[0] < best[key][0]:
                                best[key] = r
                for name, _ in builds:
                    w0, w1 = best[(name, 0)], best[(name, a.frames)]
                    thread = "%.2f" % w1[2] if w1[2] is not None else "(in line)"
                    print("| %s | %g | %d | %d | %.2f | %.2f | %.1f%% | %s | %.0f |" %
                          (name, end_time, t, w1[1], w0[0], w1[0], 100 * (w1[0] - w0[0]) / w1[0],
                           thread, w1[3] / 1e6))
                    sys.stdout.flush()


if __name__ == "__main__":
    main()
