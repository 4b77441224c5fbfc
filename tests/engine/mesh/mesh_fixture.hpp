// What the mesh generator tests share: element Jacobians, measures and
// node distances of a mesh, and MeshDefs of each generator.
#pragma once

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

#include "mesh/mesh_generators.hpp"
namespace impact::mesh_test {

constexpr double pi = std::numbers::pi;

// --- element geometry -------------------------------------------------------

// VTK_HEXAHEDRON / VTK_QUAD corner positions in the reference element.
constexpr int kHexCorner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
constexpr int kQuadCorner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};

// det(dx/dxi) of the trilinear map of hex element e at reference point xi.
inline double hex_det(const Mesh& mesh, int e, const Vec3& xi) {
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
inline double quad_det(const Mesh& mesh, int e, double xi, double eta) {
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
inline std::vector<double> corner_dets(const Mesh& mesh, int e) {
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
inline double measure(const Mesh& mesh) {
  const double g = 1 / std::sqrt(3.0);
  double sum = 0;
  for (int e = 0; e < mesh.element_count(); ++e) {
    if (mesh.type == ElementType::hex8) {
      for (int i = 0; i < 8; ++i) {
        sum += hex_det(mesh, e, g * Vec3(kHexCorner[i][0], kHexCorner[i][1], kHexCorner[i][2]));
      }
    } else {
      for (int i = 0; i < 4; ++i)
        sum += quad_det(mesh, e, g * kQuadCorner[i][0], g * kQuadCorner[i][1]);
    }
  }
  return sum;
}

inline double min_node_distance(const Mesh& mesh) {
  double best = INFINITY;
  for (int i = 0; i < mesh.node_count(); ++i) {
    for (int j = i + 1; j < mesh.node_count(); ++j) {
      best = std::min(best, (mesh.nodes[i] - mesh.nodes[j]).norm());
    }
  }
  return best;
}

// Every corner positive; returns the worst element's min/max corner det.
inline double worst_jacobian_ratio(const Mesh& mesh) {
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

inline SourceRef where() { return {"scene.yaml", 12, "bodies.0.mesh"}; }

inline MeshDef box_def(Vec3 size, std::array<int, 3> cells, Vec3 origin = Vec3::Zero()) {
  MeshDef d;
  d.generate = "box";
  d.size = size;
  d.cells = cells;
  d.origin = origin;
  d.where = where();
  return d;
}

inline MeshDef rectangle_def(double lx, double ly, int nx, int ny) {
  MeshDef d;
  d.generate = "rectangle";
  d.size = Vec3(lx, ly, 0);
  d.cells = {nx, ny, 1};
  d.where = where();
  return d;
}

inline MeshDef cylinder_def(double radius, double length, int radial, int axial, int axis = 2,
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

inline MeshDef disc_def(double radius, int radial, bool half) {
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
inline std::pair<int, int> ogrid_km(int nr) {
  const int k = std::max(1, nr / 2);
  return {k, std::max(1, nr - k)};
}

// Area of the regular polygon of n sides inscribed in a circle of radius R.
inline double polygon_area(double R, int n) { return 0.5 * n * R * R * std::sin(2 * pi / n); }

inline MeshDef sphere_def(double radius, int radial, Vec3 origin = Vec3::Zero()) {
  MeshDef d;
  d.generate = "sphere";
  d.radius = radius;
  d.radial = radial;
  d.origin = origin;
  d.where = where();
  return d;
}

// Shortest and longest element edge of a mesh.
inline std::pair<double, double> edge_range(const Mesh& mesh) {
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
                          mesh.nodes[mesh.connectivity[npe * e + ab[1]]])
                             .norm();
      lo = std::min(lo, len);
      hi = std::max(hi, len);
    }
  }
  return {lo, hi};
}

}  // namespace impact::mesh_test
