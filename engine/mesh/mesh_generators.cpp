// In-scene mesh generators (SCENE.md "Mesh generators").
//
// box / rectangle: structured grids, nodes numbered x fastest, then y, then z;
// elements in the same order. No merging is needed, every node is made once.
//
// cylinder / disc: an O-grid cross-section (below), extruded along the axis
// for the cylinder. The O-grid has no degenerate element (no element with a
// node on the axis shared by a fan of wedges), which a polar grid would have.
// sphere: its 3D analogue, the cubed-sphere O-grid (make_sphere; tet4: each
// hex into 24 tets, split_hexes_with_centres): a central
// block with bulged faces and six frusta out to the sphere.
//
// O-grid of radius R for "radial: nr" (nr cells from the centre to the rim):
//
//   k = max(1, floor(nr / 2))   cells from the centre to a side of the central
//                               block (the block has 2k x 2k cells)
//   m = max(1, nr - k)          cells across the ring, block side -> circle
//   a = s R, s = clamp(0.9 k / (k + m), 0.4, 0.45)   half-width of the block
//
// so that along a radius there are nr cells of about R / nr (nr = 1 is made
// as nr = 2: the block needs 2 x 2 cells so that the centre, and the half
// disc's axis x = 0, is a grid line). Cells per cross-section:
// (2k)^2 + 4 (2k m) = 3 nr^2 for even nr, close to the pi nr^2 of a polar
// grid of nr rings. The rim has 8k straight segments of angle pi / (4k).
// For radial 8: k = 4, m = 4, 64 + 128 = 192 cells and 209 nodes per layer.
//
// Central block side. The east side (x > 0) is, for t in [-1, 1],
//   S(t) = (1 - b) (a, a t) + b sqrt(2) a (cos(t pi/4), sin(t pi/4)),  b = 0.4,
// a blend of the square's side and the arc through the square's corners
// (a, +-a); the other three sides are S rotated by 90, 180, 270 degrees
// (rotations by quarter turns swap and negate coordinates: exact in floating
// point). The bulge b moves the block's corner angle from 90 towards 120
// degrees and the ring's from 135 towards 120, which is what sets the worst
// element. The block's interior is the Coons (transfinite) patch of its four
// sides over (u, v) in [-1, 1]^2 on a uniform 2k x 2k grid:
//   X(u, v) = (1-fu) W(v) + fu E(v) + (1-fv) Sth(u) + fv N(u)
//             - [(1-fu)(1-fv) X(-1,-1) + fu (1-fv) X(1,-1)
//                + (1-fu) fv X(-1,1) + fu fv X(1,1)],   fu = (1+u)/2, fv = (1+v)/2,
// E(v) = S(v), N(u) = rot90(S(-u)), W(v) = rot180(S(-v)), Sth(u) = rot270(S(u)).
//
// Ring. Four blocks; the east one has tangential parameter t = (j - k) / k
// (2k cells) and radial r = l / m (m cells), and its points are the linear
// blend from the block side to the rim at equal angles,
//   P(t, r) = (1 - r) S(t) + r R (cos(t pi/4), sin(t pi/4));
// the others are rotations of it.
//
// Choice of s and b (measured over nr = 1..40 on the four-corner Jacobians of
// each quad): worst min/max corner det 0.40 (nr = 1, 2; above 0.6 from
// nr = 6), worst scaled Jacobian 0.80, shortest edge >= 0.73 R / nr, longest
// <= 2.3 R / nr (odd nr = 3), largest/smallest cell area <= 2.5. Rejected: the
// straight square (b = 0), whose 135-degree ring corners give 0.29 at nr = 1, 2;
// larger b (0.5 and up), which skews the block's corner cells (scaled
// Jacobian 0.69 and falling with nr); s = 0.5-0.6, which shortens the radial
// ring edges along the diagonal (R - sqrt(2) a over m cells: 0.59 R / nr at
// s = 0.5, 0.30 R / nr at s = 0.6) and so the stable time step.
//
// Block seams: every block makes its own nodes and a tolerance merge
// (NodeMerger) joins coincident ones, so seam nodes exist once; numbering is
// by first appearance (central block, then east, north, west, south ring blocks),
// which is deterministic. Coordinates within 1e-12 R of zero are snapped to
// +0.0 so that the axis nodes are exactly on the axis.
#include "mesh/mesh_generators.hpp"

#include "mesh/generator_support.hpp"

namespace impact {

Mesh generate_mesh(const MeshDef& def, ElementType type) {
  if (def.generate == "box") return generators::make_box(def, type);
  if (def.generate == "rectangle") return generators::make_rectangle(def, type);
  if (def.generate == "cylinder") return generators::make_cylinder(def, type);
  if (def.generate == "disc") return generators::make_disc(def, type);
  if (def.generate == "sphere") return generators::make_sphere(def, type);
  if (def.generate == "rod") {
    generators::fail(
        def, "generator '" + def.generate +
                 "' is not available yet (available: box, rectangle, cylinder, disc, sphere)");
  }
  generators::fail(def, "unknown generator '" + def.generate +
                            "' (available: box, rectangle, cylinder, disc, sphere)");
}

}  // namespace impact
