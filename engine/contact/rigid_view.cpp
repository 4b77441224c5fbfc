#include "contact/rigid_view.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "contact/contact_laws.hpp"

namespace impact {

void RigidView::reset(Model& model) {
  m_ = &model;
  inv_inertia_.clear();
  radius_.clear();
  extent_.clear();
  for (const RigidBody& rb : model.rigid) {
    inv_inertia_.push_back(rb.inverse_inertia());
    radius_.push_back(model.bodies[rb.body].ball_radius);
    double e = radius_.back();
    for (const Vec3& r : rb.r0) e = std::max(e, r.norm());
    extent_.push_back(e);
  }
  moved.assign(model.rigid.size(), 0.0);
}

void RigidView::kick(int b, int node, const Vec3& towards, const Vec3& dp) {
  RigidBody& rb = m_->rigid[b];
  const Vec3 dv = dp / rb.mass;
  const Vec3 dL = arm(b, node, towards).cross(dp);
  const Vec3 dw = inv_inertia_[b] * dL;
  rb.velocity += dv;
  rb.momentum += dL;
  rb.omega += dw;
  moved[b] += dv.norm() + dw.norm() * extent_[b];
}

// For each body touched with weights c_i at arms r_i (the slave +1, the
// masters -N_i): C = sum c_i, R = sum c_i r_i, W += C^2 / M 1 - [R]x I^-1 [R]x.
bool RigidView::add_flexibility(const ContactPoint& cp, Mat3& W) const {
  int bodies[1 + kMaxMasters];
  double C[1 + kMaxMasters];
  Vec3 R[1 + kMaxMasters];
  int nb = 0;
  auto add = [&](int node, double c, const Vec3& towards) {
    const int b = m_->rigid_of_node[node];
    if (b < 0) return;
    int k = 0;
    while (k < nb && bodies[k] != b) ++k;
    if (k == nb) {
      bodies[nb] = b;
      C[nb] = 0;
      R[nb] = Vec3::Zero();
      ++nb;
    }
    C[k] += c;
    R[k] += c * arm(b, node, towards);
  };
  add(cp.node, 1.0, -cp.normal);
  for (int i = 0; i < cp.masters; ++i) add(cp.master_node[i], -cp.N[i], master_towards(cp, i));
  for (int k = 0; k < nb; ++k)
    add_rigid_body_flexibility(W, C[k], R[k], m_->rigid[bodies[k]].mass, inv_inertia_[bodies[k]]);
  return nb > 0;
}

void RigidView::update_nodes() {
  for (std::size_t b = 0; b < m_->rigid.size(); ++b) {
    const Body& body = m_->bodies[m_->rigid[b].body];
    for (int i = body.first_node; i < body.first_node + body.node_count; ++i)
      m_->state.v[i] = velocity(i, Vec3::Zero());
  }
}

}  // namespace impact
