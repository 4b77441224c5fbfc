#!/usr/bin/python3
"""One scene run as one process (--threads 1 and 2) and under mpiexec on
N ranks (issue 17): history.csv must be byte-identical; each frame's
pieces, merged (VTK's reader of the .pvtu), the one-process frame: the same
cells with the same cell data and the same points with the same point data,
bit for bit (a point shared by pieces in each, alike), at the .pvd's
times; summary.json the same but for what describes the run rather than
its result (wall time, threads, ranks, cost per element-cycle, the
profile, the communication). Fails naming the first difference.

With --refused TEXT: the run under mpiexec must instead exit 2 with TEXT
in its error and write nothing. With --resume (a scene with
output.checkpoint_interval): the ranked run's folder is copied and resumed
under mpiexec from the last checkpoints it left (checkpoint_RRRR.bin), and
that folder too must match; so must a resume on another number of ranks
be refused.

With --interrupt: every rank of the run under mpiexec gets SIGTERM once it
has written three history rows (as mpirun forwards a user's signal); all
must stop at one step: summary.json `interrupted` at the last row's step,
the last frame's pieces and .pvtu written and listed, no .tmp left, and the
rows before the last the one-process run's (run to just past them).

Usage: compare_ranks.py IMPACT MPIEXEC SCENE RANKS [--threads-per-rank T]
                        [--set KEY=VALUE ...] [--refused TEXT] [--resume]
                        [--interrupt]"""
import argparse
import filecmp
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPUnstructuredGridReader, vtkXMLUnstructuredGridReader

# What differs between runs of one result: how long, on what, at what cost.
RUN_KEYS = {"wall_seconds", "threads", "ranks", "us_per_element_cycle", "profile",
            "communication_seconds", "bytes_per_step", "output_gather_seconds"}


def run(cmd, env=None):
    done = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=900)
    if done.returncode != 0:
        sys.exit(f"{' '.join(cmd)} exited {done.returncode}:\n{done.stderr}")


def first_difference(a, b):
    la, lb = a.read_text().splitlines(), b.read_text().splitlines()
    for k, (x, y) in enumerate(zip(la, lb)):
        if x != y:
            return f"line {k + 1}:\n  {x}\n  {y}"
    return f"{len(la)} lines against {len(lb)}"


def read_grid(path):
    reader = (vtkXMLPUnstructuredGridReader() if path.suffix == ".pvtu"
              else vtkXMLUnstructuredGridReader())
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput()


def frame_tables(path):
    """A frame as {point position bytes: point data bytes} and {sorted cell
    point positions: cell data bytes}; a point seen twice must agree."""
    g = read_grid(path)
    n = g.GetNumberOfPoints()
    pts = vtk_to_numpy(g.GetPoints().GetData()) if n else np.zeros((0, 3))
    pd = [vtk_to_numpy(g.GetPointData().GetArray(k)).reshape(n, -1)
          for k in range(g.GetPointData().GetNumberOfArrays())]
    cd = [vtk_to_numpy(g.GetCellData().GetArray(k)).reshape(g.GetNumberOfCells(), -1)
          for k in range(g.GetCellData().GetNumberOfArrays())]
    names = ([g.GetPointData().GetArrayName(k) for k in range(len(pd))],
             [g.GetCellData().GetArrayName(k) for k in range(len(cd))])
    points, cells, clash = {}, {}, 0
    for i in range(n):
        key = pts[i].tobytes()
        value = b"".join(a[i].tobytes() for a in pd)
        clash += key in points and points[key] != value
        points[key] = value
    ids = vtk_to_numpy(g.GetCells().GetConnectivityArray()) if g.GetNumberOfCells() else []
    offsets = vtk_to_numpy(g.GetCells().GetOffsetsArray()) if g.GetNumberOfCells() else []
    for c in range(g.GetNumberOfCells()):
        key = tuple(sorted(pts[j].tobytes() for j in ids[offsets[c]:offsets[c + 1]]))
        cells[key] = b"".join(a[c].tobytes() for a in cd)
    return names, points, cells, clash, g.GetNumberOfCells()


def pvd_entries(path):
    return [(d.get("timestep"), pathlib.Path(d.get("file")).stem)
            for d in ET.parse(path).getroot().iter("DataSet")]


def compare_frames(ref, other, label):
    problems, count = [], 0
    for pvd in sorted(ref.glob("*.pvd")):
        e1, e2 = pvd_entries(pvd), pvd_entries(other / pvd.name)
        if e1 != e2:
            problems.append(f"{pvd.name}: times or frames differ ({label}): {e1} against {e2}")
            continue
        for _, stem in e1:
            a = frame_tables(ref / "frames" / (stem + ".vtu"))
            b = frame_tables(other / "frames" / (stem + ".pvtu"))
            count += 1
            if a[0] != b[0]:
                problems.append(f"frames/{stem}: arrays {a[0]} against {b[0]} ({label})")
            elif a[1] != b[1]:
                problems.append(f"frames/{stem}: the points or their data differ ({label})")
            elif a[2] != b[2] or a[4] != b[4]:
                problems.append(f"frames/{stem}: the cells ({a[4]} against {b[4]}) or their data "
                                f"differ ({label})")
            elif b[3]:
                problems.append(f"frames/{stem}: {b[3]} shared points differ between pieces")
    return problems, count


def compare(ref, other, label):
    problems = []
    h1, h2 = ref / "history.csv", other / "history.csv"
    if not filecmp.cmp(h1, h2, shallow=False):
        problems.append(f"history.csv differs ({label}), {first_difference(h1, h2)}")
    p, frames = compare_frames(ref, other, label)
    problems += p
    s1 = json.loads((ref / "summary.json").read_text())
    s2 = json.loads((other / "summary.json").read_text())
    for k in sorted(set(s1) | set(s2)):
        if k not in RUN_KEYS and s1.get(k) != s2.get(k):
            problems.append(f"summary.json {k} differs ({label}): {s1.get(k)} against {s2.get(k)}")
    return problems, frames


def interrupted_run(a, sets, env, tmp):
    """--interrupt: the checks of the module's docstring; a list of problems."""
    import signal
    import time
    out = tmp / "ranks"
    cmd = [a.mpiexec, "-n", str(a.ranks), "--oversubscribe", a.impact, "run", a.scene,
           "--threads", str(a.threads_per_rank), "--quiet", "--out", str(out)] + sets
    mpi = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                           text=True)
    history = out / "history.csv"
    deadline = time.time() + 120
    while time.time() < deadline and mpi.poll() is None:
        if history.exists() and len(history.read_text().splitlines()) >= 4:
            break
        time.sleep(0.01)
    ranks = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            argv = pathlib.Path(f"/proc/{pid}/cmdline").read_text().split("\0")
        except OSError:
            continue
        if argv[0] == a.impact and str(out) in argv:
            ranks.append(int(pid))
    if mpi.poll() is not None or len(ranks) != a.ranks:
        mpi.kill()
        return [f"could not interrupt: run ended ({mpi.returncode}) or {len(ranks)} ranks found"]
    for pid in ranks:
        os.kill(pid, signal.SIGTERM)
    try:
        _, err = mpi.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        mpi.kill()
        return ["the ranks did not stop within 120 s of SIGTERM"]
    problems = []
    summary = json.loads((out / "summary.json").read_text())
    rows = history.read_text().splitlines()
    last = rows[-1].split(",")
    if summary["status"] != "interrupted":
        problems.append(f"summary.json status {summary['status']}: {err}")
    if str(summary["steps"]) != last[1]:
        problems.append(f"summary.json at step {summary['steps']}, the last row at {last[1]}")
    for pvd in out.glob("*.pvd"):
        entries = [(d.get("timestep"), d.get("file"))
                   for d in ET.parse(pvd).getroot().iter("DataSet")]
        for _, f in entries:
            pvtu = out / f
            if not pvtu.exists():
                problems.append(f"{pvd.name} lists {f}, not written")
                continue
            for piece in ET.parse(pvtu).getroot().iter("Piece"):
                if not (pvtu.parent / piece.get("Source")).exists():
                    problems.append(f"{f} names {piece.get('Source')}, not written")
        # The history's %.9g of the frame's time.
        if entries and "%.9g" % float(entries[-1][0]) != last[0]:
            problems.append(f"{pvd.name}'s last frame at t = {entries[-1][0]}, the stop at "
                            f"{last[0]}")
    left = [str(p) for p in out.rglob("*.tmp")]
    if left:
        problems.append(f"left behind: {left}")
    # The rows before the stop's: the one-process run's, up to just past them.
    ref = tmp / "t1"
    end = float(rows[-2].split(",")[0]) + 10 * float(rows[-2].split(",")[2])
    run([a.impact, "run", a.scene, "--threads", "1", "--quiet", "--out", str(ref)] + sets +
        ["--set", f"end_time={end!r}"])
    ref_rows = (ref / "history.csv").read_text().splitlines()
    if ref_rows[:len(rows) - 1] != rows[:-1]:
        problems.append("the rows before the stop differ from the one-process run's")
    if not problems:
        print(f"{a.scene}: {a.ranks} ranks interrupted by SIGTERM: all stopped at step "
              f"{summary['steps']} (t = {last[0]}), its row, frame pieces and summary written; "
              f"the {len(rows) - 2} rows before it identical to one process")
    return problems


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("impact")
    ap.add_argument("mpiexec")
    ap.add_argument("scene")
    ap.add_argument("ranks", type=int)
    ap.add_argument("--threads-per-rank", type=int, default=1)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--refused")
    ap.add_argument("--resume", action="store_true")
    ap.add_argument("--interrupt", action="store_true")
    a = ap.parse_args()
    sets = [x for kv in a.set for x in ("--set", kv)]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        if a.refused:
            out = tmp / "out"
            done = subprocess.run([a.mpiexec, "-n", str(a.ranks), "--oversubscribe", a.impact,
                                   "run", a.scene, "--quiet", "--out", str(out)] + sets,
                                  capture_output=True, text=True, env=env, timeout=300)
            if a.refused not in done.stderr or out.exists() or done.returncode != 2:
                sys.exit(f"expected exit 2, '{a.refused}' and nothing written; got exit "
                         f"{done.returncode}, {'outputs' if out.exists() else 'no outputs'}:\n"
                         f"{done.stderr}")
            print(f"{a.scene}: refused on {a.ranks} ranks, exit 2: {done.stderr.splitlines()[0]}")
            return
        if a.interrupt:
            problems = interrupted_run(a, sets, env, tmp)
            if problems:
                print("\n".join(problems))
                sys.exit(1)
            return
        outs = {}
        for t in (1, 2):
            outs[f"--threads {t}"] = tmp / f"t{t}"
            run([a.impact, "run", a.scene, "--threads", str(t), "--quiet", "--out",
                 str(tmp / f"t{t}")] + sets)
        label = f"{a.ranks} ranks x {a.threads_per_rank} threads"
        ranked = tmp / "ranks"
        run([a.mpiexec, "-n", str(a.ranks), "--oversubscribe", a.impact, "run", a.scene,
             "--threads", str(a.threads_per_rank), "--quiet", "--out", str(ranked)] + sets, env)
        summary = json.loads((ranked / "summary.json").read_text())
        runs = [(ranked, label)]
        if a.resume:
            import shutil
            resumed = tmp / "resumed"
            shutil.copytree(ranked, resumed)
            checkpoints = sorted(p.name for p in resumed.glob("checkpoint_*.bin"))
            if len(checkpoints) != a.ranks:
                sys.exit(f"expected {a.ranks} checkpoints, found {checkpoints}")
            other = subprocess.run([a.mpiexec, "-n", str(a.ranks + 1), "--oversubscribe",
                                    a.impact, "run", a.scene, "--quiet", "--resume",
                                    str(resumed)] + sets, capture_output=True, text=True,
                                   env=env, timeout=300)
            if other.returncode != 2 or "cannot resume" not in other.stderr:
                sys.exit(f"a resume on {a.ranks + 1} ranks: exit {other.returncode}, "
                         f"{other.stderr}")
            run([a.mpiexec, "-n", str(a.ranks), "--oversubscribe", a.impact, "run", a.scene,
                 "--threads", str(a.threads_per_rank), "--quiet", "--resume", str(resumed)]
                + sets, env)
            runs.append((resumed, label + ", resumed"))
        problems = []
        if summary.get("ranks") != a.ranks:
            problems.append(f"summary.json ranks is {summary.get('ranks')}, not {a.ranks}")
        frames = 0
        for ref_label, ref in outs.items():
            for other, other_label in runs:
                p, frames = compare(ref, other, f"{other_label} against {ref_label}")
                problems += p
        rows = len((ranked / "history.csv").read_text().splitlines()) - 1
        if problems:
            print("\n".join(problems))
            sys.exit(1)
        print(f"{a.scene}: {label}{' (and resumed)' if a.resume else ''}: history.csv ({rows} "
              f"rows), {frames} merged frames and summary.json identical to --threads 1 and 2 "
              f"({summary['steps']} steps)")


if __name__ == "__main__":
    main()
