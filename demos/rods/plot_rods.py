#!/usr/bin/python3
"""Charts of a rod demo (plectoneme.yaml, trefoil.yaml).

Usage: /usr/bin/python3 demos/rods/plot_rods.py OUT PNG BODY NPANELS [TURNS_PER_S | zoom=HALF]

Draws the rod BODY's centreline (the points of the VTK_LINE cells of
OUT/BODY.pvd's frames) in 3D at NPANELS frames spread evenly over the run,
each segment a thick line coloured by its place along the rod (zoom=HALF:
each panel a cube of half-width HALF m round the middle third of the
rod's nodes, where a knot sits; else one cube round every frame), and a last
panel from OUT/history.csv: with TURNS_PER_S (a twisted rod), the end's
twisting moment BODY.end.mz and the self-contact's normal force
(BODY~BODY.fn) against the end's turns (time x TURNS_PER_S); without it (a
pulled rod), the pulling force |BODY.end.f| and the self-contact's normal
force against time. Needs Debian's matplotlib and the vtk module
(/usr/bin/python3).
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
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    out, png, body = sys.argv[1], sys.argv[2], sys.argv[3]
    n = int(sys.argv[4])
    extra = sys.argv[5] if len(sys.argv) > 5 else ""
    zoom = float(extra[5:]) if extra.startswith("zoom=") else None
    turns_per_s = float(extra) if extra and zoom is None else None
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
        c, w = mid, half
        if zoom:
            k3 = len(pts) // 3
            c, w = pts[k3:len(pts) - k3].mean(axis=0), zoom
        for d in range(3):
            getattr(ax, "set_" + "xyz"[d] + "lim")(c[d] - w, c[d] + w)
        ax.set_box_aspect((1, 1, 1))
        ax.set_title(f"t = {t:.3g} s", fontsize=9)
        ax.tick_params(labelsize=6)
    h = history(out)
    ax = fig.add_subplot(1, n + 1, n + 1)
    fn = body + "~" + body + ".fn"
    if turns_per_s:
        x = h["time"] * turns_per_s
        ax.plot(x, h[body + ".end.mz"] * 1e3, label="end moment mz (mN m)")
        ax.set_xlabel("end rotation (turns)")
    else:
        x = h["time"]
        pull = np.sqrt(sum(h[body + ".end.f" + c] ** 2 for c in "xyz"))
        ax.plot(x, pull, label="pulling force (N)")
        ax.set_xlabel("time (s)")
    if fn in h:
        ax.plot(x, h[fn], label="self-contact normal force (N)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=80)


if __name__ == "__main__":
    main()
