// A geometrically exact rod element (Simo-Reissner / Cosserat): two nodes,
// each a position x and an orientation (unit quaternion q, section frame
// d_k = R(q) e_k), one-point (reduced) integration at the midpoint. A kernel
// of plain data in and plain data out, with no Model: the wiring into the
// model, the scene, the integration and the frames (issue 15) calls it.
//
// Sources: Simo 1985 (CMAME 49, "A finite strain beam formulation. Part I")
// and Simo & Vu-Quoc 1986 (CMAME 58, "... Part II") for the strain measures
// Gamma = R^T x' - e3, kappa = axial(R^T R') and the resultants
// N = C_Gamma Gamma, M = C_K kappa; Crisfield & Jelenic 1999 (Proc. R. Soc.
// Lond. A 455) for interpolating the rotation relative to a node, which is
// what keeps the element objective (R_m = R_a exp(psi / 2) below); the SO(3)
// exponential, logarithm and left Jacobian from Sola, Deray & Atchuthan 2018
// ("A micro Lie theory for state estimation in robotics", arXiv:1812.01537,
// App. B). Derivations, formulas and why: rod.cpp.
//
// Conventions (for the wiring):
// - Rotations are spatial: a virtual rotation theta of a node is
//   delta R = hat(delta theta) R, and the node update with the spatial
//   angular velocity omega is q^{n+1} = quat_exp(dt omega) q^n
//   (update_rotation). A body-frame angular velocity W would be
//   q^{n+1} = q^n quat_exp(dt W).
// - element_forces returns the GRADIENT of the strain energy W (dW/dx_a,
//   dW/dtheta_a, ...): like NodalState::f_int it is subtracted from the
//   external forces and moments (a = (f_ext - f) / m).
// - The relative rotation of the two nodes of one element must stay below
//   pi (the logarithm's branch): an element bent or twisted by half a turn
//   is far outside what one point of integration resolves anyway.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace impact::rod {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

// A cross-section: area, second moments I1 about d1 and I2 about d2, the
// torsion constant J (a stiffness: J = I1 + I2 only for a circle) and the
// shear correction factor (GA_k = shear_factor G A).
struct RodSection {
  double area = 0, I1 = 0, I2 = 0, J = 0, shear_factor = 1;

  // A solid circle of radius r: A = pi r^2, I1 = I2 = pi r^4 / 4,
  // J = pi r^4 / 2; shear factor 0.9 (rod.cpp says why not Cowper's
  // 6(1 + nu) / (7 + 6 nu)).
  static RodSection circle(double r);
  // A solid rectangle of width w along d1 and height h along d2:
  // I1 = w h^3 / 12, I2 = h w^3 / 12, J from Saint-Venant's series
  // (rod.cpp), shear factor 5/6.
  static RodSection rectangle(double w, double h);

  // The polar moment of the section, I1 + I2: the section's rotational
  // inertia about d3 per unit density and length (not J, rod.cpp).
  double polar() const { return I1 + I2; }
};

// The section stiffnesses: C_Gamma = diag(GA1, GA2, EA) on the material
// strain Gamma, C_K = diag(EI1, EI2, GJ) on the material curvature kappa.
struct RodStiffness {
  double EA = 0, GA1 = 0, GA2 = 0, EI1 = 0, EI2 = 0, GJ = 0;

  // G = E / (2 (1 + nu)), GA_k = shear_factor G A.
  static RodStiffness from(double young, double poisson, const RodSection& s);

  Vec3 C_Gamma() const { return {GA1, GA2, EA}; }
  Vec3 C_K() const { return {EI1, EI2, GJ}; }
};

// A node: position and orientation (unit quaternion; R(q) = [d1 d2 d3]).
struct RodNode {
  Vec3 x = Vec3::Zero();
  Quat q = Quat::Identity();
};

// The reference of one element: its length L0 and the strains of the
// reference state, so that a curved or twisted reference (a helix) is
// stress-free: N = C_Gamma (Gamma - Gamma0), M = C_K (kappa - kappa0).
struct RodReference {
  double L0 = 0;
  Vec3 Gamma0 = Vec3::Zero(), kappa0 = Vec3::Zero();
};

// The reference of the element a-b in the state (a, b): L0 = |x_b - x_a|
// (the chord), or the L0 given; Gamma0, kappa0 that state's strains.
RodReference reference_state(const RodNode& a, const RodNode& b);
RodReference reference_state(const RodNode& a, const RodNode& b, double L0);

// What element_forces returns. f_a, f_b, m_a, m_b: the gradient of W with
// respect to x_a, x_b and the spatial virtual rotations theta_a, theta_b
// (internal force and moment at the node, to be subtracted from the
// external ones). N, M: the material stress resultants (force, moment in
// the midpoint frame R_m: components 1, 2 shear / bending, 3 axial /
// torsion); n = R_m N, m = R_m M the spatial ones; Gamma, kappa the
// material strains; W the strain energy.
struct RodForces {
  Vec3 f_a, f_b, m_a, m_b;
  Vec3 N, M, n, m;
  Vec3 Gamma, kappa;
  double W = 0;
};

RodForces element_forces(const RodNode& a, const RodNode& b, const RodReference& ref,
                         const RodStiffness& k);

// The lumped mass of one node from one element: rho A L0 / 2 and the
// rotational inertia rho L0 / 2 (I1, I2, I1 + I2) about the node's d1, d2,
// d3 (rod.cpp: why the polar moment and not J).
struct RodNodeMass {
  double mass = 0;
  Vec3 inertia = Vec3::Zero();
};
RodNodeMass lumped_node_mass(double rho, const RodSection& s, double L0);

// A bound on 2 / omega_max of the element with those lumped masses in the
// state (a, b) (rod.cpp: the bound, its derivation, what it measured).
// For a straight unstressed element it is exact:
//   omega_max^2 = max(4 E / (rho L0^2) (axial, bending), 4 G J / (rho Ip L0^2) (torsion),
//                     GA_1 / rho (4 / (A L0^2) + 1 / I2), GA_2 / rho (4 / (A L0^2) + 1 / I1))
// (shear with rotation), the last the limit of a slender rod: dt -> 2 sqrt(rho I / GA),
// r sqrt(rho / (k_s G)) for a circle, whatever L0. The second form takes the
// element's forces at that state (element_forces of the same arguments) when
// the caller has them already.
double element_stable_step(const RodNode& a, const RodNode& b, const RodReference& ref,
                           const RodStiffness& k, const RodSection& s, double rho);
double element_stable_step(const RodNode& a, const RodNode& b, const RodReference& ref,
                           const RodStiffness& k, const RodSection& s, double rho,
                           const RodForces& f);
// The forces and the stable step together, the element's kinematics
// computed once (the step pass: rod_forces.cpp); the same values as
// element_forces and element_stable_step.
RodForces element_forces(const RodNode& a, const RodNode& b, const RodReference& ref,
                         const RodStiffness& k, const RodSection& s, double rho, double& dt);

// ---------------------------------------------------------------- SO(3)

// hat(v) w = v x w.
Mat3 hat(const Vec3& v);
// The unit quaternion of the rotation vector phi (angle |phi| about
// phi / |phi|), and its inverse on the branch |phi| <= pi (q and -q alike).
Quat quat_exp(const Vec3& phi);
Vec3 quat_log(const Quat& q);
// The left Jacobian of SO(3), exp(hat(phi + d)) = exp(hat(J_l(phi) d)) exp(hat(phi))
// to first order in d, and its inverse.
Mat3 left_jacobian(const Vec3& phi);
Mat3 left_jacobian_inverse(const Vec3& phi);

// One step of a node's orientation with the spatial angular velocity omega:
// q^{n+1} = quat_exp(dt omega) q^n, renormalised (rod.cpp says why).
Quat update_rotation(const Quat& q, const Vec3& omega, double dt);

}  // namespace impact::rod
