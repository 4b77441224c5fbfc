#!/usr/bin/python3
"""Charts of a rod demo (plectoneme.yaml, trefoil.yaml).

Usage: /usr/bin/python3 demos/rods/plot_rods.py OUT PNG BODY [NPANELS]

Draws the rod BODY's centreline (from OUT/BODY.pvd's frames, the points
of the VTK_LINE cells) in 3D at NPANELS (default 4) frames spread evenly
over the run, each segment as a thick line coloured by its distance along
the rod, and a last panel with the end's twisting moment BODY.end.mz and
the self-contact's normal force (BODY~BODY.fn) against the end's number of
turns (from OUT/history.csv and the scene's angular_velocity, read from
OUT/summary.json's time and the history's time column). Needs Debian's
matplotlib and the vtk module (/usr/bin/python3).
"""
import csv
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def frames(out, body):
    text = open(os.path.join(out, body + ".pvd")).read()
    return [(float(t), os.path.join(out, f))
            for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text)]


def centreline(path):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    pts = vtk_to_numpy(g.GetPoints().GetData()).astype(float)
    conn = vtk_to_numpy(g.GetCells().GetConnectivityArray()).reshape(-1, 2)
    return pts, conn


def history(out):
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.reader(f))
    head = rows[0]
    data = np.array([[float(v) for v in r] for r in rows[1:]])
    return {h: data[:, k] for k, h in enumerate(head)}


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    out, png, body = sys.argv[1], sys.argv[2], sys.argv[3]
    n = int(sys.argv[4]) if len(sys.argv) > 4 else 4
    turns_per_s = float(sys.argv[5]) if len(sys.argv) > 5 else None
    fr = frames(out, body)
    picks = [fr[round(k * (len(fr) - 1) / (n - 1))] for k in range(n)]
    fig = plt.figure(figsize=(3.2 * (n + 1), 3.6))
    allp = np.vstack([centreline(p)[0] for _, p in picks])
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    mid, half = (lo + hi) / 2, (hi - lo).max() / 2
    for k, (t, path) in enumerate(picks):
        ax = fig.add_subplot(1, n + 1, k + 1, projection="3d")
        pts, conn = centreline(path)
        cmap = plt.get_cmap("viridis")
        for j, (a, b) in enumerate(conn):
            ax.plot(*zip(pts[a], pts[b]), color=cmap(j / max(1, len(conn) - 1)), lw=3,
                    solid_capstyle="round")
        for d in range(3):
            getattr(ax, "set_" + "xyz"[d] + "lim")(mid[d] - half, mid[d] + half)
        ax.set_box_aspect((1, 1, 1))
        ax.set_title(f"t = {t:.3g} s", fontsize=9)
        ax.tick_params(labelsize=6)
    h = history(out)
    ax = fig.add_subplot(1, n + 1, n + 1)
    x = h["time"] * turns_per_s if turns_per_s else h["time"]
    ax.plot(x, h[body + ".end.mz"] * 1e3, label="end moment mz (mN m)")
    fn = body + "~" + body + ".fn"
    if fn in h:
        ax.plot(x, h[fn], label="self-contact force (N)")
    ax.set_xlabel("end rotation (turns)" if turns_per_s else "time (s)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=80)


if __name__ == "__main__":
    main()
