// Closest points of a slave node on a master facet: the conventions, the
// regions and the limits are in contact_geometry.hpp.
#include "contact/contact_geometry.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace impact {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

double sq(double v) { return v * v; }

// The exact closest point on the facet's boundary: its n straight edges
// (corner k -> corner (k+1) % n), each in closed form.
struct EdgeHit {
  int edge = 0;
  double s = 0;  // x_c = (1 - s) x_k + s x_{k+1}
};

EdgeHit nearest_edge(const Vec3* x, int n, const Vec3& xs) {
  EdgeHit best;
  double best_d2 = 0;
  for (int k = 0; k < n; ++k) {
    // A zero-length edge (two coincident corners of a quad) is its corner.
    const SegmentPoint sp = closest_on_segment(xs, x[k], x[(k + 1) % n]);
    const double d2 = (xs - sp.point).squaredNorm();
    if (k == 0 || d2 < best_d2) {
      best = {k, sp.t};
      best_d2 = d2;
    }
  }
  return best;
}

// The region of a boundary point at parameter s of edge k of an n-gon.
int boundary_region(const EdgeHit& h, int n) {
  if (h.s <= 0) return region_vertex(h.edge);
  if (h.s >= 1) return region_vertex((h.edge + 1) % n);
  return region_edge(h.edge);
}

// point = sum N_i x_i, in corner order.
Vec3 combine(const std::array<double, 4>& N, const Vec3* x, int n) {
  Vec3 p = N[0] * x[0];
  for (int i = 1; i < n; ++i) p += N[static_cast<std::size_t>(i)] * x[i];
  return p;
}

// Interior region: the facet normal n_f at x_c, g the signed distance along it.
void finish_interior(ClosestPoint& cp, const Vec3& xs, const Vec3& nf) {
  cp.normal = nf;
  cp.gap = (xs - cp.point).dot(nf);
  cp.inside = true;
  cp.region = region_interior;
}

// Edge or vertex region: the direction x_c -> x_s signed by the facet side,
// so that g is the signed distance and stays continuous across the edges.
void finish_boundary(ClosestPoint& cp, const Vec3& xs, const Vec3& nf, int region) {
  const Vec3 d = xs - cp.point;
  const double dist = d.norm();
  if (dist == 0) {
    cp.normal = nf;
    cp.gap = 0;
  } else {  // NaN (a NaN slave) stays NaN
    const double side = d.dot(nf) >= 0 ? 1.0 : -1.0;
    cp.normal = (side / dist) * d;
    cp.gap = side * dist;
  }
  cp.inside = false;
  cp.region = region;
}

// The bilinear quad x = a0 + a1 xi + a2 eta + a3 xi eta.
struct Bilinear {
  Vec3 a0, a1, a2, a3;
  Vec3 at(double xi, double eta) const { return a0 + a1 * xi + a2 * eta + a3 * (xi * eta); }
};

std::array<double, 4> quad_shape(double xi, double eta) {
  return {0.25 * (1 - xi) * (1 - eta), 0.25 * (1 + xi) * (1 - eta), 0.25 * (1 + xi) * (1 + eta),
          0.25 * (1 - xi) * (1 + eta)};
}

// Unit x_xi x x_eta at (xi, eta); the centre normal where it (nearly)
// vanishes, at a collapsed corner of a degenerated quad.
Vec3 quad_normal(const Bilinear& q, double xi, double eta, const Vec3& centre_normal) {
  const Vec3 m = (q.a1 + q.a3 * eta).cross(q.a2 + q.a3 * xi);
  const double m2 = m.squaredNorm();
  if (m2 > sq(kDegenerateTolerance) * centre_normal.squaredNorm()) return m / std::sqrt(m2);
  return centre_normal.normalized();
}

// Newton on f = |x(xi, eta) - x_s|^2 / 2 over the plane of (xi, eta), from a
// start: gradient g = J^T r, Hessian J^T J + (r . a3) [0 1; 1 0]
// (x_xi,xi = x_eta,eta = 0, x_xi,eta = a3). Where it is not positive definite
// (a slave far on the concave side) the Gauss-Newton J^T J, where that is
// singular the gradient. Steps are capped at 1 (half the facet) and
// backtracked until f decreases. Newton steps below 1e-3 are taken whole:
// that is the quadratic regime, where f no longer changes beyond its
// round-off and a decrease test would stall. Positions are relative to the
// centre a0 (d = x_s - a0), so that r keeps its digits far from the origin.
struct NewtonRun {
  double xi = 0, eta = 0;
  int iterations = 0;
  bool minimum = false;  // converged with a positive definite Hessian
};

Vec3 quad_residual(const Bilinear& q, const Vec3& d, double xi, double eta) {
  return q.a1 * xi + q.a2 * eta + q.a3 * (xi * eta) - d;
}

NewtonRun newton(const Bilinear& q, const Vec3& d, double xi, double eta) {
  NewtonRun run;
  while (run.iterations < kMaxNewtonIterations) {
    ++run.iterations;
    const Vec3 xx = q.a1 + q.a3 * eta, xe = q.a2 + q.a3 * xi;
    const Vec3 r = quad_residual(q, d, xi, eta);
    const double g0 = r.dot(xx), g1 = r.dot(xe);
    const double A = xx.squaredNorm(), C = xe.squaredNorm(), B = xx.dot(xe);
    const double Bh = B + r.dot(q.a3);
    double d0 = 0, dn = 0;
    bool exact = false;
    if (const double det = A * C - Bh * Bh; A > 0 && det > 1e-12 * A * C) {
      exact = true;
      d0 = -(C * g0 - Bh * g1) / det;
      dn = -(A * g1 - Bh * g0) / det;
    } else if (const double dg = A * C - B * B; A > 0 && dg > 1e-12 * A * C) {
      d0 = -(C * g0 - B * g1) / dg;
      dn = -(A * g1 - B * g0) / dg;
    } else if (A + C > 0) {
      d0 = -g0 / (A + C);
      dn = -g1 / (A + C);
    } else {
      break;
    }
    const double step = std::max(std::abs(d0), std::abs(dn));
    if (step <= kNewtonTolerance) {
      // A minimum (positive definite Hessian); without one, a saddle or a
      // singular point of the distance, which the caller does not take.
      if (exact) {
        xi += d0;
        eta += dn;
        run.minimum = true;
      }
      break;
    }
    if (!(step <= 1)) {  // also catches a NaN step (NaN slave)
      if (!(step > 1)) break;
      d0 /= step;
      dn /= step;
    }
    double nxi = xi + d0, neta = eta + dn;
    if (!(exact && step <= 1e-3)) {
      const double f0 = r.squaredNorm(), slope = g0 * d0 + g1 * dn;
      const double slack = 16 * kEps * (f0 + A + C);  // round-off of f
      double t = 1;
      for (int k = 0; k < 40; ++k) {
        if (quad_residual(q, d, nxi, neta).squaredNorm() <= f0 + 1e-4 * t * slope + slack) break;
        t *= 0.5;
        nxi = xi + t * d0;
        neta = eta + t * dn;
      }
    }
    xi = nxi;
    eta = neta;
    if (std::abs(xi) > 2 || std::abs(eta) > 2) break;  // the stationary point is far outside
  }
  run.xi = xi;
  run.eta = eta;
  return run;
}

// min over t in [-1, 1] of |a + t b|^2.
double min_sq_on_segment(const Vec3& a, const Vec3& b) {
  const double bb = b.squaredNorm();
  const double t = bb > 0 ? std::clamp(-a.dot(b) / bb, -1.0, 1.0) : 0.0;
  return (a + t * b).squaredNorm();
}

// A sufficient condition for f to be strictly convex on [-1, 1]^2, hence to
// have one minimum there: the Hessian [A, Bh; Bh, C] is positive definite
// everywhere when max |Bh| < sqrt(min A min C). Bh = (a1.a2 - d.a3)
// + 2 xi a1.a3 + 2 eta a2.a3 + 2 xi eta |a3|^2 is bilinear, so its extremes
// are at the corners; A = |a1 + eta a3|^2 and C = |a2 + xi a3|^2 are
// minimised in closed form. It holds for a parallelogram (unless flatter
// than ~6 degrees), and for a warped
// quad unless the slave is far on the concave side (beyond a radius of
// curvature) or the quad is strongly skewed as well as warped.
bool convex_on_square(const Bilinear& q, const Vec3& d) {
  const double c0 = q.a1.dot(q.a2) - d.dot(q.a3), c1 = 2 * q.a1.dot(q.a3), c2 = 2 * q.a2.dot(q.a3),
               c3 = 2 * q.a3.squaredNorm();
  const double m = std::max({std::abs(c0 + c1 + c2 + c3), std::abs(c0 + c1 - c2 - c3),
                             std::abs(c0 - c1 + c2 - c3), std::abs(c0 - c1 - c2 + c3)});
  return m * m < 0.99 * min_sq_on_segment(q.a1, q.a3) * min_sq_on_segment(q.a2, q.a3);
}

}  // namespace

ClosestPoint closest_point_segment(const Vec3& xs, const Vec3& a, const Vec3& b) {
  const Vec3 p(xs.x(), xs.y(), 0), x[2] = {Vec3(a.x(), a.y(), 0), Vec3(b.x(), b.y(), 0)};
  const Vec3 t = x[1] - x[0];
  const double tt = t.squaredNorm();
  const double scale = std::max({std::abs(a.x()), std::abs(a.y()), std::abs(b.x()), std::abs(b.y())});
  // Written so that NaN and infinite corners fail too.
  if (!(tt > 0 && tt > sq(kDegenerateTolerance * scale) && tt < std::numeric_limits<double>::infinity()))
    throw std::invalid_argument("closest_point_segment: zero-length (degenerate) or non-finite segment");

  ClosestPoint cp;
  cp.n_corners = 2;
  const Vec3 nf = Vec3(t.y(), -t.x(), 0) / std::sqrt(tt);
  double s = (p - x[0]).dot(t) / tt;
  // xi = 2 s - 1, so the tolerance on s is half that on xi.
  const bool in = s >= -0.5 * kInsideTolerance && s <= 1 + 0.5 * kInsideTolerance;
  s = std::clamp(s, 0.0, 1.0);  // NaN stays NaN
  cp.N = {1 - s, s, 0, 0};
  cp.xi = 2 * s - 1;
  cp.point = combine(cp.N, x, 2);
  if (in)
    finish_interior(cp, p, nf);
  else
    finish_boundary(cp, p, nf, region_vertex(s > 0.5 ? 1 : 0));
  return cp;
}

ClosestPoint closest_point_triangle(const Vec3& xs, const Vec3& x0, const Vec3& x1, const Vec3& x2) {
  const Vec3 x[3] = {x0, x1, x2};
  const Vec3 e1 = x1 - x0, e2 = x2 - x0, n = e1.cross(e2);
  const double nn = n.squaredNorm();
  if (!(nn > sq(kDegenerateTolerance) * e1.squaredNorm() * e2.squaredNorm() &&
        nn < std::numeric_limits<double>::infinity()))
    throw std::invalid_argument("closest_point_triangle: collinear or coincident corners (degenerate) or non-finite triangle");

  ClosestPoint cp;
  cp.n_corners = 3;
  const Vec3 nf = n / std::sqrt(nn);
  // Area coordinates of the projection onto the plane (the out-of-plane
  // part of x_s - x0 drops out of both triple products).
  const Vec3 ap = xs - x0;
  const double l1 = ap.cross(e2).dot(n) / nn, l2 = e1.cross(ap).dot(n) / nn, l0 = 1 - l1 - l2;
  if (l0 >= -kInsideTolerance && l1 >= -kInsideTolerance && l2 >= -kInsideTolerance) {
    if (l0 >= 0 && l1 >= 0 && l2 >= 0) {
      cp.N = {l0, l1, l2, 0};
    } else {  // within the tolerance outside: onto the boundary
      const double m0 = std::max(l0, 0.0), m1 = std::max(l1, 0.0), m2 = std::max(l2, 0.0);
      const double sum = m0 + m1 + m2;
      cp.N = {m0 / sum, m1 / sum, m2 / sum, 0};
    }
    cp.xi = cp.N[1];
    cp.eta = cp.N[2];
    cp.point = combine(cp.N, x, 3);
    finish_interior(cp, xs, nf);
    return cp;
  }
  // The projection is outside: the closest point of a plane convex facet is
  // then on its boundary.
  const EdgeHit h = nearest_edge(x, 3, xs);
  cp.N = {0, 0, 0, 0};
  cp.N[static_cast<std::size_t>(h.edge)] = 1 - h.s;
  cp.N[static_cast<std::size_t>((h.edge + 1) % 3)] = h.s;
  cp.xi = cp.N[1];
  cp.eta = cp.N[2];
  cp.point = combine(cp.N, x, 3);
  finish_boundary(cp, xs, nf, boundary_region(h, 3));
  return cp;
}

ClosestPoint closest_point_quad(const Vec3& xs, const Vec3& x0, const Vec3& x1, const Vec3& x2,
                                const Vec3& x3) {
  const Vec3 x[4] = {x0, x1, x2, x3};
  const Vec3 d1 = x2 - x0, d2 = x3 - x1;
  const Vec3 nc = d1.cross(d2);  // 8 x_xi x x_eta at the centre
  const double ncn = nc.squaredNorm();
  if (!(ncn > sq(kDegenerateTolerance) * d1.squaredNorm() * d2.squaredNorm() &&
        ncn < std::numeric_limits<double>::infinity()))
    throw std::invalid_argument("closest_point_quad: collinear or coincident corners (degenerate) or non-finite quad");

  const Bilinear q{0.25 * (x0 + x1 + x2 + x3), 0.25 * (x1 + x2 - x0 - x3),
                   0.25 * (x2 + x3 - x0 - x1), 0.25 * (x0 - x1 + x2 - x3)};

  const Vec3 d = xs - q.a0;

  // The candidates: interior minima found by Newton (within kInsideTolerance
  // of the square, clamped onto it), and the exact closest point on the four
  // straight edges. The fast path, the common contact case: one minimum is
  // expected (f certified convex on the square, or rho <= 1/4 below) and
  // Newton from the centre ends at an interior minimum, which is then the
  // closest point. Otherwise the edges, plus, if
  // f may have several minima, Newton from the four quadrant centres, plus,
  // if the best edge point is not a constrained minimum (f decreases into
  // the square), Newton from it; the closest of all wins.
  ClosestPoint cp;
  cp.n_corners = 4;
  // Several minima need the slave beyond a focal distance of the warped
  // surface: rho = |d . n| kappa >~ 1, with kappa = |a3 . n| / |a1 x a2| the
  // curvature of the twist at the centre (n the unit centre normal). The
  // extra starts run only where f is not certified convex and rho > 1/4.
  const double dn = d.dot(nc), twist = q.a3.dot(nc);
  const bool one_start = convex_on_square(q, d) || 8 * std::abs(dn) * std::abs(twist) <= 0.25 * ncn * std::sqrt(ncn);
  int iterations = 0;
  bool have_interior = false;
  double best_xi = 0, best_eta = 0, best_f = std::numeric_limits<double>::infinity();
  auto consider = [&](const NewtonRun& run) {
    iterations += run.iterations;
    if (!run.minimum || !(std::abs(run.xi) <= 1 + kInsideTolerance) ||
        !(std::abs(run.eta) <= 1 + kInsideTolerance))
      return;
    const double xi = std::clamp(run.xi, -1.0, 1.0), eta = std::clamp(run.eta, -1.0, 1.0);
    const double f = quad_residual(q, d, xi, eta).squaredNorm();
    if (!have_interior || f < best_f) {
      have_interior = true;
      best_xi = xi;
      best_eta = eta;
      best_f = f;
    }
  };
  consider(newton(q, d, 0, 0));

  if (!(one_start && have_interior)) {
    if (!one_start)
      for (const double sx : {-0.5, 0.5})
        for (const double sy : {-0.5, 0.5}) consider(newton(q, d, sx, sy));
    const EdgeHit h = nearest_edge(x, 4, xs);
    double exi, eeta;
    switch (h.edge) {
      case 0: exi = -1 + 2 * h.s; eeta = -1; break;
      case 1: exi = 1; eeta = -1 + 2 * h.s; break;
      case 2: exi = 1 - 2 * h.s; eeta = 1; break;
      default: exi = -1; eeta = 1 - 2 * h.s; break;
    }
    // A constrained minimum at a coordinate on its bound (xi = +-1) has
    // g_xi xi >= 0 up to round-off; where f decreases into the square an
    // interior minimum exists that the runs above missed.
    const Vec3 r = quad_residual(q, d, exi, eeta), xx = q.a1 + q.a3 * eeta, xe = q.a2 + q.a3 * exi;
    const double rn = r.norm();
    const bool descends_inward =
        (std::abs(exi) == 1 && r.dot(xx) * exi > 1e-10 * xx.norm() * (rn + xx.norm())) ||
        (std::abs(eeta) == 1 && r.dot(xe) * eeta > 1e-10 * xe.norm() * (rn + xe.norm()));
    if (descends_inward) consider(newton(q, d, exi, eeta));
    // Compared on the same f as the interior candidates (positions from the
    // centre); a tie (a slave right above the edge) goes to the interior.
    // The edge point itself is computed from the corners.
    if (!have_interior || r.squaredNorm() < best_f - 16 * kEps * (best_f + xx.squaredNorm() + xe.squaredNorm())) {
      cp.iterations = iterations;
      cp.xi = exi;
      cp.eta = eeta;
      cp.N = {0, 0, 0, 0};
      cp.N[static_cast<std::size_t>(h.edge)] = 1 - h.s;
      cp.N[static_cast<std::size_t>((h.edge + 1) % 4)] = h.s;
      cp.point = combine(cp.N, x, 4);
      finish_boundary(cp, xs, quad_normal(q, exi, eeta, nc), boundary_region(h, 4));
      return cp;
    }
  }
  cp.iterations = iterations;
  cp.xi = best_xi;
  cp.eta = best_eta;
  cp.N = quad_shape(best_xi, best_eta);
  cp.point = combine(cp.N, x, 4);
  finish_interior(cp, xs, quad_normal(q, best_xi, best_eta, nc));
  return cp;
}

ClosestPoint closest_point(const Vec3& xs, std::span<const Vec3> c) {
  switch (c.size()) {
    case 2: return closest_point_segment(xs, c[0], c[1]);
    case 3: return closest_point_triangle(xs, c[0], c[1], c[2]);
    case 4: return closest_point_quad(xs, c[0], c[1], c[2], c[3]);
    default: throw std::invalid_argument("closest_point: a facet has 2, 3 or 4 corners");
  }
}

}  // namespace impact
