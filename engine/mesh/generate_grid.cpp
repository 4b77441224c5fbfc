// Structured grids: box (hex8, tet4) and rectangle (quad4, tri3).
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "mesh/generator_support.hpp"

namespace impact::generators {
namespace {

// Nodes of face `lo`/`hi` of a structured grid: index(i, j, k) with the given
// extents, coordinate `dir` fixed at 0 or n[dir].
template <class Index>
std::vector<int> grid_face(const std::array<int, 3>& n, int dir, bool hi, Index index) {
  std::vector<int> out;
  const int fixed = hi ? n[dir] : 0;
  for (int k = 0; k <= n[2]; ++k) {
    for (int j = 0; j <= n[1]; ++j) {
      for (int i = 0; i <= n[0]; ++i) {
        const std::array<int, 3> ijk{i, j, k};
        if (ijk[dir] == fixed) out.push_back(index(i, j, k));
      }
    }
  }
  return out;
}

// Coordinate of grid line i of n over [o, o + l]; i / n is exactly 1 at
// i = n, so the last line is exactly at o + l.
double grid_line(double o, double l, int i, int n) { return o + l * (static_cast<double>(i) / n); }

}  // namespace

// Splits every hex of a structured grid into the 6 tetrahedra of Kuhn's
// triangulation around its main diagonal 0-6 (corner (0,0,0) to (1,1,1)): for
// each order (a, b, c) of the three axes, the path (0,0,0) -> +e_a -> +e_b
// -> (1,1,1). Every face of the cube is cut along the diagonal through its
// corner nearest (0,0,0), the same in the two cells that share it (the cells
// are translates of each other), so the tets conform. Odd axis orders are
// mirror images: their nodes 1 and 2 are swapped to keep a positive volume.
void split_hexes_into_tets(Mesh& mesh) {
  // VTK_HEXAHEDRON corner of the unit-cube corner with bits (x, y, z).
  static constexpr int kVtk[2][2][2] = {{{0, 4}, {3, 7}}, {{1, 5}, {2, 6}}};
  static constexpr int kOrders[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1},
                                        {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};  // 3 even, 3 odd
  std::vector<int> tets;
  tets.reserve(mesh.connectivity.size() * 3);
  for (std::size_t h = 0; h < mesh.connectivity.size(); h += 8) {
    const int* c = &mesh.connectivity[h];
    for (int o = 0; o < 6; ++o) {
      int bits[3] = {0, 0, 0};
      int t[4];
      t[0] = c[kVtk[0][0][0]];
      for (int s = 0; s < 2; ++s) {
        bits[kOrders[o][s]] = 1;
        t[s + 1] = c[kVtk[bits[0]][bits[1]][bits[2]]];
      }
      t[3] = c[kVtk[1][1][1]];
      if (o >= 3) std::swap(t[1], t[2]);
      tets.insert(tets.end(), t, t + 4);
    }
  }
  mesh.connectivity = std::move(tets);
  mesh.type = ElementType::tet4;
}

// Splits any conforming hex8 mesh into tets whatever the orientation of its
// cells (the sphere's O-grid blocks are rotated against each other, so no
// choice of one diagonal per cell conforms): a node at each face centre (the
// mean of its 4 corners, shared by the two cells of an interior face, found
// by the face's sorted corner ids) and one at each cell centre; each face
// becomes 4 triangles (an edge and the face centre), each joined to the cell
// centre: 24 tets per hex, conforming since neighbours share the face node
// and the face's edges. A tet with a negative volume has nodes 0 and 1
// swapped. New nodes come after the original ones, in order of creation
// (cells in order, faces in the order below): deterministic.
void split_hexes_with_centres(Mesh& mesh) {
  static constexpr int kFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                       {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::map<std::array<int, 4>, int> face_node;
  std::vector<int> tets;
  tets.reserve(mesh.connectivity.size() * 12);
  for (std::size_t h = 0; h < mesh.connectivity.size(); h += 8) {
    const int* c = &mesh.connectivity[h];
    Vec3 centre = Vec3::Zero();
    for (int i = 0; i < 8; ++i) centre += mesh.nodes[c[i]];
    const int cc = mesh.node_count();
    mesh.nodes.push_back(centre / 8.0);
    for (const auto& f : kFaces) {
      std::array<int, 4> key{c[f[0]], c[f[1]], c[f[2]], c[f[3]]};
      std::sort(key.begin(), key.end());
      auto [it, fresh] = face_node.try_emplace(key, mesh.node_count());
      if (fresh) {
        Vec3 fc = Vec3::Zero();
        for (int k = 0; k < 4; ++k) fc += mesh.nodes[c[f[k]]];
        mesh.nodes.push_back(fc / 4.0);
      }
      for (int k = 0; k < 4; ++k) {
        int t[4] = {c[f[k]], c[f[(k + 1) % 4]], it->second, cc};
        const Vec3& x0 = mesh.nodes[t[0]];
        if ((mesh.nodes[t[1]] - x0).cross(mesh.nodes[t[2]] - x0).dot(mesh.nodes[t[3]] - x0) < 0)
          std::swap(t[0], t[1]);
        tets.insert(tets.end(), t, t + 4);
      }
    }
  }
  mesh.connectivity = std::move(tets);
  mesh.type = ElementType::tet4;
}

// box: hex8 (or tet4, split_hexes_into_tets), node (i, j, k) = i + (nx+1) (j +
// (ny+1) k). Element (i, j, k) has the VTK_HEXAHEDRON order: bottom face (z_k)
// 0-1-2-3 counter-clockwise seen from +z, top face (z_k+1) 4-7 above it, so
// the Jacobian is positive.
Mesh make_box(const MeshDef& def, ElementType type) {
  if (type != ElementType::tet4) require_type(def, type, ElementType::hex8);
  require_positive(def, def.size.x(), "size[0] (lx)");
  require_positive(def, def.size.y(), "size[1] (ly)");
  require_positive(def, def.size.z(), "size[2] (lz)");
  require_cells(def, def.cells[0], "cells[0] (nx)");
  require_cells(def, def.cells[1], "cells[1] (ny)");
  require_cells(def, def.cells[2], "cells[2] (nz)");
  const std::array<int, 3> n = def.cells;
  const double nodes = (n[0] + 1.0) * (n[1] + 1.0) * (n[2] + 1.0);
  require_fits(def, nodes, 24.0 * n[0] * n[1] * n[2]);  // tet4: 6 x 4 per cell

  const auto index = [&](int i, int j, int k) { return i + (n[0] + 1) * (j + (n[1] + 1) * k); };
  Mesh mesh;
  mesh.type = ElementType::hex8;
  mesh.nodes.reserve(static_cast<std::size_t>(nodes));
  for (int k = 0; k <= n[2]; ++k) {
    for (int j = 0; j <= n[1]; ++j) {
      for (int i = 0; i <= n[0]; ++i) {
        mesh.nodes.emplace_back(grid_line(def.origin.x(), def.size.x(), i, n[0]),
                                grid_line(def.origin.y(), def.size.y(), j, n[1]),
                                grid_line(def.origin.z(), def.size.z(), k, n[2]));
      }
    }
  }
  mesh.connectivity.reserve(8 * static_cast<std::size_t>(n[0]) * n[1] * n[2]);
  for (int k = 0; k < n[2]; ++k) {
    for (int j = 0; j < n[1]; ++j) {
      for (int i = 0; i < n[0]; ++i) {
        for (int dk = 0; dk <= 1; ++dk) {
          mesh.connectivity.insert(mesh.connectivity.end(),
                                   {index(i, j, k + dk), index(i + 1, j, k + dk),
                                    index(i + 1, j + 1, k + dk), index(i, j + 1, k + dk)});
        }
      }
    }
  }
  const char* names[3][2] = {{"xmin", "xmax"}, {"ymin", "ymax"}, {"zmin", "zmax"}};
  for (int dir = 0; dir < 3; ++dir) {
    for (int hi = 0; hi <= 1; ++hi) {
      mesh.node_groups[names[dir][hi]] = grid_face(n, dir, hi == 1, index);
    }
  }
  if (type == ElementType::tet4) split_hexes_into_tets(mesh);
  return mesh;
}

// rectangle: quad4 in the plane z = 0 (mesh.hpp: 2D meshes keep z = 0, so
// origin.z is ignored), node (i, j) =
// i + (nx+1) j, element corners (i,j) (i+1,j) (i+1,j+1) (i,j+1):
// counter-clockwise seen from +z. tri3: each quad cut along its diagonal
// (i,j)-(i+1,j+1) into (i,j) (i+1,j) (i+1,j+1) and (i,j) (i+1,j+1) (i,j+1),
// both counter-clockwise; all cells cut the same way, so the mesh conforms.
Mesh make_rectangle(const MeshDef& def, ElementType type) {
  if (type != ElementType::tri3) require_type(def, type, ElementType::quad4);
  require_positive(def, def.size.x(), "size[0] (lx)");
  require_positive(def, def.size.y(), "size[1] (ly)");
  require_cells(def, def.cells[0], "cells[0] (nx)");
  require_cells(def, def.cells[1], "cells[1] (ny)");
  const std::array<int, 3> n{def.cells[0], def.cells[1], 0};
  const double nodes = (n[0] + 1.0) * (n[1] + 1.0);
  require_fits(def, nodes, 6.0 * n[0] * n[1]);  // tri3: 2 x 3 per cell

  const auto index = [&](int i, int j, int) { return i + (n[0] + 1) * j; };
  Mesh mesh;
  mesh.type = ElementType::quad4;
  mesh.nodes.reserve(static_cast<std::size_t>(nodes));
  for (int j = 0; j <= n[1]; ++j) {
    for (int i = 0; i <= n[0]; ++i) {
      mesh.nodes.emplace_back(grid_line(def.origin.x(), def.size.x(), i, n[0]),
                              grid_line(def.origin.y(), def.size.y(), j, n[1]), 0.0);
    }
  }
  mesh.connectivity.reserve(4 * static_cast<std::size_t>(n[0]) * n[1]);
  for (int j = 0; j < n[1]; ++j) {
    for (int i = 0; i < n[0]; ++i) {
      mesh.connectivity.insert(
          mesh.connectivity.end(),
          {index(i, j, 0), index(i + 1, j, 0), index(i + 1, j + 1, 0), index(i, j + 1, 0)});
    }
  }
  const char* names[2][2] = {{"xmin", "xmax"}, {"ymin", "ymax"}};
  for (int dir = 0; dir < 2; ++dir) {
    for (int hi = 0; hi <= 1; ++hi) {
      mesh.node_groups[names[dir][hi]] = grid_face(n, dir, hi == 1, index);
    }
  }
  if (type == ElementType::tri3) {
    std::vector<int> tris;
    tris.reserve(mesh.connectivity.size() / 4 * 6);
    for (std::size_t q = 0; q < mesh.connectivity.size(); q += 4) {
      const int* c = &mesh.connectivity[q];
      tris.insert(tris.end(), {c[0], c[1], c[2], c[0], c[2], c[3]});
    }
    mesh.connectivity = std::move(tris);
    mesh.type = ElementType::tri3;
  }
  return mesh;
}

}  // namespace impact::generators
