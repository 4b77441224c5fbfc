#!/usr/bin/python3
"""A hex8 semi-cylinder as a legacy VTK file (no generator makes one): the
half disc below its diameter (x across, z up, the flat face at z = 0, the
centre at the origin) extruded along y over [0, length].

The section is a half O-grid, so that no element is degenerate: a core
rectangle [-a, a] x [-a, 0] (a = 0.5 R, 2n x n cells) and a ring of m
layers between the core's three lower sides (4n segments) and the
semicircle (4n equal arcs), each ring line straight from the core to the
circle. Usage: semi_cylinder_mesh.py OUT.vtk [R length n m ny]."""
import math
import sys

out = sys.argv[1]
R, length = (float(v) for v in (sys.argv[2:4] or [0.01, 0.02]))
n, m, ny = (int(v) for v in (sys.argv[4:7] or [3, 3, 10]))
a = 0.5 * R

# Section nodes: index -> (x, z); core grid then ring.
sec = []
core = {}
for j in range(n + 1):          # z from -a (j = 0) to 0 (j = n)
    for i in range(2 * n + 1):  # x from -a to a
        core[i, j] = len(sec)
        sec.append((-a + a * i / n, -a + a * j / n))
# The core's boundary path: up the left side reversed, i.e. from (-a, 0)
# down to (-a, -a), along the bottom to (a, -a), up to (a, 0).
path = [core[0, j] for j in range(n, 0, -1)] + [core[i, 0] for i in range(2 * n)] + \
       [core[2 * n, j] for j in range(0, n + 1)]
assert len(path) == 4 * n + 1
ring = {}
for k, p in enumerate(path):
    th = math.pi + math.pi * k / (4 * n)
    q = (R * math.cos(th), R * math.sin(th))
    ring[k, 0] = p
    for l in range(1, m + 1):
        w = l / m
        ring[k, l] = len(sec)
        x0, z0 = sec[p]
        sec.append(((1 - w) * x0 + w * q[0], (1 - w) * z0 + w * q[1]))
quads = []  # counter-clockwise in (x, z)
for j in range(n):
    for i in range(2 * n):
        quads.append((core[i, j], core[i + 1, j], core[i + 1, j + 1], core[i, j + 1]))
for k in range(4 * n):
    for l in range(m):
        quads.append((ring[k, l + 1], ring[k + 1, l + 1], ring[k + 1, l], ring[k, l]))


def area(q):
    s = 0.0
    for c in range(4):
        x0, z0 = sec[q[c]]
        x1, z1 = sec[q[(c + 1) % 4]]
        s += x0 * z1 - x1 * z0
    return 0.5 * s


quads = [q if area(q) > 0 else q[::-1] for q in quads]
ns = len(sec)
with open(out, "w") as f:
    f.write("# vtk DataFile Version 3.0\nsemi-cylinder\nASCII\nDATASET UNSTRUCTURED_GRID\n")
    f.write(f"POINTS {ns * (ny + 1)} double\n")
    for s in range(ny + 1):
        y = length * s / ny
        for x, z in sec:
            f.write(f"{x:.17g} {y:.17g} {z:.17g}\n")
    cells = len(quads) * ny
    f.write(f"CELLS {cells} {9 * cells}\n")
    for s in range(ny):
        for q in quads:
            # (x, z) counter-clockwise seen from +y is clockwise seen from -y:
            # the base quad at y_s listed so that its normal points to -y
            # (VTK_HEXAHEDRON: base counter-clockwise seen from the top).
            lo = [s * ns + v for v in q]
            hi = [(s + 1) * ns + v for v in q]
            f.write("8 " + " ".join(str(v) for v in lo[::-1] + hi[::-1]) + "\n")
    f.write(f"CELL_TYPES {cells}\n" + "12\n" * cells)
