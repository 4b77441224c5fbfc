// Geometry of the bilinear quadrilateral (counter-clockwise in x-y) for
// one-point integration, plane strain and axisymmetric (x = radius, y = axis).
#pragma once

#include <array>
#include <cmath>

namespace impact::quad4 {

inline constexpr std::array<std::array<int, 2>, 4> kCorner{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
// The one hourglass mode of the one-point quad: h = xi eta at the corners.
inline constexpr std::array<double, 4> kHourglass{1, -1, 1, -1};

// Exact area of the bilinear quad and its derivatives with respect to the
// nodal coordinates: dA/dx_I = (y_{I+1} - y_{I-1}) / 2, dA/dy_I = (x_{I-1} - x_{I+1}) / 2.
// The uniform gradient is b_aI = (dA/dx_aI) / A (Flanagan & Belytschko 1981, 2D).
inline double area_gradient(const double* x, const double* y, double* dadx, double* dady) {
  for (int i = 0; i < 4; ++i) {
    const int n = (i + 1) % 4, p = (i + 3) % 4;
    dadx[i] = 0.5 * (y[n] - y[p]);
    dady[i] = 0.5 * (x[p] - x[n]);
  }
  return 0.5 * ((x[2] - x[0]) * (y[3] - y[1]) - (x[3] - x[1]) * (y[2] - y[0]));
}

// int N_I dA and int N_I r dA (r = x), exact with 2x2 Gauss points.
inline void mass_weights(const double* x, const double* y, double* w, double* wr) {
  const double g = 1.0 / std::sqrt(3.0);
  for (int i = 0; i < 4; ++i) w[i] = wr[i] = 0;
  for (int q = 0; q < 4; ++q) {
    const double xi = kCorner[q][0] * g, eta = kCorner[q][1] * g;
    double J[2][2] = {}, N[4], r = 0;
    for (int i = 0; i < 4; ++i) {
      const double a = 1 + kCorner[i][0] * xi, b = 1 + kCorner[i][1] * eta;
      N[i] = a * b / 4;
      const double dxi = kCorner[i][0] * b / 4, deta = a * kCorner[i][1] / 4;
      J[0][0] += x[i] * dxi;
      J[0][1] += x[i] * deta;
      J[1][0] += y[i] * dxi;
      J[1][1] += y[i] * deta;
      r += N[i] * x[i];
    }
    const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    for (int i = 0; i < 4; ++i) {
      w[i] += N[i] * det;
      wr[i] += N[i] * r * det;
    }
  }
}

inline double max_edge(const double* x, const double* y) {
  double best = 0;
  for (int i = 0; i < 4; ++i) {
    const int n = (i + 1) % 4;
    const double d = (x[n] - x[i]) * (x[n] - x[i]) + (y[n] - y[i]) * (y[n] - y[i]);
    if (d > best) best = d;
  }
  return std::sqrt(best);
}

}  // namespace impact::quad4
