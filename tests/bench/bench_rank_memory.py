#!/usr/bin/python3
"""Resident memory of each MPI rank of `impact run` (issue 17): the j2 box
of bench_memory.py on 2 ranks x 1 thread, each rank's VmRSS sampled from
/proc every 0.2 s; prints its peak (while the model is built and its share
cut out) and its value at 90% of the run (stepping).

    tests/bench/bench_rank_memory.py [--binary build/release/engine/impact]
        [--mpiexec mpiexec] [--cells 100] [--end-time 2.5e-6]

Not a ctest test: it prints, it does not pass or fail.
"""
import argparse
import os
import re
import subprocess
import tempfile
import time

from bench_memory import SCENE


def rank_of(pid, binary):
    """The MPI rank of process `pid` if it runs `binary run`, else None."""
    try:
        cmdline = open("/proc/%s/cmdline" % pid).read().split("\0")
        environ = open("/proc/%s/environ" % pid).read()
    except OSError:
        return None
    if len(cmdline) < 2 or os.path.basename(cmdline[0]) != os.path.basename(binary) or \
            cmdline[1] != "run":
        return None
    m = re.search(r"OMPI_COMM_WORLD_RANK=(\d+)", environ)
    return int(m.group(1)) if m else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--binary", default=os.path.join("build", "release", "engine", "impact"))
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--cells", type=int, default=100)
    ap.add_argument("--end-time", default="2.5e-6")
    a = ap.parse_args()
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    with tempfile.TemporaryDirectory() as tmp:
        box = os.path.join(tmp, "box.yaml")
        with open(box, "w") as f:
            f.write(SCENE.format(n=a.cells ** 3, c=a.cells, contacts=""))
        cmd = [a.mpiexec, "-n", "2", "--oversubscribe", "--bind-to", "none", a.binary, "run",
               box, "--threads", "1", "--quiet", "--out", os.path.join(tmp, "out"),
               "--set", "end_time=" + a.end_time]
        run = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL)
        samples = {}
        while run.poll() is None:
            for pid in filter(str.isdigit, os.listdir("/proc")):
                rank = rank_of(pid, a.binary)
                if rank is None:
                    continue
                try:
                    rss = re.search(r"VmRSS:\s+(\d+) kB", open("/proc/%s/status" % pid).read())
                except OSError:
                    continue
                if rss:
                    samples.setdefault(rank, []).append(int(rss.group(1)) / 1024)
            time.sleep(0.2)
        if run.returncode != 0:
            raise SystemExit("the run failed: exit %d" % run.returncode)
    print("| rank | peak RSS (MB) | RSS at 90% of the run (MB) | samples |")
    print("|---|---|---|---|")
    for rank, mb in sorted(samples.items()):
        print("| %d | %.0f | %.0f | %d |" % (rank, max(mb), mb[int(len(mb) * 0.9)], len(mb)))


if __name__ == "__main__":
    main()
