// Geometry of the trilinear hexahedron (VTK node order) for one-point
// integration: the exact volume, its derivatives with respect to the nodal
// coordinates (the uniform gradient of Flanagan & Belytschko 1981), the lumped
// mass weights and the hourglass base vectors.
#pragma once

#include <array>

namespace impact::hex8 {

// Natural coordinates of the corners (VTK_HEXAHEDRON order).
inline constexpr std::array<std::array<int, 3>, 8> kCorner{{{-1, -1, -1}, {1, -1, -1}, {1, 1, -1},
                                                             {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1},
                                                             {1, 1, 1}, {-1, 1, 1}}};

// Hourglass base vectors h_alpha = (eta zeta, zeta xi, xi eta, xi eta zeta) at
// the corners: the four bilinear/trilinear modes the one-point rule does not see.
inline constexpr std::array<std::array<double, 8>, 4> kHourglass = [] {
  std::array<std::array<double, 8>, 4> h{};
  for (int i = 0; i < 8; ++i) {
    const auto& c = kCorner[i];
    h[0][i] = c[1] * c[2];
    h[1][i] = c[2] * c[0];
    h[2][i] = c[0] * c[1];
    h[3][i] = c[0] * c[1] * c[2];
  }
  return h;
}();

// The 2x2x2 Gauss rule (points at xi = +-1/sqrt(3), weights 1), point q at
// kCorner[q] / sqrt(3): dN_I/dxi_k at point q is kGaussGradient[q][I][k].
inline constexpr double kGauss = 0.57735026918962576451;  // 1 / sqrt(3)
inline constexpr std::array<std::array<std::array<double, 3>, 8>, 8> kGaussGradient = [] {
  std::array<std::array<std::array<double, 3>, 8>, 8> g{};
  for (int q = 0; q < 8; ++q)
    for (int i = 0; i < 8; ++i) {
      const auto& c = kCorner[i];
      const double p[3] = {kCorner[q][0] * kGauss, kCorner[q][1] * kGauss, kCorner[q][2] * kGauss};
      const double a = 1 + c[0] * p[0], b = 1 + c[1] * p[1], d = 1 + c[2] * p[2];
      g[q][i] = {c[0] * b * d / 8, a * c[1] * d / 8, a * b * c[2] / 8};
    }
  return g;
}();

// sum_I dN_I/dxi (x) dN_I/dxi at Gauss point q (row-major 3x3): with
// grad_x N_I = j^-T dN_I/dxi, sum_I grad N_I grad N_I^T = j^-T C_q j^-1.
inline constexpr std::array<std::array<double, 9>, 8> kGaussGradientGram = [] {
  std::array<std::array<double, 9>, 8> c{};
  for (int q = 0; q < 8; ++q)
    for (int i = 0; i < 8; ++i)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) c[q][3 * a + b] += kGaussGradient[q][i][a] * kGaussGradient[q][i][b];
  return c;
}();

namespace detail {
// A_IJK x 12 by Simpson's rule in integers (exact: the integrand has degree
// <= 2 in each natural coordinate). Shape-function gradients are scaled by 8
// and the 1/3 Simpson weights by 3, so A_IJK = S / (512 * 27); the non-zero
// entries are all +-1/12 (checked below), so only the sign of S is kept.
constexpr int simpson_sign(int i, int j, int k) {
  const int w[3] = {1, 4, 1};
  long s = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c) {
        const int p[3] = {a - 1, b - 1, c - 1};
        long g[3][3];
        const int ids[3] = {i, j, k};
        for (int r = 0; r < 3; ++r) {
          const auto& q = kCorner[ids[r]];
          const long fx = 1 + q[0] * p[0], fy = 1 + q[1] * p[1], fz = 1 + q[2] * p[2];
          g[r][0] = q[0] * fy * fz;
          g[r][1] = fx * q[1] * fz;
          g[r][2] = fx * fy * q[2];
        }
        const long det = g[0][0] * (g[1][1] * g[2][2] - g[1][2] * g[2][1]) -
                         g[0][1] * (g[1][0] * g[2][2] - g[1][2] * g[2][0]) +
                         g[0][2] * (g[1][0] * g[2][1] - g[1][1] * g[2][0]);
        s += w[a] * w[b] * w[c] * det;
      }
  // 12 * A = 12 s / (512 * 27) must be 0 or +-1.
  if (s != 0 && 12 * s != 512 * 27 && 12 * s != -512 * 27) throw "unexpected hex8 volume coefficient";
  return s > 0 ? 1 : (s < 0 ? -1 : 0);
}

// The pairs (J < K) that appear, and per node I its 9 terms (pair, sign):
// dV/dx_I = (1/12) sum sign * (y_J z_K - y_K z_J), cyclically for y and z.
struct VolumeTable {
  int pairs = 0;
  int pj[28] = {}, pk[28] = {};
  int term_pair[8][9] = {};
  int term_sign[8][9] = {};
};

constexpr VolumeTable make_volume_table() {
  VolumeTable t;
  int pair_id[8][8] = {};
  for (auto& row : pair_id)
    for (int& v : row) v = -1;
  for (int i = 0; i < 8; ++i) {
    int n = 0;
    for (int j = 0; j < 8; ++j)
      for (int k = j + 1; k < 8; ++k) {
        const int sg = simpson_sign(i, j, k);
        if (sg == 0) continue;
        if (pair_id[j][k] < 0) {
          pair_id[j][k] = t.pairs;
          t.pj[t.pairs] = j;
          t.pk[t.pairs] = k;
          ++t.pairs;
        }
        if (n >= 9) throw "more than 9 terms per node";
        t.term_pair[i][n] = pair_id[j][k];
        t.term_sign[i][n] = sg;
        ++n;
      }
    if (n != 9) throw "fewer than 9 terms per node";
  }
  return t;
}
}  // namespace detail

// The table of volume_gradient (and of the lane kernel, hex8_lanes.hpp).
using detail::VolumeTable;
inline constexpr VolumeTable kVolumeTable = detail::make_volume_table();

// Exact volume of the trilinear hex and dV/dx_I, dV/dy_I, dV/dz_I.
// V = sum A_IJK x_I y_J z_K with A_IJK = int det[grad N_I, grad N_J, grad N_K] dxi
// (det J is multilinear in the three coordinate vectors), so
// dV/dx_I = sum_JK A_IJK y_J z_K and cyclically for y and z. A is totally
// antisymmetric; its non-zero entries are tabulated once (exact 2x2x2 Gauss).
// The uniform gradient of Flanagan & Belytschko (1981) is b_aI = (dV/dx_aI) / V.
double volume_gradient(const double* x, const double* y, const double* z, double* dvdx,
                       double* dvdy, double* dvdz);

// Row-sum lumped mass weights: w_I = int N_I dV (exact, 2x2x2 Gauss).
void mass_weights(const double* x, const double* y, const double* z, double* w);

// Area of each of the six faces (half the cross product of the diagonals),
// returns the largest: the characteristic length is V / A_max.
double max_face_area(const double* x, const double* y, const double* z);

}  // namespace impact::hex8
