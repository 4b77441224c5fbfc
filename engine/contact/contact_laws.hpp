// The local laws of frictional contact at the velocity level (DESIGN.md
// "Contact: bi-potential at the velocity level"): one contact's impulse r
// from its free velocity q and its flexibility W, u = q + W r the velocity
// after the impulse. Plain inputs (vectors, a normal, coefficients), like
// contact_geometry.hpp: nothing here knows the model, the mesh or the
// solve; solve_contacts.cpp applies these to each contact in turn.
//
// Conventions: n the unit contact normal, u_n = u . n >= 0 separating,
// r_n = r . n >= 0 compressive, u_t and r_t the parts orthogonal to n;
// K_mu = {|r_t| <= mu r_n} the Coulomb cone.
//
// The law is the bi-potential one of De Saxce & Feng (1991): with the
// modified velocity u + mu |u_t| n (the normal part shifted by mu |u_t|, what
// makes Coulomb friction non-associated),
//   r = proj_{K_mu}(r - rho (u + mu |u_t| n)),  u = q + W r,  rho > 0;
// its fixed points are the Coulomb solutions: r in K_mu, u_n >= 0,
// r_n u_n = 0, and r_t = -mu r_n u_t / |u_t| where u_t != 0.
#pragma once

#include <Eigen/Core>

namespace impact {

using Vec3 = Eigen::Vector3d;  // as in mesh.hpp
using Mat3 = Eigen::Matrix3d;  // as in model.hpp

// The projection onto the Coulomb cone K_mu (DESIGN.md "Contact"): of
// x = (x_n, x_t), s = |x_t|: 0 if mu s <= -x_n (x in the polar cone); x if
// s <= mu x_n (x in K_mu); else onto the cone's edge in the plane of n and
// x_t, r_n = (x_n + mu s) / (1 + mu^2), r_t = mu r_n x_t / s.
Vec3 project_on_cone(const Vec3& x, const Vec3& n, double mu);

// The exact fixed point of an isolated contact with isotropic W = I / mass
// (a node against a rigid surface, or a contact of node-to-surface weights
// with mass 1 / (1/m_s + sum N_i^2 / m_i)): the radial return (DESIGN.md
// "Contact"), r_n = max(0, -mass q_n), r_t = -mass q_t scaled back along
// itself onto |r_t| <= mu r_n. It is the Coulomb solution (u = q + r / mass:
// u = 0 when sticking; u_n = 0 and u_t along q_t, against r_t, when
// slipping), hence the bi-potential iteration's fixed point for every rho,
// and it is not the orthogonal projection of -mass q onto K_mu.
Vec3 radial_return(const Vec3& q, const Vec3& n, double mass, double mu);

// Orthotropic friction (mu1 along t1, the friction direction projected on
// the tangent plane; mu2 along t2 = n x t1): the elliptic cone
// |(r_t1 / mu1, r_t2 / mu2)| <= r_n, the same radial return in the scaled
// metric T = diag(1, 1/mu1, 1/mu2) (DESIGN.md "Contact"): the trial
// tangential impulse -mass q_t is scaled back along itself until it meets
// the elliptic cone. A zero coefficient holds nothing in its direction (the
// contact slides freely along it, the other direction limited alone). A
// direction along n takes any tangent as t1.
Vec3 radial_return_orthotropic(const Vec3& q, const Vec3& n, double mass, double mu1, double mu2,
                               const Vec3& friction_direction);

// The bi-potential iteration itself, for a contact whose W (symmetric,
// positive definite) is not isotropic (a free rigid body's lever arms):
//   r <- proj_K(r - rho (u + mu |u_t| n)),  u = q + W r,
// from r0 (the impulse of the last sweep), until the change of r is below
// `tolerance` times the impulse scale |q| / lambda_min(W). rho starts at
// 1 / lambda_max(W) (where the iteration contracts: DESIGN.md, it converges
// for 0 < rho < 2 / W and fastest near 1 / W), or at `rho` when that is
// given, and is adapted as DESIGN.md says: shrunk by 2/3 while
// rho |du| > 0.9 |dr|, grown by 3/2 when rho |du| < 0.3 |dr| and the change
// fell (du = W dr, the velocity change an impulse change dr makes).
struct BipotentialOptions {
  double rho = 0;         // the starting rho; <= 0: 1 / lambda_max(W)
  bool adapt_rho = true;  // false: rho stays where it starts
  int max_iterations = 2000;
  double tolerance = 1e-13;  // on |dr|, relative to |q| / lambda_min(W)
};
struct BipotentialResult {
  Vec3 r = Vec3::Zero();
  int iterations = 0;
  bool converged = false;  // false: max_iterations ran out
  double rho = 0;          // rho at the end
};
BipotentialResult bipotential_iteration(const Vec3& q, const Vec3& n, const Mat3& W, double mu,
                                        const Vec3& r0, const BipotentialOptions& options = {});

// The same fixed point with anisotropic W found by its cases instead of by
// the iteration (its result agrees with a converged bipotential_iteration
// to rounding; tests/engine/contact): r lies in K_mu and
// u^ = u + mu |u_t| n in the dual cone with r . u^ = 0, i.e.
// - separation, r = 0: q_n >= 0;
// - stick, u = 0: r = -W^-1 q inside K_mu;
// - slip, r = r_n (n + mu t) on the cone, |t| = 1: u_n = 0 gives
//   r_n = -q_n / (n . W (n + mu t)), and u_t = -lambda t, lambda >= 0, one
//   equation in the angle of t, f = u_t . (n x t) = 0 with u_t . t < 0,
//   bracketed from the stick trial's direction outwards (steps of pi / 16)
//   and refined by the Illinois method to the last bits of the angle.
// Returns false when no case holds (a slip root not bracketed: W far from
// isotropic with mu large, where the law can have several solutions); the
// caller then runs the iteration.
bool bipotential_cases(const Vec3& q, const Vec3& n, const Mat3& W, double mu, Vec3& r);

// [a]x, the matrix of a x (.): [a]x b = a x b.
Mat3 cross_matrix(const Vec3& a);

// The flexibility one free rigid body adds to a contact's W = H M^-1 H^T
// (the lever arms): touched with weights c_i at arms r_i from its centre
// (C = sum c_i, R = sum c_i r_i), an impulse p at the contact changes the
// contact's velocity by (C^2 / M) p + (I^-1 (R x p)) x R, i.e.
//   W_body = C^2 / M 1 - [R]x I^-1 [R]x,
// symmetric and positive semi-definite (inv_inertia = (R I0 R^T)^-1, the
// inverse inertia about the centre in the current orientation). Adds W_body
// to W (the deformable part, and the other bodies' parts, are in W already).
void add_rigid_body_flexibility(Mat3& W, double C, const Vec3& R, double mass,
                                const Mat3& inv_inertia);

}  // namespace impact
