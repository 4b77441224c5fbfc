// The inertia the contact solve sees: a node's inverse mass (none when it is
// fully constrained) and the free rigid bodies, whose lever arms make a
// contact's W anisotropic (contact_laws.hpp, add_rigid_body_flexibility).
#pragma once

#include <vector>

#include "model/model.hpp"
#include "model/step_types.hpp"

namespace impact {

// 1 / m of a node, 0 when all three components are fixed or prescribed.
inline double free_inv_mass(const Model& m, int node) {
  const auto& c = m.info.constraint[node];
  return (c[0] && c[1] && c[2]) ? 0.0 : m.state.inv_mass[node];
}

// The contacts' view of the free rigid bodies during a solve: impulses at a
// node of one change its V and omega; its nodes' velocities follow. The
// contact point is the node, except on a rigid ball, whose node is its
// centre: there the point is R along `towards` from it (-n for the ball as
// the slave, +n as the master, n the contact normal). Kept from one step to
// the next (ContactWorkspace) so that its arrays keep their capacity.
class RigidView {
 public:
  // Binds the view to the model's free rigid bodies at x^n: their inverse
  // inertia (R I0 R^T)^-1, size and ball radius; no sweep movement yet.
  void reset(Model& model);

  Vec3 arm(int rb, int node, const Vec3& towards) const {
    const Vec3 r = m_->state.x[node] - m_->rigid[rb].centre;
    return radius_[rb] > 0 ? Vec3(r + radius_[rb] * towards) : r;
  }
  Vec3 velocity(int node, const Vec3& towards) const {
    const int b = m_->rigid_of_node[node];
    if (b < 0) return m_->state.v[node];
    const RigidBody& rb = m_->rigid[b];
    return rb.velocity + rb.omega.cross(arm(b, node, towards));
  }
  // The impulse dp at `node` of free rigid body b (its contact point
  // `towards`): V += dp / M, L += r x dp, omega += I^-1 (r x dp).
  void kick(int b, int node, const Vec3& towards, const Vec3& dp);
  // Adds the rigid part of the contact's W = H M^-1 H^T (every free rigid
  // body it touches, add_rigid_body_flexibility); false when it touches none.
  bool add_flexibility(const ContactPoint& cp, Mat3& W) const;
  // Every node of every free rigid body takes its body's velocity.
  void update_nodes();

  // A sweep's velocity change of each body (for convergence): |dV| plus
  // |d omega| times the body's largest arm; the solve reads and zeroes it.
  std::vector<double> moved;

 private:
  Model* m_ = nullptr;
  std::vector<Mat3> inv_inertia_;  // (R I0 R^T)^-1 at x^n
  std::vector<double> extent_;     // largest |r0|: turns a change of omega into one of velocity
  std::vector<double> radius_;     // a ball's radius, else 0
};

}  // namespace impact
