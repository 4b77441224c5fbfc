#!/usr/bin/python3
"""One frame of a run drawn headless, as a PNG (matplotlib, no display).

Usage: /usr/bin/python3 demos/plot_frame.py OUT PNG [--time T] [--field NAME]
           [--bodies A,B,..] [--view ELEV,AZIM] [--range LO,HI] [--title TEXT]

Reads OUT/BODY.pvd for every body that wrote frames (or those of
--bodies), takes the frame nearest to time T (default: the last), and
draws each body's outer surface (the faces towards the viewer) coloured by the point or cell array NAME
(default: the magnitude of `velocity`; a vector array is drawn as its
magnitude): 3D bodies as their boundary faces in perspective (painter's
order, shaded, VIEW elevation and azimuth in degrees, default 25,-60), 2D bodies
(quad4 and tri3 in the x-y plane) as their cells, rods as thick lines. A
colour bar names the array and its range over the drawn bodies (or
LO..HI, beyond which the colours saturate). Needs
Debian's matplotlib and the vtk module (/usr/bin/python3). ParaView shows
the same frames interactively (OUT/BODY.pvd).
"""
import argparse
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402


def frames(pvd):
    text = open(pvd).read()
    return [(float(t), os.path.join(os.path.dirname(pvd), f))
            for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text)]


def surface(path, field):
    """The body's outer surface: (points, faces as index lists, face values, 2D?, rod?)."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    grid = r.GetOutput()
    pts = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    types = {grid.GetCellType(k) for k in range(grid.GetNumberOfCells())}
    rod = types <= {vtk.VTK_LINE, vtk.VTK_POLY_LINE}
    flat = types <= {vtk.VTK_QUAD, vtk.VTK_TRIANGLE}
    if rod or flat:
        cells, data = grid, grid
    else:
        f = vtk.vtkDataSetSurfaceFilter()
        f.SetInputData(grid)
        f.PassThroughCellIdsOn()
        f.Update()
        cells = data = f.GetOutput()
        pts = vtk_to_numpy(cells.GetPoints().GetData()).astype(float)
    faces = []
    for k in range(cells.GetNumberOfCells()):
        ids = cells.GetCell(k).GetPointIds()
        faces.append([ids.GetId(i) for i in range(ids.GetNumberOfIds())])

    def values(arrays, per_cell):
        a = arrays.GetArray(field)
        if a is None:
            return None
        v = vtk_to_numpy(a).astype(float)
        if v.ndim > 1:
            v = np.linalg.norm(v, axis=1)
        return v if per_cell else np.array([v[f].mean() for f in faces])

    v = values(data.GetCellData(), True)
    if v is None:
        v = values(data.GetPointData(), False)
    if v is None:
        v = np.zeros(len(faces))
    return pts, faces, v, flat, rod


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("png")
    ap.add_argument("--time", type=float)
    ap.add_argument("--field", default="velocity")
    ap.add_argument("--bodies")
    ap.add_argument("--view", default="25,-60")
    ap.add_argument("--range")
    ap.add_argument("--title")
    a = ap.parse_args()
    names = a.bodies.split(",") if a.bodies else sorted(
        f[:-4] for f in os.listdir(a.out) if f.endswith(".pvd"))
    drawn, t_drawn = [], None
    for name in names:
        fr = frames(os.path.join(a.out, name + ".pvd"))
        if not fr:
            continue
        t, path = min(fr, key=lambda f: abs(f[0] - a.time)) if a.time is not None else fr[-1]
        t_drawn = t
        drawn.append((name,) + surface(path, a.field))
    if not drawn:
        raise SystemExit(f"plot_frame: no frames under {a.out}")
    lo = min(d[3].min() for d in drawn)
    hi = max(d[3].max() for d in drawn)
    if a.range:
        lo, hi = (float(x) for x in a.range.split(","))
    norm = matplotlib.colors.Normalize(lo, hi if hi > lo else lo + 1)
    cmap = plt.get_cmap("viridis")
    flat = all(d[4] for d in drawn)
    fig = plt.figure(figsize=(6.4, 5.2))
    ax = fig.add_subplot(111) if flat else fig.add_subplot(111, projection="3d")
    allp = np.vstack([d[1] for d in drawn])
    for name, pts, faces, v, is_flat, is_rod in drawn:
        colours = cmap(norm(v))
        if is_rod:
            for f, c in zip(faces, colours):
                xyz = pts[f]
                if flat:
                    ax.plot(xyz[:, 0], xyz[:, 1], color=c, lw=3)
                else:
                    ax.plot(xyz[:, 0], xyz[:, 1], xyz[:, 2], color=c, lw=3)
        elif flat:
            ax.add_collection(PolyCollection([pts[f][:, :2] for f in faces], facecolors=colours,
                                             edgecolors="k", linewidths=0.1))
        else:
            # Lambert shading from the viewer's side, so the shape reads.
            elev, azim = (np.radians(float(x)) for x in a.view.split(","))
            eye = np.array([np.cos(elev) * np.cos(azim), np.cos(elev) * np.sin(azim), np.sin(elev)])
            # Faces turned away from the viewer are left out (the surface's
            # faces are ordered outwards, as the cells are), so the painter's
            # order of the rest cannot put a back face in front.
            shown, shades = [], []
            for k, f in enumerate(faces):
                p = pts[f]
                n = np.cross(p[1] - p[0], p[2] - p[1])
                norm_n = np.linalg.norm(n)
                facing = n @ eye / norm_n if norm_n > 0 else 1.0
                if facing < 0:
                    continue
                shown.append(f)
                c = colours[k].copy()
                c[:3] *= 0.55 + 0.45 * facing
                shades.append(c)
            faces, colours = shown, np.array(shades).reshape(-1, 4)
            ax.add_collection3d(Poly3DCollection([pts[f] for f in faces], facecolors=colours,
                                                 edgecolors=(0, 0, 0, 0.15), linewidths=0.1))
    lo_p, hi_p = allp.min(axis=0), allp.max(axis=0)
    mid, half = (lo_p + hi_p) / 2, (hi_p - lo_p).max() / 2 * 1.05
    if flat:
        ax.set_xlim(mid[0] - half, mid[0] + half)
        ax.set_ylim(mid[1] - half, mid[1] + half)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
    else:
        for d in range(3):
            getattr(ax, "set_" + "xyz"[d] + "lim")(mid[d] - half, mid[d] + half)
        ax.set_box_aspect((1, 1, 1))
        elev, azim = (float(x) for x in a.view.split(","))
        ax.view_init(elev, azim)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_zlabel("z (m)")
    ax.tick_params(labelsize=7)
    sm = matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(sm, ax=ax, shrink=0.7, extend="max" if a.range else "neither", label=a.field + (" (magnitude)" if a.field in
                                                         ("velocity", "displacement") else ""))
    ax.set_title(a.title or f"{', '.join(d[0] for d in drawn)} at t = {t_drawn:.4g} s", fontsize=9)
    fig.tight_layout()
    fig.savefig(a.png, dpi=90)


if __name__ == "__main__":
    main()
