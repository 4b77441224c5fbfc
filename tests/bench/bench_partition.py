#!/usr/bin/env python3
"""What dividing a model between MPI ranks would cost (issue 17: "a
projection of strong scaling to 16, 64 and 256 ranks from the measured
per-element cost and the partition's halo sizes"), from `impact check
SCENE --ranks N` (engine/ranks/: METIS partitions of the mesh itself, so
the imbalance and the halo are exact), on the 3D Taylor bar of issue 12 and
a 1M-element box.

    tests/bench/bench_partition.py [--binary build/release/engine/impact]
        [--ranks 2,16,64,256] [--cells 100]

Per scene and rank count it prints the largest rank's cost per cycle (the
elements' measured costs, tests/bench/README.md), the imbalance, the shared
nodes, the largest rank's bytes received a step, and a projected step time
and speed-up over one rank:
    t(N) = max_r cost_r + max_r bytes_r / B + 2 k L + 2 ceil(log2 N) L
with the network figures ASSUMED, not measured: B = 10 GB/s, L = 2 us a
message, k = 6 neighbour ranks (a 3D partition's faces) each way; the
last term is the step's two collectives (the element check's
MPI_Allgather, the energy sums' and flags' MPI_Allreduce), of a few
hundred bytes each, taken as log2 N rounds of one message. Contact
and the node stages are left out (the element pass is most of a step on
these scenes). Not a ctest test: it prints, it does not pass or fail.
"""
import argparse
import math
import os
import re
import subprocess
import tempfile

# The same j2 hex8 box as the memory benchmark (its floor is a surface: not
# divided), written without its contact pair.
from bench_memory import SCENE as BOX

HERE = os.path.dirname(os.path.abspath(__file__))
TAYLOR = os.path.join(HERE, "..", "..", "demos", "taylor_bar", "taylor_3d.yaml")
BANDWIDTH = 10e9  # bytes/s, assumed
LATENCY = 2e-6    # s a message, assumed
NEIGHBOURS = 6    # ranks each way, assumed


def partition(binary, scene, ranks, sets):
    cmd = [binary, "check", scene, "--ranks", str(ranks), "--threads", "2"]
    for s in sets:
        cmd += ["--set", s]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    rows = re.findall(r"rank \d+: (\d+) elements \(([0-9.e+]+) us a cycle\), .*receives (\d+) corner", out)
    shared = int(re.search(r"shared nodes (\d+)", out).group(1))
    imbalance = float(re.search(r"imbalance ([0-9.]+)", out).group(1))
    cost = max(float(r[1]) for r in rows) * 1e-6
    received = max(int(r[2]) for r in rows) * 48
    total = sum(float(r[1]) for r in rows) * 1e-6
    return cost, total, imbalance, shared, received


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--binary", default=os.path.join("build", "release", "engine", "impact"))
    ap.add_argument("--ranks", default="2,16,64,256")
    ap.add_argument("--cells", type=int, default=100)
    a = ap.parse_args()
    main_with(a.binary, [int(x) for x in a.ranks.split(",")], a.cells)


def main_with(binary, rank_counts, cells):
    with tempfile.TemporaryDirectory() as tmp:
        box = os.path.join(tmp, "box.yaml")
        with open(box, "w") as f:
            f.write(BOX.format(n=cells ** 3, c=cells, contacts=""))
        scenes = [("Taylor bar, 15,552 hex8", TAYLOR,
                   ["bodies.0.mesh.cells.axial=81", "output.frames=0"]),
                  ("box, %d hex8" % cells ** 3, box, [])]
        print("| scene | ranks | largest rank (us a cycle) | imbalance | shared nodes | "
              "largest rank receives (KiB a step) | projected step (us) | speed-up |")
        print("|---|---|---|---|---|---|---|---|")
        for name, scene, sets in scenes:
            one = None
            for n in rank_counts:
                cost, total, imbalance, shared, received = partition(binary, scene, n, sets)
                one = total if one is None else one
                t = (cost + received / BANDWIDTH + 2 * NEIGHBOURS * LATENCY +
                     2 * math.ceil(math.log2(n)) * LATENCY)
                print("| %s | %d | %.4g | %.3f | %d | %.1f | %.1f | %.1f |" %
                      (name, n, cost * 1e6, imbalance, shared, received / 1024, t * 1e6,
                       one / t), flush=True)
    print("network ASSUMED: %.0f GB/s, %.0f us a message, %d neighbours each way, "
          "2 collectives of log2 N messages a step" % (BANDWIDTH / 1e9, LATENCY * 1e6, NEIGHBOURS))


if __name__ == "__main__":
    main()
