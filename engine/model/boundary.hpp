// A body's boundary facets (broadphase/boundary_extraction.hpp) in
// body-local node ids: the surface that body contact searches, that a
// rigid ball meets between nodes, and that penalty springs' areas come from.
#pragma once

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

// The boundary facets of a body's elements, in body-local node ids (one
// element family per body).
inline broadphase::Surface body_boundary(const Model& m, const Body& body) {
  std::vector<int> conn;
  ElementType type = ElementType::hex8;
  for (int bi : body.batches) {
    type = m.batches[bi].type;
    for (int n : m.batches[bi].conn) conn.push_back(n - body.first_node);
  }
  return broadphase::extract_boundary(boundary_type(type), conn);
}

}  // namespace impact
