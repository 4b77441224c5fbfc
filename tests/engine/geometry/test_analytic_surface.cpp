// AnalyticSurface::project (engine/analytic_surface): closed-form gaps and
// normals at known points; on random points, that the closest point lies on
// the surface, that the normal is the surface's normal there, that x = c + g n,
// that dg/dx = n (central differences, away from the medial set), that the
// parabola's closest point is the minimum of a dense sampling, that
// inside: true flips the sides, that the offset translates, and that gap()
// is project().gap.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "geometry/analytic_surface.hpp"
#include "scene/scene_def.hpp"
#include "setup/build_model.hpp"

namespace impact {
namespace {

// Tolerances. "ulps": a few roundings of O(1) numbers (sqrt, a division, a
// dot product); 1e-14 relative leaves room for ~50 of them.
constexpr double kUlps = 1e-14;
// On-surface residuals and x = c + g n, relative to the size of the problem:
// c is x - g n, so the residual is the rounding of |x| and |g| times eps,
// amplified by at most the cubic's conditioning; 1e-12 is the brief's bound.
constexpr double kResidual = 1e-12;

::testing::AssertionResult vec_near(const Vec3& a, const Vec3& b, double tol) {
  if ((a - b).norm() <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << a.transpose() << "\nwant " << b.transpose()
                                       << "\n|difference| " << (a - b).norm() << " > " << tol;
}
#define EXPECT_VEC_NEAR(a, b, tol) EXPECT_TRUE(vec_near((a), (b), (tol)))

// The parabolic cylinder's local coordinates (x', y', z') of a world point.
Vec3 local(const AnalyticSurface& s, const Vec3& x) {
  const Vec3 d = x - s.offset - s.point;
  const Vec3 ex = s.normal.cross(s.axis);
  return {d.dot(ex), d.dot(s.normal), d.dot(s.axis)};
}

// ------------------------------------------------------- known points

TEST(AnalyticSurface, PlaneGapNormalClosest) {
  const AnalyticSurface s = AnalyticSurface::plane(Vec3(0, 0, 1), Vec3(0, 0, 2));
  const SurfacePoint p = s.project(Vec3(3, 4, 5));
  EXPECT_EQ(p.gap, 4);  // exact: integers
  EXPECT_EQ(p.normal, Vec3(0, 0, 1));
  EXPECT_EQ(p.closest, Vec3(3, 4, 1));
  EXPECT_EQ(s.project(Vec3(3, 4, -1)).gap, -2);  // below: penetrated
}

TEST(AnalyticSurface, SphereOutsideAndInside) {
  // x - centre = (3, 4, 0) * 2/5 ... a 3-4-5 triangle: r = 5 exactly.
  const Vec3 c(1, 2, 3), x = c + Vec3(3, 4, 0);
  const AnalyticSurface ball = AnalyticSurface::sphere(c, 2);
  const SurfacePoint p = ball.project(x);
  EXPECT_EQ(p.gap, 3);
  EXPECT_VEC_NEAR(p.normal, Vec3(0.6, 0.8, 0), kUlps);
  EXPECT_VEC_NEAR(p.closest, c + Vec3(1.2, 1.6, 0), 10 * kUlps);
  EXPECT_EQ(ball.project(c + Vec3(0, 0, 1.5)).gap, -0.5);  // inside the ball: penetrated

  const AnalyticSurface cavity = AnalyticSurface::sphere(c, 10, true);
  const SurfacePoint q = cavity.project(x);
  EXPECT_EQ(q.gap, 5);
  EXPECT_VEC_NEAR(q.normal, Vec3(-0.6, -0.8, 0), kUlps);
  EXPECT_VEC_NEAR(q.closest, c + Vec3(6, 8, 0), 10 * kUlps);
  EXPECT_EQ(cavity.project(c + Vec3(0, 12, 0)).gap, -2);  // beyond the wall
}

TEST(AnalyticSurface, CylinderOutsideAndInside) {
  // The axis along z through (0, 0, 0), given unnormalised.
  const AnalyticSurface post = AnalyticSurface::cylinder(Vec3::Zero(), Vec3(0, 0, 3), 1);
  const SurfacePoint p = post.project(Vec3(3, 4, 7));
  EXPECT_EQ(p.gap, 4);
  EXPECT_VEC_NEAR(p.normal, Vec3(0.6, 0.8, 0), kUlps);
  EXPECT_VEC_NEAR(p.closest, Vec3(0.6, 0.8, 7), 10 * kUlps);
  // An oblique axis: a point at distance 2 from the axis (1, 1, 1)/sqrt 3.
  const Vec3 a = Vec3(1, 1, 1).normalized(), radial = Vec3(1, -1, 0).normalized();
  const AnalyticSurface tilted = AnalyticSurface::cylinder(Vec3(1, 0, 0), Vec3(1, 1, 1), 0.5);
  const SurfacePoint t = tilted.project(Vec3(1, 0, 0) + 3 * a + 2 * radial);
  EXPECT_NEAR(t.gap, 1.5, 10 * kUlps);
  EXPECT_VEC_NEAR(t.normal, radial, 10 * kUlps);

  const AnalyticSurface bore = AnalyticSurface::cylinder(Vec3::Zero(), Vec3::UnitZ(), 10, true);
  const SurfacePoint q = bore.project(Vec3(3, 4, 7));
  EXPECT_EQ(q.gap, 5);
  EXPECT_VEC_NEAR(q.normal, Vec3(-0.6, -0.8, 0), kUlps);
  EXPECT_VEC_NEAR(q.closest, Vec3(6, 8, 7), 10 * kUlps);
}

// y = x^2 (curvature 2) about the vertex (0, 0, 0), generator z, normal y;
// x' = normal x axis = x.
TEST(AnalyticSurface, ParabolicCylinderKnownPoints) {
  const AnalyticSurface s =
      AnalyticSurface::parabolic_cylinder(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitY(), 2);
  // Above the vertex, nearer than the vertex's centre of curvature (y = 1/2):
  // the vertex is the closest point.
  const SurfacePoint v = s.project(Vec3(0, 0.25, 5));
  EXPECT_EQ(v.gap, 0.25);
  EXPECT_EQ(v.normal, Vec3(0, 1, 0));
  EXPECT_EQ(v.closest, Vec3(0, 0, 5));
  // (1, 1) lies on y = x^2, normal (-2, 1) / sqrt 5 there. Along that normal
  // by d, (1, 1) stays the closest point and the gap is d: on the convex side
  // (d < 0) always; on the free side while x > 0, d < sqrt 5 / 2 (a point
  // with x > 0 has exactly one foot with x > 0, and its nearest foot has x > 0).
  const Vec3 foot(1, 1, 0), n = Vec3(-2, 1, 0) / std::sqrt(5.0);
  for (double d : {0.0, 0.5, 1.1, -1.0, -4.0}) {
    const SurfacePoint p = s.project(foot + d * n);
    EXPECT_NEAR(p.gap, d, 10 * kUlps) << "d = " << d;
    EXPECT_VEC_NEAR(p.normal, n, 10 * kUlps);
    EXPECT_VEC_NEAR(p.closest, foot, 10 * kUlps);
  }
  // On the medial half-plane (x = 0, y > 1/2): the cubic's root is
  // t = sqrt(2 (V - 1)) with V = k y = 4, so the foot is at x = sqrt 6 / 2,
  // y = 3/2 (the x >= 0 branch), at distance sqrt(3/2 + 1/4).
  const SurfacePoint m = s.project(Vec3(0, 2, 0));
  EXPECT_NEAR(m.gap, std::sqrt(1.75), 10 * kUlps);
  EXPECT_VEC_NEAR(m.closest, Vec3(std::sqrt(6.0) / 2, 1.5, 0), 10 * kUlps);
  // The cusp of the evolute (the vertex's centre of curvature): a triple
  // root t = 0 of the cubic, the vertex at distance 1/k.
  const SurfacePoint cusp = s.project(Vec3(0, 0.5, 0));
  EXPECT_NEAR(cusp.gap, 0.5, 10 * kUlps);
  EXPECT_VEC_NEAR(cusp.closest, Vec3::Zero(), 1e-7);  // |t| ~ cbrt(eps) there: flat minimum
  // Below the vertex (convex side): penetrated.
  EXPECT_EQ(s.project(Vec3(0, -0.5, 0)).gap, -0.5);
}

// ------------------------------------------------------- random points

struct Case {
  const char* name;
  AnalyticSurface surface;
  double scale;  // the size of the sampled region (m)
};

std::vector<Case> cases() {
  const Vec3 p(0.3, -0.2, 0.7);
  return {
      {"plane", AnalyticSurface::plane(p, Vec3(1, 2, 2)), 1},
      {"ball", AnalyticSurface::sphere(p, 0.5), 1},
      {"spherical cavity", AnalyticSurface::sphere(p, 0.8, true), 1},
      {"post", AnalyticSurface::cylinder(p, Vec3(1, -2, 0.5), 0.4), 1},
      {"bore", AnalyticSurface::cylinder(p, Vec3(0, 1, 1), 0.9, true), 1},
      {"trough k=1", AnalyticSurface::parabolic_cylinder(p, Vec3(0, 1, 1), Vec3(1, 0, 0), 1), 3},
      {"trough k=40", AnalyticSurface::parabolic_cylinder(p, Vec3::UnitZ(), Vec3(0, 1, 0), 40),
       0.1},
      {"trough k=1e-3", AnalyticSurface::parabolic_cylinder(p, Vec3(1, 1, 0), Vec3(-1, 1, 3), 1e-3),
       2e3},
  };
}

std::vector<Vec3> points(const Case& c, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-c.scale, c.scale);
  std::vector<Vec3> out;
  for (int i = 0; i < count; ++i) out.push_back(c.surface.point + Vec3(u(rng), u(rng), u(rng)));
  return out;
}

// The implicit equation's residual at y, relative (|y| is a distance for the
// round shapes; for the parabola relative to the larger of its terms and
// the vertex's radius of curvature).
double surface_residual(const AnalyticSurface& s, const Vec3& y) {
  const Vec3 d = y - s.offset - s.point;
  switch (s.kind) {
    case AnalyticSurface::Kind::plane:
      return std::abs(d.dot(s.normal)) / std::max(1.0, d.norm());
    case AnalyticSurface::Kind::sphere:
      return std::abs(d.norm() - s.radius) / s.radius;
    case AnalyticSurface::Kind::cylinder:
      return std::abs((d - d.dot(s.axis) * s.axis).norm() - s.radius) / s.radius;
    case AnalyticSurface::Kind::parabolic_cylinder: {
      const Vec3 l = local(s, y);
      const double h = 0.5 * s.curvature * l.x() * l.x();
      return std::abs(l.y() - h) / std::max({std::abs(l.y()), h, 1 / s.curvature});
    }
  }
  return 1;
}

// The unit normal of the surface at y (on it), towards the free side, from
// the implicit equation's gradient; for the round shapes on their medial
// set it is undefined (not asked here).
Vec3 surface_normal(const AnalyticSurface& s, const Vec3& y) {
  const Vec3 d = y - s.offset - s.point;
  Vec3 n;
  switch (s.kind) {
    case AnalyticSurface::Kind::plane:
      return s.normal;
    case AnalyticSurface::Kind::sphere:
      n = d;
      break;
    case AnalyticSurface::Kind::cylinder:
      n = d - d.dot(s.axis) * s.axis;
      break;
    case AnalyticSurface::Kind::parabolic_cylinder: {
      const Vec3 ex = s.normal.cross(s.axis);
      return (s.normal - s.curvature * local(s, y).x() * ex).normalized();
    }
  }
  return s.inside ? Vec3(-n.normalized()) : Vec3(n.normalized());
}

// True where the medial set is near: FD derivatives are not asked there.
// Round shapes: within 0.1 R of the centre or axis (where g'' ~ 1/r). The
// parabola: the half-plane x' = 0, y' > 1/k, and the cusp (0, 1/k) where it
// starts: dimensionless |k x'| < 0.3 with k y' > 0.5.
bool near_medial(const AnalyticSurface& s, const Vec3& x) {
  const Vec3 d = x - s.offset - s.point;
  switch (s.kind) {
    case AnalyticSurface::Kind::plane:
      return false;
    case AnalyticSurface::Kind::sphere:
      return d.norm() < 0.1 * s.radius;
    case AnalyticSurface::Kind::cylinder:
      return (d - d.dot(s.axis) * s.axis).norm() < 0.1 * s.radius;
    case AnalyticSurface::Kind::parabolic_cylinder: {
      const Vec3 l = local(s, x);
      return std::abs(s.curvature * l.x()) < 0.3 && s.curvature * l.y() > 0.5;
    }
  }
  return true;
}

TEST(AnalyticSurface, ClosestPointLiesOnTheSurfaceAlongTheNormal) {
  for (const Case& c : cases()) {
    for (const Vec3& x : points(c, 2000, 11)) {
      const SurfacePoint p = c.surface.project(x);
      const double size = (x - c.surface.point).norm() + c.scale;
      EXPECT_NEAR(p.normal.norm(), 1, kUlps) << c.name;
      EXPECT_LE(surface_residual(c.surface, p.closest), kResidual)
          << c.name << " at " << x.transpose();
      EXPECT_LE((x - p.gap * p.normal - p.closest).norm(), kResidual * size) << c.name;
      EXPECT_NEAR(std::abs(p.gap), (x - p.closest).norm(), kResidual * size) << c.name;
      // The normal is the surface's own normal at the closest point (so the
      // closest point is a foot of x, not merely a point of the surface).
      if (!near_medial(c.surface, x)) {
        EXPECT_VEC_NEAR(p.normal, surface_normal(c.surface, p.closest), 1e-10) << c.name;
      }
    }
  }
}

// The parabola's closest point against a dense sampling of the surface
// parameter s in [-L, L], L = |x'| + |x - vertex| (no nearer foot can be
// further out: the vertex is at distance |x - vertex|). On squared
// distances D(s) = (s - x')^2 + (k s^2 / 2 - y')^2: our g^2 may not exceed
// the sampled minimum (beyond rounding), and the sampled minimum may exceed
// g^2 by at most max|D''| (h/2)^2 / 2 with D'' = 2 + 3 k^2 s^2 - 2 k y',
// h the spacing, the error of the nearest sample to the true minimiser.
TEST(AnalyticSurface, ParabolaMatchesADenseSampling) {
  for (const Case& c : cases()) {
    if (c.surface.kind != AnalyticSurface::Kind::parabolic_cylinder) continue;
    const double k = c.surface.curvature;
    for (const Vec3& x : points(c, 200, 23)) {
      const Vec3 l = local(c.surface, x);
      const double L = std::abs(l.x()) + (x - c.surface.point).norm();
      const int n = 40000;
      const double h = 2 * L / n;
      double best = INFINITY, max_d2 = 0;
      for (int i = 0; i <= n; ++i) {
        const double s = -L + i * h;
        const double dy = 0.5 * k * s * s - l.y();
        best = std::min(best, (s - l.x()) * (s - l.x()) + dy * dy);
        max_d2 = std::max(max_d2, std::abs(2 + 3 * k * k * s * s - 2 * k * l.y()));
      }
      const double g2 = std::pow(c.surface.project(x).gap, 2);
      const double rounding = 1e-12 * (l.squaredNorm() + 1 / (k * k));
      EXPECT_LE(g2, best + rounding) << c.name << " at " << x.transpose();
      EXPECT_LE(best - g2, 0.5 * max_d2 * (h / 2) * (h / 2) + rounding) << c.name;
    }
  }
}

// dg/dx = n by central differences, step 1e-6 of the region size: the
// truncation error is h^2 |g'''| / 6 with |g'''| <~ 1 / rho^2 (rho the
// distance to the medial set, >= 0.1 of the size by near_medial), ~1e-10;
// rounding eps |g| / h ~ 1e-10; 1e-6 leaves four orders of margin.
TEST(AnalyticSurface, GapGradientIsTheNormal) {
  for (const Case& c : cases()) {
    for (const Vec3& x : points(c, 300, 37)) {
      if (near_medial(c.surface, x)) continue;
      const SurfacePoint p = c.surface.project(x);
      const double h = 1e-6 * c.scale;
      Vec3 grad;
      for (int i = 0; i < 3; ++i) {
        const Vec3 e = h * Vec3::Unit(i);
        grad[i] = (c.surface.project(x + e).gap - c.surface.project(x - e).gap) / (2 * h);
      }
      EXPECT_VEC_NEAR(grad, p.normal, 1e-6) << c.name << " at " << x.transpose();
    }
  }
}

TEST(AnalyticSurface, InsideFlipsTheSides) {
  const Vec3 c(0.3, -0.2, 0.7);
  const std::vector<std::pair<AnalyticSurface, AnalyticSurface>> pairs{
      {AnalyticSurface::sphere(c, 0.5), AnalyticSurface::sphere(c, 0.5, true)},
      {AnalyticSurface::cylinder(c, Vec3(1, -2, 0.5), 0.4),
       AnalyticSurface::cylinder(c, Vec3(1, -2, 0.5), 0.4, true)}};
  for (const auto& [out, in] : pairs) {
    for (const Vec3& x : points({"", out, 1}, 500, 5)) {
      const SurfacePoint a = out.project(x), b = in.project(x);
      EXPECT_EQ(b.gap, -a.gap);
      EXPECT_EQ(b.normal, Vec3(-a.normal));
      EXPECT_VEC_NEAR(b.closest, a.closest, 1e-15 * 4);  // x - g n both ways: a rounding of |x|
    }
  }
}

// On the centre of a sphere or the axis of a cylinder the normal is a fixed
// choice, still unit, and the closest point still on the surface.
TEST(AnalyticSurface, MedialSetGivesAUnitNormalAndASurfacePoint) {
  const AnalyticSurface ball = AnalyticSurface::sphere(Vec3(1, 2, 3), 0.5);
  const SurfacePoint p = ball.project(Vec3(1, 2, 3));
  EXPECT_EQ(p.gap, -0.5);
  EXPECT_EQ(p.normal, Vec3::UnitY());
  EXPECT_LE(surface_residual(ball, p.closest), kResidual);
  const AnalyticSurface post = AnalyticSurface::cylinder(Vec3(1, 2, 3), Vec3(0, 2, 0), 0.5);
  const SurfacePoint q = post.project(Vec3(1, 7, 3));
  EXPECT_EQ(q.gap, -0.5);
  EXPECT_NEAR(q.normal.norm(), 1, kUlps);
  EXPECT_NEAR(q.normal.dot(post.axis), 0, kUlps);
  EXPECT_EQ(q.normal, Vec3::UnitX());  // the basis vector least along the axis (x, z tie: x)
  EXPECT_LE(surface_residual(post, q.closest), kResidual);
}

TEST(AnalyticSurface, OffsetTranslatesTheSurface) {
  const Vec3 o(0.25, -1.5, 2.0);
  for (Case c : cases()) {
    AnalyticSurface moved = c.surface;
    moved.offset = o;
    for (const Vec3& x : points(c, 200, 3)) {
      const SurfacePoint a = c.surface.project(x), b = moved.project(x + o);
      // The same arithmetic on x + o - o, which is x up to a rounding of |o|.
      const double tol = 1e-14 * (o.norm() + c.scale) * (1 + c.surface.curvature * c.scale);
      EXPECT_NEAR(b.gap, a.gap, tol) << c.name;
      EXPECT_VEC_NEAR(b.closest, Vec3(a.closest + o), tol);
    }
  }
}

TEST(AnalyticSurface, GapIsProjectGap) {
  for (Case c : cases()) {
    c.surface.offset = Vec3(0.1, 0.2, -0.3);
    for (const Vec3& x : points(c, 300, 17)) EXPECT_EQ(c.surface.gap(x), c.surface.project(x).gap);
  }
}

// In a 2D scene the shapes are sections by z = 0: normals stay in the plane,
// exactly, for points in it.
TEST(AnalyticSurface, TwoDimensionalSectionsKeepNormalsInThePlane) {
  const std::vector<AnalyticSurface> shapes{
      AnalyticSurface::cylinder(Vec3(0.5, 1, 0), Vec3::UnitZ(), 0.3),
      AnalyticSurface::sphere(Vec3(0, 1, 0), 0.3),
      AnalyticSurface::parabolic_cylinder(Vec3(0.1, 0, 0), Vec3::UnitZ(), Vec3(1, 3, 0), 2.5)};
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-2, 2);
  for (const AnalyticSurface& s : shapes)
    for (int i = 0; i < 200; ++i) {
      const SurfacePoint p = s.project(Vec3(u(rng), u(rng), 0));
      EXPECT_EQ(p.normal.z(), 0);
      EXPECT_EQ(p.closest.z(), 0);
    }
}

// A very flat and a very sharp parabola far from O(1): the cubic's
// dimensionless form keeps them as accurate as k = 1.
TEST(AnalyticSurface, ParabolaExtremeCurvatures) {
  for (double k : {1e-9, 1e-3, 1e3, 1e8}) {
    const AnalyticSurface s =
        AnalyticSurface::parabolic_cylinder(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitY(), k);
    // A foot at x' = a / k for several a, and points along its normal: up
    // to half the distance at which the normal crosses x' = 0 on the free
    // side (the foot stays the nearest, see above), any depth on the other.
    for (double a : {1e-6, 0.3, 1.0, 7.0}) {
      const double px = a / k;
      const Vec3 foot(px, 0.5 * k * px * px, 0);
      const Vec3 n = Vec3(-a, 1, 0) / std::sqrt(1 + a * a);
      const double cross = std::sqrt(1 + a * a) / k;  // along n to x' = 0
      for (double f : {-3.0, -0.5, 0.0, 0.5}) {
        const double d = f * cross;
        const SurfacePoint p = s.project(foot + d * n);
        const double size = foot.norm() + std::abs(d) + 1 / k;
        EXPECT_NEAR(p.gap, d, 1e-13 * size) << "k = " << k << " a = " << a << " f = " << f;
        EXPECT_VEC_NEAR(p.closest, foot, 1e-13 * size);
      }
    }
  }
}

// Near the vertex the foot is small and must be accurate relative to
// itself, not only to the size 1/k (a point just beside the vertex, in a
// coarse contact search, decides the tangential direction): the cubic is
// then nearly linear: p (1 - k y') + k^2 p^3 / 2 = x', so with
// p0 = x' / (1 - k y'), p = x' / (1 - k y' + k^2 p0^2 / 2) to a relative
// O((k p)^4) < 1e-18 for these points. Cardano's A - c / A loses
// every digit here (two terms ~ 0.6 for t ~ 1e-10); see largest_cubic_root.
TEST(AnalyticSurface, ParabolaFootNearTheVertexIsRelativelyAccurate) {
  const AnalyticSurface s =
      AnalyticSurface::parabolic_cylinder(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitY(), 2);
  for (double u : {1e-10, -3e-8, 1e-5}) {
    const double v = 0.1;
    const double p0 = u / (1 - 2 * v);
    const double p = u / (1 - 2 * v + 2 * p0 * p0);
    const SurfacePoint sp = s.project(Vec3(u, v, 0));
    EXPECT_NEAR(sp.closest.x(), p, 1e-14 * std::abs(p)) << "x' = " << u;
  }
}

TEST(AnalyticSurface, MakeSurfaceFromAShapeDef) {
  ShapeDef d;
  d.kind = "cylinder";
  d.point = Vec3(1, 0, 0);
  d.axis = Vec3(0, 2, 0);
  d.radius = 0.5;
  d.inside = true;
  const AnalyticSurface s = make_surface(d);
  EXPECT_EQ(s.kind, AnalyticSurface::Kind::cylinder);
  EXPECT_EQ(s.axis, Vec3::UnitY());
  EXPECT_TRUE(s.inside);
  EXPECT_EQ(s.project(Vec3(1, 7, 0.25)).gap, 0.25);
  d.kind = "sphere";
  d.center = Vec3(0, 0, 1);
  EXPECT_EQ(make_surface(d).kind, AnalyticSurface::Kind::sphere);
  EXPECT_EQ(make_surface(d).point, Vec3(0, 0, 1));
  d.kind = "parabolic_cylinder";
  d.axis = Vec3::UnitZ();
  d.normal = Vec3(0, 1, 1e-12);  // the loader's tolerance; made exactly perpendicular
  d.curvature = 2;
  const AnalyticSurface para = make_surface(d);
  EXPECT_EQ(para.normal.dot(para.axis), 0);
  EXPECT_EQ(para.curvature, 2);
  d.kind = "plane";
  d.normal = Vec3(0, 0, -3);
  EXPECT_EQ(make_surface(d).normal, Vec3(0, 0, -1));
}

}  // namespace
}  // namespace impact
