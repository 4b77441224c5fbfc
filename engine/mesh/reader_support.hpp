// What the two mesh readers share (read_gmsh.cpp, read_vtk.cpp): block and
// group bookkeeping, the orientation check that turns inside-out cells, and
// the message for unsupported cell types. Private to mesh/.
#pragma once

#include <Eigen/Geometry>  // cross()
#include <Eigen/LU>        // determinant()
#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

#include "mesh/mesh_readers.hpp"

namespace impact::readers {

static_assert(std::endian::native == std::endian::little,
              "the binary .msh reader copies little-endian values as they are");

inline constexpr const char* kSupported = "supported: hex8, quad4, tet4, tri3";

// Blocks being filled, keyed by (id, family) so that the result is sorted.
struct BlockSet {
  std::map<std::pair<int, int>, MeshBlock> blocks;

  void add(int id, const std::string& name, CellFamily family, std::int64_t file_tag,
           const int* nodes) {
    MeshBlock& b = blocks[{id, static_cast<int>(family)}];
    if (b.connectivity.empty()) {
      b.name = name;
      b.id = id;
      b.family = family;
    }
    b.connectivity.insert(b.connectivity.end(), nodes, nodes + nodes_per_cell(family));
    b.file_tags.push_back(file_tag);
  }
};

inline void add_to_group(std::map<std::string, std::vector<int>>& groups, const std::string& name,
                         const std::vector<int>& nodes) {
  std::vector<int>& g = groups[name];
  g.insert(g.end(), nodes.begin(), nodes.end());
}

inline void sort_groups(std::map<std::string, std::vector<int>>& groups) {
  for (auto& [name, g] : groups) {
    std::sort(g.begin(), g.end());
    g.erase(std::unique(g.begin(), g.end()), g.end());
  }
}

// "24 elements of Gmsh type 6 (6-node prism) and 3 ... are not supported"
inline std::string unsupported_message(
    const std::map<int, std::pair<std::int64_t, std::string>>& found, const std::string& noun,
    const std::string& kind) {
  std::string s;
  int i = 0;
  for (const auto& [type, count_name] : found) {
    if (i > 0) s += i + 1 == static_cast<int>(found.size()) ? " and " : ", ";
    s += std::to_string(count_name.first) + " " + noun + (count_name.first == 1 ? "" : "s") +
         " of " + kind + " type " + std::to_string(type) + " (" + count_name.second + ")";
    ++i;
  }
  return s + (found.size() == 1 && found.begin()->second.first == 1 ? " is" : " are") +
         " not supported; " + kSupported;
}

// det(dx/dxi) at the element's centroid (the reference element's centre),
// in the VTK node order; for quad4 and tri3 in the x-y plane.
inline double centroid_det(CellFamily f, const int* c, const std::vector<Vec3>& x) {
  switch (f) {
    case CellFamily::hex8: {
      // Trilinear map at xi = 0: dx/dxi_k = 1/8 sum_a s_ak x_a, s_a the corner signs.
      static constexpr int s[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                      {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
      Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
      for (int a = 0; a < 8; ++a)
        for (int k = 0; k < 3; ++k) J.col(k) += 0.125 * s[a][k] * x[c[a]];
      return J.determinant();
    }
    case CellFamily::quad4: {
      static constexpr int s[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
      for (int a = 0; a < 4; ++a)
        for (int k = 0; k < 2; ++k) J.col(k) += 0.25 * s[a][k] * x[c[a]].head<2>();
      return J.determinant();
    }
    case CellFamily::tet4:
      return (x[c[1]] - x[c[0]]).cross(x[c[2]] - x[c[0]]).dot(x[c[3]] - x[c[0]]);
    case CellFamily::tri3: {
      const Vec3 a = x[c[1]] - x[c[0]], b = x[c[2]] - x[c[0]];
      return a.x() * b.y() - a.y() * b.x();
    }
  }
  return 0;
}

// The node order of the element's mirror image: its Jacobian changes sign.
// hex8: bottom and top faces swapped; quad4: the other way round; tet4, tri3:
// nodes 1 and 2 swapped.
inline void mirror(CellFamily f, int* c) {
  switch (f) {
    case CellFamily::hex8:
      for (int a = 0; a < 4; ++a) std::swap(c[a], c[a + 4]);
      break;
    case CellFamily::quad4:
      std::swap(c[1], c[3]);
      break;
    case CellFamily::tet4:
    case CellFamily::tri3:
      std::swap(c[1], c[2]);
      break;
  }
}

// Bounding-box sizes of n points.
inline Vec3 extent(const Vec3* x, std::size_t n) {
  Vec3 lo = x[0], hi = x[0];
  for (std::size_t i = 1; i < n; ++i) {
    lo = lo.cwiseMin(x[i]);
    hi = hi.cwiseMax(x[i]);
  }
  return hi - lo;
}

// The checks and fixes shared by both formats, once the blocks are built:
// 2D meshes in the plane z = 0 (snapped to exactly 0), no repeated node in an
// element, no zero Jacobian at a centroid, mirrored elements reordered.
// `node_noun` and `cell_noun` name the file's numbering in messages
// ("Gmsh node" / "Gmsh element", "VTK point" / "VTK cell").
inline void check_and_orient(MeshFile& file, const SourceRef& where, const std::string& node_noun,
                             const std::string& cell_noun) {
  const std::string& path = file.path;
  if (file.dimension == 2 && !file.nodes.empty()) {
    // Tolerance relative to the mesh's in-plane size: a z of 1e-9 of it is
    // round-off in a CAD export; anything larger is a mesh not in the x-y plane.
    const Vec3 sizes = extent(file.nodes.data(), file.nodes.size());
    const double size = std::max({sizes.x(), sizes.y(), 1e-300});
    const double tol = 1e-9 * size;
    for (std::size_t i = 0; i < file.nodes.size(); ++i) {
      Vec3& p = file.nodes[i];
      if (std::abs(p.z()) > tol) {
        std::ostringstream s;
        s << path << ": " << node_noun << " " << file.node_tags[i] << " has z = " << p.z()
          << ": a 2D mesh (quad4, tri3) must lie in the x-y plane, z = 0 (tolerance " << tol << ")";
        throw SceneError(where, s.str());
      }
      p.z() = 0.0;  // also turns -0.0 into +0.0
    }
  }
  for (MeshBlock& b : file.blocks) {
    const int npe = nodes_per_cell(b.family);
    const int dim = cell_dimension(b.family);
    for (int e = 0; e < b.element_count(); ++e) {
      int* c = &b.connectivity[static_cast<std::size_t>(npe) * e];
      const auto name = [&] { return cell_noun + " " + std::to_string(b.file_tags[e]); };
      for (int i = 0; i < npe; ++i)
        for (int j = i + 1; j < npe; ++j)
          if (c[i] == c[j])
            throw SceneError(where, path + ": " + name() + " (" + cell_family_name(b.family) +
                                        ") uses " + node_noun + " " +
                                        std::to_string(file.node_tags[c[i]]) +
                                        " twice: collapsed elements are not supported");
      Vec3 lo = file.nodes[c[0]], hi = lo;
      for (int i = 1; i < npe; ++i) {
        lo = lo.cwiseMin(file.nodes[c[i]]);
        hi = hi.cwiseMax(file.nodes[c[i]]);
      }
      const double h = (hi - lo).maxCoeff();
      const double det = centroid_det(b.family, c, file.nodes);
      // Degenerate: |det J| below 1e-10 of the element's size^dim (a unit
      // cube has det J = 1/8; a sliver of relative thickness 1e-10 is flat).
      if (!(std::abs(det) > 1e-10 * std::pow(h, dim)))
        throw SceneError(where, path + ": " + name() + " (" + cell_family_name(b.family) +
                                    ") is degenerate: zero Jacobian at its centroid");
      if (det < 0) {
        mirror(b.family, c);
        b.reoriented.push_back(e);
      }
    }
  }
}

// The readers (read_gmsh.cpp, read_vtk.cpp).
MeshFile read_msh(const std::string& path, const std::string& data, const SourceRef& where);
MeshFile read_vtk(const std::string& path, bool legacy, const SourceRef& where);

}  // namespace impact::readers
