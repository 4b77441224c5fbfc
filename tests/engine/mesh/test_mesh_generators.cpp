// Mesh generators (engine/mesh_generators.cpp): counts, exact volumes and
// areas, positive Jacobians at every corner, element quality of the O-grid,
// no duplicate nodes, conformity of the O-grid, placement along each axis,
// the half disc's axis, the cubed-sphere O-grid, and bad inputs.

#include "mesh/mesh_generators.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>  // cross()
#include <Eigen/LU>        // determinant()

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace impact {
namespace {

constexpr double pi = std::numbers::pi;

// --- element geometry -------------------------------------------------------

// VTK_HEXAHEDRON / VTK_QUAD corner positions in the reference element.
constexpr int kHexCorner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
constexpr int kQuadCorner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};

// det(dx/dxi) of the trilinear map of hex element e at reference point xi.
double hex_det(const Mesh& mesh, int e, const Vec3& xi) {
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  for (int a = 0; a < 8; ++a) {
    const Vec3& x = mesh.nodes[mesh.connectivity[8 * e + a]];
    const double s0 = kHexCorner[a][0], s1 = kHexCorner[a][1], s2 = kHexCorner[a][2];
    const double f0 = 1 + s0 * xi[0], f1 = 1 + s1 * xi[1], f2 = 1 + s2 * xi[2];
    const Vec3 grad(s0 * f1 * f2 / 8, f0 * s1 * f2 / 8, f0 * f1 * s2 / 8);
    J += x * grad.transpose();
  }
  return J.determinant();
}

// det(dx/dxi) of the bilinear map of quad element e in the x-y plane.
double quad_det(const Mesh& mesh, int e, double xi, double eta) {
  Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
  for (int a = 0; a < 4; ++a) {
    const Vec3& x = mesh.nodes[mesh.connectivity[4 * e + a]];
    const double s0 = kQuadCorner[a][0], s1 = kQuadCorner[a][1];
    const Eigen::Vector2d grad(s0 * (1 + s1 * eta) / 4, (1 + s0 * xi) * s1 / 4);
    J += Eigen::Vector2d(x.x(), x.y()) * grad.transpose();
  }
  return J.determinant();
}

// The Jacobian determinant at each corner of element e.
std::vector<double> corner_dets(const Mesh& mesh, int e) {
  std::vector<double> d;
  if (mesh.type == ElementType::hex8) {
    for (const auto& c : kHexCorner) d.push_back(hex_det(mesh, e, Vec3(c[0], c[1], c[2])));
  } else {
    for (const auto& c : kQuadCorner) d.push_back(quad_det(mesh, e, c[0], c[1]));
  }
  return d;
}

// Volume (hex8) or area (quad4) of the mesh: 2-point Gauss per direction.
// det J of a trilinear (bilinear) map is at most quadratic in each reference
// coordinate, and 2-point Gauss is exact to cubics, so this is exact up to
// round-off.
double measure(const Mesh& mesh) {
  const double g = 1 / std::sqrt(3.0);
  double sum = 0;
  for (int e = 0; e < mesh.element_count(); ++e) {
    if (mesh.type == ElementType::hex8) {
      for (int i = 0; i < 8; ++i) {
        sum += hex_det(mesh, e, g * Vec3(kHexCorner[i][0], kHexCorner[i][1], kHexCorner[i][2]));
      }
    } else {
      for (int i = 0; i < 4; ++i) sum += quad_det(mesh, e, g * kQuadCorner[i][0], g * kQuadCorner[i][1]);
    }
  }
  return sum;
}

double min_node_distance(const Mesh& mesh) {
  double best = INFINITY;
  for (int i = 0; i < mesh.node_count(); ++i) {
    for (int j = i + 1; j < mesh.node_count(); ++j) {
      best = std::min(best, (mesh.nodes[i] - mesh.nodes[j]).norm());
    }
  }
  return best;
}

// Every corner positive; returns the worst element's min/max corner det.
double worst_jacobian_ratio(const Mesh& mesh) {
  double worst = 1;
  for (int e = 0; e < mesh.element_count(); ++e) {
    const std::vector<double> d = corner_dets(mesh, e);
    const auto [lo, hi] = std::minmax_element(d.begin(), d.end());
    EXPECT_GT(*lo, 0) << "element " << e;
    worst = std::min(worst, *lo / *hi);
  }
  return worst;
}

// --- definitions --------------------------------------------------------------

SourceRef where() { return {"scene.yaml", 12, "bodies.0.mesh"}; }

MeshDef box_def(Vec3 size, std::array<int, 3> cells, Vec3 origin = Vec3::Zero()) {
  MeshDef d;
  d.generate = "box";
  d.size = size;
  d.cells = cells;
  d.origin = origin;
  d.where = where();
  return d;
}

MeshDef rectangle_def(double lx, double ly, int nx, int ny) {
  MeshDef d;
  d.generate = "rectangle";
  d.size = Vec3(lx, ly, 0);
  d.cells = {nx, ny, 1};
  d.where = where();
  return d;
}

MeshDef cylinder_def(double radius, double length, int radial, int axial, int axis = 2,
                     Vec3 origin = Vec3::Zero()) {
  MeshDef d;
  d.generate = "cylinder";
  d.radius = radius;
  d.length = length;
  d.radial = radial;
  d.axial = axial;
  d.axis = axis;
  d.origin = origin;
  d.where = where();
  return d;
}

MeshDef disc_def(double radius, int radial, bool half) {
  MeshDef d;
  d.generate = "disc";
  d.radius = radius;
  d.radial = radial;
  d.half = half;
  d.where = where();
  return d;
}

// The O-grid counts documented in mesh_generators.cpp: k cells centre ->
// central block side, m cells across the ring.
std::pair<int, int> ogrid_km(int nr) {
  const int k = std::max(1, nr / 2);
  return {k, std::max(1, nr - k)};
}

// Area of the regular polygon of n sides inscribed in a circle of radius R.
double polygon_area(double R, int n) { return 0.5 * n * R * R * std::sin(2 * pi / n); }

// --- box and rectangle ----------------------------------------------------------

TEST(Box, CountsGroupsAndVolume) {
  const Vec3 origin(1, -2, 0.5), size(0.3, 0.4, 0.5);
  const Mesh mesh = generate_mesh(box_def(size, {3, 4, 5}, origin), ElementType::hex8);
  EXPECT_EQ(mesh.type, ElementType::hex8);
  EXPECT_EQ(mesh.node_count(), 4 * 5 * 6);
  EXPECT_EQ(mesh.element_count(), 3 * 4 * 5);
  ASSERT_EQ(mesh.connectivity.size(), 8u * 60u);

  // Faces: the node count of each face and the coordinate, exactly.
  const std::map<std::string, std::pair<int, double>> faces = {
      {"xmin", {5 * 6, origin.x()}},           {"xmax", {5 * 6, origin.x() + size.x()}},
      {"ymin", {4 * 6, origin.y()}},           {"ymax", {4 * 6, origin.y() + size.y()}},
      {"zmin", {4 * 5, origin.z()}},           {"zmax", {4 * 5, origin.z() + size.z()}}};
  for (const auto& [name, expect] : faces) {
    ASSERT_TRUE(mesh.node_groups.count(name)) << name;
    const std::vector<int>& g = mesh.node_groups.at(name);
    EXPECT_EQ(static_cast<int>(g.size()), expect.first) << name;
    const int dir = name[0] - 'x';
    for (int n : g) EXPECT_EQ(mesh.nodes[n][dir], expect.second) << name;
  }

  // Gauss volume of 60 hexes: each term carries ~1e-16 relative round-off,
  // so 1e-12 is generous and far below any missing or overlapping cell (1/60).
  const double volume = size.prod();
  EXPECT_NEAR(measure(mesh), volume, 1e-12 * volume);
  // A brick: every corner det is the cell volume / 8.
  for (int e = 0; e < mesh.element_count(); ++e) {
    for (double d : corner_dets(mesh, e)) EXPECT_NEAR(d, volume / 60 / 8, 1e-12 * volume);
  }
  // Smallest spacing is 0.1 (x); any duplicate would give 0.
  EXPECT_NEAR(min_node_distance(mesh), 0.1, 1e-12);
}

TEST(Rectangle, CountsGroupsAreaOrientation) {
  const Mesh mesh = generate_mesh(rectangle_def(2.0, 0.5, 8, 3), ElementType::quad4);
  EXPECT_EQ(mesh.type, ElementType::quad4);
  EXPECT_EQ(mesh.node_count(), 9 * 4);
  EXPECT_EQ(mesh.element_count(), 8 * 3);
  for (const Vec3& x : mesh.nodes) EXPECT_EQ(x.z(), 0.0);
  EXPECT_EQ(mesh.node_groups.at("xmin").size(), 4u);
  EXPECT_EQ(mesh.node_groups.at("xmax").size(), 4u);
  EXPECT_EQ(mesh.node_groups.at("ymin").size(), 9u);
  EXPECT_EQ(mesh.node_groups.at("ymax").size(), 9u);
  for (int n : mesh.node_groups.at("xmax")) EXPECT_EQ(mesh.nodes[n].x(), 2.0);
  for (int n : mesh.node_groups.at("ymax")) EXPECT_EQ(mesh.nodes[n].y(), 0.5);
  // Same round-off argument as the box.
  EXPECT_NEAR(measure(mesh), 1.0, 1e-12);
  // Counter-clockwise: every corner det is +cell area / 4.
  EXPECT_DOUBLE_EQ(worst_jacobian_ratio(mesh), 1.0);
  EXPECT_NEAR(min_node_distance(mesh), 0.5 / 3, 1e-12);
}

// --- cylinder -------------------------------------------------------------------

TEST(Cylinder, CountsFollowTheDocumentedMapping) {
  // radial 8 -> k = 4, m = 4: an 8 x 8 central block plus 4 ring blocks of 8 x 4.
  const Mesh m8 = generate_mesh(cylinder_def(0.01, 0.3, 8, 60), ElementType::hex8);
  EXPECT_EQ(m8.element_count(), (64 + 4 * 8 * 4) * 60);  // 192 per layer, 11520
  EXPECT_EQ(m8.node_count(), (81 + 4 * 8 * 4) * 61);     // 209 per layer, 12749

  for (int nr = 1; nr <= 12; ++nr) {
    const auto [k, m] = ogrid_km(nr);
    const Mesh mesh = generate_mesh(cylinder_def(1.0, 1.0, nr, 2), ElementType::hex8);
    // Per layer: (2k)^2 central cells + 4 blocks of 2k x m; nodes: (2k+1)^2 of
    // the central block, each ring block adds 2k x m once its seams are merged.
    EXPECT_EQ(mesh.element_count(), (4 * k * k + 8 * k * m) * 2) << nr;
    EXPECT_EQ(mesh.node_count(), ((2 * k + 1) * (2 * k + 1) + 8 * k * m) * 3) << nr;
    // "radial: nr" should look like a polar grid of nr rings: pi nr^2 cells
    // per layer; the O-grid has 3 nr^2 for even nr (within 2x for nr >= 2).
    if (nr >= 2) {
      const double ratio = mesh.element_count() / 2.0 / (pi * nr * nr);
      EXPECT_GT(ratio, 0.5) << nr;
      EXPECT_LT(ratio, 2.0) << nr;
    }
  }
}

TEST(Cylinder, VolumeIsTheInscribedPolygonTimesLength) {
  const double R = 0.02, L = 0.15;
  for (int nr : {1, 2, 3, 5, 8, 13}) {
    const Mesh mesh = generate_mesh(cylinder_def(R, L, nr, 4), ElementType::hex8);
    // The rim has N = 8k straight segments, each hex is a straight prism over
    // its bilinear section quad, so the mesh fills exactly the inscribed
    // N-gon times L; 1e-12 covers the round-off of a few hundred terms.
    const int N = 8 * ogrid_km(nr).first;
    const double exact = polygon_area(R, N) * L;
    const double volume = measure(mesh);
    EXPECT_NEAR(volume, exact, 1e-12 * exact) << nr;
    // Against the true cylinder: the N-gon misses 1 - sin(x)/x of pi R^2
    // with x = 2 pi / N, which is below x^2 / 6 (alternating series).
    const double x = 2 * pi / N;
    const double deficit = 1 - volume / (pi * R * R * L);
    EXPECT_GT(deficit, 0) << nr;
    EXPECT_LE(deficit, x * x / 6) << nr;
  }
}

// Shortest and longest element edge of a mesh.
std::pair<double, double> edge_range(const Mesh& mesh) {
  static const int hex_edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                       {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  static const int quad_edges[4][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  const int npe = nodes_per_element(mesh.type);
  const int ne = mesh.type == ElementType::hex8 ? 12 : 4;
  double lo = INFINITY, hi = 0;
  for (int e = 0; e < mesh.element_count(); ++e) {
    for (int i = 0; i < ne; ++i) {
      const int* ab = mesh.type == ElementType::hex8 ? hex_edges[i] : quad_edges[i];
      const double len = (mesh.nodes[mesh.connectivity[npe * e + ab[0]]] -
                          mesh.nodes[mesh.connectivity[npe * e + ab[1]]]).norm();
      lo = std::min(lo, len);
      hi = std::max(hi, len);
    }
  }
  return {lo, hi};
}

TEST(Cylinder, PositiveJacobianQualityAndSizes) {
  for (int nr = 1; nr <= 16; ++nr) {
    // Axial cells of about the section's cell size, so that the axial edges
    // do not decide the edge range below.
    const double R = 1.0;
    const Mesh mesh = generate_mesh(cylinder_def(R, 1.0, nr, nr), ElementType::hex8);
    // The brief's bound: no element with min/max corner det below ~0.3. The
    // mapping was chosen on this measure (mesh_generators.cpp: worst 0.40 at
    // nr = 1, 2, rising with nr); 0.35 keeps the margin visible, and a broken
    // map (a folded or collapsed cell) would give <= 0.
    EXPECT_GE(worst_jacobian_ratio(mesh), 0.35) << nr;
    // About uniform sizes: edges between 0.73 and 2.3 times h = R / nr
    // (nr = 1 is made as nr = 2), asserted with some slack: [0.6 h, 2.5 h].
    const double h = R / std::max(nr, 2);
    const auto [lo, hi] = edge_range(mesh);
    EXPECT_GE(lo, 0.6 * h) << nr;
    EXPECT_LE(hi, 2.5 * h) << nr;
  }
}

TEST(Cylinder, NoDuplicateNodes) {
  for (int nr : {1, 2, 3, 6, 9}) {
    const double R = 0.05;
    const Mesh mesh = generate_mesh(cylinder_def(R, 0.1, nr, 3), ElementType::hex8);
    // h = R / nr is the nominal cell size; the shortest edges (radial, along
    // the diagonals) are about 0.73 h (0.36 h for nr = 1), a seam node left
    // unmerged would sit ~1e-16 h from its twin. 0.1 h separates them widely.
    EXPECT_GT(min_node_distance(mesh), 0.1 * R / nr) << nr;
  }
}

TEST(Cylinder, BaseAtOriginAlongEachAxis) {
  const double R = 0.03, L = 0.2;
  const Vec3 origin(1.0, -2.0, 3.0);
  for (int axis = 0; axis < 3; ++axis) {
    const Mesh mesh = generate_mesh(cylinder_def(R, L, 4, 5, axis, origin), ElementType::hex8);
    const int iu = (axis + 1) % 3, iv = (axis + 2) % 3;
    Vec3 lo = mesh.nodes[0], hi = mesh.nodes[0];
    double rmax = 0;
    for (const Vec3& x : mesh.nodes) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
      rmax = std::max(rmax, std::hypot(x[iu] - origin[iu], x[iv] - origin[iv]));
    }
    // Along the axis: exactly [origin, origin + L] (layer fractions reach 1
    // exactly); across: the rim points at 0, 90, 180, 270 degrees are exactly
    // at +-R, up to the rounding of origin + R (1e-15 relative).
    EXPECT_EQ(lo[axis], origin[axis]) << axis;
    EXPECT_EQ(hi[axis], origin[axis] + L) << axis;
    for (int d : {iu, iv}) {
      EXPECT_NEAR(lo[d], origin[d] - R, 1e-14) << axis;
      EXPECT_NEAR(hi[d], origin[d] + R, 1e-14) << axis;
    }
    EXPECT_NEAR(rmax, R, 1e-14) << axis;

    for (int n : mesh.node_groups.at("base")) EXPECT_EQ(mesh.nodes[n][axis], origin[axis]);
    for (int n : mesh.node_groups.at("top")) EXPECT_EQ(mesh.nodes[n][axis], origin[axis] + L);
    const std::vector<int>& along = mesh.node_groups.at("axis");
    EXPECT_EQ(along.size(), 6u);  // one per layer
    for (int n : along) {
      EXPECT_EQ(mesh.nodes[n][iu], origin[iu]);
      EXPECT_EQ(mesh.nodes[n][iv], origin[iv]);
    }
    // Lateral surface: 8k rim nodes per layer, all at R (round-off of the
    // cos/sin and of the origin shift, 1e-14 absolute for R = 0.03).
    const std::vector<int>& surface = mesh.node_groups.at("surface");
    EXPECT_EQ(surface.size(), static_cast<std::size_t>(8 * 2 * 6));
    for (int n : surface) {
      const double r = std::hypot(mesh.nodes[n][iu] - origin[iu], mesh.nodes[n][iv] - origin[iv]);
      EXPECT_NEAR(r, R, 1e-14);
    }
    // Positive Jacobian whatever the axis (the permutation is cyclic).
    EXPECT_GE(worst_jacobian_ratio(mesh), 0.35) << axis;
    // Volume unchanged by the axis choice (same bound as above).
    const double exact = polygon_area(R, 16) * L;
    EXPECT_NEAR(measure(mesh), exact, 1e-12 * exact) << axis;
  }
}

TEST(Cylinder, Deterministic) {
  const MeshDef def = cylinder_def(0.01, 0.05, 7, 3, 1, Vec3(0.1, 0.2, 0.3));
  const Mesh a = generate_mesh(def, ElementType::hex8);
  const Mesh b = generate_mesh(def, ElementType::hex8);
  ASSERT_EQ(a.node_count(), b.node_count());
  for (int i = 0; i < a.node_count(); ++i) EXPECT_EQ(a.nodes[i], b.nodes[i]);
  EXPECT_EQ(a.connectivity, b.connectivity);
  EXPECT_EQ(a.node_groups, b.node_groups);
}

// --- disc -----------------------------------------------------------------------

// Edges of a quad mesh (sorted node pair) -> how many quads use them.
std::map<std::pair<int, int>, int> edge_uses(const Mesh& mesh) {
  std::map<std::pair<int, int>, int> uses;
  for (int e = 0; e < mesh.element_count(); ++e) {
    for (int a = 0; a < 4; ++a) {
      int p = mesh.connectivity[4 * e + a], q = mesh.connectivity[4 * e + (a + 1) % 4];
      ++uses[{std::min(p, q), std::max(p, q)}];
    }
  }
  return uses;
}

TEST(Disc, AreaOrientationConformity) {
  const double R = 0.5;
  for (int nr = 1; nr <= 12; ++nr) {
    const Mesh mesh = generate_mesh(disc_def(R, nr, false), ElementType::quad4);
    const auto [k, m] = ogrid_km(nr);
    EXPECT_EQ(mesh.element_count(), 4 * k * k + 8 * k * m) << nr;
    for (const Vec3& x : mesh.nodes) EXPECT_EQ(x.z(), 0.0);
    // Exactly the inscribed 8k-gon: straight-edged quads over the rim's 8k
    // chords (see the cylinder test).
    const double exact = polygon_area(R, 8 * k);
    EXPECT_NEAR(measure(mesh), exact, 1e-12 * exact) << nr;
    EXPECT_GE(worst_jacobian_ratio(mesh), 0.35) << nr;  // as the cylinder
    EXPECT_GT(min_node_distance(mesh), 0.1 * R / nr) << nr;
    // Conforming: each edge in one or two quads, and the edges in one quad
    // are the 8k rim segments (both ends on the circle). With the exact area
    // and positive Jacobians this means the quads tile the polygon.
    int boundary = 0;
    for (const auto& [edge, n] : edge_uses(mesh)) {
      EXPECT_LE(n, 2);
      if (n == 1) {
        ++boundary;
        EXPECT_NEAR(mesh.nodes[edge.first].norm(), R, 1e-15);
        EXPECT_NEAR(mesh.nodes[edge.second].norm(), R, 1e-15);
      }
    }
    EXPECT_EQ(boundary, 8 * k) << nr;
    EXPECT_EQ(mesh.node_groups.at("surface").size(), static_cast<std::size_t>(8 * k)) << nr;
    EXPECT_EQ(mesh.node_groups.count("axis"), 0u);
  }
}

TEST(Disc, HalfIsTheMeridianSection) {
  const double R = 0.5;
  for (int nr = 1; nr <= 12; ++nr) {
    const Mesh mesh = generate_mesh(disc_def(R, nr, true), ElementType::quad4);
    const auto [k, m] = ogrid_km(nr);
    EXPECT_EQ(mesh.element_count(), (4 * k * k + 8 * k * m) / 2) << nr;
    for (const Vec3& x : mesh.nodes) EXPECT_GE(x.x(), 0.0);
    // Half the full disc's polygon, exactly (same round-off bound).
    const double exact = polygon_area(R, 8 * k) / 2;
    EXPECT_NEAR(measure(mesh), exact, 1e-12 * exact) << nr;
    EXPECT_GE(worst_jacobian_ratio(mesh), 0.35) << nr;  // as the cylinder
    EXPECT_GT(min_node_distance(mesh), 0.1 * R / nr) << nr;

    // The axis: 2k+1 central-block nodes plus m on each ring block, at x == 0
    // exactly (positive zero), from y = -R to y = R.
    const std::vector<int>& axis = mesh.node_groups.at("axis");
    EXPECT_EQ(static_cast<int>(axis.size()), 2 * k + 1 + 2 * m) << nr;
    double ylo = 0, yhi = 0;
    for (int n : axis) {
      EXPECT_EQ(mesh.nodes[n].x(), 0.0);
      EXPECT_FALSE(std::signbit(mesh.nodes[n].x()));
      ylo = std::min(ylo, mesh.nodes[n].y());
      yhi = std::max(yhi, mesh.nodes[n].y());
    }
    EXPECT_DOUBLE_EQ(ylo, -R);
    EXPECT_DOUBLE_EQ(yhi, R);
    const std::set<int> on_axis(axis.begin(), axis.end());
    int not_in_group = 0;
    for (int i = 0; i < mesh.node_count(); ++i) {
      if (mesh.nodes[i].x() == 0.0 && !on_axis.count(i)) ++not_in_group;
    }
    EXPECT_EQ(not_in_group, 0);
    // Boundary: 4k rim segments plus 2k + 2m axis segments.
    int rim = 0, cut = 0;
    for (const auto& [edge, n] : edge_uses(mesh)) {
      EXPECT_LE(n, 2);
      if (n != 1) continue;
      if (on_axis.count(edge.first) && on_axis.count(edge.second)) {
        ++cut;
      } else {
        ++rim;
        EXPECT_NEAR(mesh.nodes[edge.first].norm(), R, 1e-15);
        EXPECT_NEAR(mesh.nodes[edge.second].norm(), R, 1e-15);
      }
    }
    EXPECT_EQ(rim, 4 * k) << nr;
    EXPECT_EQ(cut, 2 * k + 2 * m) << nr;
  }
}

// --- sphere ---------------------------------------------------------------------

MeshDef sphere_def(double radius, int radial, Vec3 origin = Vec3::Zero()) {
  MeshDef d;
  d.generate = "sphere";
  d.radius = radius;
  d.radial = radial;
  d.origin = origin;
  d.where = where();
  return d;
}

// The six faces of a VTK_HEXAHEDRON, each ordered so that its normal
// (right-hand rule) points out of a positive-Jacobian hex.
constexpr int kHexFace[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

struct HexFaces {
  std::vector<std::array<int, 4>> boundary;  // faces of one hex only, outward order
  int shared = 0;                            // faces of exactly two hexes
  int overused = 0;                          // faces of three or more (never in a mesh)
};

HexFaces hex_faces(const Mesh& mesh) {
  std::map<std::array<int, 4>, std::pair<int, std::array<int, 4>>> uses;
  for (int e = 0; e < mesh.element_count(); ++e) {
    for (const auto& f : kHexFace) {
      std::array<int, 4> ids;
      for (int a = 0; a < 4; ++a) ids[a] = mesh.connectivity[8 * e + f[a]];
      std::array<int, 4> key = ids;
      std::sort(key.begin(), key.end());
      auto& u = uses[key];
      ++u.first;
      u.second = ids;
    }
  }
  HexFaces out;
  for (const auto& [key, u] : uses) {
    if (u.first == 1) out.boundary.push_back(u.second);
    if (u.first == 2) ++out.shared;
    if (u.first > 2) ++out.overused;
  }
  return out;
}

// Volume enclosed by bilinear quads (outward order) about `centre`, by the
// divergence theorem: V = 1/3 sum of int x . (x_s x x_t) ds dt, the integrand
// of degree 2 in each of s and t, so 2-point Gauss is exact.
double enclosed_volume(const Mesh& mesh, const std::vector<std::array<int, 4>>& faces,
                       const Vec3& centre) {
  const double g = 1 / std::sqrt(3.0);
  double sum = 0;
  for (const auto& f : faces) {
    for (const auto& q : kQuadCorner) {
      const double s = g * q[0], t = g * q[1];
      Vec3 x = Vec3::Zero(), xs = Vec3::Zero(), xt = Vec3::Zero();
      for (int a = 0; a < 4; ++a) {
        const Vec3 p = mesh.nodes[f[a]] - centre;
        const double sa = kQuadCorner[a][0], ta = kQuadCorner[a][1];
        x += p * (1 + sa * s) * (1 + ta * t) / 4;
        xs += p * sa * (1 + ta * t) / 4;
        xt += p * (1 + sa * s) * ta / 4;
      }
      sum += x.dot(xs.cross(xt));
    }
  }
  return sum / 3;
}

// Worst scaled Jacobian (det of the three unit edge vectors at a corner) of
// a hex mesh.
double worst_scaled_jacobian(const Mesh& mesh) {
  // At corner a of the reference cube, its three edges go to the corners
  // that differ from it in one coordinate, in x, y, z order: right-handed
  // for a positive-Jacobian hex.
  double worst = 1;
  for (int e = 0; e < mesh.element_count(); ++e) {
    for (int a = 0; a < 8; ++a) {
      Eigen::Matrix3d J;
      for (int d = 0; d < 3; ++d) {
        int b = 0;
        for (int c = 0; c < 8; ++c) {
          bool differs_only_in_d = true;
          for (int dd = 0; dd < 3; ++dd) {
            if ((kHexCorner[c][dd] != kHexCorner[a][dd]) != (dd == d)) differs_only_in_d = false;
          }
          if (differs_only_in_d) b = c;
        }
        const Vec3 edge =
            mesh.nodes[mesh.connectivity[8 * e + b]] - mesh.nodes[mesh.connectivity[8 * e + a]];
        J.col(d) = kHexCorner[b][d] > kHexCorner[a][d] ? edge.normalized() : (-edge).normalized();
      }
      worst = std::min(worst, J.determinant());
    }
  }
  return worst;
}

TEST(Sphere, CountsFollowTheDocumentedMapping) {
  // radial 8 -> k = 4, m = 4: an 8^3 central block and six 8 x 8 x 4 frusta.
  const Mesh m8 = generate_mesh(sphere_def(0.01, 8), ElementType::hex8);
  EXPECT_EQ(m8.type, ElementType::hex8);
  EXPECT_EQ(m8.element_count(), 512 + 6 * 64 * 4);  // 2048
  EXPECT_EQ(m8.node_count(), 729 + 4 * 386);        // 2273
  EXPECT_EQ(m8.node_groups.at("surface").size(), 386u);

  for (int nr = 1; nr <= 12; ++nr) {
    const auto [k, m] = ogrid_km(nr);
    const Mesh mesh = generate_mesh(sphere_def(1.0, nr), ElementType::hex8);
    // (2k)^3 central cells + 6 frusta of (2k)^2 x m; nodes: the central
    // block's (2k+1)^3, then each frustum layer is a closed cube-sphere shell
    // of 6 (2k)^2 + 2 nodes once the seams are merged.
    EXPECT_EQ(mesh.element_count(), 8 * k * k * k + 24 * k * k * m) << nr;
    EXPECT_EQ(mesh.node_count(), (2 * k + 1) * (2 * k + 1) * (2 * k + 1) + m * (24 * k * k + 2))
        << nr;
    EXPECT_EQ(mesh.node_groups.at("surface").size(), static_cast<std::size_t>(24 * k * k + 2))
        << nr;
    // "radial: nr" should look like nr spherical shells of cubic cells,
    // 4/3 pi nr^3 cells; the O-grid has 4 nr^3 for even nr, and fewer for
    // odd nr, whose central block is the smaller part: 56 cells at nr = 3
    // (k = 1, m = 2), 0.50 of 4/3 pi 27, then 0.67 at 5. Within [0.45, 2]
    // for nr >= 2.
    if (nr >= 2) {
      const double ratio = mesh.element_count() / (4.0 / 3.0 * pi * nr * nr * nr);
      EXPECT_GT(ratio, 0.45) << nr;
      EXPECT_LT(ratio, 2.0) << nr;
    }
  }
}

TEST(Sphere, ConformingAndVolumeOfTheInscribedSurface) {
  const double R = 0.02;
  const Vec3 origin(0.1, -0.2, 0.3);
  for (int nr : {1, 2, 3, 5, 8, 12}) {
    const Mesh mesh = generate_mesh(sphere_def(R, nr, origin), ElementType::hex8);
    const auto [k, m] = ogrid_km(nr);
    // Conforming: every face in one or two hexes; the faces in one are the
    // 6 (2k)^2 surface quads, all four nodes on the sphere.
    const HexFaces faces = hex_faces(mesh);
    EXPECT_EQ(faces.overused, 0) << nr;
    ASSERT_EQ(faces.boundary.size(), static_cast<std::size_t>(24 * k * k)) << nr;
    for (const auto& f : faces.boundary) {
      for (int n : f) EXPECT_NEAR((mesh.nodes[n] - origin).norm(), R, 1e-15) << nr;
    }
    // The hexes fill exactly the volume their surface quads enclose (the
    // polyhedral volume, bilinear faces): both sides exact to round-off, so
    // 1e-12 relative; a gap, an overlap or an inverted hex would break it.
    const double volume = measure(mesh);
    const double enclosed = enclosed_volume(mesh, faces.boundary, origin);
    EXPECT_NEAR(volume, enclosed, 1e-12 * enclosed) << nr;
    // Against the ball: each surface quad is a convex combination of its
    // corners, which lie on the sphere, so the mesh is inside the ball
    // (deficit > 0). If all corners of every quad are within an angle rho of
    // the quad's mean direction, every point of the surface is at least
    // R cos(rho) from the centre, and the surface, which encloses the centre,
    // encloses the ball of that radius: deficit <= 1 - cos^3(rho).
    double rho = 0;
    for (const auto& f : faces.boundary) {
      Vec3 mean = Vec3::Zero();
      for (int n : f) mean += (mesh.nodes[n] - origin).normalized();
      mean.normalize();
      for (int n : f) {
        const double c = std::clamp(mean.dot((mesh.nodes[n] - origin).normalized()), -1.0, 1.0);
        rho = std::max(rho, std::acos(c));
      }
    }
    const double ball = 4.0 / 3.0 * pi * R * R * R;
    const double deficit = 1 - volume / ball;
    EXPECT_GT(deficit, 0) << nr;
    EXPECT_LE(deficit, 1 - std::pow(std::cos(rho), 3)) << nr;
    // The surface spacing is about pi R / (4k) at the faces' centres (the
    // disc's rim spacing), so rho ~ pi / (4 sqrt(2) k) = 0.56 / k; measured
    // 0.55 at k = 1, 0.15 at k = 4 (the cube-corner quads are skewed), for
    // bounds of 38% and 3.4% and deficits of 23% and 1.7%.
    EXPECT_LT(rho, 0.75 / k) << nr;
  }
}

TEST(Sphere, PositiveJacobianQualityAndSizes) {
  for (int nr = 1; nr <= 14; ++nr) {
    const double R = 1.0;
    const Mesh mesh = generate_mesh(sphere_def(R, nr), ElementType::hex8);
    // min/max corner det per hex, every corner positive (worst_jacobian_ratio
    // checks). Measured (mesh_generators.cpp): 0.13 at nr = 1, 2, where one
    // frustum cell spans from the block (0.47 to 0.63 R) to R and its outer
    // face has three times the area of its inner one; 0.16 at 3, 0.25 at 4, rising to 0.44 at 8
    // and 0.60 at 14. Asserted with margin: 0.1, and 0.35 from nr = 8.
    const double ratio = worst_jacobian_ratio(mesh);
    EXPECT_GE(ratio, nr >= 8 ? 0.35 : 0.1) << nr;
    // Angles: worst scaled Jacobian 0.675 measured (nr = 1, 2), 0.74 from
    // nr = 6; a folded or flattened corner would be near 0.
    EXPECT_GE(worst_scaled_jacobian(mesh), 0.6) << nr;
    // Sizes as the cylinder's: edges 0.72 h to 2.3 h (h = R / nr, nr = 1 made
    // as 2), asserted within [0.6 h, 2.5 h]; the shortest edge sets the
    // stable step.
    const double h = R / std::max(nr, 2);
    const auto [lo, hi] = edge_range(mesh);
    EXPECT_GE(lo, 0.6 * h) << nr;
    EXPECT_LE(hi, 2.5 * h) << nr;
  }
}

TEST(Sphere, NoDuplicateNodesAndSymmetric) {
  for (int nr : {1, 2, 3, 6, 9}) {
    const double R = 0.05;
    const Mesh mesh = generate_mesh(sphere_def(R, nr), ElementType::hex8);
    // As the cylinder: the shortest edges are 0.72 h, an unmerged seam node
    // would sit ~1e-16 h from its twin.
    EXPECT_GT(min_node_distance(mesh), 0.1 * R / nr) << nr;
    // Mirror-symmetric about the three coordinate planes (the cubed sphere
    // is): every mirrored node has a twin within round-off.
    for (int d = 0; d < 3; ++d) {
      int unmatched = 0;
      for (const Vec3& x : mesh.nodes) {
        Vec3 y = x;
        y[d] = -y[d];
        double best = INFINITY;
        for (const Vec3& z : mesh.nodes) best = std::min(best, (z - y).norm());
        if (best > 1e-14 * R) ++unmatched;
      }
      EXPECT_EQ(unmatched, 0) << nr << " plane " << d;
    }
  }
}

TEST(Sphere, CentredAtOriginWithSurfaceGroup) {
  const double R = 0.01;
  const Vec3 origin(1.0, -2.0, 3.0);
  for (int nr : {1, 4, 7}) {
    const Mesh mesh = generate_mesh(sphere_def(R, nr, origin), ElementType::hex8);
    // One node exactly at the centre (the central block's middle, snapped),
    // and the six poles exactly at +-R along each axis, up to the rounding
    // of origin + R.
    int centre = 0;
    Vec3 lo = mesh.nodes[0], hi = mesh.nodes[0];
    for (const Vec3& x : mesh.nodes) {
      if (x == origin) ++centre;
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    EXPECT_EQ(centre, 1) << nr;
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(lo[d], origin[d] - R) << nr;
      EXPECT_EQ(hi[d], origin[d] + R) << nr;
    }
    // The surface group: exactly the nodes at r = R (1e-14 covers the
    // rounding of the origin shift), each once, ascending.
    const std::vector<int>& surface = mesh.node_groups.at("surface");
    EXPECT_TRUE(std::is_sorted(surface.begin(), surface.end()));
    EXPECT_EQ(std::adjacent_find(surface.begin(), surface.end()), surface.end());
    const std::set<int> in_group(surface.begin(), surface.end());
    for (int i = 0; i < mesh.node_count(); ++i) {
      const double r = (mesh.nodes[i] - origin).norm();
      if (in_group.count(i)) {
        EXPECT_NEAR(r, R, 1e-14) << nr;
      } else {
        EXPECT_LT(r, R * (1 - 0.1 / std::max(nr, 2))) << nr;  // an interior node is a layer inside
      }
    }
    EXPECT_EQ(mesh.node_groups.size(), 1u);
  }
}

TEST(Sphere, Deterministic) {
  const MeshDef def = sphere_def(0.01, 5, Vec3(0.1, 0.2, 0.3));
  const Mesh a = generate_mesh(def, ElementType::hex8);
  const Mesh b = generate_mesh(def, ElementType::hex8);
  ASSERT_EQ(a.node_count(), b.node_count());
  for (int i = 0; i < a.node_count(); ++i) EXPECT_EQ(a.nodes[i], b.nodes[i]);
  EXPECT_EQ(a.connectivity, b.connectivity);
  EXPECT_EQ(a.node_groups, b.node_groups);
}

// --- bad input ------------------------------------------------------------------

void expect_error(const MeshDef& def, ElementType type, const std::string& fragment) {
  try {
    generate_mesh(def, type);
    ADD_FAILURE() << "no error for " << def.generate << ", expected '" << fragment << "'";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scene.yaml:12"), std::string::npos) << what;
    EXPECT_NE(what.find("bodies.0.mesh"), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(MeshErrors, BadSizesCellsAndFamilies) {
  const ElementType hex = ElementType::hex8, quad = ElementType::quad4;
  expect_error(box_def(Vec3(0, 1, 1), {1, 1, 1}), hex, "size[0] (lx) must be a positive");
  expect_error(box_def(Vec3(1, -1, 1), {1, 1, 1}), hex, "size[1] (ly) must be a positive");
  expect_error(box_def(Vec3(1, 1, NAN), {1, 1, 1}), hex, "size[2] (lz) must be a positive");
  expect_error(box_def(Vec3(1, 1, 1), {1, 0, 1}), hex, "cells[1] (ny) must be >= 1");
  expect_error(box_def(Vec3(1, 1, 1), {1, 1, -3}), hex, "cells[2] (nz) must be >= 1");
  expect_error(box_def(Vec3(1, 1, 1), {1, 1, 1}), quad, "makes hex8 elements only");
  expect_error(box_def(Vec3(1, 1, 1), {2000, 2000, 2000}), hex, "too many cells");

  expect_error(rectangle_def(1, 0, 1, 1), quad, "size[1] (ly) must be a positive");
  expect_error(rectangle_def(1, 1, 0, 1), quad, "cells[0] (nx) must be >= 1");
  expect_error(rectangle_def(1, 1, 1, 1), hex, "makes quad4 elements only");

  expect_error(cylinder_def(0, 1, 2, 2), hex, "radius must be a positive");
  expect_error(cylinder_def(1, -1, 2, 2), hex, "length must be a positive");
  expect_error(cylinder_def(1, 1, 0, 2), hex, "cells.radial must be >= 1");
  expect_error(cylinder_def(1, 1, 2, 0), hex, "cells.axial must be >= 1");
  expect_error(cylinder_def(1, 1, 2, 2, 3), hex, "axis must be x, y or z");
  expect_error(cylinder_def(1, 1, 2, 2), quad, "makes hex8 elements only");

  expect_error(disc_def(-0.1, 2, false), quad, "radius must be a positive");
  expect_error(disc_def(1, 0, true), quad, "cells.radial must be >= 1");
  expect_error(disc_def(1, 2, false), hex, "makes quad4 elements only");

  expect_error(sphere_def(0, 2), hex, "radius must be a positive");
  expect_error(sphere_def(1, 0), hex, "cells.radial must be >= 1");
  expect_error(sphere_def(1, 2), quad, "makes hex8 elements only");
  expect_error(sphere_def(1, 100000), hex, "too many cells");

  MeshDef other = box_def(Vec3(1, 1, 1), {1, 1, 1});
  other.generate = "rod";
  expect_error(other, hex, "not available yet");
  other.generate = "torus";
  expect_error(other, hex, "unknown generator 'torus'");
}

}  // namespace
}  // namespace impact

namespace impact {
namespace {

// --- tet4 and tri3 from the box, the sphere and the rectangle ---------------

MeshDef generated(const std::string& g) {
  MeshDef d;
  d.generate = g;
  d.where = SourceRef{"test.yaml", 1, "bodies.0.mesh"};
  return d;
}

double tet_volume(const Mesh& m, int e) {
  const int* c = &m.connectivity[4 * e];
  const Vec3& x0 = m.nodes[c[0]];
  return (m.nodes[c[1]] - x0).cross(m.nodes[c[2]] - x0).dot(m.nodes[c[3]] - x0) / 6.0;
}

// Faces met once are the boundary; a face met more than twice, or an interior
// face met once (a crack), would break conformity. Returns the boundary count.
int boundary_triangles(const Mesh& m) {
  std::map<std::array<int, 3>, int> count;
  static constexpr int kFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  for (int e = 0; e < m.element_count(); ++e)
    for (const auto& f : kFaces) {
      std::array<int, 3> k{m.connectivity[4 * e + f[0]], m.connectivity[4 * e + f[1]],
                           m.connectivity[4 * e + f[2]]};
      std::sort(k.begin(), k.end());
      ++count[k];
    }
  int boundary = 0;
  for (const auto& [k, n] : count) {
    EXPECT_LE(n, 2);
    boundary += n == 1;
  }
  return boundary;
}

// The box as tet4: 6 positive tets a cell, filling the box exactly (volumes
// of straight-sided tets of a rectangular cell: round-off, 1e-12), and
// conforming: the boundary is 2 triangles per boundary quad, no more.
TEST(MeshGenerators, BoxAsTet4ConformsAndFills) {
  MeshDef d = generated("box");
  d.size = Vec3(0.3, 0.2, 0.1);
  d.cells = {3, 4, 2};
  const Mesh m = generate_mesh(d, ElementType::tet4);
  ASSERT_EQ(m.type, ElementType::tet4);
  EXPECT_EQ(m.element_count(), 6 * 24);
  EXPECT_EQ(m.node_count(), 4 * 5 * 3);
  double v = 0;
  for (int e = 0; e < m.element_count(); ++e) {
    EXPECT_GT(tet_volume(m, e), 0) << e;
    v += tet_volume(m, e);
  }
  EXPECT_NEAR(v, 0.3 * 0.2 * 0.1, 1e-12 * 0.006);
  EXPECT_EQ(boundary_triangles(m), 2 * 2 * (3 * 4 + 4 * 2 + 3 * 2));
}

// The sphere as tet4 (24 tets a hex: face and cell centres): all positive,
// conforming (4 boundary triangles per boundary quad of the hex O-grid), and
// its volume that of the hex mesh to round-off (1e-12): the flux of x through
// a bilinear face equals that through its 4-triangle fan about the mean of
// its corners, so the 24 tets have the trilinear hex's exact volume
// (measured: equal to 12 digits).
TEST(MeshGenerators, SphereAsTet4ConformsAndFills) {
  MeshDef d = generated("sphere");
  d.radius = 0.01;
  d.radial = 4;
  const Mesh hex = generate_mesh(d, ElementType::hex8);
  const Mesh m = generate_mesh(d, ElementType::tet4);
  EXPECT_EQ(m.element_count(), 24 * hex.element_count());
  double v = 0;
  for (int e = 0; e < m.element_count(); ++e) {
    ASSERT_GT(tet_volume(m, e), 0) << e;
    v += tet_volume(m, e);
  }
  const double vh = measure(hex);
  std::printf("sphere radial 4: tet4 volume %.12g, hex8 %.12g, sphere %.12g\n", v, vh,
              4.0 / 3.0 * pi * 1e-6);
  EXPECT_NEAR(v, vh, 1e-12 * vh);
  const int surface_quads = static_cast<int>(hex.node_groups.at("surface").size()) - 2;
  EXPECT_EQ(boundary_triangles(m), 4 * surface_quads);
  EXPECT_EQ(m.node_groups.at("surface"), hex.node_groups.at("surface"));
}

// The rectangle as tri3: 2 counter-clockwise triangles a cell, the area exact.
TEST(MeshGenerators, RectangleAsTri3) {
  MeshDef d = generated("rectangle");
  d.size = Vec3(0.3, 0.2, 0);
  d.cells = {3, 4, 1};
  const Mesh m = generate_mesh(d, ElementType::tri3);
  ASSERT_EQ(m.type, ElementType::tri3);
  EXPECT_EQ(m.element_count(), 24);
  double a = 0;
  for (int e = 0; e < m.element_count(); ++e) {
    const Vec3 p = m.nodes[m.connectivity[3 * e + 1]] - m.nodes[m.connectivity[3 * e]];
    const Vec3 q = m.nodes[m.connectivity[3 * e + 2]] - m.nodes[m.connectivity[3 * e]];
    const double ae = 0.5 * (p.x() * q.y() - p.y() * q.x());
    EXPECT_GT(ae, 0) << e;
    a += ae;
  }
  EXPECT_NEAR(a, 0.06, 1e-12 * 0.06);
}

}  // namespace
}  // namespace impact
