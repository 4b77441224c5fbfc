// Over 500 lines: the closest point on each facet kind (segment, triangle,
// warped quad) with its random-case checks and their shared generators.
// Closest-point geometry (engine/contact/contact_geometry): node-to-segment (2D),
// node-to-triangle, node-to-bilinear-quad (warped), against brute force,
// finite differences and the orientation of broadphase/boundary_extraction.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <new>
#include <random>
#include <stdexcept>
#include <vector>

#include "contact/contact_geometry.hpp"
#include "contact/rod_contact.hpp"

// Counts heap allocations so that a test can check that queries make none.
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace impact {
namespace {

// The face and edge tables of broadphase/boundary_extraction.cpp (copied:
// this test links the engine only), VTK node order.
constexpr int kHexFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                 {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
constexpr int kQuadEdges[4][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};

const std::array<Vec3, 8> kUnitHex = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0),
                                      Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1)};

using Quad = std::array<Vec3, 4>;

Vec3 bilinear(const Quad& q, double xi, double eta) {
  return 0.25 * ((1 - xi) * (1 - eta) * q[0] + (1 + xi) * (1 - eta) * q[1] +
                 (1 + xi) * (1 + eta) * q[2] + (1 - xi) * (1 + eta) * q[3]);
}

ClosestPoint on_quad(const Vec3& xs, const Quad& q) {
  return closest_point_quad(xs, q[0], q[1], q[2], q[3]);
}

// A random convex quad of side L: the square [-L/2, L/2]^2 with corners moved
// in plane by up to `jitter` L/2 and out of plane by +-warp L (alternating
// signs: the twist that makes a bilinear quad non-planar), then rotated and
// moved away from the origin.
struct Frame {
  Eigen::Matrix3d R;
  Vec3 origin;
  double L;
  Vec3 to_world(const Vec3& local) const { return origin + R * local; }
};

Frame random_frame(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1), size(0.5, 2);
  Eigen::Quaterniond rot(u(rng), u(rng), u(rng), u(rng));
  rot.normalize();
  return {rot.toRotationMatrix(), Vec3(u(rng), u(rng), u(rng)) * 10, size(rng)};
}

Quad random_quad(std::mt19937& rng, const Frame& f, double jitter, double warp) {
  std::uniform_real_distribution<double> u(-1, 1);
  const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1}, sz[4] = {1, -1, 1, -1};
  Quad q;
  for (int i = 0; i < 4; ++i) {
    const Vec3 local(0.5 * f.L * (sx[i] + jitter * u(rng)), 0.5 * f.L * (sy[i] + jitter * u(rng)),
                     f.L * warp * sz[i] * (0.5 + 0.5 * u(rng)));
    q[i] = f.to_world(local);
  }
  return q;
}

// A slave around the facet: in-plane up to `reach` L from the centre (the
// facet spans L/2), out of plane up to `height` L on either side.
Vec3 random_slave(std::mt19937& rng, const Frame& f, double reach, double height) {
  std::uniform_real_distribution<double> u(-1, 1);
  return f.to_world(Vec3(reach * f.L * u(rng), reach * f.L * u(rng), height * f.L * u(rng)));
}

struct Sampled {
  double d;
  double xi, eta;
};

// Dense sampling of the distance over an M x M grid of [-1, 1]^2.
Sampled dense_min(const Vec3& xs, const Quad& q, int M) {
  Sampled best{std::numeric_limits<double>::infinity(), 0, 0};
  for (int i = 0; i < M; ++i)
    for (int j = 0; j < M; ++j) {
      const double xi = -1 + 2.0 * i / (M - 1), eta = -1 + 2.0 * j / (M - 1);
      const double d = (xs - bilinear(q, xi, eta)).norm();
      if (d < best.d) best = {d, xi, eta};
    }
  return best;
}

// Refines a sample by zooming: an 11 x 11 grid on a window shrinking by 0.3
// each round, clamped to the square; 60 rounds take the window below 1e-30.
Sampled refine(const Vec3& xs, const Quad& q, Sampled s, double half_width) {
  double w = half_width;
  for (int round = 0; round < 60; ++round) {
    Sampled best = s;
    for (int i = -5; i <= 5; ++i)
      for (int j = -5; j <= 5; ++j) {
        const double xi = std::clamp(s.xi + w * i / 5, -1.0, 1.0);
        const double eta = std::clamp(s.eta + w * j / 5, -1.0, 1.0);
        const double d = (xs - bilinear(q, xi, eta)).norm();
        if (d < best.d) best = {d, xi, eta};
      }
    s = best;
    w *= 0.3;
  }
  return s;
}

// Upper bound of |x_xi| + |x_eta| over the square: both are affine in the
// other coordinate, so their norms peak at a corner.
double max_tangent_sum(const Quad& q) {
  const Vec3 a1 = 0.25 * (q[1] + q[2] - q[0] - q[3]), a2 = 0.25 * (q[2] + q[3] - q[0] - q[1]),
             a3 = 0.25 * (q[0] - q[1] + q[2] - q[3]);
  return std::max((a1 - a3).norm(), (a1 + a3).norm()) +
         std::max((a2 - a3).norm(), (a2 + a3).norm());
}

void expect_shape_functions(const ClosestPoint& cp, std::span<const Vec3> x, double scale) {
  double sum = 0;
  Vec3 p = Vec3::Zero();
  for (int i = 0; i < cp.n_corners; ++i) {
    EXPECT_GE(cp.N[i], 0.0);
    sum += cp.N[i];
    p += cp.N[i] * x[i];
  }
  for (int i = cp.n_corners; i < 4; ++i) EXPECT_EQ(cp.N[i], 0.0);
  // A few ulps: N is computed once, the sums here in the same order.
  EXPECT_NEAR(sum, 1.0, 4e-16);
  EXPECT_LE((p - cp.point).norm(), 4e-16 * scale);
}

// ---------------------------------------------------------------- segment

TEST(ContactGeometrySegment, BeforeInsideBeyond) {
  const Vec3 a(0, 0, 0), b(2, 0, 0);  // outward normal of a -> b: (t.y, -t.x) = (0, -1)
  const double r2 = std::sqrt(2.0);

  ClosestPoint c = closest_point_segment(Vec3(0.5, -0.5, 0), a, b);  // inside, outside the body
  EXPECT_EQ(c.region, region_interior);
  EXPECT_TRUE(c.inside);
  EXPECT_EQ(c.n_corners, 2);
  EXPECT_NEAR(c.gap, 0.5, 1e-15);
  EXPECT_NEAR((c.normal - Vec3(0, -1, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((c.point - Vec3(0.5, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR(c.N[0], 0.75, 1e-15);
  EXPECT_NEAR(c.N[1], 0.25, 1e-15);
  EXPECT_NEAR(c.xi, -0.5, 1e-15);

  c = closest_point_segment(Vec3(1.5, 0.25, 0), a, b);  // inside, behind: penetration
  EXPECT_EQ(c.region, region_interior);
  EXPECT_NEAR(c.gap, -0.25, 1e-15);
  EXPECT_NEAR((c.normal - Vec3(0, -1, 0)).norm(), 0, 1e-15);

  c = closest_point_segment(Vec3(-1, -1, 0), a, b);  // before a, outside
  EXPECT_EQ(c.region, region_vertex(0));
  EXPECT_FALSE(c.inside);
  EXPECT_NEAR((c.point - a).norm(), 0, 1e-15);
  EXPECT_NEAR(c.gap, r2, 1e-15);
  EXPECT_NEAR((c.normal - Vec3(-1, -1, 0) / r2).norm(), 0, 1e-15);
  EXPECT_EQ(c.N[0], 1.0);
  EXPECT_EQ(c.xi, -1.0);

  c = closest_point_segment(Vec3(3, 1, 0), a, b);  // beyond b, behind: negative distance
  EXPECT_EQ(c.region, region_vertex(1));
  EXPECT_NEAR((c.point - b).norm(), 0, 1e-15);
  EXPECT_NEAR(c.gap, -r2, 1e-15);
  EXPECT_NEAR((c.normal + Vec3(1, 1, 0) / r2).norm(), 0, 1e-15);  // g = (x_s - x_c) . n
  EXPECT_EQ(c.N[1], 1.0);

  // Exactly above the end: on the boundary, so inside.
  c = closest_point_segment(Vec3(2, -1, 0), a, b);
  EXPECT_TRUE(c.inside);
  EXPECT_NEAR(c.gap, 1.0, 1e-15);

  // 2D: z is ignored.
  const ClosestPoint z = closest_point_segment(Vec3(0.5, -0.5, 7), Vec3(0, 0, 3), Vec3(2, 0, -1));
  EXPECT_NEAR(z.gap, 0.5, 1e-15);
  EXPECT_EQ(z.point.z(), 0.0);
  EXPECT_EQ(z.normal.z(), 0.0);
}

// The edges of a counter-clockwise quad4, as boundary_extraction lists them
// (kQuadEdges): the right-hand normal points out, a point in the element is
// behind every edge.
TEST(ContactGeometrySegment, CounterClockwiseBoundaryIsOutward) {
  const Vec3 x[4] = {Vec3(0, 0, 0), Vec3(2, 0.2, 0), Vec3(1.8, 1.5, 0), Vec3(-0.3, 1.1, 0)};
  const Vec3 centre = 0.25 * (x[0] + x[1] + x[2] + x[3]);
  for (const auto& e : kQuadEdges) {
    const Vec3 mid = 0.5 * (x[e[0]] + x[e[1]]);
    const ClosestPoint in = closest_point_segment(centre, x[e[0]], x[e[1]]);
    EXPECT_LT(in.gap, 0);
    EXPECT_GT(in.normal.dot(mid - centre), 0);
    EXPECT_NEAR(in.normal.norm(), 1.0, 1e-15);
    const ClosestPoint out = closest_point_segment(mid + 0.1 * in.normal, x[e[0]], x[e[1]]);
    EXPECT_NEAR(out.gap, 0.1, 1e-15);
  }
}

// Around the end b the gap is the distance to b: continuous at the hand-over
// from the interior (|dg| <= the move, g is 1-Lipschitz) and dg/dx_s = n.
TEST(ContactGeometrySegment, ContinuousAroundTheEnd) {
  const Vec3 a(0, 0, 0), b(1, 0, 0);
  double prev = closest_point_segment(Vec3(0.9, -0.3, 0), a, b).gap;
  const double step = 1e-3;
  for (int k = 1; k <= 400; ++k) {
    const Vec3 xs(0.9 + k * step, -0.3, 0);
    const ClosestPoint c = closest_point_segment(xs, a, b);
    EXPECT_LE(std::abs(c.gap - prev), step * (1 + 1e-9));
    prev = c.gap;
    const double h = 1e-6;
    for (int d = 0; d < 2; ++d) {
      Vec3 e = Vec3::Zero();
      e[d] = h;
      const double fd =
          (closest_point_segment(xs + e, a, b).gap - closest_point_segment(xs - e, a, b).gap) /
          (2 * h);
      // Truncation h^2 / dist^2 ~ 1e-11 in a region, but up to h / (2 dist)
      // ~ 2e-6 where the difference straddles the hand-over (the gap is C1,
      // its curvature jumps there); round-off 1e-16 / h.
      EXPECT_NEAR(fd, c.normal[d], 5e-6);
    }
  }
}

TEST(ContactGeometrySegment, DegenerateThrows) {
  EXPECT_THROW(closest_point_segment(Vec3(1, 1, 0), Vec3(1, 2, 0), Vec3(1, 2, 0)),
               std::invalid_argument);
  // Only z differs: zero length in the x-y plane.
  EXPECT_THROW(closest_point_segment(Vec3(1, 1, 0), Vec3(1, 2, 0), Vec3(1, 2, 5)),
               std::invalid_argument);
  // Below the relative tolerance: the ends agree to 1e-12 of their coordinates.
  EXPECT_THROW(closest_point_segment(Vec3(0, 0, 0), Vec3(1e3, 0, 0), Vec3(1e3 + 1e-9, 0, 0)),
               std::invalid_argument);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(closest_point_segment(Vec3(0, 0, 0), Vec3(nan, 0, 0), Vec3(1, 0, 0)),
               std::invalid_argument);
  // Small but well resolved: fine.
  EXPECT_NO_THROW(closest_point_segment(Vec3(0, 0, 0), Vec3(1e-9, 0, 0), Vec3(2e-9, 0, 0)));
}

// --------------------------------------------------------------- triangle

// geometry/segment.hpp (through contact_geometry.hpp): the clamped
// projection on a straight 3D segment. Exact values: dyadic coordinates, so
// every operation is exact in double (EXPECT_EQ).
TEST(ClosestOnSegment, InsideClampedAndZeroLength) {
  const Vec3 a(1, 2, 3), b(5, 2, 3);  // along x, length 4
  const SegmentPoint in = closest_on_segment(Vec3(2, 7, -1), a, b);
  EXPECT_EQ(in.t, 0.25);
  EXPECT_EQ(in.point, Vec3(2, 2, 3));
  const SegmentPoint before = closest_on_segment(Vec3(-3, 0, 0), a, b);
  EXPECT_EQ(before.t, 0.0);
  EXPECT_EQ(before.point, a);
  const SegmentPoint beyond = closest_on_segment(Vec3(9, 1, 1), a, b);
  EXPECT_EQ(beyond.t, 1.0);
  EXPECT_EQ(beyond.point, b);
  const SegmentPoint point = closest_on_segment(Vec3(0, 0, 0), a, a);  // a = b: its end a
  EXPECT_EQ(point.t, 0.0);
  EXPECT_EQ(point.point, a);
}

TEST(ContactGeometryTriangle, Regions) {
  const Vec3 x0(0, 0, 0), x1(1, 0, 0), x2(0, 1, 0);  // normal +z
  struct Case {
    Vec3 xs;
    int region;
    Vec3 point;
    double gap;
  };
  const double r2 = std::sqrt(2.0);
  const Case cases[] = {
      {Vec3(0.2, 0.3, 0.5), region_interior, Vec3(0.2, 0.3, 0), 0.5},
      {Vec3(0.2, 0.3, -0.1), region_interior, Vec3(0.2, 0.3, 0), -0.1},
      {Vec3(0.5, 0, 1), region_interior, Vec3(0.5, 0, 0), 1.0},  // above edge 0: on the boundary
      {Vec3(0.5, -0.5, 0.5), region_edge(0), Vec3(0.5, 0, 0), std::sqrt(0.5)},
      {Vec3(1, 1, 0.2), region_edge(1), Vec3(0.5, 0.5, 0), std::sqrt(0.5 + 0.04)},
      {Vec3(-0.5, 0.5, -0.2), region_edge(2), Vec3(0, 0.5, 0), -std::sqrt(0.25 + 0.04)},
      {Vec3(-1, -1, 0), region_vertex(0), x0, r2},  // in the plane: counted outside
      {Vec3(2, -0.5, 0.1), region_vertex(1), x1, std::sqrt(1 + 0.25 + 0.01)},
      {Vec3(-0.1, 2, -0.3), region_vertex(2), x2, -std::sqrt(0.01 + 1 + 0.09)},
  };
  for (const Case& c : cases) {
    const ClosestPoint cp = closest_point_triangle(c.xs, x0, x1, x2);
    EXPECT_EQ(cp.region, c.region) << c.xs.transpose();
    EXPECT_EQ(cp.inside, c.region == region_interior);
    EXPECT_NEAR((cp.point - c.point).norm(), 0, 1e-15) << c.xs.transpose();
    EXPECT_NEAR(cp.gap, c.gap, 1e-15) << c.xs.transpose();
    EXPECT_NEAR(cp.normal.norm(), 1, 1e-15);
    EXPECT_NEAR(cp.gap, (c.xs - cp.point).dot(cp.normal), 1e-15);
    EXPECT_NEAR(cp.xi, cp.point.x(), 1e-15);  // area coordinates of this triangle: xi = x, eta = y
    EXPECT_NEAR(cp.eta, cp.point.y(), 1e-15);
    EXPECT_EQ(cp.iterations, 0);
  }
}

TEST(ContactGeometryTriangle, DegenerateThrows) {
  const Vec3 xs(0, 0, 1);
  EXPECT_THROW(closest_point_triangle(xs, Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2)),
               std::invalid_argument);
  EXPECT_THROW(closest_point_triangle(xs, Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 1, 0)),
               std::invalid_argument);
  EXPECT_THROW(closest_point_triangle(xs, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0)),
               std::invalid_argument);
  // A sliver whose angles are below 1e-10 rad: its normal would be noise.
  EXPECT_THROW(closest_point_triangle(xs, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 1e-11, 0)),
               std::invalid_argument);
  // Thin (aspect 1e-6) but sound.
  const ClosestPoint c =
      closest_point_triangle(xs, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1e-6, 0));
  EXPECT_NEAR((c.normal - Vec3(0, 0, 1)).norm(), 0, 1e-9);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(closest_point_triangle(xs, Vec3(nan, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)),
               std::invalid_argument);
}

// ------------------------------------------------------------------- quad

struct IterationStats {
  int max = 0;
  long total = 0, count = 0;
  std::array<int, 6 * kMaxNewtonIterations + 1> histogram{};  // up to 6 Newton runs per query
  void add(int it) {
    max = std::max(max, it);
    total += it;
    ++count;
    ++histogram[static_cast<std::size_t>(it)];
  }
  double mean() const { return static_cast<double>(total) / static_cast<double>(count); }
  long above(int k) const {
    long n = 0;
    for (std::size_t i = static_cast<std::size_t>(k) + 1; i < histogram.size(); ++i)
      n += histogram[i];
    return n;
  }
  void print(const char* what) const {
    std::cout << "[ iterations ] " << what << ": mean " << static_cast<double>(total) / count
              << ", max " << max << ", histogram";
    for (int i = 0; i <= max; ++i)
      if (histogram[i]) std::cout << " " << i << ":" << histogram[i];
    std::cout << "\n";
  }
};

// Random slaves against random warped quads, against the dense sampling
// (resolution h = 2/(M-1) in natural coordinates) and its refinement.
void check_against_sampling(double jitter, double warp, double reach, double height, int cases,
                            unsigned seed, IterationStats& stats, std::array<int, 3>& regions) {
  std::mt19937 rng(seed);
  const int M = 301;
  const double h = 2.0 / (M - 1);
  for (int c = 0; c < cases; ++c) {
    const Frame f = random_frame(rng);
    const Quad q = random_quad(rng, f, jitter, warp);
    const Vec3 xs = random_slave(rng, f, reach, height);
    const ClosestPoint cp = on_quad(xs, q);
    stats.add(cp.iterations);
    ++regions[cp.region == region_interior ? 0 : is_edge_region(cp.region) ? 1 : 2];
    const double scale = f.L;
    const double coords = (f.origin.norm() + f.L) * 1e-15;  // round-off of positions near |origin|

    const Sampled dense = dense_min(xs, q, M);
    // No sample is closer than the closest point (up to round-off) ...
    EXPECT_LE(std::abs(cp.gap), dense.d + 4 * coords) << "case " << c;
    // ... and the nearest sample to it is at most h/2 away in each coordinate.
    EXPECT_LE(dense.d - std::abs(cp.gap), 0.5 * h * max_tangent_sum(q) + 4 * coords)
        << "case " << c;

    // The refinement converges to the true minimum near the best sample: the
    // gap agrees to round-off (the Newton tolerance 1e-12 in coordinates
    // costs ~1e-24 L in distance at a minimum).
    const Sampled fine = refine(xs, q, dense, h);
    EXPECT_NEAR(std::abs(cp.gap), fine.d, 1e-12 * scale + 8 * coords) << "case " << c;
    if (cp.inside && std::abs(cp.gap) < 0.5 * scale) {
      // Location: the refinement only resolves it to ~sqrt(eps) d (the
      // distance is flat at its minimum).
      EXPECT_LE((cp.point - bilinear(q, fine.xi, fine.eta)).norm(), 1e-6 * scale) << "case " << c;
    }

    // Consistency of the result itself.
    EXPECT_NEAR(cp.normal.norm(), 1.0, 1e-14);
    EXPECT_NEAR(cp.gap, (xs - cp.point).dot(cp.normal), 1e-14 * scale + coords);
    EXPECT_LE((cp.point - bilinear(q, cp.xi, cp.eta)).norm(), 1e-14 * scale + 4 * coords);
    expect_shape_functions(cp, q, f.origin.norm() + f.L);
    EXPECT_LE(std::abs(cp.xi), 1.0);
    EXPECT_LE(std::abs(cp.eta), 1.0);
    if (cp.inside) {
      // Interior: x_s - x_c is along the normal (a stationary point).
      const Vec3 r = xs - cp.point;
      EXPECT_LE((r - r.dot(cp.normal) * cp.normal).norm(), 1e-9 * scale + 4 * coords)
          << "case " << c;
    }
  }
}

// Contact-like: slaves within half a facet of a quad warped by up to 20% of its side.
TEST(ContactGeometryQuad, RandomWarpedAgainstSampling) {
  IterationStats stats;
  std::array<int, 3> regions{};
  check_against_sampling(0.3, 0.2, 0.9, 0.5, 300, 11, stats, regions);
  stats.print("warped quads, slaves within L/2");
  std::cout << "[ regions    ] interior " << regions[0] << ", edge " << regions[1] << ", vertex "
            << regions[2] << "\n";
  EXPECT_GT(regions[0], 20);
  EXPECT_GT(regions[1], 20);
  EXPECT_GT(regions[2], 20);
  // One Newton run from the centre: 3 to 7 iterations (the last confirms the
  // step is below 1e-12). A few per cent of these slaves are far enough from
  // the twist for the four extra starts (up to 5 runs).
  EXPECT_LE(stats.mean(), 7.0);
  EXPECT_LE(stats.above(8), stats.count / 20);
  EXPECT_LE(stats.max, 5 * kMaxNewtonIterations);
}

// Harder: warp up to 40% of the side, slaves up to 1.5 L away on either side.
TEST(ContactGeometryQuad, StronglyWarpedFarSlavesAgainstSampling) {
  IterationStats stats;
  std::array<int, 3> regions{};
  check_against_sampling(0.4, 0.4, 1.5, 1.5, 300, 12, stats, regions);
  stats.print("strongly warped quads, slaves within 1.5 L");
  EXPECT_LE(stats.max, 6 * kMaxNewtonIterations);  // at most six runs: centre, four quadrants, edge
}

// Slaves close to the surface, on both sides (the contact case: small gaps).
TEST(ContactGeometryQuad, NearSurfaceSlaves) {
  IterationStats stats;
  std::array<int, 3> regions{};
  check_against_sampling(0.3, 0.2, 0.6, 0.02, 200, 13, stats, regions);
  stats.print("warped quads, slaves within 0.02 L of the plane");
  EXPECT_LE(stats.max, 7);  // one run, quadratic convergence: seen 4 to 6
}

// A planar quad is two triangles: for interior projections the gap and the
// normal are the triangle's (the one that contains the projection).
TEST(ContactGeometryQuad, PlanarQuadIsTwoTriangles) {
  std::mt19937 rng(21);
  int compared = 0;
  for (int c = 0; c < 500; ++c) {
    const Frame f = random_frame(rng);
    const Quad q = random_quad(rng, f, 0.3, 0.0);
    const Vec3 xs = random_slave(rng, f, 0.6, 0.5);
    const ClosestPoint cq = on_quad(xs, q);
    const ClosestPoint t1 = closest_point_triangle(xs, q[0], q[1], q[2]);
    const ClosestPoint t2 = closest_point_triangle(xs, q[0], q[2], q[3]);
    const double coords = (f.origin.norm() + f.L) * 1e-15;
    if (!cq.inside) continue;
    ASSERT_TRUE(t1.inside || t2.inside) << "case " << c;
    const ClosestPoint& t = t1.inside ? t1 : t2;
    EXPECT_NEAR(cq.gap, t.gap, 16 * coords) << "case " << c;
    // The normals agree up to the round-off of a planar quad given in world
    // coordinates (corners ~10 L from the origin).
    EXPECT_NEAR((cq.normal - t.normal).norm(), 0, 1e-13 * (1 + f.origin.norm() / f.L))
        << "case " << c;
    EXPECT_LE((cq.point - t.point).norm(), 16 * coords) << "case " << c;
    ++compared;
  }
  EXPECT_GT(compared, 100);
}

// A planar parallelogram makes the distance quadratic in (xi, eta): one
// Newton step lands on the minimum, the second confirms it.
TEST(ContactGeometryQuad, ParallelogramInTwoIterations) {
  const Quad q = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(3, 1, 0), Vec3(1, 1, 0)};
  const ClosestPoint c = on_quad(Vec3(2.1, 0.8, 0.7), q);
  EXPECT_EQ(c.iterations, 2);
  EXPECT_EQ(c.region, region_interior);
  EXPECT_NEAR(c.gap, 0.7, 1e-15);
  EXPECT_NEAR(c.xi, 0.3, 1e-15);  // (0.6, 0.3) = xi (1, 0) + eta (0.5, 0.5) from the centre
  EXPECT_NEAR(c.eta, 0.6, 1e-15);
}

// The faces of a unit hex in the order of boundary_extraction: the normal is
// unit and outward, the centre is behind every face, as quads and as the two
// triangles of each face loop. Then the same on a distorted hex (warped faces).
TEST(ContactGeometryQuad, HexFacesAreOutward) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.12, 0.12);
  for (int variant = 0; variant < 2; ++variant) {
    std::array<Vec3, 8> x = kUnitHex;
    if (variant == 1)
      for (Vec3& p : x) p += Vec3(u(rng), u(rng), u(rng));
    Vec3 centre = Vec3::Zero();
    for (const Vec3& p : x) centre += p / 8;
    for (const auto& face : kHexFaces) {
      const Quad q = {x[face[0]], x[face[1]], x[face[2]], x[face[3]]};
      const Vec3 fc = 0.25 * (q[0] + q[1] + q[2] + q[3]);
      const ClosestPoint in = on_quad(centre, q);
      EXPECT_TRUE(in.inside);
      EXPECT_NEAR(in.normal.norm(), 1.0, 1e-15);
      EXPECT_GT(in.normal.dot(fc - centre), 0);
      EXPECT_LT(in.gap, 0);
      if (variant == 0) {
        EXPECT_NEAR(in.gap, -0.5, 1e-15);
        EXPECT_NEAR((in.normal - 2 * (fc - centre)).norm(), 0, 1e-15);
      }
      const Vec3 n_centre = (q[2] - q[0]).cross(q[3] - q[1]).normalized();
      const ClosestPoint out = on_quad(fc + 0.25 * n_centre, q);
      EXPECT_GT(out.gap, 0);
      const ClosestPoint t1 = closest_point_triangle(centre, q[0], q[1], q[2]);
      const ClosestPoint t2 = closest_point_triangle(centre, q[0], q[2], q[3]);
      EXPECT_GT(t1.normal.dot(fc - centre), 0);
      EXPECT_GT(t2.normal.dot(fc - centre), 0);
      if (variant == 0) {
        EXPECT_NEAR(t1.gap, -0.5, 1e-15);
        EXPECT_NEAR(t2.gap, -0.5, 1e-15);
      }
    }
  }
}

// dg/dx_s = n: central differences on random warped quads and triangles, in
// every region. Step h = 1e-6 L: truncation ~ h^2 kappa (kappa the curvature
// of the distance, ~1/L or 1/dist) ~ 1e-12, round-off ~ 1e-16 |x| / h ~ 1e-9
// at |x| ~ 10 L; the tolerance 1e-6 leaves room for both.
TEST(ContactGeometryQuad, GapGradientIsTheNormal) {
  std::mt19937 rng(31);
  int checked[3] = {0, 0, 0};
  for (int c = 0; c < 300; ++c) {
    const Frame f = random_frame(rng);
    const Quad q = random_quad(rng, f, 0.3, 0.2);
    const Vec3 xs = random_slave(rng, f, 0.8, 0.4);
    const ClosestPoint cp = on_quad(xs, q);
    const ClosestPoint ct = closest_point_triangle(xs, q[0], q[1], q[2]);
    // Skip where the difference would straddle a sign flip or a kink: a
    // slave too close to the surface (|g| < 1e-3 L) or to the plane extension.
    if (std::abs(cp.gap) < 1e-3 * f.L || std::abs(ct.gap) < 1e-3 * f.L) continue;
    const double h = 1e-6 * f.L;
    for (int d = 0; d < 3; ++d) {
      Vec3 e = Vec3::Zero();
      e[d] = h;
      const double fq = (on_quad(xs + e, q).gap - on_quad(xs - e, q).gap) / (2 * h);
      const double ft = (closest_point_triangle(xs + e, q[0], q[1], q[2]).gap -
                         closest_point_triangle(xs - e, q[0], q[1], q[2]).gap) /
                        (2 * h);
      EXPECT_NEAR(fq, cp.normal[d], 1e-6) << "case " << c << " region " << cp.region;
      EXPECT_NEAR(ft, ct.normal[d], 1e-6) << "case " << c << " region " << ct.region;
    }
    ++checked[cp.region == region_interior ? 0 : is_edge_region(cp.region) ? 1 : 2];
  }
  EXPECT_GT(checked[0], 30);
  EXPECT_GT(checked[1], 30);
  EXPECT_GT(checked[2], 10);
}

// Across an edge of a warped quad the gap and the normal are continuous:
// the slave crosses from above the facet to beyond its edge at a fixed height.
TEST(ContactGeometryQuad, ContinuousAcrossEdges) {
  const Quad q = {Vec3(0, 0, 0.1), Vec3(1, 0, -0.1), Vec3(1, 1, 0.1), Vec3(0, 1, -0.1)};
  for (const double z : {0.3, -0.2}) {
    const double step = 1e-3;
    ClosestPoint prev = on_quad(Vec3(0.8, 0.4, z), q);
    bool crossed = false;
    for (int k = 1; k <= 400; ++k) {
      const ClosestPoint c = on_quad(Vec3(0.8 + k * step, 0.4, z), q);
      EXPECT_LE(std::abs(c.gap - prev.gap), step * (1 + 1e-9))
          << k;  // the signed distance is 1-Lipschitz
      EXPECT_LE((c.normal - prev.normal).norm(), 50 * step) << k;  // turns at most at rate 1/dist
      crossed = crossed || (prev.inside && !c.inside);
      prev = c;
    }
    EXPECT_TRUE(crossed);
  }
}

// A quad with two coincident corners (a degenerated hex face) is its
// triangle: the same gap everywhere, and no trouble at the collapsed corner.
TEST(ContactGeometryQuad, CollapsedCornerIsTheTriangle) {
  const Vec3 x0(0, 0, 0), x1(1, 0, 0), x2(0.2, 1, 0);
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-0.5, 1.5), w(-0.5, 0.5);
  IterationStats stats;
  for (int c = 0; c < 300; ++c) {
    const Vec3 xs(u(rng), u(rng), w(rng));
    const ClosestPoint cq = closest_point_quad(xs, x0, x1, x2, x0);
    const ClosestPoint ct = closest_point_triangle(xs, x0, x1, x2);
    stats.add(cq.iterations);
    EXPECT_NEAR(cq.gap, ct.gap, 1e-12) << xs.transpose();
    EXPECT_NEAR(cq.normal.norm(), 1.0, 1e-14);
    if (ct.inside && std::abs(ct.gap) > 1e-9) {
      EXPECT_NEAR((cq.normal - ct.normal).norm(), 0, 1e-9);
    }
  }
  stats.print("collapsed quad");
  const ClosestPoint at =
      closest_point_quad(Vec3(0, 0, 0.5), x0, x1, x2, x0);  // above the collapsed corner
  EXPECT_NEAR(at.gap, 0.5, 1e-12);
  EXPECT_NEAR((at.normal - Vec3(0, 0, 1)).norm(), 0, 1e-9);
}

TEST(ContactGeometryQuad, DegenerateThrows) {
  const Vec3 xs(0, 0, 1);
  EXPECT_THROW(closest_point_quad(xs, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)),
               std::invalid_argument);
  EXPECT_THROW(closest_point_quad(xs, Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(1, 1, 1)),
               std::invalid_argument);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(closest_point_quad(xs, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, inf, 0), Vec3(0, 1, 0)),
               std::invalid_argument);
  Vec3 corners[5] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  EXPECT_THROW(closest_point(xs, std::span<const Vec3>(corners, 5)), std::invalid_argument);
  EXPECT_THROW(closest_point(xs, std::span<const Vec3>(corners, 1)), std::invalid_argument);
}

TEST(ContactGeometryQuad, NonFiniteSlaveDoesNotHang) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Quad q = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  const ClosestPoint c = on_quad(Vec3(nan, 0, 0), q);
  EXPECT_FALSE(std::isfinite(c.gap));
  EXPECT_LE(c.iterations, kMaxNewtonIterations);
}

// ----------------------------------------------------------------- common

TEST(ContactGeometry, DispatchAndShapeFunctions) {
  std::mt19937 rng(51);
  for (int c = 0; c < 200; ++c) {
    const Frame f = random_frame(rng);
    const Quad q = random_quad(rng, f, 0.3, 0.15);
    const Vec3 xs = random_slave(rng, f, 1.0, 0.5);
    const double scale = f.origin.norm() + f.L;
    for (int n = 2; n <= 4; ++n) {
      std::array<Vec3, 4> x = q;
      if (n == 2)
        for (Vec3& p : x) p.z() = 0;  // a 2D segment lives in z = 0
      const ClosestPoint cp =
          closest_point(xs, std::span<const Vec3>(x.data(), static_cast<std::size_t>(n)));
      EXPECT_EQ(cp.n_corners, n);
      expect_shape_functions(cp, std::span<const Vec3>(x.data(), 4), scale);
      EXPECT_EQ(cp.inside, cp.region == region_interior);
      EXPECT_NEAR(cp.normal.norm(), 1.0, 1e-14);
    }
  }
}

TEST(ContactGeometry, RelativeVelocity) {
  const Quad q = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  const ClosestPoint c = on_quad(Vec3(0.3, 0.6, 0.2), q);
  const Vec3 w(0.3, -2, 5);
  const std::array<Vec3, 4> vm = {w, w, w, w};
  EXPECT_NEAR(relative_velocity(c, w, vm).norm(), 0, 1e-15);  // rigid translation
  // The facet's corner 2 moves up: the master point moves by N_2 of it.
  std::array<Vec3, 4> v2 = {Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero()};
  const Vec3 u = relative_velocity(c, Vec3(0, 0, 1), v2);
  EXPECT_NEAR(u.dot(c.normal), 1 - c.N[2], 1e-15);  // separating
  EXPECT_NEAR(c.N[2], 0.3 * 0.6, 1e-15);
}

// No heap allocation per query (the exceptions of degenerate input aside).
TEST(ContactGeometry, NoAllocation) {
  std::mt19937 rng(61);
  std::vector<Quad> quads;
  std::vector<Vec3> slaves;
  for (int c = 0; c < 100; ++c) {
    const Frame f = random_frame(rng);
    quads.push_back(random_quad(rng, f, 0.3, 0.2));
    slaves.push_back(random_slave(rng, f, 1.0, 0.5));
  }
  double sink = 0;
  const long before = g_allocations.load();
  for (std::size_t c = 0; c < quads.size(); ++c) {
    const Quad& q = quads[c];
    sink += on_quad(slaves[c], q).gap;
    sink += closest_point_triangle(slaves[c], q[0], q[1], q[2]).gap;
    sink += closest_point_segment(slaves[c], q[0], q[1]).gap;
    sink += closest_point(slaves[c], std::span<const Vec3>(q.data(), 4)).gap;
  }
  EXPECT_EQ(g_allocations.load(), before);
  EXPECT_TRUE(std::isfinite(sink));
}

// The closest point is the facet's, not its corner numbering's: the same
// warped quad (or triangle) with its corners renumbered cyclically is the
// same surface with the same outward side, and with the loop reversed the
// same surface facing the other way. Every path of closest_point_quad (one
// Newton start, the four extra starts, the edges, Newton from an edge) sees
// its inputs in another order, so an index slip (N on the wrong corner, an
// edge region numbered from the wrong corner, a sign) shows here. This
// replaces a timing print: query costs belong in tests/bench.
TEST(ContactGeometry, CornerOrderDoesNotMatter) {
  std::mt19937 rng(71);
  double worst_point = 0, worst_gap = 0, worst_normal = 0, worst_N = 0;
  std::array<int, 3> regions{};
  int several_starts = 0;
  for (int c = 0; c < 2000; ++c) {
    const Frame f = random_frame(rng);
    // Half mildly warped (0.1 L), half strongly (0.3 L); a third of the
    // slaves far off the facet (up to 1.5 L aside, 1 L above or below), where
    // the warped quad needs the extra Newton starts.
    const Quad q = random_quad(rng, f, 0.3, c % 2 ? 0.1 : 0.3);
    const Vec3 xs = random_slave(rng, f, c % 3 ? 0.8 : 1.5, c % 3 ? 0.2 : 1.0);
    // Round-off of positions near |origin| (as in check_against_sampling).
    const double coords = (f.origin.norm() + f.L) * 1e-15;
    for (const int n : {3, 4}) {
      const ClosestPoint ref =
          closest_point(xs, std::span<const Vec3>(q.data(), static_cast<std::size_t>(n)));
      ++regions[ref.region == region_interior ? 0 : is_edge_region(ref.region) ? 1 : 2];
      // One Newton run takes 3 to 7 iterations (RandomWarpedAgainstSampling).
      if (n == 4 && ref.iterations > 8) ++several_starts;
      for (int shift = 0; shift < n; ++shift)
        for (const bool reversed : {false, true}) {
          // Corner i of the renumbered facet is corner map[i] of q.
          std::array<int, 4> map{};
          std::array<Vec3, 4> x;
          for (int i = 0; i < n; ++i) {
            map[i] = reversed ? (shift - i + n) % n : (shift + i) % n;
            x[i] = q[map[i]];
          }
          const ClosestPoint cp =
              closest_point(xs, std::span<const Vec3>(x.data(), static_cast<std::size_t>(n)));
          const double sign = reversed ? -1.0 : 1.0;
          // The point and the gap to 16 round-offs of the coordinates (the
          // figure PlanarQuadIsTwoTriangles allows; seen: under 1).
          EXPECT_LE((cp.point - ref.point).norm(), 16 * coords) << "case " << c << " n " << n;
          EXPECT_NEAR(cp.gap, sign * ref.gap, 16 * coords) << "case " << c << " n " << n;
          // The normal is a unit vector of x_s - x_c (edge, vertex) or of the
          // facet's tangents (interior): its round-off is that of the
          // positions over the length it is normalised by, the gap or the
          // facet size, whichever is smaller.
          const double length = std::min(std::abs(ref.gap), f.L);
          EXPECT_LE((cp.normal - sign * ref.normal).norm(), 16 * coords / length)
              << "case " << c << " n " << n;
          // N: the point's coordinates in units of the facet size.
          for (int i = 0; i < n; ++i)
            EXPECT_NEAR(cp.N[i], ref.N[map[i]], 16 * coords / f.L)
                << "case " << c << " n " << n << " i " << i;
          worst_point = std::max(worst_point, (cp.point - ref.point).norm() / coords);
          worst_gap = std::max(worst_gap, std::abs(cp.gap - sign * ref.gap) / coords);
          worst_normal =
              std::max(worst_normal, (cp.normal - sign * ref.normal).norm() * length / coords);
          for (int i = 0; i < n; ++i)
            worst_N = std::max(worst_N, std::abs(cp.N[i] - ref.N[map[i]]) * f.L / coords);
        }
    }
  }
  std::cout << "[ reorder    ] worst, in round-offs: point " << worst_point << ", gap " << worst_gap
            << ", normal " << worst_normal << ", N " << worst_N << "; regions " << regions[0]
            << " interior, " << regions[1] << " edge, " << regions[2] << " vertex; "
            << several_starts << " quads with several Newton runs\n";
  // Every region and the several-start path were met (else the renumbering
  // would not have been checked there).
  EXPECT_GT(regions[0], 100);
  EXPECT_GT(regions[1], 100);
  EXPECT_GT(regions[2], 100);
  EXPECT_GT(several_starts, 10);
}

}  // namespace

// ------------------------------------------------- segment closest points
// (rod contact, contact/rod_contact.hpp)

TEST(SegmentClosest, CrossingParallelAndDegenerateCases) {
  // Perpendicular segments crossing 0.3 apart at their middles.
  SegmentClosest c = closest_points({-1, 0, 0}, {1, 0, 0}, {0, -1, 0.3}, {0, 1, 0.3});
  EXPECT_DOUBLE_EQ(c.s, 0.5);
  EXPECT_DOUBLE_EQ(c.t, 0.5);
  EXPECT_DOUBLE_EQ(c.distance, 0.3);
  // Parallel, overlapping over x in [0.5, 1]: the middle of the overlap,
  // from either side and with the second segment reversed.
  c = closest_points({0, 0, 0}, {1, 0, 0}, {0.5, 0.2, 0}, {1.5, 0.2, 0});
  EXPECT_DOUBLE_EQ(c.s, 0.75);
  EXPECT_DOUBLE_EQ(c.t, 0.25);
  EXPECT_DOUBLE_EQ(c.distance, 0.2);
  c = closest_points({0, 0, 0}, {1, 0, 0}, {1.5, 0.2, 0}, {0.5, 0.2, 0});
  EXPECT_DOUBLE_EQ(c.s, 0.75);
  EXPECT_DOUBLE_EQ(c.t, 0.75);
  // Parallel and apart along their line: the nearest ends.
  c = closest_points({0, 0, 0}, {1, 0, 0}, {2, 0.1, 0}, {3, 0.1, 0});
  EXPECT_DOUBLE_EQ(c.s, 1.0);
  EXPECT_DOUBLE_EQ(c.t, 0.0);
  EXPECT_DOUBLE_EQ(c.distance, std::hypot(1.0, 0.1));
  // A segment of zero length (a point) against a segment.
  c = closest_points({0.25, 1, 0}, {0.25, 1, 0}, {0, 0, 0}, {1, 0, 0});
  EXPECT_DOUBLE_EQ(c.t, 0.25);
  EXPECT_DOUBLE_EQ(c.distance, 1.0);
}

// Random segments against a search over (s, t): the distance is convex in
// (s, t), so a grid of 201 x 201 and a local refinement around its best
// point find the minimum to round-off; the closed form must not be above it
// (it is the exact minimum).
TEST(SegmentClosest, MatchesASearchOnRandomSegments) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  auto point = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    const Vec3 p0 = point(), q0 = point();
    // Every fourth pair nearly parallel (directions 1e-9 apart).
    const Vec3 p1 = point();
    const Vec3 q1 = k % 4 == 0 ? Vec3(q0 + (p1 - p0) * 0.7 + Vec3::Constant(1e-9)) : point();
    const SegmentClosest c = closest_points(p0, p1, q0, q1);
    auto dist = [&](double s, double t) {
      return (p0 + s * (p1 - p0) - q0 - t * (q1 - q0)).norm();
    };
    double best = 1e9, bs = 0, bt = 0;
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 200; ++j)
        if (const double d = dist(i / 200.0, j / 200.0); d < best) {
          best = d;
          bs = i / 200.0;
          bt = j / 200.0;
        }
    for (double h = 1.0 / 200; h > 1e-12; h /= 2)
      for (int it = 0; it < 4; ++it)
        for (double ds : {-h, 0.0, h})
          for (double dt : {-h, 0.0, h}) {
            const double s = std::clamp(bs + ds, 0.0, 1.0), t = std::clamp(bt + dt, 0.0, 1.0);
            if (const double d = dist(s, t); d < best) {
              best = d;
              bs = s;
              bt = t;
            }
          }
    // The distance is that of the points (s, t) (so never below the true
    // minimum), and not above the search's best by more than round-off.
    EXPECT_NEAR(c.distance, dist(c.s, c.t), 1e-15);
    EXPECT_LE(c.distance, best + 1e-12) << "pair " << k;
    worst = std::max(worst, c.distance - best);
  }
  std::printf("segment closest points: worst excess over the search %.3g\n", worst);
}

}  // namespace impact
