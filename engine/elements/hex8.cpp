#include "elements/hex8.hpp"

// lane_math.hpp's volume gradient for one lane.
#include <cmath>

#include "elements/lane_math_scalar.hpp"

namespace impact::hex8 {
namespace {

// Gradient of N_I = (1 + xi_I xi)(1 + eta_I eta)(1 + zeta_I zeta) / 8 at p.
std::array<double, 3> shape_gradient(int i, const double* p) {
  const auto& c = kCorner[i];
  const double a = 1 + c[0] * p[0], b = 1 + c[1] * p[1], d = 1 + c[2] * p[2];
  return {c[0] * b * d / 8, a * c[1] * d / 8, a * b * c[2] / 8};
}

double shape(int i, const double* p) {
  const auto& c = kCorner[i];
  return (1 + c[0] * p[0]) * (1 + c[1] * p[1]) * (1 + c[2] * p[2]) / 8;
}

}  // namespace

double volume_gradient(const double* x, const double* y, const double* z, double* dvdx,
                       double* dvdy, double* dvdz) {
  return kernel::scalar::volume_gradient(x, y, z, dvdx, dvdy, dvdz);
}

void mass_weights(const double* x, const double* y, const double* z, double* w) {
  const double g = 1.0 / std::sqrt(3.0);
  for (int i = 0; i < 8; ++i) w[i] = 0;
  for (int q = 0; q < 8; ++q) {
    const double p[3] = {kCorner[q][0] * g, kCorner[q][1] * g, kCorner[q][2] * g};
    double J[3][3] = {};
    for (int i = 0; i < 8; ++i) {
      const auto gi = shape_gradient(i, p);
      for (int c = 0; c < 3; ++c) {
        J[0][c] += x[i] * gi[c];
        J[1][c] += y[i] * gi[c];
        J[2][c] += z[i] * gi[c];
      }
    }
    const double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
                       J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                       J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
    for (int i = 0; i < 8; ++i) w[i] += shape(i, p) * det;
  }
}

double max_face_area(const double* x, const double* y, const double* z) {
  static constexpr int kFaces[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                       {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  double best = 0;
  for (const auto& f : kFaces) {
    const double d1[3] = {x[f[2]] - x[f[0]], y[f[2]] - y[f[0]], z[f[2]] - z[f[0]]};
    const double d2[3] = {x[f[3]] - x[f[1]], y[f[3]] - y[f[1]], z[f[3]] - z[f[1]]};
    const double cx = d1[1] * d2[2] - d1[2] * d2[1], cy = d1[2] * d2[0] - d1[0] * d2[2],
                 cz = d1[0] * d2[1] - d1[1] * d2[0];
    const double a2 = cx * cx + cy * cy + cz * cz;  // (2 A)^2
    if (a2 > best) best = a2;
  }
  return 0.5 * std::sqrt(best);
}

}  // namespace impact::hex8
