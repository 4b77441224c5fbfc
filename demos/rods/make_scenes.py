#!/usr/bin/python3
"""Writes the rod demos' scenes (their centrelines are point lists).

Usage: /usr/bin/python3 demos/rods/make_scenes.py [DIR]   (default: this folder)

plectoneme.yaml: a soft rod (E 10 MPa, r 1 mm, L 0.1 m, 40 cells) whose
stress-free shape is a clamped-clamped arch, y = a (1 - cos(2 pi z / D)) / 2
for z in [0, D], D = 0.6 L, with a set so that the arc is L long: both end
tangents lie along z. The start is clamped; the end is held in place and
turned about z at 1 turn/s for 4 s. The arch writhes out of its plane,
closes into a loop that touches itself (the first self-contact, about 1.1
turns) and winds into a plectoneme, with friction 0.3.

trefoil.yaml: an open trefoil (overhand) knot of the same rod, 80 cells,
0.121 m: the trefoil curve (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t)
scaled by s = 2.5 mm, cut open at its outer lobe (t from pi + 0.2 to
3 pi - 0.2: the ends 4 mm apart), with 25 mm straight tails that leave the
cut outwards (-y), each leaning 27 degrees to its own side. The strands of
the scaled curve are at least 1.21 s apart (3 mm, against 2r = 2 mm). The
tails' ends are pulled apart along the curve's direction at the cut,
+-p'(pi), at 2 cm/s each for 2 s: the knot tightens, with friction 0.3.
"""
import math
import os
import sys


def resample(pts, n):
    """n + 1 points equally spaced in arc length along the polyline pts."""
    s = [0.0]
    for a, b in zip(pts, pts[1:]):
        s.append(s[-1] + math.dist(a, b))
    out, j = [], 0
    for i in range(n + 1):
        target = s[-1] * i / n
        while j < len(pts) - 2 and s[j + 1] < target:
            j += 1
        f = (target - s[j]) / (s[j + 1] - s[j])
        out.append([pts[j][k] + f * (pts[j + 1][k] - pts[j][k]) for k in range(3)])
    return out, s[-1]


def points_yaml(pts):
    return ", ".join("[" + ", ".join("%.9g" % c for c in p) + "]" for p in pts)


def arch(length, span, n):
    def polyline(a, m=20000):
        return [[0.0, a / 2 * (1 - math.cos(2 * math.pi * k / m)), span * k / m] for k in range(m + 1)]

    lo, hi = 0.0, length  # bisect the amplitude for the arc length
    for _ in range(80):
        a = (lo + hi) / 2
        if resample(polyline(a, 4000), 1)[1] < length:
            lo = a
        else:
            hi = a
    return resample(polyline(a), n)[0]


def trefoil(scale, tail, n, gap=0.2, m=20000):
    def p(t):
        return [scale * (math.sin(t) + 2 * math.sin(2 * t)),
                scale * (math.cos(t) - 2 * math.cos(2 * t)), -scale * math.sin(3 * t)]

    t0, t1 = math.pi + gap, 3 * math.pi - gap
    knot = [p(t0 + (t1 - t0) * k / m) for k in range(m + 1)]
    # The tails leave the cut outwards (-y, away from the knot), each
    # leaning 27 degrees towards its own side of the cut (along +-p'(pi),
    # the curve's direction there), so that they part.
    tangent = [knot[1][k] - knot[-2][k] for k in range(3)]
    norm = math.sqrt(sum(c * c for c in tangent))
    tangent = [c / norm for c in tangent]

    def leave(side):
        d = [side * 0.5 * tangent[k] for k in range(3)]
        d[1] -= 1.0
        norm = math.sqrt(sum(c * c for c in d))
        return [c / norm for c in d]

    d0, d1 = leave(1), leave(-1)
    steps = 200
    start = [[knot[0][k] + tail * (steps - i) / steps * d0[k] for k in range(3)] for i in range(steps)]
    end = [[knot[-1][k] + tail * (i + 1) / steps * d1[k] for k in range(3)] for i in range(steps)]
    pts, length = resample(start + knot + end, n)
    return pts, tangent, length


HEAD = """materials:
  soft: {model: elastic, young: 1.0e7, poisson: 0.3, density: 1000}
bodies:
  - name: rod
    type: deformable
    material: soft
    element: rod
    section: {radius: 0.001}
    mesh: {generate: rod, points: [%s]}
contacts:
  - {pair: [rod, rod], friction: 0.3}
"""


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    turns_per_s = 1.0
    with open(os.path.join(out, "plectoneme.yaml"), "w") as f:
        f.write("# Written by make_scenes.py (its docstring says what this is).\n")
        f.write("title: a twisted arch writhes into a plectoneme\nend_time: 4.0\n")
        f.write(HEAD % points_yaml(arch(0.1, 0.06, 40)))
        f.write("""boundary_conditions:
  - nodes: {body: rod, group: start}
    fix: [x, y, z, rx, ry, rz]
  - nodes: {body: rod, group: end}
    velocity: [0, 0, 0]
    angular_velocity: [0, 0, %.12g]
output:
  frames: 40
  history_interval: 0.01
  probes:
    - {nodes: {body: rod, group: end}, quantity: reaction}
    - {pair: [rod, rod], quantity: normal_force}
""" % (2 * math.pi * turns_per_s))
    pts, tangent, length = trefoil(0.0025, 0.025, 80)
    v = 0.02
    with open(os.path.join(out, "trefoil.yaml"), "w") as f:
        f.write("# Written by make_scenes.py (its docstring says what this is).\n")
        f.write("# The rod is %.4g m long.\n" % length)
        f.write("title: an open trefoil knot pulled tight\nend_time: 2.0\n")
        f.write(HEAD % points_yaml(pts))
        f.write("""boundary_conditions:
  - nodes: {body: rod, group: start}
    velocity: [%s]
  - nodes: {body: rod, group: end}
    velocity: [%s]
output:
  frames: 40
  history_interval: 0.01
  probes:
    - {nodes: {body: rod, group: end}, quantity: reaction}
    - {pair: [rod, rod], quantity: normal_force}
""" % (", ".join("%.9g" % (v * c) for c in tangent), ", ".join("%.9g" % (-v * c) for c in tangent)))


if __name__ == "__main__":
    main()
