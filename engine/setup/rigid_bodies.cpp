// Free rigid bodies: mass, centre and inertia from the mesh or the shape.
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "elements/hex8.hpp"
#include "setup/setup_parts.hpp"

namespace impact {

// Mass, centre and inertia of a rigid body's hex8 mesh: the density
// integrated over each element's trilinear map with 3 x 3 x 3 Gauss points
// (exact: the integrands x^2 det J are of degree 4 per direction, within
// the rule's 5). Returns the body at its initial position and velocity.
RigidBody make_rigid_body(const Model& m, int body_index) {
  const Body& body = m.bodies[body_index];
  RigidBody rb;
  rb.body = body_index;
  const BodyDef& bd = m.def.bodies[body_index];
  if (body.ball_radius > 0) {
    // A solid ball: I = 2/5 M R^2 about any axis through the centre.
    rb.mass = m.state.mass[body.first_node];  // 4/3 pi R^3 rho (build_model)
    rb.centre = m.info.X[body.first_node];
    rb.inertia0 = (0.4 * rb.mass * body.ball_radius * body.ball_radius) * Mat3::Identity();
    rb.velocity = rb.velocity_old = bd.initial_velocity;
    rb.omega = rb.omega_old = bd.initial_angular_velocity;
    rb.momentum = rb.inertia0 * rb.omega;
    rb.r0 = {Vec3::Zero()};
    return rb;
  }
  static constexpr double kCorner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                           {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const double g = std::sqrt(0.6);
  const double gp[3] = {-g, 0.0, g}, gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  double mass = 0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();  // integral of rho x x^T
  for (int bi : body.batches) {
    const ElementBatch& b = m.batches[bi];
    if (b.type != ElementType::hex8)
      throw SceneError(m.def.bodies[body_index].where, "a rigid body needs a hex8 mesh");
    const double rho = materials::density(m.materials[b.material]);
    for (int e = 0; e < b.size(); ++e) {
      const int* c = &b.conn[8 * e];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k) {
            const double xi[3] = {gp[i], gp[j], gp[k]};
            Vec3 x = Vec3::Zero();
            Mat3 J = Mat3::Zero();  // dx / dxi
            for (int a = 0; a < 8; ++a) {
              const double* ca = kCorner[a];
              const double f[3] = {1 + xi[0] * ca[0], 1 + xi[1] * ca[1], 1 + xi[2] * ca[2]};
              const Vec3 dN(ca[0] * f[1] * f[2] / 8, f[0] * ca[1] * f[2] / 8,
                            f[0] * f[1] * ca[2] / 8);
              const Vec3& X = m.info.X[c[a]];
              x += (f[0] * f[1] * f[2] / 8) * X;
              J += X * dN.transpose();
            }
            const double dm = rho * J.determinant() * gw[i] * gw[j] * gw[k];
            mass += dm;
            first += dm * x;
            second += dm * x * x.transpose();
          }
    }
  }
  rb.mass = mass;
  rb.centre = first / mass;
  const Mat3 central = second - mass * rb.centre * rb.centre.transpose();
  rb.inertia0 = central.trace() * Mat3::Identity() - central;  // I = int rho (|r|^2 1 - r r^T)
  rb.velocity = rb.velocity_old = bd.initial_velocity;
  rb.omega = rb.omega_old = bd.initial_angular_velocity;
  rb.momentum = rb.inertia0 * rb.omega;
  rb.r0.resize(body.node_count);
  for (int i = 0; i < body.node_count; ++i) rb.r0[i] = m.info.X[body.first_node + i] - rb.centre;
  return rb;
}

}  // namespace impact
