// The numerics the element kernels share, written once for one lane
// (D = double) and for four (D = a GCC vector of four doubles): the hex8
// volume gradient, the largest-eigenvalue bound of the stable length and its
// trigonometry-free cos(acos(r) / 3). The scalar callers (hex8.cpp,
// element_kernel.hpp) and the lane kernel (hex8_lanes.hpp) run the same
// code, so the lanes are bitwise the scalar functions by construction.
//
// No include guard, on purpose: a file includes this once per namespace it
// wants the functions in, with LANE_MATH_NS defined to that name (inside
// impact::kernel). The lane kernel's AVX2 build gets its own copy that way,
// so no inline function compiled for AVX2 can be picked by the linker for a
// caller built for the default target.
#include <cmath>

#include "elements/hex8.hpp"

#ifndef LANE_MATH_NS
#error "define LANE_MATH_NS before including lane_math.hpp"
#endif

// The four-lane functions return 32-byte vectors, which GCC notes changes
// the ABI where AVX is off; they are inline, used in one file at a time,
// never across a library boundary.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace impact::kernel::LANE_MATH_NS {

// --------------------------------------------------------------- lane types
//
// D is double (one lane) or a GCC vector of W doubles; the helpers below
// give both the same interface.
typedef double v4d __attribute__((vector_size(32)));

template <class D>
constexpr int lanes() {
  if constexpr (sizeof(D) == sizeof(double))
    return 1;
  else
    return sizeof(D) / sizeof(double);
}

template <class D>
inline D splat(double v) {
  if constexpr (lanes<D>() == 1)
    return v;
  else
    return D{} + v;
}

inline double& lane(double& a, int) { return a; }
inline double lane(const double& a, int) { return a; }
inline double& lane(v4d& a, int l) { return a[l]; }
inline double lane(const v4d& a, int l) { return a[l]; }

// a where m (a comparison of the same lanes) holds, else b.
inline double select(bool m, double a, double b) { return m ? a : b; }
template <class M>
inline v4d select(M m, v4d a, v4d b) {
  return m ? a : b;
}

// sqrt per lane: IEEE square roots, bitwise those of std::sqrt (the lane
// kernels' translation units are built with -fno-math-errno so that the
// loop is one vector instruction).
inline double vsqrt(double a) { return __builtin_sqrt(a); }
inline v4d vsqrt(v4d a) {
  v4d r;
  for (int l = 0; l < 4; ++l) r[l] = __builtin_sqrt(a[l]);
  return r;
}

// std::clamp(r, -1, 1) lane by lane (NaN stays NaN, as std::clamp's
// comparisons leave it).
template <class D>
inline D clamp_unit(D r) {
  const D one = splat<D>(1.0), minus_one = splat<D>(-1.0);
  r = select(r < minus_one, minus_one, r);
  return select(one < r, one, r);
}

// ------------------------------------------------------------ the geometry

// dV/dx_I and V (hex8::volume_gradient's definition, hex8.hpp: the
// tabulated antisymmetric A_IJK).
template <class D>
inline D volume_gradient(const D* x, const D* y, const D* z, D* dx, D* dy, D* dz) {
  constexpr const hex8::VolumeTable& t = hex8::kVolumeTable;
  D cx[t.pairs], cy[t.pairs], cz[t.pairs];
#pragma GCC unroll 32
  for (int p = 0; p < t.pairs; ++p) {
    const int j = t.pj[p], k = t.pk[p];
    cx[p] = y[j] * z[k] - y[k] * z[j];
    cy[p] = z[j] * x[k] - z[k] * x[j];
    cz[p] = x[j] * y[k] - x[k] * y[j];
  }
  const D twelfth = splat<D>(1.0 / 12.0);
  D v = splat<D>(0.0);
#pragma GCC unroll 8
  for (int i = 0; i < 8; ++i) {
    D sx = splat<D>(0.0), sy = splat<D>(0.0), sz = splat<D>(0.0);
#pragma GCC unroll 9
    for (int k = 0; k < 9; ++k) {
      const int p = t.term_pair[i][k];
      if (t.term_sign[i][k] > 0) {
        sx += cx[p];
        sy += cy[p];
        sz += cz[p];
      } else {
        sx -= cx[p];
        sy -= cy[p];
        sz -= cz[p];
      }
    }
    dx[i] = twelfth * sx;
    dy[i] = twelfth * sy;
    dz[i] = twelfth * sz;
    v += x[i] * dx[i] + y[i] * dy[i] + z[i] * dz[i];
  }
  return v / splat<D>(3.0);
}

// cos(acos(r) / 3) for r in [-1, 1], the largest root t of 4 t^3 - 3 t = r,
// without trigonometric calls: with u = sqrt((1 + r) / 2) = cos(phi),
// t = cos(2 phi / 3) is analytic in u on [0, 1] (the square-root branch point
// of t(r) at r = -1 goes into u). Its 12-term Chebyshev interpolant on [0, 1]
// (at the Chebyshev nodes), rewritten exactly as a degree-11 polynomial in
// x = 2 u - 1, is within 1.22e-11 of it (measured on 200,001 points; 16 terms
// give 7e-15, which the step does not need). Evaluated by Estrin's scheme: a
// dependency chain of 4 multiply-adds where Horner or Clenshaw has 11, which
// the element loop felt. Raised by 2e-11 to be an upper bound.
template <class D>
inline D cos_third_acos_bound(D r) {
  static constexpr double kM[12] = {
      0.7660444431275519,      0.24740906632031995,     -0.015509189053053278,
      0.002466352997502604,    -0.0005041175435023539,  0.00011642333797109068,
      -2.8950033708952105e-05, 7.5499831055185025e-06,  -1.979265721985257e-06,
      5.474111522592769e-07,   -2.0722215765545116e-07, 5.994715953268799e-08};
  const D u = vsqrt(0.5 * (1 + r));
  const D x = 2 * u - 1, x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
  const D p01 = kM[0] + kM[1] * x, p23 = kM[2] + kM[3] * x, p45 = kM[4] + kM[5] * x;
  const D p67 = kM[6] + kM[7] * x, p89 = kM[8] + kM[9] * x, pab = kM[10] + kM[11] * x;
  const D q0 = p01 + p23 * x2, q1 = p45 + p67 * x2, q2 = p89 + pab * x2;
  return q0 + q1 * x4 + q2 * x8 + 2e-11;
}

// The largest eigenvalue of a symmetric positive semi-definite 3x3 matrix
// (a00 a11 a22 a01 a12 a02), by the closed form of Smith (1961), "Eigenvalues
// of a symmetric 3x3 matrix", Comm. ACM 4(4) 168: with q = tr / 3,
// p = sqrt(|A - q I|^2 / 6), r = det((A - q I) / p) / 2 in [-1, 1],
// lambda_max = q + 2 p cos(acos(r) / 3); an upper bound within 1e-10 wherever
// r is not within round-off of -1 (the interpolant's margin, times 2 p). Where the largest
// eigenvalue is double (a square-section brick) r = -1 and the round-off of
// r enters under a square root: there it is within 1e-8, either side (the
// same with acos from libm), which is nothing against a cfl below 1. Rejected: Newton on the
// characteristic polynomial from an upper bound, which converges only linearly onto a double root
// (2% high after three steps on a 1:1:1.35 brick); acos and cos from libm, which cost 3% of the
// hex8 element loop where the interpolant costs a third of that.
// (The early return of the isotropic case is a select, lane by lane.)
template <class D>
inline D largest_eigenvalue_bound(D a00, D a11, D a22, D a01, D a12, D a02) {
  const D q = (a00 + a11 + a22) / 3.0;
  const D d0 = a00 - q, d1 = a11 - q, d2 = a22 - q;
  const D p2 = d0 * d0 + d1 * d1 + d2 * d2 + 2 * (a01 * a01 + a12 * a12 + a02 * a02);
  const D p = vsqrt(p2 / 6.0);
  const D det =
      d0 * (d1 * d2 - a12 * a12) - a01 * (a01 * d2 - a12 * a02) + a02 * (a01 * a12 - d1 * a02);
  const D r = clamp_unit(0.5 * det / (p * p * p));
  const D general = (q + 2 * p * cos_third_acos_bound(r)) * (1 + 1e-13);
  const D isotropic = q * (1 + 1e-13);
  return select(1e-28 * q * q < p2, general, isotropic);
}

}  // namespace impact::kernel::LANE_MATH_NS

#pragma GCC diagnostic pop
