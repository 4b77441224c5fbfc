// The nodes a boundary condition or probe selects: a box or a node group.
#include <algorithm>

#include "setup/setup_parts.hpp"

namespace impact {

std::vector<int> select_nodes(const Model& m, const NodeSelectDef& sel,
                              const std::vector<std::map<std::string, std::vector<int>>>& groups) {
  const int b = m.body_index(sel.body);
  if (b < 0) throw SceneError(sel.where, "unknown body '" + sel.body + "'");
  const Body& body = m.bodies[b];
  if (body.type == BodyType::rigid)
    throw SceneError(sel.where, "body '" + sel.body +
                                    "' is rigid: it moves as a whole, give its motion (free, fixed "
                                    "or {velocity: [..]}) instead of boundary conditions");
  if (body.type != BodyType::deformable)
    throw SceneError(sel.where, "body '" + sel.body + "' has no nodes (it is a " +
                                    std::string(body_type_name(body.type)) + ")");
  std::vector<int> out;
  if (sel.has_box) {
    // Inclusive, with a tolerance of 1e-9 of the body's size so that a box
    // face written at a mesh coordinate catches the nodes on it.
    Vec3 lo = m.info.X[body.first_node], hi = lo;
    for (int i = body.first_node; i < body.first_node + body.node_count; ++i) {
      lo = lo.cwiseMin(m.info.X[i]);
      hi = hi.cwiseMax(m.info.X[i]);
    }
    const double tol = 1e-9 * std::max((hi - lo).norm(), 1e-30);
    for (int i = body.first_node; i < body.first_node + body.node_count; ++i) {
      const Vec3& p = m.info.X[i];
      bool in = true;
      for (int k = 0; k < 3; ++k)
        in = in && p[k] >= sel.box_min[k] - tol && p[k] <= sel.box_max[k] + tol;
      if (in) out.push_back(i);
    }
  } else {
    const auto& g = groups[b];
    auto it = g.find(sel.group);
    if (it == g.end()) {
      std::string names;
      for (const auto& [k, v] : g) names += (names.empty() ? "" : ", ") + k;
      throw SceneError(sel.where, "body '" + sel.body + "' has no node group '" + sel.group +
                                      "' (groups: " + (names.empty() ? "none" : names) + ")");
    }
    for (int i : it->second) out.push_back(body.first_node + i);
  }
  if (out.empty()) throw SceneError(sel.where, "selects no nodes of body '" + sel.body + "'");
  return out;
}

}  // namespace impact
