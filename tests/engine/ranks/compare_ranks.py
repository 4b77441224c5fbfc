#!/usr/bin/python3
"""One scene run as one process (--threads 1 and 2) and under mpiexec on
N ranks (issue 17): history.csv and every frame file must be byte-identical,
and summary.json the same but for what describes the run rather than its
result (wall time, threads, ranks, cost per element-cycle, the profile).
Fails naming the first difference.

With --refused TEXT: the run under mpiexec must instead exit 2 with TEXT
in its error and write nothing.

Usage: compare_ranks.py IMPACT MPIEXEC SCENE RANKS [--threads-per-rank T]
                        [--set KEY=VALUE ...] [--refused TEXT]"""
import argparse
import filecmp
import json
import os
import pathlib
import subprocess
import sys
import tempfile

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


def compare(ref, other, label):
    problems = []
    h1, h2 = ref / "history.csv", other / "history.csv"
    if not filecmp.cmp(h1, h2, shallow=False):
        problems.append(f"history.csv differs ({label}), {first_difference(h1, h2)}")
    f1 = sorted(p.name for p in (ref / "frames").iterdir())
    f2 = sorted(p.name for p in (other / "frames").iterdir())
    if f1 != f2:
        problems.append(f"frames differ in their files ({label}): {f1} against {f2}")
    else:
        for name in f1:
            if not filecmp.cmp(ref / "frames" / name, other / "frames" / name, shallow=False):
                problems.append(f"frames/{name} differs ({label})")
    s1 = json.loads((ref / "summary.json").read_text())
    s2 = json.loads((other / "summary.json").read_text())
    for k in sorted(set(s1) | set(s2)):
        if k not in RUN_KEYS and s1.get(k) != s2.get(k):
            problems.append(f"summary.json {k} differs ({label}): {s1.get(k)} against {s2.get(k)}")
    return problems, len(f1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("impact")
    ap.add_argument("mpiexec")
    ap.add_argument("scene")
    ap.add_argument("ranks", type=int)
    ap.add_argument("--threads-per-rank", type=int, default=1)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--refused")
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
        problems = []
        if summary.get("ranks") != a.ranks:
            problems.append(f"summary.json ranks is {summary.get('ranks')}, not {a.ranks}")
        frames = 0
        for ref_label, ref in outs.items():
            p, frames = compare(ref, ranked, f"{label} against {ref_label}")
            problems += p
        rows = len((ranked / "history.csv").read_text().splitlines()) - 1
        if problems:
            print("\n".join(problems))
            sys.exit(1)
        print(f"{a.scene}: {label}: history.csv ({rows} rows), {frames} frame files and "
              f"summary.json identical to --threads 1 and 2 ({summary['steps']} steps)")


if __name__ == "__main__":
    main()
