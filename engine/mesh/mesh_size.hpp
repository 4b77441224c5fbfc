// How large a mesh will be before it is made or read (issue 14, defect 3):
// the counts of a generator's mesh from its MeshDef, and the counts a VTK
// file declares in its head, so that a model larger than memory is refused
// with its estimate instead of failing in an allocation (or being killed).
#pragma once

#include <optional>
#include <string>

#include "mesh/mesh.hpp"
#include "scene/scene_def.hpp"

namespace impact {

struct MeshSize {
  double nodes = 0, elements = 0;  // doubles: a request may be far beyond int
};

// The counts generate_mesh(def, type) would make (exact for box and
// rectangle, the O-grid counts of generator_support.hpp for the others, an
// upper bound for the half disc and the tet4 sphere).
MeshSize generated_size(const MeshDef& def, ElementType type);

// The counts a .vtu (NumberOfPoints / NumberOfCells of its Piece elements)
// or a legacy .vtk (its POINTS and CELLS lines) declares within its first
// 64 KiB, before VTK allocates for them; nothing when none is found there
// (a .msh's counts are checked against its size by its own reader).
std::optional<MeshSize> declared_size(const std::string& path);

}  // namespace impact
