#!/usr/bin/python3
"""Where the energy goes: stacked energies against time for runs of a study.

Usage: /usr/bin/python3 demos/studies/plot_energy_stack.py OUT [PNG]
       (default PNG: OUT/stack.png)

For the runs of OUT/study.csv picked below (the cylinder_energy study: the
demo itself, then one change at a time: no friction, no linear bulk
viscosity, the stiffness hourglass form, no hourglass control), one panel
each: kinetic, internal (strain energy and the bulk viscosity's work),
hourglass, contact work (the normal impulses' dissipation) and friction
dissipation from OUT/runs/NNN/history.csv, stacked, and the initial energy
plus external work as a dashed line: where the stack meets it, the balance
closes. Each panel's axis reaches 1.15 times the energy put in, so an
unstable run's blow-up leaves it. Needs Debian's matplotlib (/usr/bin/python3).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# (title, the varied values that pick the run)
PANELS = [
    ("the demo: mu 0.3, linear bulk viscosity 0.06, viscous hourglass",
     {"contacts.0.friction": 0.3, "bulk_viscosity.linear": 0.06, "bodies.0.hourglass.model": "viscous"}),
    ("no friction", {"contacts.0.friction": 0.0, "bulk_viscosity.linear": 0.06,
                     "bodies.0.hourglass.model": "viscous"}),
    ("linear bulk viscosity 0.3", {"contacts.0.friction": 0.3, "bulk_viscosity.linear": 0.3,
                                   "bodies.0.hourglass.model": "viscous"}),
    ("stiffness hourglass", {"contacts.0.friction": 0.3, "bulk_viscosity.linear": 0.06,
                             "bodies.0.hourglass.model": "stiffness"}),
    ("no hourglass control", {"contacts.0.friction": 0.3, "bulk_viscosity.linear": 0.06,
                              "bodies.0.hourglass.model": "none"}),
]
TERMS = [("kinetic", "kinetic"), ("internal", "internal"), ("hourglass", "hourglass"),
         ("contact_work", "contact work"), ("friction_dissipation", "friction")]


def matches(row, want):
    for k, v in want.items():
        got = row[k]
        if isinstance(v, float):
            if abs(float(got) - v) > 1e-12:
                return False
        elif got != v:
            return False
    return True


def history(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    head = rows[0]
    data = np.array([[float(v) for v in r] for r in rows[1:]])
    return {h: data[:, k] for k, h in enumerate(head)}


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(out, "stack.png")
    with open(os.path.join(out, "study.csv")) as f:
        rows = list(csv.DictReader(f))
    fig, axes = plt.subplots(1, len(PANELS), figsize=(3.4 * len(PANELS), 3.4))
    for ax, (title, want) in zip(axes, PANELS):
        row = next((r for r in rows if matches(r, want)), None)
        if row is None:
            ax.set_title(title + "\n(not in the study)", fontsize=8)
            continue
        h = history(os.path.join(out, "runs", "%03d" % int(row["run"]), "history.csv"))
        t = h["time"] * 1e6
        ax.stackplot(t, *[h[c] for c, _ in TERMS], labels=[n for _, n in TERMS], alpha=0.85)
        e0 = h["kinetic"][0] + h["internal"][0] + h["hourglass"][0]
        ax.plot(t, e0 + h["external_work"], "k--", lw=1, label="initial + external work")
        # The axis to the energy put in: an unstable run's last steps (its
        # inverted elements' internal energy below zero, the kinetic energy
        # above everything) run off it.
        top = (e0 + h["external_work"]).max()
        ax.set_ylim(0, 1.15 * top)
        ax.set_xlim(t[0], t[-1])
        ax.set_title(f"{title}\n(run {row['run']}, {row['status']})", fontsize=8)
        ax.set_xlabel("time (us)")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("energy (J)")
    axes[0].legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    fig.savefig(png, dpi=80)


if __name__ == "__main__":
    main()
