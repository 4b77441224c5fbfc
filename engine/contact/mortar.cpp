#include "contact/mortar.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>

#include "contact/contact_geometry.hpp"

namespace impact {
namespace {

using P2 = Eigen::Vector2d;

// Master facets whose outward normal is within 60 degrees of the slave's
// (cos > -0.5) do not face it: a side of the other body, not its contact face.
constexpr double kMortarFacing = -0.5;

double cross2(const P2& a, const P2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Shape functions of a triangle (area coordinates) or a quad (corners
// (-1,-1), (1,-1), (1,1), (-1,1), contact_geometry.hpp) at natural (xi, eta).
void shape(int n, double xi, double eta, double* N) {
  if (n == 3) {
    N[0] = 1 - xi - eta;
    N[1] = xi;
    N[2] = eta;
    return;
  }
  N[0] = 0.25 * (1 - xi) * (1 - eta);
  N[1] = 0.25 * (1 + xi) * (1 - eta);
  N[2] = 0.25 * (1 + xi) * (1 + eta);
  N[3] = 0.25 * (1 - xi) * (1 + eta);
}

// The shape functions at a point x of a planar triangle or quad p (its
// inverse map: barycentric, or Newton on the bilinear map, which converges
// in a few iterations from the centre for a convex quad).
void shape_at(const P2* p, int n, const P2& x, double* N) {
  if (n == 3) {
    const double a = cross2(p[1] - p[0], p[2] - p[0]);
    const double l1 = cross2(x - p[0], p[2] - p[0]) / a, l2 = cross2(p[1] - p[0], x - p[0]) / a;
    shape(3, l1, l2, N);
    return;
  }
  double xi = 0, eta = 0;
  const double size = (p[2] - p[0]).norm() + (p[3] - p[1]).norm();
  for (int it = 0; it < 20; ++it) {
    shape(4, xi, eta, N);
    P2 r = -x;
    for (int k = 0; k < 4; ++k) r += N[k] * p[k];
    const P2 dxi = 0.25 * ((1 - eta) * (p[1] - p[0]) + (1 + eta) * (p[2] - p[3]));
    const P2 deta = 0.25 * ((1 - xi) * (p[3] - p[0]) + (1 + xi) * (p[2] - p[1]));
    const double det = cross2(dxi, deta);
    const double dx = cross2(r, deta) / det, de = cross2(dxi, r) / det;
    xi -= dx;
    eta -= de;
    if (std::abs(dx) + std::abs(de) < 1e-14 || r.norm() < 1e-15 * size) break;
  }
  shape(4, xi, eta, N);
}

// Sutherland-Hodgman: the convex counter-clockwise polygon `clip` cuts the
// counter-clockwise polygon `poly` (in place; at most 4 + 4 vertices).
int clip_polygon(const P2* clip, int nc, P2* poly, int np) {
  P2 in[16];
  for (int e = 0; e < nc && np > 0; ++e) {
    const P2 a = clip[e], b = clip[(e + 1) % nc];
    const P2 d = b - a;
    for (int i = 0; i < np; ++i) in[i] = poly[i];
    const int m = np;
    np = 0;
    for (int i = 0; i < m; ++i) {
      const P2 &p = in[i], &q = in[(i + 1) % m];
      const double sp = cross2(d, p - a), sq = cross2(d, q - a);
      if (sp >= 0) poly[np++] = p;
      if ((sp >= 0) != (sq >= 0)) poly[np++] = p + (sp / (sp - sq)) * (q - p);
    }
  }
  return np;
}

// Dunavant's 7-point rule, exact to degree 5 on a triangle (area
// coordinates and weights summing to 1): psi_i N_j is of degree 4 where the
// facets are parallelograms.
constexpr double kTriA[7][3] = {{1.0 / 3, 1.0 / 3, 1.0 / 3},
                                {0.059715871789770, 0.470142064105115, 0.470142064105115},
                                {0.470142064105115, 0.059715871789770, 0.470142064105115},
                                {0.470142064105115, 0.470142064105115, 0.059715871789770},
                                {0.797426985353087, 0.101286507323456, 0.101286507323456},
                                {0.101286507323456, 0.797426985353087, 0.101286507323456},
                                {0.101286507323456, 0.101286507323456, 0.797426985353087}};
constexpr double kTriW[7] = {0.225,
                             0.132394152788506,
                             0.132394152788506,
                             0.132394152788506,
                             0.125939180544827,
                             0.125939180544827,
                             0.125939180544827};
// Gauss-Legendre, 3 points on [-1, 1] (exact to degree 5).
constexpr double kGaussX[3] = {-0.774596669241483, 0.0, 0.774596669241483};
constexpr double kGaussW[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};

int slot(MortarFacet& out, int node) {
  for (int j = 0; j < out.count; ++j)
    if (out.node[j] == node) return j;
  if (out.count == MortarFacet::kMaxNodes) {
    out.overflow = true;
    return -1;
  }
  out.node[out.count] = node;
  for (auto& row : out.integral) row[out.count] = 0;
  return out.count++;
}

// The dual coefficients A = D M^-1 of a facet from its mass matrix M and the
// row sums D (the biorthogonality of the file comment).
template <int K>
Eigen::Matrix<double, K, K> dual_coefficients(const Eigen::Matrix<double, K, K>& M) {
  const Eigen::Matrix<double, K, 1> D = M.rowwise().sum();
  return D.asDiagonal() * M.inverse();
}

// 2D: a slave segment against master segments, on the segment's line.
void integrate_segment(std::span<const Vec3> slave, std::span<const MortarMaster> masters,
                       bool radial, MortarFacet& out) {
  const Vec3 a = slave[0], b = slave[1];
  const double L = (b - a).norm();
  if (!(L > 0)) return;
  const Vec3 e = (b - a) / L;
  const Vec3 n = facet_area_vector(slave.data(), 2) / L;
  auto measure = [&](double s) { return radial ? (a + s * e).x() : 1.0; };
  // Dual coefficients with the (radial) measure, 3-point Gauss (exact).
  Eigen::Matrix2d M = Eigen::Matrix2d::Zero();
  for (int g = 0; g < 3; ++g) {
    const double s = 0.5 * L * (1 + kGaussX[g]), w = 0.5 * L * kGaussW[g] * measure(s);
    const double phi[2] = {1 - s / L, s / L};
    for (int i = 0; i < 2; ++i)
      for (int k = 0; k < 2; ++k) M(i, k) += w * phi[i] * phi[k];
  }
  out.area = M.sum();
  if (!(out.area > 0)) return;
  const Eigen::Matrix2d A = dual_coefficients<2>(M);
  for (const MortarMaster& mf : masters) {
    const Vec3 am = facet_area_vector(mf.x.data(), 2);
    const double lm = am.norm();
    if (!(lm > 0) || am.dot(n) > kMortarFacing * lm) continue;
    const double s0 = (mf.x[0] - a).dot(e), s1 = (mf.x[1] - a).dot(e);
    const double lo = std::max(0.0, std::min(s0, s1)), hi = std::min(L, std::max(s0, s1));
    if (!(hi > lo)) continue;
    int js[2];
    for (int j = 0; j < 2; ++j) js[j] = slot(out, mf.node[j]);
    if (out.overflow) return;
    for (int g = 0; g < 3; ++g) {
      const double s = 0.5 * (lo + hi) + 0.5 * (hi - lo) * kGaussX[g];
      const double w = 0.5 * (hi - lo) * kGaussW[g] * measure(s);
      const double phi[2] = {1 - s / L, s / L};
      const double Nm1 = (s - s0) / (s1 - s0);
      const double Nm[2] = {1 - Nm1, Nm1};
      out.covered += w;
      for (int i = 0; i < 2; ++i) {
        const double psi = A(i, 0) * phi[0] + A(i, 1) * phi[1];
        for (int j = 0; j < 2; ++j) out.integral[i][js[j]] += w * psi * Nm[j];
      }
    }
  }
}

template <int K>
void integrate_polygon(std::span<const Vec3> slave, std::span<const MortarMaster> masters,
                       MortarFacet& out) {
  Vec3 c[4];
  Vec3 o = Vec3::Zero();
  for (int i = 0; i < K; ++i) o += (c[i] = slave[i]) / K;
  const Vec3 area = facet_area_vector(c, K);
  if (!(area.norm() > 0)) return;
  const Vec3 n = area.normalized();
  Vec3 e1 = c[1] - c[0];
  e1 = (e1 - e1.dot(n) * n).normalized();
  const Vec3 e2 = n.cross(e1);
  auto plane = [&](const Vec3& x) { return P2((x - o).dot(e1), (x - o).dot(e2)); };
  P2 p[4];
  for (int i = 0; i < K; ++i) p[i] = plane(c[i]);
  // The facet's mass matrix on its plane: 3 x 3 Gauss in (xi, eta) for the
  // quad (exact: phi_i phi_k det J is cubic in each), closed form for the
  // triangle (M = A / 12 (1 + delta_ik)).
  Eigen::Matrix<double, K, K> M = Eigen::Matrix<double, K, K>::Zero();
  if constexpr (K == 3) {
    const double a = 0.5 * cross2(p[1] - p[0], p[2] - p[0]);
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) M(i, k) = a / 12 * (i == k ? 2 : 1);
  } else {
    for (int gi = 0; gi < 3; ++gi)
      for (int gj = 0; gj < 3; ++gj) {
        const double xi = kGaussX[gi], eta = kGaussX[gj];
        const P2 dxi = 0.25 * ((1 - eta) * (p[1] - p[0]) + (1 + eta) * (p[2] - p[3]));
        const P2 deta = 0.25 * ((1 - xi) * (p[3] - p[0]) + (1 + xi) * (p[2] - p[1]));
        const double w = kGaussW[gi] * kGaussW[gj] * cross2(dxi, deta);
        double N[4];
        shape(4, xi, eta, N);
        for (int i = 0; i < 4; ++i)
          for (int k = 0; k < 4; ++k) M(i, k) += w * N[i] * N[k];
      }
  }
  out.area = M.sum();
  if (!(out.area > 0)) return;
  const Eigen::Matrix<double, K, K> A = dual_coefficients<K>(M);
  for (const MortarMaster& mf : masters) {
    const int nm = mf.corners;
    P2 q[4], poly[16];
    for (int j = 0; j < nm; ++j) q[j] = plane(mf.x[j]);
    const Vec3 am = facet_area_vector(mf.x.data(), nm);
    if (!(am.norm() > 0) || am.dot(n) > kMortarFacing * am.norm()) continue;
    // Facing, the master's loop runs clockwise on the slave's plane.
    for (int j = 0; j < nm; ++j) poly[j] = q[nm - 1 - j];
    const int np = clip_polygon(p, K, poly, nm);
    if (np < 3) continue;
    int js[4];
    for (int j = 0; j < nm; ++j) js[j] = slot(out, mf.node[j]);
    if (out.overflow) return;
    for (int t = 1; t + 1 < np; ++t) {
      const double at = 0.5 * cross2(poly[t] - poly[0], poly[t + 1] - poly[0]);
      if (!(at > 0)) continue;
      for (int g = 0; g < 7; ++g) {
        const P2 x = kTriA[g][0] * poly[0] + kTriA[g][1] * poly[t] + kTriA[g][2] * poly[t + 1];
        const double w = kTriW[g] * at;
        double phi[4], Nm[4];
        shape_at(p, K, x, phi);
        shape_at(q, nm, x, Nm);
        out.covered += w;
        for (int i = 0; i < K; ++i) {
          double psi = 0;
          for (int k = 0; k < K; ++k) psi += A(i, k) * phi[k];
          for (int j = 0; j < nm; ++j) out.integral[i][js[j]] += w * psi * Nm[j];
        }
      }
    }
  }
}

}  // namespace

void integrate_mortar_facet(std::span<const Vec3> slave, std::span<const MortarMaster> masters,
                            bool radial, MortarFacet& out) {
  out = MortarFacet{};
  out.corners = static_cast<int>(slave.size());
  if (out.corners == 2)
    integrate_segment(slave, masters, radial, out);
  else if (out.corners == 3)
    integrate_polygon<3>(slave, masters, out);
  else
    integrate_polygon<4>(slave, masters, out);
}

}  // namespace impact
