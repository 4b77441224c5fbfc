// A body's mesh as the engine receives it: nodes, one element family and the
// connectivity, plus named node groups. Generators (mesh_generators.hpp) and,
// later, file readers produce it; the model builder turns it into batches.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace impact {

using Vec3 = Eigen::Vector3d;

// Element topologies (the mesh's cells; hex8_full is a hex8 mesh run with
// another integration rule, ElementBatch::points). Node order follows VTK:
// hex8 = VTK_HEXAHEDRON (bottom face 0-1-2-3 counter-clockwise seen from +z,
// i.e. right-handed so that the Jacobian is positive, top face 4-7 above it),
// quad4 = VTK_QUAD counter-clockwise in the x-y plane, tet4 = VTK_TETRA with
// (x1 - x0) x (x2 - x0) . (x3 - x0) > 0, tri3 = VTK_TRIANGLE counter-clockwise
// in the x-y plane.
enum class ElementType { hex8, quad4, tet4, tri3 };

inline int nodes_per_element(ElementType t) {
  switch (t) {
    case ElementType::hex8:
      return 8;
    case ElementType::quad4:
      return 4;
    case ElementType::tet4:
      return 4;
    case ElementType::tri3:
      return 3;
  }
  return 0;
}
// The stiffness hourglass form's generalised forces per one-point element
// (Flanagan & Belytschko 1981: 4 modes x 3 components for hex8, 1 x 2 for
// quad4); the simplices have no hourglass modes.
inline int hourglass_state_size(ElementType t) {
  return t == ElementType::hex8 ? 12 : t == ElementType::quad4 ? 2 : 0;
}
inline const char* element_name(ElementType t) {
  switch (t) {
    case ElementType::hex8:
      return "hex8";
    case ElementType::quad4:
      return "quad4";
    case ElementType::tet4:
      return "tet4";
    case ElementType::tri3:
      return "tri3";
  }
  return "?";
}
// 2D topologies live in the x-y plane.
inline bool is_planar(ElementType t) { return t == ElementType::quad4 || t == ElementType::tri3; }

struct Mesh {
  std::vector<Vec3> nodes;  // 2D meshes keep z = 0
  ElementType type = ElementType::hex8;
  std::vector<int> connectivity;  // nodes_per_element(type) entries per element
  std::map<std::string, std::vector<int>> node_groups;

  int element_count() const {
    return static_cast<int>(connectivity.size()) / nodes_per_element(type);
  }
  int node_count() const { return static_cast<int>(nodes.size()); }
};

}  // namespace impact
