// In-scene mesh generators (SCENE.md "Mesh generators").
//
// box / rectangle: structured grids, nodes numbered x fastest, then y, then z;
// elements in the same order. No merging is needed, every node is made once.
//
// cylinder / disc: an O-grid cross-section (below), extruded along the axis
// for the cylinder. The O-grid has no degenerate element (no element with a
// node on the axis shared by a fan of wedges), which a polar grid would have.
// sphere: its 3D analogue, the cubed-sphere O-grid (make_sphere; tet4: each
// hex into 24 tets, split_hexes_with_centres): a central
// block with bulged faces and six frusta out to the sphere.
//
// O-grid of radius R for "radial: nr" (nr cells from the centre to the rim):
//
//   k = max(1, floor(nr / 2))   cells from the centre to a side of the central
//                               block (the block has 2k x 2k cells)
//   m = max(1, nr - k)          cells across the ring, block side -> circle
//   a = s R, s = clamp(0.9 k / (k + m), 0.4, 0.45)   half-width of the block
//
// so that along a radius there are nr cells of about R / nr (nr = 1 is made
// as nr = 2: the block needs 2 x 2 cells so that the centre, and the half
// disc's axis x = 0, is a grid line). Cells per cross-section:
// (2k)^2 + 4 (2k m) = 3 nr^2 for even nr, close to the pi nr^2 of a polar
// grid of nr rings. The rim has 8k straight segments of angle pi / (4k).
// For radial 8: k = 4, m = 4, 64 + 128 = 192 cells and 209 nodes per layer.
//
// Central block side. The east side (x > 0) is, for t in [-1, 1],
//   S(t) = (1 - b) (a, a t) + b sqrt(2) a (cos(t pi/4), sin(t pi/4)),  b = 0.4,
// a blend of the square's side and the arc through the square's corners
// (a, +-a); the other three sides are S rotated by 90, 180, 270 degrees
// (rotations by quarter turns swap and negate coordinates: exact in floating
// point). The bulge b moves the block's corner angle from 90 towards 120
// degrees and the ring's from 135 towards 120, which is what sets the worst
// element. The block's interior is the Coons (transfinite) patch of its four
// sides over (u, v) in [-1, 1]^2 on a uniform 2k x 2k grid:
//   X(u, v) = (1-fu) W(v) + fu E(v) + (1-fv) Sth(u) + fv N(u)
//             - [(1-fu)(1-fv) X(-1,-1) + fu (1-fv) X(1,-1)
//                + (1-fu) fv X(-1,1) + fu fv X(1,1)],   fu = (1+u)/2, fv = (1+v)/2,
// E(v) = S(v), N(u) = rot90(S(-u)), W(v) = rot180(S(-v)), Sth(u) = rot270(S(u)).
//
// Ring. Four blocks; the east one has tangential parameter t = (j - k) / k
// (2k cells) and radial r = l / m (m cells), and its points are the linear
// blend from the block side to the rim at equal angles,
//   P(t, r) = (1 - r) S(t) + r R (cos(t pi/4), sin(t pi/4));
// the others are rotations of it.
//
// Choice of s and b (measured over nr = 1..40 on the four-corner Jacobians of
// each quad): worst min/max corner det 0.40 (nr = 1, 2; above 0.6 from
// nr = 6), worst scaled Jacobian 0.80, shortest edge >= 0.73 R / nr, longest
// <= 2.3 R / nr (odd nr = 3), largest/smallest cell area <= 2.5. Rejected: the
// straight square (b = 0), whose 135-degree ring corners give 0.29 at nr = 1, 2;
// larger b (0.5 and up), which skews the block's corner cells (scaled
// Jacobian 0.69 and falling with nr); s = 0.5-0.6, which shortens the radial
// ring edges along the diagonal (R - sqrt(2) a over m cells: 0.59 R / nr at
// s = 0.5, 0.30 R / nr at s = 0.6) and so the stable time step.
//
// Block seams: every block makes its own nodes and a tolerance merge
// (NodeMerger) joins coincident ones, so seam nodes exist once; numbering is
// by first appearance (central block, then east, north, west, south ring blocks),
// which is deterministic. Coordinates within 1e-12 R of zero are snapped to
// +0.0 so that the axis nodes are exactly on the axis.

#include "mesh/mesh_generators.hpp"

#include <Eigen/Geometry>  // cross()
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace impact {
namespace {

using Vec2 = Eigen::Vector2d;

[[noreturn]] void fail(const MeshDef& def, const std::string& what) {
  throw SceneError(def.where, what);
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void require_positive(const MeshDef& def, double v, const std::string& name) {
  if (!(v > 0) || !std::isfinite(v)) {
    fail(def, name + " must be a positive finite length in metres (got " + number(v) + ")");
  }
}

void require_cells(const MeshDef& def, int n, const std::string& name) {
  if (n < 1) fail(def, name + " must be >= 1 (got " + std::to_string(n) + ")");
}

void require_type(const MeshDef& def, ElementType type, ElementType wanted) {
  if (type != wanted) {
    fail(def, "generator '" + def.generate + "' makes " + element_name(wanted) +
                  " elements only, not " + element_name(type));
  }
}

// Node and connectivity counts must fit the int indices of Mesh.
void require_fits(const MeshDef& def, double nodes, double connectivity_entries) {
  const double limit = static_cast<double>(std::numeric_limits<int>::max());
  if (nodes > limit || connectivity_entries > limit) {
    fail(def, "too many cells: " + number(nodes) + " nodes, " + number(connectivity_entries) +
                  " connectivity entries (at most " + number(limit) + ")");
  }
}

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
double grid_line(double o, double l, int i, int n) {
  return o + l * (static_cast<double>(i) / n);
}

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
      mesh.connectivity.insert(mesh.connectivity.end(), {index(i, j, 0), index(i + 1, j, 0),
                                                         index(i + 1, j + 1, 0), index(i, j + 1, 0)});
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

// Joins points closer than `tol`: a hash grid of cell 2 tol, so a point within
// tol of another is in the same cell or one of the 3^D - 1 around it. Ids are
// given in order of first appearance. Only block-boundary points can have a
// twin; interior points go through add_unique, which skips the hash grid (a
// hashed look-up per point costs 10x the rest of the generator on large
// meshes). D = 2 for the O-grid section, 3 for the sphere.
template <int D>
class NodeMerger {
 public:
  using Point = Eigen::Matrix<double, D, 1>;

  explicit NodeMerger(double tol) : tol_(tol), cell_(2 * tol) {}

  int add_unique(const Point& p) {
    points_.push_back(p);
    return static_cast<int>(points_.size()) - 1;
  }

  int add(const Point& p) {
    Key c;
    for (int d = 0; d < D; ++d) c[d] = cell_of(p[d]);
    int neighbours = 1;
    for (int d = 0; d < D; ++d) neighbours *= 3;
    for (int n = 0; n < neighbours; ++n) {
      Key k = c;
      for (int d = 0, r = n; d < D; ++d, r /= 3) k[d] += r % 3 - 1;
      const auto it = grid_.find(k);
      if (it == grid_.end()) continue;
      for (int id : it->second) {
        if ((points_[id] - p).norm() <= tol_) return id;
      }
    }
    const int id = static_cast<int>(points_.size());
    points_.push_back(p);
    grid_[c].push_back(id);
    return id;
  }

  const std::vector<Point>& points() const { return points_; }

 private:
  using Key = std::array<std::int64_t, D>;
  // The cell indices reach 1e9 nr, beyond 32 bits: hash every word fully
  // (the splitmix64 finaliser) rather than pack them into one 64-bit key.
  struct KeyHash {
    static std::uint64_t mix(std::uint64_t z) {
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      return z ^ (z >> 31);
    }
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 0;
      for (int d = D - 1; d >= 0; --d) h = mix(static_cast<std::uint64_t>(k[d]) ^ h);
      return static_cast<std::size_t>(h);
    }
  };

  std::int64_t cell_of(double x) const { return static_cast<std::int64_t>(std::floor(x / cell_)); }

  double tol_, cell_;
  std::vector<Point> points_;
  std::unordered_map<Key, std::vector<int>, KeyHash> grid_;
};

// The O-grid cross-section of the file comment, centred at (0, 0).
struct Section {
  std::vector<Vec2> points;
  std::vector<std::array<int, 4>> quads;  // counter-clockwise
  std::vector<int> rim;                   // points on the circle, ascending
};

struct OGridCounts {
  int k;     // central block half-width in cells (the block has 2k x 2k)
  int m;     // ring cells, block side -> circle
  double s;  // central block half-width / R
};

OGridCounts ogrid_counts(int nr) {
  const int k = std::max(1, nr / 2);
  const int m = std::max(1, nr - k);
  const double s = std::clamp(0.9 * k / (k + m), 0.4, 0.45);
  return {k, m, s};
}

// Bulge of the central block's sides (file comment).
constexpr double kBulge = 0.4;

Vec2 rotate_quarter(const Vec2& p, int q) {
  switch (q & 3) {
    case 1: return Vec2(-p.y(), p.x());
    case 2: return Vec2(-p.x(), -p.y());
    case 3: return Vec2(p.y(), -p.x());
    default: return p;
  }
}

Section make_ogrid(double R, int nr) {
  const OGridCounts c = ogrid_counts(nr);
  const int k = c.k, m = c.m, w = 2 * k + 1;
  const double a = c.s * R;
  const double quarter = std::numbers::pi / 4;
  // Unit vector at angle t pi/4 and the central block's east side S(t).
  const auto arc = [&](double t) { return Vec2(std::cos(t * quarter), std::sin(t * quarter)); };
  const auto side = [&](double t) {
    return ((1 - kBulge) * Vec2(a, a * t) + kBulge * std::numbers::sqrt2 * a * arc(t)).eval();
  };
  const double snap = 1e-12 * R;
  const auto clean = [&](Vec2 p) {
    for (int d = 0; d < 2; ++d) {
      if (std::abs(p[d]) < snap) p[d] = 0.0;  // also turns -0.0 into +0.0
    }
    return p;
  };
  // Merge tolerance: far below the smallest node spacing (>= 0.73 R / nr, or
  // 0.36 R for nr = 1: the file comment) and far above round-off (1e-16 R).
  NodeMerger<2> merger(1e-9 * R / nr);
  Section sec;
  std::vector<char> on_rim;
  // `seam`: on a block boundary, where a twin from another block may exist.
  const auto add = [&](const Vec2& p, bool seam, bool rim) {
    const int id = seam ? merger.add(clean(p)) : merger.add_unique(clean(p));
    if (static_cast<std::size_t>(id) >= on_rim.size()) on_rim.resize(id + 1, 0);
    if (rim) on_rim[id] = 1;
    return id;
  };
  const auto frac = [&](int i) { return static_cast<double>(i - k) / k; };  // in [-1, 1]

  // Central block: Coons patch of its four sides, (2k+1)^2 points (i, j).
  {
    const Vec2 c00(-a, -a), c10(a, -a), c01(-a, a), c11(a, a);
    std::vector<int> id(static_cast<std::size_t>(w) * w);
    for (int j = 0; j < w; ++j) {
      for (int i = 0; i < w; ++i) {
        const double u = frac(i), v = frac(j);
        const double fu = 0.5 * (1 + u), fv = 0.5 * (1 + v);
        const Vec2 east = side(v), north = rotate_quarter(side(-u), 1);
        const Vec2 west = rotate_quarter(side(-v), 2), south = rotate_quarter(side(u), 3);
        const Vec2 x = (1 - fu) * west + fu * east + (1 - fv) * south + fv * north -
                       ((1 - fu) * (1 - fv) * c00 + fu * (1 - fv) * c10 + (1 - fu) * fv * c01 +
                        fu * fv * c11);
        id[i + w * j] = add(x, i == 0 || j == 0 || i == w - 1 || j == w - 1, false);
      }
    }
    // (i, j) (i+1, j) (i+1, j+1) (i, j+1): counter-clockwise.
    for (int j = 0; j < 2 * k; ++j) {
      for (int i = 0; i < 2 * k; ++i) {
        sec.quads.push_back({id[i + w * j], id[i + 1 + w * j], id[i + 1 + w * (j + 1)],
                             id[i + w * (j + 1)]});
      }
    }
  }
  // Ring blocks: the east block's P(t, r), rotated by q quarter turns.
  for (int q = 0; q < 4; ++q) {
    std::vector<int> id(static_cast<std::size_t>(w) * (m + 1));
    for (int l = 0; l <= m; ++l) {
      const double r = static_cast<double>(l) / m;
      for (int j = 0; j < w; ++j) {
        const double t = frac(j);
        const Vec2 p = (1 - r) * side(t) + r * R * arc(t);
        id[j + w * l] = add(rotate_quarter(p, q), l == 0 || j == 0 || j == w - 1, l == m);
      }
    }
    // Radial (l) runs along +x and tangential (j) along +y in the east block:
    // (l, j) (l+1, j) (l+1, j+1) (l, j+1) is counter-clockwise.
    for (int l = 0; l < m; ++l) {
      for (int j = 0; j < 2 * k; ++j) {
        sec.quads.push_back({id[j + w * l], id[j + w * (l + 1)], id[j + 1 + w * (l + 1)],
                             id[j + 1 + w * l]});
      }
    }
  }
  sec.points = merger.points();
  for (int i = 0; i < static_cast<int>(on_rim.size()); ++i) {
    if (on_rim[i]) sec.rim.push_back(i);
  }
  return sec;
}

// The half x >= 0 of a section: x = 0 is a grid line (column k of the block,
// t = 0 of the north and south blocks), so every quad lies on one side; keep
// those whose centroid has x > 0 and renumber the points they use in their
// old order.
Section keep_half(const Section& full) {
  Section half;
  std::vector<int> renumber(full.points.size(), -1);
  std::vector<std::array<int, 4>> kept;
  for (const auto& q : full.quads) {
    double cx = 0;
    for (int v : q) cx += full.points[v].x();
    if (cx > 0) kept.push_back(q);
  }
  for (const auto& q : kept) {
    for (int v : q) renumber[v] = 0;
  }
  for (std::size_t i = 0; i < full.points.size(); ++i) {
    if (renumber[i] == 0) {
      renumber[i] = static_cast<int>(half.points.size());
      half.points.push_back(full.points[i]);
    }
  }
  for (auto q : kept) {
    for (int& v : q) v = renumber[v];
    half.quads.push_back(q);
  }
  for (int v : full.rim) {
    if (renumber[v] >= 0) half.rim.push_back(renumber[v]);
  }
  std::sort(half.rim.begin(), half.rim.end());
  return half;
}

double ogrid_node_estimate(int nr) {
  const OGridCounts c = ogrid_counts(nr);
  return (2.0 * c.k + 1) * (2.0 * c.k + 1) + 4.0 * (2.0 * c.k) * c.m;
}

// disc: quad4 in the plane z = 0 (origin.z ignored, as for the rectangle), the
// section moved to the origin.
// Groups: "surface" (the rim), and for the half disc "axis" (x = 0).
Mesh make_disc(const MeshDef& def, ElementType type) {
  require_type(def, type, ElementType::quad4);
  require_positive(def, def.radius, "radius");
  require_cells(def, def.radial, "cells.radial");
  require_fits(def, ogrid_node_estimate(def.radial), 4.0 * ogrid_node_estimate(def.radial));

  Section sec = make_ogrid(def.radius, def.radial);
  if (def.half) sec = keep_half(sec);
  Mesh mesh;
  mesh.type = ElementType::quad4;
  mesh.nodes.reserve(sec.points.size());
  for (const Vec2& p : sec.points) {
    mesh.nodes.emplace_back(def.origin.x() + p.x(), def.origin.y() + p.y(), 0.0);
  }
  mesh.connectivity.reserve(4 * sec.quads.size());
  for (const auto& q : sec.quads) mesh.connectivity.insert(mesh.connectivity.end(), q.begin(), q.end());
  mesh.node_groups["surface"] = sec.rim;
  if (def.half) {
    std::vector<int>& axis = mesh.node_groups["axis"];
    for (int i = 0; i < static_cast<int>(sec.points.size()); ++i) {
      if (sec.points[i].x() == 0.0) axis.push_back(i);
    }
  }
  return mesh;
}

// cylinder: the section in the plane (u, v) extruded along w in `axial`
// layers, node (p, layer) = p + n2 layer. (u, v, w) map to (x, y, z) by the
// cyclic permutation that puts w on the axis: z-axis (u, v, w) -> (x, y, z),
// x-axis -> (y, z, x), y-axis -> (z, x, y). A cyclic permutation is a
// rotation, so the counter-clockwise section quad (seen from +w) as the
// bottom face and the same quad one layer up as the top face keep the
// VTK_HEXAHEDRON orientation with a positive Jacobian.
// Groups: "base" (w = 0), "top" (w = length), "axis" (u = v = 0), "surface"
// (the lateral surface, r = R).
Mesh make_cylinder(const MeshDef& def, ElementType type) {
  require_type(def, type, ElementType::hex8);
  require_positive(def, def.radius, "radius");
  require_positive(def, def.length, "length");
  require_cells(def, def.radial, "cells.radial");
  require_cells(def, def.axial, "cells.axial");
  if (def.axis < 0 || def.axis > 2) {
    fail(def, "axis must be x, y or z (got index " + std::to_string(def.axis) + ")");
  }
  const double n2_estimate = ogrid_node_estimate(def.radial);
  require_fits(def, n2_estimate * (def.axial + 1.0), 8.0 * n2_estimate * def.axial);

  const Section sec = make_ogrid(def.radius, def.radial);
  const int n2 = static_cast<int>(sec.points.size());
  const int na = def.axial;
  // Components of (x, y, z) that receive u, v and w.
  const int iu = (def.axis + 1) % 3, iv = (def.axis + 2) % 3, iw = def.axis;
  Mesh mesh;
  mesh.type = ElementType::hex8;
  mesh.nodes.reserve(static_cast<std::size_t>(n2) * (na + 1));
  for (int layer = 0; layer <= na; ++layer) {
    const double w = def.length * (static_cast<double>(layer) / na);
    for (const Vec2& p : sec.points) {
      Vec3 x = def.origin;
      x[iu] += p.x();
      x[iv] += p.y();
      x[iw] += w;
      mesh.nodes.push_back(x);
    }
  }
  mesh.connectivity.reserve(8 * sec.quads.size() * na);
  for (int layer = 0; layer < na; ++layer) {
    for (const auto& q : sec.quads) {
      for (int up = 0; up <= 1; ++up) {
        for (int v : q) mesh.connectivity.push_back(v + n2 * (layer + up));
      }
    }
  }
  std::vector<int> centre;
  for (int i = 0; i < n2; ++i) {
    if (sec.points[i].x() == 0.0 && sec.points[i].y() == 0.0) centre.push_back(i);
  }
  auto& base = mesh.node_groups["base"];
  auto& top = mesh.node_groups["top"];
  for (int i = 0; i < n2; ++i) {
    base.push_back(i);
    top.push_back(i + n2 * na);
  }
  auto& axis = mesh.node_groups["axis"];
  auto& surface = mesh.node_groups["surface"];
  for (int layer = 0; layer <= na; ++layer) {
    for (int i : centre) axis.push_back(i + n2 * layer);
    for (int i : sec.rim) surface.push_back(i + n2 * layer);
  }
  return mesh;
}

// sphere: the cubed-sphere O-grid of the file comment, hex8.
//
// Reference cube [-1, 1]^3; a point c on its surface (one coordinate exactly
// +-1) has the equiangular direction
//   d(c) = normalize(tan(c_x pi/4), tan(c_y pi/4), tan(c_z pi/4))
// (tan(+-pi/4) taken as exactly +-1), which on a face's centre lines is the
// disc's rim parameterisation (cos(t pi/4), sin(t pi/4)). The central block's
// surface is the bulged cube
//   B(c) = (1 - b) a c + b sqrt(3) a d(c),   b = kBulge,
// the blend of the cube of half-width a and the sphere through its corners.
// Its interior is the transfinite (Gordon-Hall) interpolation of its six
// faces over a uniform (2k)^3 grid of (u, v, w) in [-1, 1]^3: the sum of the
// three face blends minus the twelve edge blends plus the trilinear corner
// blend, which reproduces B on every face (the 3D Coons patch). Each of the six
// frusta is a 2k x 2k x m grid of the radial blend
//   P(c, r) = (1 - r) B(c) + r R d(c),   r = l / m,
// c on its face of the cube. Both B and d are computed from c alone, so the
// seams between blocks are bit-identical except at the central block's
// surface, where the Gordon-Hall sum agrees with B to round-off and the
// merge joins them.
//
// Sizes: k, m as for the disc (ogrid_counts: k cells from the centre to the
// block face, m across the frustum, nr = 1 made as nr = 2); the block's
// half-width is a = s R with s = k / (m + sqrt(3) k), which makes the central
// block's cells (edge a / k) as long as the frusta's shortest radial edges,
// those along the cube's diagonals ((R - sqrt(3) a) / m). For k = m, s =
// 0.366 and both are 0.73 R / nr. (The disc's s = 0.40-0.45 would leave
// 0.44 R / nr along the diagonals in 3D and cut the stable step by 40%.)
// The bulge b = 0.4 as for the disc; measured over nr = 1..30 on the eight
// corner Jacobians of each hex: positive everywhere, worst scaled Jacobian
// 0.675 (nr = 1, 2; 0.74 from nr = 6), worst min/max corner det 0.13 at
// nr = 1, 2 (one frustum cell spans from the block, 0.47 to 0.63 R, to R:
// its outer face has three times the area of its inner one), 0.25 at 4,
// 0.44 at 8, 0.69 at 20; edges between 0.72 and 2.3 R / nr (1.57 for even
// nr); largest/smallest cell volume about 7.5 at most (the outer frustum
// cells subtend the same solid angle as the inner ones at up to twice the
// radius); the stable-step length V / A_max (volume over largest face) is
// >= 0.57 R / nr from nr = 4 (0.59 at nr = 20 to 30, the central block's
// corner cells and the frusta's diagonal cells alike; 0.47 at nr = 1, 2).
// b = 0.3 or 0.5 lower the worst scaled Jacobian to 0.65 and 0.61, and
// b = 0.2, 0.3 the stable-step length to 0.55, 0.58 R / nr (nr = 20).
//
// Counts: (2k)^3 + 6 (2k)^2 m cells (4 nr^3 for even nr, about the 4/3 pi nr^3
// of nr spherical shells of cubic cells); (2k+1)^3 + m (24 k^2 + 2) nodes
// (every frustum layer l >= 1 is a cube-sphere shell of 24 k^2 + 2 nodes). For
// radial 8: 2048 cells, 2273 nodes, 386 on the surface. Nodes are numbered by
// first appearance: the central block (u fastest, then v, w), then the
// frusta on +x, +y, -x, -y, +z, -z.
//
// The frustum on the face with outward normal e is the +x frustum rotated by
// a proper rotation (a signed permutation of determinant +1) taking +x to e:
// the +x hex (l, j1, j2) (l+1, j1, j2) (l+1, j1+1, j2) (l, j1+1, j2), then
// the same at j2+1, runs radial, +y, +z, which is right-handed, and a
// rotation keeps it so: every Jacobian is positive. Group "surface": the
// nodes on the sphere (r = R), ascending.
Mesh make_sphere(const MeshDef& def, ElementType type) {
  if (type != ElementType::tet4) require_type(def, type, ElementType::hex8);
  require_positive(def, def.radius, "radius");
  require_cells(def, def.radial, "cells.radial");
  const OGridCounts c = ogrid_counts(def.radial);
  const int k = c.k, m = c.m, w = 2 * k + 1;
  {
    const double kk = k, mm = m;
    const double nodes = (2 * kk + 1) * (2 * kk + 1) * (2 * kk + 1) + mm * (24 * kk * kk + 2);
    const double cells = 8 * kk * kk * kk + 24 * kk * kk * mm;
    require_fits(def, nodes, 8 * cells);
  }
  const double R = def.radius;
  const double a = R * k / (m + std::numbers::sqrt3 * k);
  const double quarter = std::numbers::pi / 4;
  // tan(t pi/4), exactly +-1 at the cube's faces and 0 at its centre lines.
  const auto eq = [&](double t) { return t == 1 || t == -1 ? t : std::tan(t * quarter); };
  const auto direction = [&](const Vec3& p) {
    return Vec3(eq(p.x()), eq(p.y()), eq(p.z())).normalized();
  };
  const auto bulged = [&](const Vec3& p) {
    return ((1 - kBulge) * a * p + kBulge * std::numbers::sqrt3 * a * direction(p)).eval();
  };
  const double snap = 1e-12 * R;
  const auto clean = [&](Vec3 p) {
    for (int d = 0; d < 3; ++d) {
      if (std::abs(p[d]) < snap) p[d] = 0.0;  // also turns -0.0 into +0.0
    }
    return p;
  };
  // Merge tolerance: far below the shortest edge (0.72 R / nr) and far above
  // round-off (1e-16 R), as for the O-grid section.
  NodeMerger<3> merger(1e-9 * R / def.radial);
  std::vector<char> on_surface;
  const auto add = [&](const Vec3& p, bool seam, bool surface) {
    const int id = seam ? merger.add(clean(p)) : merger.add_unique(clean(p));
    if (static_cast<std::size_t>(id) >= on_surface.size()) on_surface.resize(id + 1, 0);
    if (surface) on_surface[id] = 1;
    return id;
  };
  const auto frac = [&](int i) { return static_cast<double>(i - k) / k; };  // in [-1, 1]
  Mesh mesh;
  mesh.type = ElementType::hex8;
  const auto hex = [&](const std::vector<int>& id, int stride1, int stride2, int base) {
    // base = corner 0; strides along the element's first, second and third
    // directions are 1, stride1, stride2 (a structured block).
    const int c0 = base, c1 = base + 1, c2 = base + 1 + stride1, c3 = base + stride1;
    mesh.connectivity.insert(mesh.connectivity.end(),
                             {id[c0], id[c1], id[c2], id[c3], id[c0 + stride2], id[c1 + stride2],
                              id[c2 + stride2], id[c3 + stride2]});
  };

  // Central block: Gordon-Hall interpolation of the bulged faces.
  {
    std::vector<int> id(static_cast<std::size_t>(w) * w * w);
    for (int l = 0; l < w; ++l) {
      for (int j = 0; j < w; ++j) {
        for (int i = 0; i < w; ++i) {
          const Vec3 p(frac(i), frac(j), frac(l));
          Vec3 f;  // blend weights of the +1 faces
          for (int d = 0; d < 3; ++d) f[d] = 0.5 * (1 + p[d]);
          const auto weight = [&](int d, int side) { return side > 0 ? f[d] : 1 - f[d]; };
          Vec3 x = Vec3::Zero();
          for (int d = 0; d < 3; ++d) {
            for (int side : {-1, 1}) {
              Vec3 q = p;
              q[d] = side;
              x += weight(d, side) * bulged(q);
            }
          }
          for (int d = 0; d < 3; ++d) {
            const int e = (d + 1) % 3;
            for (int sd : {-1, 1}) {
              for (int se : {-1, 1}) {
                Vec3 q = p;
                q[d] = sd;
                q[e] = se;
                x -= weight(d, sd) * weight(e, se) * bulged(q);
              }
            }
          }
          for (int sx : {-1, 1}) {
            for (int sy : {-1, 1}) {
              for (int sz : {-1, 1}) {
                x += weight(0, sx) * weight(1, sy) * weight(2, sz) * bulged(Vec3(sx, sy, sz));
              }
            }
          }
          const bool seam = i == 0 || j == 0 || l == 0 || i == w - 1 || j == w - 1 || l == w - 1;
          id[i + w * (j + w * l)] = add(x, seam, false);
        }
      }
    }
    for (int l = 0; l < 2 * k; ++l) {
      for (int j = 0; j < 2 * k; ++j) {
        for (int i = 0; i < 2 * k; ++i) hex(id, w, w * w, i + w * (j + w * l));
      }
    }
  }
  // Frusta: the +x one's points c = (1, t1, t2), rotated to each face.
  const auto rotate = [](const Vec3& p, int face) -> Vec3 {
    switch (face) {
      case 1: return Vec3(-p.y(), p.x(), p.z());   // +y: a quarter turn about z
      case 2: return Vec3(-p.x(), -p.y(), p.z());  // -x: a half turn about z
      case 3: return Vec3(p.y(), -p.x(), p.z());   // -y
      case 4: return Vec3(-p.z(), p.y(), p.x());   // +z: a quarter turn about y
      case 5: return Vec3(p.z(), p.y(), -p.x());   // -z
      default: return p;                            // +x
    }
  };
  const int layer = m + 1;
  for (int face = 0; face < 6; ++face) {
    // id[l + layer (j1 + w j2)]: radial fastest, so that the element's first
    // direction is radial.
    std::vector<int> id(static_cast<std::size_t>(layer) * w * w);
    for (int j2 = 0; j2 < w; ++j2) {
      for (int j1 = 0; j1 < w; ++j1) {
        const Vec3 q = rotate(Vec3(1, frac(j1), frac(j2)), face);  // exact: +-1, (j - k) / k
        const Vec3 inner = bulged(q), outer = R * direction(q);
        for (int l = 0; l <= m; ++l) {
          const double r = static_cast<double>(l) / m;
          const bool seam = l == 0 || j1 == 0 || j2 == 0 || j1 == w - 1 || j2 == w - 1;
          id[l + layer * (j1 + w * j2)] = add((1 - r) * inner + r * outer, seam, l == m);
        }
      }
    }
    for (int j2 = 0; j2 < 2 * k; ++j2) {
      for (int j1 = 0; j1 < 2 * k; ++j1) {
        for (int l = 0; l < m; ++l) hex(id, layer, layer * w, l + layer * (j1 + w * j2));
      }
    }
  }
  mesh.nodes.reserve(merger.points().size());
  for (const Vec3& p : merger.points()) mesh.nodes.push_back(def.origin + p);
  auto& surface = mesh.node_groups["surface"];
  for (int i = 0; i < static_cast<int>(on_surface.size()); ++i) {
    if (on_surface[i]) surface.push_back(i);
  }
  // tet4: after the surface group, which keeps the corner nodes on r = R (the
  // new face-centre nodes of the surface faces lie just inside the sphere).
  if (type == ElementType::tet4) split_hexes_with_centres(mesh);
  return mesh;
}

}  // namespace

Mesh generate_mesh(const MeshDef& def, ElementType type) {
  if (def.generate == "box") return make_box(def, type);
  if (def.generate == "rectangle") return make_rectangle(def, type);
  if (def.generate == "cylinder") return make_cylinder(def, type);
  if (def.generate == "disc") return make_disc(def, type);
  if (def.generate == "sphere") return make_sphere(def, type);
  if (def.generate == "rod") {
    fail(def, "generator '" + def.generate +
                  "' is not available yet (available: box, rectangle, cylinder, disc, sphere)");
  }
  fail(def, "unknown generator '" + def.generate +
                "' (available: box, rectangle, cylinder, disc, sphere)");
}

}  // namespace impact
