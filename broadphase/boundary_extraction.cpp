#include "boundary_extraction.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace impact::broadphase {
namespace {

// Local faces with the node loop ordered so that the right-hand normal points
// out of a positively oriented element (checked on the unit element: for a
// loop a-b-c-d the normal is (c - a) x (d - b)). 2D edges a -> b follow the
// counter-clockwise boundary, so (t.y, -t.x) points out.
constexpr int kHexFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                 {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
constexpr int kTetFaces[4][4] = {{0, 2, 1, -1}, {0, 1, 3, -1}, {1, 2, 3, -1}, {0, 3, 2, -1}};
constexpr int kQuadEdges[4][4] = {{0, 1, -1, -1}, {1, 2, -1, -1}, {2, 3, -1, -1}, {3, 0, -1, -1}};
constexpr int kTriEdges[3][4] = {{0, 1, -1, -1}, {1, 2, -1, -1}, {2, 0, -1, -1}};

struct FaceTable {
  const int (*faces)[4];
  int count;
};

FaceTable face_table(VolumeType t) {
  switch (t) {
    case VolumeType::hex8: return {kHexFaces, 6};
    case VolumeType::tet4: return {kTetFaces, 4};
    case VolumeType::quad4: return {kQuadEdges, 4};
    case VolumeType::tri3: return {kTriEdges, 3};
  }
  return {kHexFaces, 0};
}

// A face identified by its sorted node ids (padding -1 sorts first and is
// the same for every face of one element family).
Facet sorted_key(Facet f) {
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace

std::span<const Facet> local_faces(VolumeType t) {
  static const auto table = [](const int (*f)[4], int n) {
    std::vector<Facet> v;
    for (int i = 0; i < n; ++i) v.push_back({f[i][0], f[i][1], f[i][2], f[i][3]});
    return v;
  };
  static const std::vector<Facet> hex = table(kHexFaces, 6), tet = table(kTetFaces, 4),
                                  quad = table(kQuadEdges, 4), tri = table(kTriEdges, 3);
  switch (t) {
    case VolumeType::hex8: return hex;
    case VolumeType::tet4: return tet;
    case VolumeType::quad4: return quad;
    case VolumeType::tri3: return tri;
  }
  return {};
}

int nodes_per_element(VolumeType t) {
  switch (t) {
    case VolumeType::hex8: return 8;
    case VolumeType::tet4: return 4;
    case VolumeType::quad4: return 4;
    case VolumeType::tri3: return 3;
  }
  return 0;
}

// Every element face once, sorted by its key: faces met once are boundary.
// Sorting (rather than a hash map) keeps the work and the result independent
// of hashing; n log n on a few million faces is well under a second and this
// runs once per body.
Surface extract_boundary(VolumeType type, std::span<const int> connectivity) {
  const int npe = nodes_per_element(type);
  if (connectivity.size() % static_cast<std::size_t>(npe) != 0)
    throw std::invalid_argument("extract_boundary: connectivity size " +
                                std::to_string(connectivity.size()) + " is not a multiple of " +
                                std::to_string(npe));
  for (int id : connectivity)
    if (id < 0) throw std::invalid_argument("extract_boundary: negative node id");

  const FaceTable table = face_table(type);
  const int elements = static_cast<int>(connectivity.size()) / npe;
  const int total = elements * table.count;

  std::vector<Facet> faces(static_cast<std::size_t>(total));
  std::vector<Facet> keys(faces.size());
  for (int e = 0; e < elements; ++e) {
    const int* conn = connectivity.data() + static_cast<std::size_t>(e) * npe;
    for (int s = 0; s < table.count; ++s) {
      Facet f{-1, -1, -1, -1};
      for (int k = 0; k < 4 && table.faces[s][k] >= 0; ++k) f[k] = conn[table.faces[s][k]];
      const std::size_t i = static_cast<std::size_t>(e) * table.count + s;
      faces[i] = f;
      keys[i] = sorted_key(f);
    }
  }

  std::vector<int> order(faces.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
  });

  std::vector<int> boundary;  // indices e * count + s of faces met once
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && keys[order[j]] == keys[order[i]]) ++j;
    if (j - i > 2)
      throw std::invalid_argument("extract_boundary: a face is shared by " +
                                  std::to_string(j - i) + " elements (non-manifold mesh)");
    if (j - i == 1) boundary.push_back(order[i]);
    i = j;
  }
  std::sort(boundary.begin(), boundary.end());

  Surface out;
  out.facets.reserve(boundary.size());
  out.facet_element.reserve(boundary.size());
  out.facet_side.reserve(boundary.size());
  for (int i : boundary) {
    out.facets.push_back(faces[i]);
    out.facet_element.push_back(i / table.count);
    out.facet_side.push_back(i % table.count);
  }
  return out;
}

}  // namespace impact::broadphase
