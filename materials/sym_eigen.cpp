#include "sym_eigen.hpp"

#include "lanes.hpp"

#include <bit>
#include <cmath>
#include <cstring>

namespace impact::materials::detail {
namespace {

// The kLanes = 4 matrices as GCC vectors of four doubles (lanes.hpp).
static_assert(kLanes == 4);
inline v4 vsqrt(v4 a) {
  v4 r;
  for (int l = 0; l < 4; ++l) r[l] = __builtin_sqrt(a[l]);
  return r;
}
// |a| and the sign bit of a, by the bits (std::abs and std::signbit per lane).
inline m4 sign_bit(v4 a) { return std::bit_cast<m4>(a) < 0; }
inline v4 vabs(v4 a) {
  return std::bit_cast<v4>(std::bit_cast<m4>(a) & (m4{} + 0x7fffffffffffffffLL));
}

// One Jacobi rotation in the (p, q) plane for every active lane: the
// symmetric 2x2 Schur decomposition of [[a_pp, a_pq], [a_pq, a_qq]]
// (Golub & Van Loan, Alg. 8.5.1), written with one division fewer:
// with d = a_qq - a_pp, e = 2 a_pq, r = sqrt(d^2 + e^2),
// t = tan(theta) = sign(d) e / (|d| + r) is the smaller root of
// t^2 + 2 (d/e) t - 1 = 0 (|theta| <= pi/4, the choice that converges).
// An inactive lane gets t = 0, c = 1, s = 0: every update below is then an
// exact no-op, except zeroing a_pq, which is masked.
template <int p, int q>
inline void rotate(SymEigenLanes& m, m4 active) {
  constexpr int r = 3 - p - q;
  const v4 zero = {}, one = zero + 1.0;
  const v4 apq = ld(m.o[r]);
  const v4 dp = ld(m.d[p]), dq = ld(m.d[q]);
  const v4 d = dq - dp, e = 2.0 * apq;
  const v4 root = vsqrt(d * d + e * e);
  v4 t = (sign_bit(d) ? -e : e) / (vabs(d) + root);
  v4 c = 1.0 / vsqrt(1.0 + t * t);
  const m4 skip = (active == 0) | (apq == 0.0);
  t = skip ? zero : t;
  c = skip ? one : c;
  const v4 s = t * c;
  // o[q] couples (r, p), o[p] couples (r, q).
  const v4 arp = ld(m.o[q]), arq = ld(m.o[p]);
  st(m.d[p], dp - t * apq);
  st(m.d[q], dq + t * apq);
  st(m.o[r], active != 0 ? zero : apq);
  st(m.o[q], c * arp - s * arq);
  st(m.o[p], s * arp + c * arq);
  for (int k = 0; k < 3; ++k) {
    const v4 vp = ld(m.v[k][p]), vq = ld(m.v[k][q]);
    st(m.v[k][p], c * vp - s * vq);
    st(m.v[k][q], s * vp + c * vq);
  }
}

}  // namespace

// Built twice, for the build's instruction set and for AVX2, the processor
// choosing at load time (GCC's target_clones): the vectors above are one
// instruction for the four matrices with AVX2, two with SSE2, and the
// square roots are vector instructions without errno (-fno-math-errno for
// this file, materials/CMakeLists.txt). Either way each lane does the same
// IEEE operations in the same order: bitwise the same result (the demos'
// histories byte-identical to the scalar code's). Measured with perf on a
// 97k-element elastic block, 1 thread: its samples halved (2,546 -> 1,291;
// 19.7% -> 12.2% of the step).
IMPACT_AVX2_CLONES void sym_eigen(SymEigenLanes& m) {
  const v4 d0 = ld(m.d[0]), d1 = ld(m.d[1]), d2 = ld(m.d[2]);
  const v4 norm2 = d0 * d0 + d1 * d1 + d2 * d2 +
                   2.0 * (ld(m.o[0]) * ld(m.o[0]) + ld(m.o[1]) * ld(m.o[1]) +
                          ld(m.o[2]) * ld(m.o[2]));
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) st(m.v[i][k], v4{} + (i == k ? 1.0 : 0.0));
  for (int sweep = 0; sweep < 10; ++sweep) {
    const v4 o0 = ld(m.o[0]), o1 = ld(m.o[1]), o2 = ld(m.o[2]);
    const v4 off = o0 * o0 + o1 * o1 + o2 * o2;
    const m4 active = off > 1e-32 * norm2;  // false for NaN as well
    bool any = false;
    for (int l = 0; l < 4; ++l) any = any || active[l] != 0;
    if (!any) return;
    rotate<0, 1>(m, active);
    rotate<0, 2>(m, active);
    rotate<1, 2>(m, active);
  }
}

}  // namespace impact::materials::detail
