// The memory a model takes, estimated before it is built (issue 14, defect
// 3): a scene whose model would not fit in this machine's memory is refused
// at load with the estimate, instead of ending in std::bad_alloc or in the
// kernel's out-of-memory kill. `impact check` prints the same figure.
#pragma once

#include <string>
#include <vector>

#include "mesh/mesh.hpp"
#include "model/model.hpp"
#include "scene/scene_def.hpp"

namespace impact {

// The peak resident bytes of `impact run` for a model, measured (release
// build, one thread, a box or rectangle alone, the 20 MiB of an empty
// model subtracted; 64^3 and 512 x 512 x 1 boxes separate the node's share
// from the element's): 540 bytes a node (nodal state, constraints, the
// node-to-corner lists), and per element hex8 930, hex8_full 2370, tet4 500,
// quad4 470, tri3 390 (corner slots, reference geometry, the points'
// stress and state). A contact pair reserves one ContactPoint per node of
// its bodies (run/simulation.cpp). Measured peaks of other sizes agree to
// within 5%. Since 2026-12-21 less the 32-bit corner ids and, but for the
// stiffness hourglass form, its state (memory_estimate.cpp).
double element_bytes(ElementType type, int points, bool stiffness_hourglass);
inline constexpr double kNodeBytes = 540;
// The same for a built model (what `impact check` prints).
double model_bytes(const Model& m);

// This machine's memory: the physical memory, or the cgroup (v2) limit of
// this process when it is lower. 0 when neither can be read.
double machine_memory_bytes();

// "68.2 GiB" / "512 MiB"
std::string memory_text(double bytes);

// Refuses (SceneError at the mesh of the largest body, naming the estimate
// and the machine's memory) a scene whose model, with the meshes it is
// built from, would not fit in memory. `meshes`: per body the meshes when
// they are known (after reading or generating: exact counts); empty before,
// when generated meshes are counted from their MeshDef and VTK files from
// the counts they declare.
void check_model_memory(const SceneDef& def, const std::vector<Mesh>& meshes = {});

}  // namespace impact
