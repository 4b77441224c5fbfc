// A body's boundary facets (broadphase/boundary_extraction.hpp) in
// body-local node ids: the surface that body contact searches, that a
// rigid ball meets between nodes, and that penalty springs' areas come from.
#pragma once

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "boundary_extraction.hpp"
#include "model/model.hpp"

namespace impact {

// The broadphase's name of a mesh's element topology (for its boundary).
inline broadphase::VolumeType boundary_type(ElementType t) {
  switch (t) {
    case ElementType::hex8:
      return broadphase::VolumeType::hex8;
    case ElementType::quad4:
      return broadphase::VolumeType::quad4;
    case ElementType::tet4:
      return broadphase::VolumeType::tet4;
    case ElementType::tri3:
      return broadphase::VolumeType::tri3;
  }
  return broadphase::VolumeType::hex8;
}

// The boundary facets of a body's live elements (ElementBatch::live: an
// eroded element has no faces, and the faces it shared are exposed), in
// body-local node ids (one element family per body).
inline broadphase::Surface body_boundary(const Model& m, const Body& body) {
  std::vector<int> conn;
  ElementType type = ElementType::hex8;
  for (int bi : body.batches) {
    const ElementBatch& b = m.batches[bi];
    type = b.type;
    for (int e = 0; e < b.size(); ++e) {
      if (!b.live(e)) continue;
      for (int k = 0; k < b.npe; ++k) conn.push_back(b.conn[e * b.npe + k] - body.first_node);
    }
  }
  return broadphase::extract_boundary(boundary_type(type), conn);
}

// The facets of a body that a rigid ball of radius R meets between their
// nodes (ContactPair::ball_facets, detect_contacts.cpp): those wider than
// the ball (corner 0 to the farthest corner, reference mesh).
inline std::vector<std::array<int, 4>> ball_facets(const Model& m, const Body& body, double R) {
  std::vector<std::array<int, 4>> out;
  for (const auto& f : body_boundary(m, body).facets) {
    double reach = 0;
    for (int k = 1; k < 4 && f[k] >= 0; ++k)
      reach = std::max(reach,
                       (m.info.X[body.first_node + f[k]] - m.info.X[body.first_node + f[0]]).norm());
    if (reach > R) out.push_back(f);
  }
  return out;
}

// The nodes on a body's live boundary (global ids, ascending), without the
// fully constrained ones when `movable_only`: the contact candidates of an
// eroding body after its surface changed (ContactPair::candidates).
inline std::vector<int> boundary_nodes(const Model& m, const Body& body, bool movable_only) {
  std::vector<int> out;
  for (int local : broadphase::surface_nodes(body_boundary(m, body))) {
    const int i = body.first_node + local;
    const auto& c = m.info.constraint[i];
    if (!movable_only || !(c[0] && c[1] && c[2])) out.push_back(i);
  }
  return out;
}

// The diagonal of a body's bounding box at t = 0 (its size), 0 without nodes.
inline double reference_size(const Model& m, const Body& b) {
  if (b.node_count == 0) return 0.0;
  Vec3 lo = m.info.X[b.first_node], hi = lo;
  for (int i = b.first_node; i < b.first_node + b.node_count; ++i) {
    lo = lo.cwiseMin(m.info.X[i]);
    hi = hi.cwiseMax(m.info.X[i]);
  }
  return (hi - lo).norm();
}

namespace detail {
inline std::string overlap_number(double v) {
  char t[32];
  std::snprintf(t, sizeof t, "%.4g", v);
  return std::string(t);
}
inline std::string overlap_point(const Vec3& x) {
  std::string out = "(";
  out += overlap_number(x.x());
  out += ", ";
  out += overlap_number(x.y());
  out += ", ";
  out += overlap_number(x.z());
  out += ')';
  return out;
}
// "`count` `what`s of body 'b' is/are inside 'other' at t = 0, up to D m
// deep (`deepest`); the tolerance ...".
inline std::string overlap_text(const Body& body, const std::string& other, int count,
                                const std::string& what, const std::string& deepest, double depth,
                                double tol) {
  std::string out = std::to_string(count);
  out += ' ';
  out += what;
  if (count != 1) out += 's';
  out += " of body '";
  out += body.name;
  out += count == 1 ? "' is inside '" : "' are inside '";
  out += other;
  out += "' at t = 0, up to ";
  out += overlap_number(depth);
  out += " m deep (";
  out += deepest;
  out += "); the tolerance is ";
  out += overlap_number(tol);
  out +=
      " m (1e-6 of the size): place the bodies apart, or give the contact "
      "allow_initial_penetration: true to run it so";
  return out;
}
}  // namespace detail

// The message of a contact refused for an overlap at t = 0 (issue 14,
// defect 10): `count` nodes of `body` inside `other`, the deepest `node`
// (global id) `depth` m in, against the tolerance `tol`.
inline std::string initial_overlap_text(const Model& m, const Body& body, const std::string& other,
                                        int count, int node, double depth, double tol) {
  std::string deepest = "node ";
  deepest += std::to_string(node - body.first_node);
  deepest += " at ";
  deepest += detail::overlap_point(m.info.X[node]);
  return detail::overlap_text(body, other, count, "node", deepest, depth, tol);
}

// The same for a rod's centreline segments (its elements) inside a ball:
// `count` segments, the deepest `element` (the body's element number, its
// nodes global ids a and b), its point nearest the ball's centre `point`.
inline std::string initial_segment_overlap_text(const Body& body, const std::string& other,
                                                int count, int element, int a, int b,
                                                const Vec3& point, double depth, double tol) {
  std::string deepest = "element ";
  deepest += std::to_string(element);
  deepest += ", between nodes ";
  deepest += std::to_string(a - body.first_node);
  deepest += " and ";
  deepest += std::to_string(b - body.first_node);
  deepest += ", its point nearest the centre at ";
  deepest += detail::overlap_point(point);
  return detail::overlap_text(body, other, count, "segment", deepest, depth, tol);
}

// True when some element of the body can erode.
inline bool body_erodes(const Model& m, const Body& body) {
  for (int bi : body.batches)
    if (m.batches[bi].erodes()) return true;
  return false;
}

}  // namespace impact
