#!/usr/bin/python3
"""The same scene on one process and on MPI ranks (issue 17): for the 3D
Taylor bar of issue 12 and a 1M-element j2 box, the time per element-cycle
of 1 rank x 2 threads and of 2 ranks x 1 thread (and 1 x 1 for reference),
the bytes the ranks send a step, the time in communication, and whether
history.csv came out byte-identical. Then the projection of strong scaling
to 16, 64 and 256 ranks (bench_partition.py: METIS partitions of the same
meshes, the network assumed and stated).

    tests/bench/bench_ranks.py [--binary build/release/engine/impact]
        [--mpiexec mpiexec] [--cells 100] [--steps 20] [--no-projection]

Each run's figures come from its summary.json: us_per_element_cycle (the
run's wall time over elements x steps, outputs included, the model's build
not), communication_seconds (the largest rank's time in the step's MPI
calls, waiting included), bytes_per_step (all ranks, the step's exchange
and reductions), output_gather_seconds (gathering rows and frames to rank
0). Not a ctest test: it prints, it does not pass or fail.
"""
import argparse
import filecmp
import json
import os
import re
import subprocess
import tempfile

from bench_memory import SCENE as BOX
import bench_partition

HERE = os.path.dirname(os.path.abspath(__file__))
TAYLOR = os.path.join(HERE, "..", "..", "demos", "taylor_bar", "taylor_3d.yaml")


def run(a, scene, sets, ranks, threads, out):
    cmd = [a.binary, "run", scene, "--threads", str(threads), "--quiet", "--out", out]
    for s in sets:
        cmd += ["--set", s]
    if ranks > 1:
        cmd = [a.mpiexec, "-n", str(ranks), "--oversubscribe", "--bind-to", "none"] + cmd
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    subprocess.run(cmd, check=True, env=env)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--binary", default=os.path.join("build", "release", "engine", "impact"))
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--cells", type=int, default=100)
    ap.add_argument("--steps", type=int, default=20, help="about how many steps of the box")
    ap.add_argument("--no-projection", action="store_true")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        box = os.path.join(tmp, "box.yaml")
        with open(box, "w") as f:
            f.write(BOX.format(n=a.cells ** 3, c=a.cells, contacts=""))
        # The box's step, as impact check gives it.
        check = subprocess.run([a.binary, "check", box], check=True, capture_output=True,
                               text=True).stdout
        box_end = a.steps * float(re.search(r"step used ([0-9.e+-]+) s", check).group(1))
        scenes = [("Taylor bar, 15,552 hex8, 20 us", TAYLOR,
                   ["bodies.0.mesh.cells.axial=81", "output.frames=2", "end_time=20e-6"]),
                  ("box, %d hex8 j2" % a.cells ** 3, box,
                   ["end_time=%.3g" % box_end, "output.history_interval=%.3g" % (box_end / 4)])]
        print("| scene | ranks x threads | steps | us per element-cycle | vs 1 x 1 | "
              "communication (s, largest rank) | bytes a step | output gather (s) | "
              "history.csv |")
        print("|---|---|---|---|---|---|---|---|---|")
        for name, scene, sets in scenes:
            ref = None
            for ranks, threads in ((1, 1), (1, 2), (2, 1)):
                out = os.path.join(tmp, "%d_%d" % (ranks, threads))
                s = run(a, scene, sets, ranks, threads, out)
                us = s["us_per_element_cycle"]
                if ref is None:
                    ref, ref_out = us, out
                same = filecmp.cmp(os.path.join(ref_out, "history.csv"),
                                   os.path.join(out, "history.csv"), shallow=False)
                print("| %s | %d x %d | %d | %.4g | %.2fx | %s | %s | %s | %s |" % (
                    name, ranks, threads, s["steps"], us, ref / us,
                    "%.3g" % s["communication_seconds"] if ranks > 1 else "-",
                    "%.0f" % s["bytes_per_step"] if ranks > 1 else "-",
                    "%.3g" % s["output_gather_seconds"] if ranks > 1 else "-",
                    "reference" if out == ref_out else ("identical" if same else "DIFFERS")),
                    flush=True)
    if not a.no_projection:
        print()
        bench_partition.main_with(a.binary, [2, 16, 64, 256], a.cells)


if __name__ == "__main__":
    main()
