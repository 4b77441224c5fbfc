// In-scene mesh generators (SCENE.md "Mesh generators"): box, cylinder
// (O-grid hex8, no degenerate elements), rectangle and disc (quad4); box
// and sphere also as tet4, rectangle as tri3.
#pragma once

#include "mesh/mesh.hpp"
#include "scene/scene_def.hpp"

namespace impact {

// Builds the mesh that `def` describes with elements of family `type`.
// Throws SceneError (naming def.where) when the generator does not make that
// family or a size is out of range.
Mesh generate_mesh(const MeshDef& def, ElementType type);

}  // namespace impact
