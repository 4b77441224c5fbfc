// Prescribed motion in time (SCENE.md, "Additions of the second wave":
// `motion: {table}` and `motion: {rotation}` of boundary conditions and
// surfaces): where a point written at X (at t = 0) is at time t.
//
// - table: rows [t_k, v_k], v linear between rows, the first row held
//   before it and the last row held after it. The displacement is the exact
//   integral of that piecewise linear velocity from 0 to t (the trapezoid
//   is exact on each linear piece).
// - rotation: about the axis through `point` at `angular_velocity` (rad/s,
//   right-handed about `axis`), the point itself moving at `velocity` (a
//   spiral when both): x(t) = p + v t + R(omega t) (X - p), R by Rodrigues'
//   formula (Eigen::AngleAxis).
//
// The step (step/prescribed_motion.cpp) prescribes v^{n+1/2} = (x(t^{n+1})
// - x^n) / dt_{n+1/2}: positions land on x(t^{n+1}) to rounding at every
// step, whatever the step size (no drift off the circle, no phase error),
// and nothing but the time needs saving in a checkpoint.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace impact {

struct MotionLaw {
  using Vec3 = Eigen::Vector3d;
  enum class Kind { table, rotation };
  Kind kind = Kind::table;
  std::vector<std::array<double, 4>> table;  // [t, vx, vy, vz], t strictly increasing
  Vec3 point = Vec3::Zero();                  // rotation: a point of the axis at t = 0
  Vec3 axis = Vec3::UnitZ();                  // rotation: unit
  double angular_velocity = 0;                // rotation (rad/s)
  Vec3 velocity = Vec3::Zero();               // rotation: the axis point's velocity

  // The translation part at time t: the table's integral from 0, or velocity t.
  Vec3 translation(double t) const;
  // The velocity at time t (the table's value, or omega x (x - p(t)) + v).
  Vec3 velocity_at(const Vec3& X, double t) const;
  // Where the point written at X is at time t.
  Vec3 position(const Vec3& X, double t) const;

  // The same as an affine map x = R X + shift, formed once for all the
  // points of a motion (R the identity for a table).
  struct Frame {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Vec3 shift = Vec3::Zero();
  };
  Frame frame(double t) const;
};

}  // namespace impact
