#!/usr/bin/python3
"""The charts of the seed demos (demos/seeds/README.md), drawn from the
history.csv of a study's runs (OUT/runs/NNN/, one per contact method, in
the order of study.csv). Usage:
  plot_seeds.py coulomb OUT PNG   kinetic energy against time, each method,
                                  beside 1/2 m (v0 - mu g t)^2 (REFERENCES.md)
  plot_seeds.py plate OUT PNG     kinetic, internal, friction dissipation,
                                  contact work and their total (with the
                                  hourglass energy: the balance of
                                  REFERENCES.md) against time, each method
  plot_seeds.py spiral OUT PNG    one run (spiral.yaml): the contact force's
                                  normal and tangential parts against time,
                                  and the sliding path of the bottom line's
                                  nodes over the trough (from the frames)
  plot_seeds.py rubber OUT PNG    a study (rubber.yaml): shear force against
                                  the drive's shear displacement per
                                  material and mu, and the blocking load
                                  (the largest shear force) against mu
Runs with Debian's /usr/bin/python3 (matplotlib)."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def runs(out):
    """(method, history rows as dicts of floats) of each run of OUT/study.csv."""
    with open(f"{out}/study.csv", newline="") as f:
        table = list(csv.DictReader(f))
    result = []
    for r in table:
        with open(f"{out}/runs/{int(r['run']):03d}/history.csv", newline="") as f:
            rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
        result.append((r["contacts.0.method"], rows))
    return result


def column(rows, name):
    return [r[name] for r in rows]


def coulomb(out, png):
    # block_on_plane.yaml: steel 7800 kg/m^3, 20 x 20 x 10 mm, v0 = 1 m/s, mu = 0.5.
    m, v0, mu, g = 7800 * 0.02 * 0.02 * 0.01, 1.0, 0.5, 9.81
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for (method, rows), style in zip(runs(out), ["-", "--"]):
        ax.plot(column(rows, "time"), [1e3 * k for k in column(rows, "kinetic")], style,
                lw=2, label=f"impact, {method}")
    t = [i * 0.25 / 500 for i in range(501)]
    closed = [1e3 * 0.5 * m * max(v0 - mu * g * s, 0.0) ** 2 for s in t]
    ax.plot(t, closed, ":", color="black", lw=1.5, label="1/2 m (v0 - mu g t)^2")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("kinetic energy (mJ)")
    ax.set_title("Coulomb block, mu = 0.5, v0 = 1 m/s", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=80)


def plate(out, png):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    colours = {"kinetic": "C0", "internal": "C1", "friction_dissipation": "C2",
               "contact_work": "C4", "total": "C3"}
    for (method, rows), style in zip(runs(out), ["-", "--"]):
        t = [1e6 * s for s in column(rows, "time")]
        total = [r["kinetic"] + r["internal"] + r["hourglass"] + r["friction_dissipation"] +
                 r["contact_work"] for r in rows]
        for name, colour in colours.items():
            y = total if name == "total" else column(rows, name)
            ax.plot(t, y, style, color=colour, lw=1.5, label=f"{name}, {method}")
    ax.set_xlabel("time (us)")
    ax.set_ylabel("energy (J)")
    ax.set_title("oblique plate impact, 41 x 80 quad4, mu = 0.3 (solid: bipotential, "
                 "dashed: penalty)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(png, dpi=80)


def history(path):
    with open(path, newline="") as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def bottom_paths(out, body):
    """x, y (mm) over the frames of the nodes of `body` on its lowest line
    (z within 1 um of the minimum at t = 0), one path per node."""
    import xml.etree.ElementTree as ET

    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    files = [d.get("file") for d in ET.parse(f"{out}/{body}.pvd").iter("DataSet")]
    frames = []
    for name in files:
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(f"{out}/{name}")
        reader.Update()
        frames.append(vtk_to_numpy(reader.GetOutput().GetPoints().GetData()))
    z0 = frames[0][:, 2]
    line = [i for i in range(len(z0)) if z0[i] < z0.min() + 1e-6]
    line.sort(key=lambda i: frames[0][i, 1])
    return [([1e3 * f[i, 0] for f in frames], [1e3 * f[i, 1] for f in frames]) for i in line]


def spiral(out, png):
    rows = history(f"{out}/history.csv")
    t = [1e3 * r["time"] for r in rows]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4.2))
    ax.plot(t, column(rows, "half~trough.fn"), lw=2, label="normal part fn")
    ax.plot(t, column(rows, "half~trough.ft"), lw=2, label="tangential part |ft| (vector sum)")
    ax.plot(t, [0.3 * r["half~trough.fn"] for r in rows], ":", color="black", lw=1,
            label="mu fn (mu = 0.3)")
    ax.set_xlabel("time (ms)")
    ax.set_ylabel("contact force (N)")
    ax.set_title("contact force, half~trough", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    for k, (x, y) in enumerate(bottom_paths(out, "half")):
        bx.plot(x, y, "-", lw=1, color="C%d" % (k % 10))
        bx.plot(x[-1:], y[-1:], "o", ms=3, color="C%d" % (k % 10))
    bx.plot([1e3 * r["half.cx"] for r in rows], [1e3 * r["half.cy"] for r in rows], "--",
            color="black", lw=1.5, label="centre of mass")
    bx.set_xlabel("x, across the trough (mm)")
    bx.set_ylabel("y, along the trough (mm)")
    bx.set_title("sliding path of the bottom line's nodes (dots: t end)", fontsize=10)
    bx.set_aspect("equal", adjustable="datalim")
    bx.grid(alpha=0.3)
    bx.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=72)


def table_displacement(rows, t, k):
    """The integral from 0 to t of component k of a motion table (linear
    between rows, the end rows held): the drive's displacement."""
    pts = [(r[0], r[1 + k]) for r in rows]
    total = 0.0
    for (t0, v0), (t1, v1) in zip(pts, pts[1:]):
        if t <= t0:
            break
        b = min(t, t1)
        vb = v0 + (v1 - v0) * (b - t0) / (t1 - t0)
        total += 0.5 * (b - t0) * (v0 + vb)
    if t > pts[-1][0]:
        total += (t - pts[-1][0]) * pts[-1][1]
    return total


def rubber(out, png):
    import yaml

    with open(f"{out}/../rubber_block.yaml") as f:
        table = yaml.safe_load(f)["boundary_conditions"][0]["motion"]["table"]
    with open(f"{out}/study.csv", newline="") as f:
        study = list(csv.DictReader(f))
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4.2))
    blocking = {}
    for r in study:
        rows = history(f"{out}/runs/{int(r['run']):03d}/history.csv")
        mat, mu = r["bodies.0.material"], float(r["contacts.0.friction"])
        d = [1e3 * table_displacement(table, h["time"], 0) for h in rows]
        ft = column(rows, "block~ground.ft")
        style = "-" if mat == "mooney" else "--"
        colour = "C%d" % int(round(mu / 0.2))
        ax.plot(d, ft, style, color=colour, lw=1.5, label=f"{mat}, mu {mu:g}")
        peak = max(range(len(ft)), key=lambda i: ft[i])
        blocking.setdefault(mat, []).append((mu, ft[peak], mu * rows[peak]["block~ground.fn"]))
    ax.set_xlabel("shear displacement of the top (mm)")
    ax.set_ylabel("shear force, block~ground.ft (N)")
    ax.set_title("press 0.5 mm, then shear (solid: Mooney-Rivlin, dashed: Ogden)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    for (mat, pts), marker in zip(sorted(blocking.items()), ["o", "s"]):
        pts.sort()
        bx.plot([p[0] for p in pts], [p[1] for p in pts], marker + "-", label=f"{mat}: blocking load")
        bx.plot([p[0] for p in pts], [p[2] for p in pts], marker + ":", color="gray",
                label=f"{mat}: mu fn at that time")
    bx.set_xlabel("friction coefficient mu")
    bx.set_ylabel("blocking load, max ft (N)")
    bx.set_title("blocking load against mu", fontsize=10)
    bx.grid(alpha=0.3)
    bx.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=72)


if __name__ == "__main__":
    kinds = {"coulomb": coulomb, "plate": plate, "spiral": spiral, "rubber": rubber}
    if len(sys.argv) != 4 or sys.argv[1] not in kinds:
        sys.exit(__doc__)
    kinds[sys.argv[1]](sys.argv[2], sys.argv[3])
