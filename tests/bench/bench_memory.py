#!/usr/bin/env python3
"""A big model's memory and start (issue 12: "peak resident memory <= 700
bytes per hex8 j2 element at 1M elements, everything included; a 1M-element
scene starts (load, mesh, masses, first step) in <= 5 s").

    tests/bench/bench_memory.py [--binary build/release/engine/impact]
        [--baseline OLD/impact] [--cells 100] [--threads 2] [--reps 2]

Writes a j2_plasticity hex8 box of cells^3 elements (100: 1,000,000) on a
rigid plane into a temporary directory and runs it for one step (end_time
2e-8 s, under the first step of about 2.4e-8 s), frames off, then a second
variant without the contact pair, so that the contact's share shows. Prints
per build and variant the wall time of the whole process (load, mesh,
masses, the first step and the outputs: the start) and the peak resident
memory (getrusage of the child, ru_maxrss), in bytes per element, best of
the repetitions. Not a ctest test: it prints, it does not pass or fail.
"""
import argparse
import os
import subprocess
import tempfile

SCENE = """title: {n} hex8 j2 box on a plane (bench_memory.py)
dimension: 3d
end_time: 2.0e-8
materials:
  steel: {{model: j2_plasticity, density: 7800, young: 200.0e9, poisson: 0.3, yield: 300.0e6, hardening: 1.0e9}}
bodies:
  - name: block
    type: deformable
    material: steel
    mesh: {{generate: box, size: [0.1, 0.1, 0.1], cells: [{c}, {c}, {c}], origin: [0, 0, 1.0e-6]}}
    element: hex8
    initial_velocity: [0, 0, -50.0]
  - name: floor
    type: surface
    shape: {{plane: {{point: [0, 0, 0], normal: [0, 0, 1]}}}}
{contacts}output:
  frames: 0
"""


def run_once(binary, scene, out, threads):
    """Wall seconds and peak RSS in bytes of one run in a child of its own."""
    # A fresh child per measurement: ru_maxrss of RUSAGE_CHILDREN is the
    # largest of all waited-for children, so each run goes through a
    # one-shot intermediate python that reports its own child's figure.
    code = ("import resource,subprocess,sys,time;t=time.perf_counter();"
            "subprocess.run(sys.argv[1:],check=True,stdout=subprocess.DEVNULL);"
            "w=time.perf_counter()-t;"
            "print(w,resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss*1024)")
    cmd = ["/usr/bin/python3", "-c", code, binary, "run", scene, "--threads", str(threads),
           "--out", out, "--quiet"]
    wall, rss = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.split()
    return float(wall), int(rss)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--binary", default=os.path.join("build", "release", "engine", "impact"))
    ap.add_argument("--baseline", help="an old build's impact binary, measured the same way")
    ap.add_argument("--cells", type=int, default=100)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--reps", type=int, default=2)
    a = ap.parse_args()
    n = a.cells ** 3
    builds = [("new", a.binary)] + ([("old", a.baseline)] if a.baseline else [])
    print("# %d hex8 j2 box, %d threads, one step, best of %d" % (n, a.threads, a.reps))
    print("| build | variant | start (s) | peak RSS (MB) | bytes per element |")
    print("|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        variants = {
            "on a plane": "contacts:\n  - {pair: [block, floor], friction: 0.0}\n",
            "no contact": "",
        }
        for variant, contacts in variants.items():
            scene = os.path.join(tmp, "box_%s.yaml" % variant.replace(" ", "_"))
            with open(scene, "w") as f:
                f.write(SCENE.format(n=n, c=a.cells, contacts=contacts))
            for name, binary in builds:
                best = None
                for r in range(a.reps):
                    wall, rss = run_once(binary, scene, os.path.join(tmp, "out"), a.threads)
                    best = (wall, rss) if best is None else (min(best[0], wall), min(best[1], rss))
                print("| %s | %s | %.2f | %.0f | %.0f |" %
                      (name, variant, best[0], best[1] / 1e6, best[1] / n), flush=True)
    print("command: tests/bench/bench_memory.py --cells %d --threads %d --reps %d%s" %
          (a.cells, a.threads, a.reps, " --baseline " + a.baseline if a.baseline else ""))


if __name__ == "__main__":
    main()
