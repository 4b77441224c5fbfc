// Geometry of the linear tetrahedron (VTK_TETRA order) and triangle
// (VTK_TRIANGLE, counter-clockwise in x-y): exact volume / area and its
// derivatives with respect to the nodal coordinates. For these constant-
// strain elements B_I = dV/dx_I is the exact shape-function gradient times V
// (grad N_I = B_I / V), so one point integrates them exactly.
#pragma once

#include <cmath>

namespace impact::tet4 {

// V = d1 . (d2 x d3) / 6 with d_k = x_k - x_0; dV/dx_1 = (d2 x d3) / 6,
// dV/dx_2 = (d3 x d1) / 6, dV/dx_3 = (d1 x d2) / 6, dV/dx_0 = -(their sum).
// |dV/dx_I| = A_I / 3, A_I the area of the face opposite node I.
inline double volume_gradient(const double* x, const double* y, const double* z, double* bx,
                              double* by, double* bz) {
  const double d[3][3] = {{x[1] - x[0], y[1] - y[0], z[1] - z[0]},
                          {x[2] - x[0], y[2] - y[0], z[2] - z[0]},
                          {x[3] - x[0], y[3] - y[0], z[3] - z[0]}};
  constexpr double kSixth = 1.0 / 6.0;
  for (int i = 1; i <= 3; ++i) {
    const double* a = d[i % 3];        // i = 1: d2, d3; i = 2: d3, d1; i = 3: d1, d2
    const double* b = d[(i + 1) % 3];
    bx[i] = kSixth * (a[1] * b[2] - a[2] * b[1]);
    by[i] = kSixth * (a[2] * b[0] - a[0] * b[2]);
    bz[i] = kSixth * (a[0] * b[1] - a[1] * b[0]);
  }
  bx[0] = -(bx[1] + bx[2] + bx[3]);
  by[0] = -(by[1] + by[2] + by[3]);
  bz[0] = -(bz[1] + bz[2] + bz[3]);
  return d[0][0] * bx[1] + d[0][1] * by[1] + d[0][2] * bz[1];
}

// The shortest altitude 3 V / A_max = V / max_I |dV/dx_I|.
inline double shortest_altitude(const double* bx, const double* by, const double* bz, double V) {
  double best = 0;
  for (int i = 0; i < 4; ++i) {
    const double s = bx[i] * bx[i] + by[i] * by[i] + bz[i] * bz[i];
    if (s > best) best = s;
  }
  return V / std::sqrt(best);
}

}  // namespace impact::tet4

namespace impact::tri3 {

// A = ((x1 - x0)(y2 - y0) - (x2 - x0)(y1 - y0)) / 2; cyclically
// dA/dx_I = (y_{I+1} - y_{I+2}) / 2, dA/dy_I = (x_{I+2} - x_{I+1}) / 2,
// |dA/dx_I| = l_I / 2 with l_I the edge opposite node I.
inline double area_gradient(const double* x, const double* y, double* bx, double* by) {
  for (int i = 0; i < 3; ++i) {
    const int n = (i + 1) % 3, p = (i + 2) % 3;
    bx[i] = 0.5 * (y[n] - y[p]);
    by[i] = 0.5 * (x[p] - x[n]);
  }
  return 0.5 * ((x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]));
}

// The shortest altitude 2 A / l_max = A / max_I |dA/dx_I|.
inline double shortest_altitude(const double* bx, const double* by, double A) {
  double best = 0;
  for (int i = 0; i < 3; ++i) {
    const double s = bx[i] * bx[i] + by[i] * by[i];
    if (s > best) best = s;
  }
  return A / std::sqrt(best);
}

// int N_I r dA = A (r_0 + r_1 + r_2 + r_I) / 12 (exact for linear N and r = x).
inline void ring_weights(const double* x, double A, double* wr) {
  const double s = x[0] + x[1] + x[2];
  for (int i = 0; i < 3; ++i) wr[i] = A * (s + x[i]) / 12.0;
}

}  // namespace impact::tri3
