// Boundary facets of a volume mesh given as a connectivity array: the element
// faces (3D) or edges (2D) that belong to exactly one element, oriented
// outward. This is what the contact search runs on.
#pragma once

#include <span>

#include "surface.hpp"

namespace impact::broadphase {

// Element families, node order as in VTK (the engine's order):
//   hex8  = VTK_HEXAHEDRON: 0-1-2-3 counter-clockwise seen from the top face 4-5-6-7,
//   tet4  = VTK_TETRA: (p1-p0) x (p2-p0) . (p3-p0) > 0,
//   quad4 = VTK_QUAD and tri3 = VTK_TRIANGLE, counter-clockwise in the x-y plane.
// Elements must be positively oriented (positive Jacobian): the face tables
// give outward facets only then. Mirrored (inverted) elements give inward ones.
enum class VolumeType { hex8, tet4, quad4, tri3 };

int nodes_per_element(VolumeType t);

// The local faces (3D) or edges (2D) of an element family, each as 4 local
// corner ids padded with -1, in the order (and orientation) extract_boundary
// uses.
std::span<const Facet> local_faces(VolumeType t);

// Facets are listed by element, then by local face number, so the output
// depends only on the connectivity. facet_element and facet_side are filled.
// Throws std::invalid_argument on a connectivity whose size is not a multiple
// of nodes_per_element(type), on negative node ids, or on a face shared by
// more than two elements (not a manifold mesh).
Surface extract_boundary(VolumeType type, std::span<const int> connectivity);

}  // namespace impact::broadphase
