// Exact closest-point geometry for contact (DESIGN.md "Contact"): one slave
// node against one master facet, a 2D segment, a triangle or a bilinear
// (possibly warped) quad. Plain inputs: the slave position and the facet's
// corner positions; nothing here knows the mesh, the model or the search.
//
// Conventions (those of the contact solver):
//   n   the master facet's outward unit normal at the closest point x_c,
//   g   = (x_s - x_c) . n, >= 0 when the slave is outside, < 0 when it is
//       behind the facet (penetration),
//   u   = v_s - sum_i N_i v_i (relative_velocity below), u_n = u . n >= 0 separating.
//
// Orientation, matching broadphase/boundary_extraction.hpp and surface.hpp:
//   - segment a -> b (2D, x-y plane): boundary edges run counter-clockwise
//     around the body, so the outward normal is the right-hand one,
//     n = (t.y, -t.x) / |t|, t = b - a.
//   - triangle 0-1-2 and quad 0-1-2-3 (3D): the right-hand normal of the
//     corner loop points out of the body: (x1 - x0) x (x2 - x0) for the
//     triangle, x_xi x x_eta for the quad (at the centre it is
//     (x2 - x0) x (x3 - x1) / 8; the hex8 face table {0,3,2,1}, {4,5,6,7}, ...
//     of boundary_extraction.cpp is written so that this points out).
//
// Regions. The closest point is in the facet's interior (region_interior),
// on edge k (corner k -> corner (k+1) % n) or at vertex k (a segment has its
// interior and its two vertices only). When the orthogonal projection onto
// the facet's surface lies in the closed facet (within kInsideTolerance of
// the facet size, so that a slave right above a shared edge is interior to
// both facets) the region is interior, `inside` is true, the normal is the
// facet normal at x_c and g is the signed distance along it. Otherwise (edge or vertex region, `inside` false) the normal is
// the direction from x_c to the slave, signed by the facet side:
//   n = s (x_s - x_c) / |x_s - x_c|,  s = +1 if (x_s - x_c) . n_f >= 0 else -1,
//   g = s |x_s - x_c|,
// with n_f the facet normal at x_c. Why: the gap is then the signed distance
// to the facet, continuous (and n continuous) across the facet's edges, where
// the interior projection hands over to the edge region with the same value,
// and dg/dx_s = n in every region. A facet-normal gap would jump at the edge
// (it measures the distance to the facet's plane, not to the facet). The
// sign is decided by the side of the facet's plane extension; beyond the
// facet's edge, in that plane, the gap (= +distance to the edge) changes
// sign across the extension: a single facet cannot tell inside from
// outside there, the neighbouring facet (whose interior the point usually
// projects into) does. A slave exactly on the edge (|x_s - x_c| = 0) gets
// n = n_f, g = 0.
//
// Natural coordinates (xi, eta) and shape functions N (point = sum N_i x_i):
//   segment:  xi in [-1, 1], N = ((1 - xi)/2, (1 + xi)/2), eta = 0;
//   triangle: area coordinates, N = (1 - xi - eta, xi, eta);
//   quad:     (xi, eta) in [-1, 1]^2, N_i = (1 + xi xi_i)(1 + eta eta_i)/4 with
//             corners (-1,-1), (1,-1), (1,1), (-1,1).
// N_i >= 0 always (the closest point is on the facet); unused N are 0.
//
// Degenerate facets throw std::invalid_argument: a segment whose length is
// below kDegenerateTolerance times its corner coordinates' size, a triangle
// or quad whose (centre) normal is below kDegenerateTolerance times the
// product of the two edge (diagonal) lengths it is made of (collinear or
// coincident corners). A quad with two coincident corners (a degenerated hex
// face) is accepted: where x_xi x x_eta vanishes the centre normal is used.
// Non-finite facet corners throw too; a non-finite slave gives non-finite
// results.
//
// Cost: no heap allocation, no exception on valid input; the segment and the
// triangle are closed form (~30 ns), the quad is a few Newton iterations
// (~130 ns; plus the exact projections onto its four straight edges when the
// projection falls outside).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <span>

#include "geometry/facet.hpp"
#include "geometry/segment.hpp"  // closest_on_segment: a point's on a straight segment

namespace impact {

using Vec3 = Eigen::Vector3d;  // as in mesh.hpp

// Region codes of ClosestPoint::region.
inline constexpr int region_interior = 0;
constexpr int region_edge(int k) { return 1 + k; }    // edge k: corner k -> corner (k+1) % n, k < 4
constexpr int region_vertex(int k) { return 5 + k; }  // corner k, k < 4
constexpr bool is_edge_region(int r) { return r >= 1 && r <= 4; }
constexpr bool is_vertex_region(int r) { return r >= 5 && r <= 8; }
// The edge or corner number of an edge or vertex region, -1 for the interior.
constexpr int region_index(int r) { return is_edge_region(r) ? r - 1 : is_vertex_region(r) ? r - 5 : -1; }

// The projection counts as inside when it is within this distance of the
// facet, in natural coordinates (a fraction of the facet size).
inline constexpr double kInsideTolerance = 1e-12;
// The quad's Newton iteration stops when its step is below this, in natural
// coordinates (relative to the facet size).
inline constexpr double kNewtonTolerance = 1e-12;
inline constexpr int kMaxNewtonIterations = 30;
// See "Degenerate facets" above.
inline constexpr double kDegenerateTolerance = 1e-10;

struct ClosestPoint {
  Vec3 point = Vec3::Zero();   // x_c, on the facet
  Vec3 normal = Vec3::Zero();  // n, unit, outward (see the regions above)
  double gap = 0;              // (x_s - x_c) . n, negative = penetration
  std::array<double, 4> N{};   // master shape functions at x_c; point = sum N_i x_i
  int n_corners = 0;           // 2, 3 or 4: the N in use
  double xi = 0, eta = 0;      // natural coordinates of x_c
  bool inside = false;         // the projection falls in the closed facet (region interior)
  int region = region_interior;
  int iterations = 0;          // quad: Newton iterations, all starts; segment, triangle: 0
};

// Node-to-segment, 2D: only the x and y of the inputs are used (z is taken
// as 0); point and normal have z = 0. Outward normal of a -> b: (t.y, -t.x)/|t|.
ClosestPoint closest_point_segment(const Vec3& xs, const Vec3& a, const Vec3& b);

// Node-to-triangle, 3D. Outward normal: (x1 - x0) x (x2 - x0), normalised.
ClosestPoint closest_point_triangle(const Vec3& xs, const Vec3& x0, const Vec3& x1, const Vec3& x2);

// Node-to-bilinear-quad, 3D, warped allowed: Newton on (xi, eta) minimising
// |x_s - x(xi, eta)|^2, from the centre (exact Hessian; Gauss-Newton or
// gradient steps where it is not positive definite; backtracking on the
// distance), to kNewtonTolerance. An interior minimum within
// kInsideTolerance of [-1, 1]^2 is clamped onto it. Otherwise (the
// stationary point is outside, the iteration left [-2, 2]^2 or failed) the
// exact closest point on the four straight edges. Outward normal:
// x_xi x x_eta, normalised.
// The distance over a warped quad can have several minima when the slave is
// beyond a focal distance of the twisted surface (far, on its concave
// side). The centre start alone is kept when a sufficient convexity test of
// the distance over the square passes, or when |gap to the mean plane| x
// twist curvature <= 1/4; otherwise Newton also runs from the four quadrant
// centres and the closest candidate wins. And when the best edge point is
// not a constrained minimum (the distance decreases into the square),
// Newton runs from it too. ClosestPoint::iterations counts the Newton
// iterations of all runs (one run: 3 to 7 for contact-like slaves).
ClosestPoint closest_point_quad(const Vec3& xs, const Vec3& x0, const Vec3& x1, const Vec3& x2,
                                const Vec3& x3);

// Dispatch on the corner count: 2 = segment (2D), 3 = triangle, 4 = quad.
// Throws std::invalid_argument for any other count.
ClosestPoint closest_point(const Vec3& xs, std::span<const Vec3> corners);

// u = v_s - sum_i N_i v_i; v_corners holds at least cp.n_corners velocities.
inline Vec3 relative_velocity(const ClosestPoint& cp, const Vec3& v_slave,
                              std::span<const Vec3> v_corners) {
  Vec3 u = v_slave;
  for (int i = 0; i < cp.n_corners; ++i) u -= cp.N[static_cast<std::size_t>(i)] * v_corners[static_cast<std::size_t>(i)];
  return u;
}

}  // namespace impact
