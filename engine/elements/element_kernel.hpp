// What the element kernels of compute_internal_forces share: the chunk
// result, the material update on a span of points, bulk viscosity with the
// element step, and the characteristic length that bounds the stable step of
// a distorted element (stable_length_3d / _2d).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "elements/compute_internal_forces.hpp"
#include "elements/hex8.hpp"
#include "model/model.hpp"

// lane_math.hpp's functions for one lane, in impact::kernel::scalar.
#include "elements/lane_math_scalar.hpp"

namespace impact::kernel {

constexpr int kChunk = 128;
constexpr double kTwoPi = 6.283185307179586476925286766559;

struct Coefficients {
  double c_lin = 0, c_quad = 0;
};

// The corner coordinates of an element (c: its n node ids) as the x, y (and
// z) arrays the element kernels take.
inline void gather_corners(const Vec3* X, const int* c, int n, double* x, double* y) {
  for (int i = 0; i < n; ++i) {
    x[i] = X[c[i]].x();
    y[i] = X[c[i]].y();
  }
}
inline void gather_corners(const Vec3* X, const int* c, int n, double* x, double* y, double* z) {
  for (int i = 0; i < n; ++i) {
    x[i] = X[c[i]].x();
    y[i] = X[c[i]].y();
    z[i] = X[c[i]].z();
  }
}

// dx/dxi of a hex8 at its Gauss point q (hex8::kGaussGradient) from the
// corner coordinates.
inline Mat3 hex8_gauss_jacobian(const double* x, const double* y, const double* z, int q) {
  Mat3 j = Mat3::Zero();
  const auto& G = hex8::kGaussGradient[q];
  for (int i = 0; i < 8; ++i)
    for (int k = 0; k < 3; ++k) {
      j(0, k) += x[i] * G[i][k];
      j(1, k) += y[i] * G[i][k];
      j(2, k) += z[i] * G[i][k];
    }
  return j;
}

// The material update of points [p0, p0 + n) of a batch, on spans of its
// per-point arrays (one dispatch for the chunk); `work` (n entries) for a
// material with an equation of state, null otherwise.
inline void update_material(const materials::Material& mat, ElementBatch& b, int p0, int n,
                            double dt, const materials::PointWork* work = nullptr) {
  const std::size_t ss = static_cast<std::size_t>(materials::state_size(mat));
  materials::PointSpan pts{std::span<const Mat3>(b.F.data() + p0, n),
                           std::span<Vec6>(b.stress.data() + p0, n),
                           std::span<double>(b.wave_speed.data() + p0, n),
                           std::span<double>(b.state.data() + ss * p0, ss * n),
                           dt,
                           work ? std::span<const materials::PointWork>(work, n)
                                : std::span<const materials::PointWork>()};
  materials::update(mat, pts);
}

// Bulk viscosity pressure q for a compressing element (eps_v = div v < 0),
//   q = rho L (C_q L eps_v^2 - C_l c eps_v),
// and the element's stable step with it, dt_e = L / (Q + sqrt(Q^2 + c^2)),
// Q = C_l c + C_q L |eps_v| (LS-DYNA theory manual, "Artificial bulk
// viscosity" and "Time step control"); the step is stored and the chunk's
// smallest kept. A material with an equation of state takes q before its
// update (compute_internal_forces.cpp): bulk_viscosity and record_step apart.
inline double bulk_viscosity(double rho, double L, double c, double ev, Coefficients q) {
  return ev < 0 ? rho * L * (q.c_quad * L * ev * ev - q.c_lin * c * ev) : 0.0;
}

inline void record_step(double L, double c, double ev, Coefficients q, ElementBatch& b, int e,
                        ChunkResult& res) {
  const double Q = ev < 0 ? q.c_lin * c + q.c_quad * L * (-ev) : 0.0;
  const double dte = L / (Q + std::sqrt(Q * Q + c * c));
  b.dt_element[e] = dte;
  if (dte < res.dt_min) {
    res.dt_min = dte;
    res.dt_element = e;
  }
}

inline double bulk_viscosity_and_step(double rho, double L, double c, double ev, Coefficients q,
                                      ElementBatch& b, int e, ChunkResult& res) {
  record_step(L, c, ev, q, b, e, res);
  return bulk_viscosity(rho, L, c, ev, q);
}

// ---------------------------------------------------------------- stable length
//
// The face estimate L_A (hex8: V / A_max, quad4: A / l_max, tet4 and tri3:
// the shortest altitude) is exact for a rectangular element (a regular mesh's
// highest mode is the 1D one, dt = h / c) but not a bound for a distorted one:
// a crushed or sheared element vibrates faster than L_A / c says
// (REFERENCES.md "Stable step"; the Taylor bar late in its run). The
// stable-step test measures cases 9% to 100% above 2 / omega_max.
//
// The bound used instead. By the element eigenvalue inequality, the
// assembled lumped system's omega_max is at most the largest element
// omega_max (Belytschko, Liu & Moran 2000, Sec. 6.3; Hughes 1987, Sec. 9.2).
// For a uniform-strain element (Flanagan & Belytschko 1981: strain
// eps = sym(sum_I u_I (x) B_I) / V with B_I = dV/dx_I) with corner masses
// m_I >= m_min, the Rayleigh quotient u.K u / u.M u with isotropic moduli
// lambda, mu is, by Cauchy-Schwarz on the mass-scaled u'_I = sqrt(m_I) u_I,
//   omega^2 <= [lambda tr S + 2 mu lambda_max(S)] / V,   S = sum_I B_I B_I^T / m_I
//           <= (D lambda + 2 mu) lambda_max(S) / V      (tr S <= D lambda_max, D = 3 or 2).
// FB 1981 bound it with tr S alone (their b_iI b_iI), which is tight for an
// incompressible single element but sqrt(3) below L_A on a cube. Here
//   omega_est^2 = c^2 rho lambda_max(S) / V,  c^2 = (lambda + 2 mu) / rho,
// which is exactly 2 c / h for any rectangular brick (it reproduces V / A_max
// there, so regular meshes keep their step), and for every shape
//   omega_true / omega_est <= sqrt((D lambda + 2 mu) / (lambda + 2 mu)),
// the ratio a free cube has with V / A_max: on a distorted element the
// estimate is never less safe than V / A_max is on a cube, and at nu = 0 it is
// a strict bound. With m_min = rho0 V0 / k_e (k_e = V0 / min_I w_I,
// ElementBatch::mass_factor) and rho = rho0 V0 / V:
//   L_S = 2 / (omega_est / c) = 2 V / sqrt(k_e lambda_max(sum_I B_I B_I^T)).
// L_S is the step length of every family (hex8_full adds a full-integration
// term, hex8_full.cpp); it replaces L_A rather than taking min(L_A, L_S): it is
// the bound, equal to L_A on rectangular elements and below it on the shapes
// where L_A fails, and skipping the face areas pays for the eigenvalue. The
// hourglass stiffness (kappa = 0.1) acts on modes orthogonal to the
// uniform-strain ones and is 20x softer; it does not enter (the stable-step
// test includes it in what it measures).

// The stable length's numerics, one lane (their derivation and sources in
// lane_math.hpp, which the lane kernel shares).
inline double cos_third_acos_bound(double r) { return scalar::cos_third_acos_bound(r); }
inline double largest_eigenvalue_bound(double a00, double a11, double a22, double a01, double a12,
                                       double a02) {
  return scalar::largest_eigenvalue_bound(a00, a11, a22, a01, a12, a02);
}

// L_S in 3D from B_I = dV/dx_I (bx, by, bz over n corners).
inline double stable_length_3d(const double* bx, const double* by, const double* bz, int n,
                               double V, double k) {
  double g00 = 0, g11 = 0, g22 = 0, g01 = 0, g12 = 0, g02 = 0;
  for (int i = 0; i < n; ++i) {
    g00 += bx[i] * bx[i];
    g11 += by[i] * by[i];
    g22 += bz[i] * bz[i];
    g01 += bx[i] * by[i];
    g12 += by[i] * bz[i];
    g02 += bx[i] * bz[i];
  }
  return 2 * V / std::sqrt(k * largest_eigenvalue_bound(g00, g11, g22, g01, g12, g02));
}

// The same in 2D (plane strain and axisymmetric alike, on the section's
// area A and dA/dx_I; the axisymmetric hoop stiffness is not in it, as it was
// not in A / l_max either). The 2x2 eigenvalue is closed-form.
inline double stable_length_2d(const double* bx, const double* by, int n, double A, double k) {
  double g00 = 0, g11 = 0, g01 = 0;
  for (int i = 0; i < n; ++i) {
    g00 += bx[i] * bx[i];
    g11 += by[i] * by[i];
    g01 += bx[i] * by[i];
  }
  const double h = 0.5 * (g00 - g11);
  const double lam = 0.5 * (g00 + g11) + std::sqrt(h * h + g01 * g01);
  return 2 * A / std::sqrt(k * lam);
}

// The kernels of the other families: each computes F (and the stress) of
// elements [e0, e1) of a batch, writes its corner forces and element steps.
void tet4_chunk(Model& m, ElementBatch& b, int e0, int e1, double dt_prev, Coefficients q,
                ChunkResult& res);
void tri3_chunk(Model& m, ElementBatch& b, int e0, int e1, double dt_prev, Coefficients q,
                double thickness, ChunkResult& res);
void hex8_full_chunk(Model& m, ElementBatch& b, int e0, int e1, double dt_prev, Coefficients q,
                     ChunkResult& res);

// The one-point hex8 kernel (hex8_lanes.hpp) in its three builds: four
// lanes with the build's instruction set (portable), four with AVX2 (only
// where avx2_supported()), one lane (scalar, the reference). All three give
// bitwise the same forces, steps and states.
void hex8_chunk_portable(Model& m, ElementBatch& b, int e0, int e1, double dt_prev, Coefficients q,
                         ChunkResult& res);
void hex8_chunk_avx2(Model& m, ElementBatch& b, int e0, int e1, double dt_prev, Coefficients q,
                     ChunkResult& res);
void hex8_chunk_scalar(Model& m, ElementBatch& b, int e0, int e1, double dt_prev, Coefficients q,
                       ChunkResult& res);
bool avx2_supported();

}  // namespace impact::kernel
