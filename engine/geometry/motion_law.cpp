#include "geometry/motion_law.hpp"

#include <algorithm>

#include <Eigen/Geometry>

namespace impact {
namespace {

using Vec3 = MotionLaw::Vec3;
using Row = std::array<double, 4>;

Vec3 row_velocity(const Row& r) { return {r[1], r[2], r[3]}; }

// The table's velocity at time s (linear between rows, the end rows held).
Vec3 table_velocity(const std::vector<Row>& rows, double s) {
  if (s <= rows.front()[0]) return row_velocity(rows.front());
  if (s >= rows.back()[0]) return row_velocity(rows.back());
  const auto next = std::upper_bound(rows.begin(), rows.end(), s,
                                     [](double v, const Row& r) { return v < r[0]; });
  const Row& b = *next;
  const Row& a = *(next - 1);
  const double w = (s - a[0]) / (b[0] - a[0]);
  return (1 - w) * row_velocity(a) + w * row_velocity(b);
}

// The integral of the table's velocity over [lo, hi], lo <= hi: the exact
// trapezoid on every linear piece that [lo, hi] meets (the held ends are
// constant pieces).
Vec3 table_integral(const std::vector<Row>& rows, double lo, double hi) {
  Vec3 sum = Vec3::Zero();
  auto piece = [&](double a, double b) {
    a = std::max(a, lo);
    b = std::min(b, hi);
    if (b > a) sum += 0.5 * (b - a) * (table_velocity(rows, a) + table_velocity(rows, b));
  };
  piece(std::min(lo, rows.front()[0]), rows.front()[0]);
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) piece(rows[k][0], rows[k + 1][0]);
  piece(rows.back()[0], std::max(hi, rows.back()[0]));
  return sum;
}

}  // namespace

Vec3 MotionLaw::translation(double t) const {
  if (kind == Kind::rotation) return t * velocity;
  return t >= 0 ? table_integral(table, 0, t) : Vec3(-table_integral(table, t, 0));
}

Vec3 MotionLaw::velocity_at(const Vec3& X, double t) const {
  if (kind == Kind::table) return table_velocity(table, t);
  const Vec3 p = point + t * velocity;
  return velocity + angular_velocity * axis.cross(position(X, t) - p);
}

Vec3 MotionLaw::position(const Vec3& X, double t) const {
  if (kind == Kind::table) return X + translation(t);
  const Eigen::AngleAxisd r(angular_velocity * t, axis);
  return point + t * velocity + r * (X - point);
}

MotionLaw::Frame MotionLaw::frame(double t) const {
  Frame f;
  if (kind == Kind::table) {
    f.shift = translation(t);
    return f;
  }
  f.R = Eigen::AngleAxisd(angular_velocity * t, axis).toRotationMatrix();
  f.shift = point + t * velocity - f.R * point;
  return f;
}

}  // namespace impact
