// The rod element kernel (rod.hpp): sections, strains and resultants, the
// exact gradient of the strain energy, the stable step, the SO(3) helpers.
#include "elements/rod.hpp"

#include <algorithm>
#include <cmath>

namespace impact::rod {

namespace {

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------- SO(3) coefficients
//
// With t = |phi| and Phi = hat(phi) (Sola, Deray & Atchuthan 2018, App. B):
//   J_l(phi)    = I + a(t) Phi + b(t) Phi^2,  a = (1 - cos t) / t^2,  b = (t - sin t) / t^3,
//   J_l^-1(phi) = I - Phi / 2 + c(t) Phi^2,   c = (1 - (t/2) cot(t/2)) / t^2
// (c = 1/t^2 - (1 + cos t) / (2 t sin t), written with the half angle so that
// it stays finite at t = pi; J_l^-1 is singular only at t = 2 pi). The closed
// forms lose digits to cancellation, about eps / t^2 relative; below
// kSeries their Taylor series (a: sum (-1)^k t^2k / (2k+2)!, b: sum (-1)^k
// t^2k / (2k+3)!, c from the series of cot) are used, truncated after t^6:
// at t = 0.05 the truncation is below 1e-16 and the closed form's
// cancellation about 1e-13, so the switch costs no accuracy on either side.
constexpr double kSeries = 0.05;

struct JacobianCoefficients {
  double a, b;
};

JacobianCoefficients jl_coefficients(double t) {
  if (t < kSeries) {
    const double t2 = t * t;
    return {0.5 - t2 / 24 + t2 * t2 / 720 - t2 * t2 * t2 / 40320,
            1.0 / 6 - t2 / 120 + t2 * t2 / 5040 - t2 * t2 * t2 / 362880};
  }
  return {(1 - std::cos(t)) / (t * t), (t - std::sin(t)) / (t * t * t)};
}

double jl_inverse_coefficient(double t) {
  if (t < kSeries) {
    const double t2 = t * t;
    return 1.0 / 12 + t2 / 720 + t2 * t2 / 30240 + t2 * t2 * t2 / 1209600;
  }
  const double h = 0.5 * t;
  return (1 - h * std::cos(h) / std::sin(h)) / (t * t);
}

// ---------------------------------------------------------------- kinematics
//
// The element's strains at its midpoint (Simo 1985, Simo & Vu-Quoc 1986):
//   R_ab = R_a^T R_b,  psi = log(R_ab)  (|psi| <= pi),  kappa = psi / L0,
//   R_m  = R_a exp(psi / 2),  Gamma = R_m^T (x_b - x_a) / L0 - e3.
// R_m interpolates the rotation relative to node a (Crisfield & Jelenic
// 1999): a superposed rigid rotation Q (R_i -> Q R_i, x_i -> Q x_i) leaves
// R_ab, psi and Gamma unchanged, where interpolating the nodes' total
// rotation vectors would not be objective. It is also symmetric in a and
// b: R_b exp(-psi / 2) = R_a exp(psi) exp(-psi / 2) = R_m.
struct Kinematics {
  Vec3 psi, dx;  // log(R_a^T R_b); x_b - x_a
  Mat3 Ra, Rm;
  Vec3 Gamma, kappa;
};

Kinematics kinematics(const RodNode& a, const RodNode& b, double L0) {
  Kinematics k;
  k.psi = quat_log(a.q.conjugate() * b.q);
  k.Ra = a.q.toRotationMatrix();
  k.Rm = (a.q * quat_exp(0.5 * k.psi)).toRotationMatrix();
  k.dx = b.x - a.x;
  k.Gamma = k.Rm.transpose() * k.dx / L0 - Vec3::UnitZ();
  k.kappa = k.psi / L0;
  return k;
}

// Saint-Venant's torsion constant of a solid rectangle, long side a, short
// side b (Timoshenko & Goodier 1970, Theory of Elasticity, 3rd ed., Sec. 109):
//   J = a b^3 / 3 [1 - (192 / pi^5) (b / a) sum_{n odd} tanh(n pi a / (2 b)) / n^5].
// The sum is written as sum 1/n^5 - sum (1 - tanh) / n^5: the first is
// (1 - 2^-5) zeta(5) over the odd n, the second decays as exp(-n pi a / b)
// (a >= b), so that six terms leave it below 1e-16. (Roark's approximation,
// a b^3 [1/3 - 0.21 (b/a)(1 - b^4 / (12 a^4))], is within 0.5% of it; the
// test checks the series against Timoshenko & Goodier's table.)
double rectangle_torsion_constant(double w, double h) {
  const double a = std::max(w, h), b = std::min(w, h);
  constexpr double kOddZeta5 = 31.0 / 32.0 * 1.0369277551433699263;  // zeta(5) = 1.03692...
  double tail = 0;
  for (int n = 1; n <= 11; n += 2) {
    const double x = n * kPi * a / (2 * b);
    // 1 - tanh x = 2 / (exp(2x) + 1), without the cancellation of 1 - tanh.
    tail += 2 / (std::exp(2 * x) + 1) / std::pow(n, 5);
  }
  const double sum = kOddZeta5 - tail;
  return a * b * b * b / 3 * (1 - 192 / std::pow(kPi, 5) * (b / a) * sum);
}

}  // namespace

// ---------------------------------------------------------------- sections

// Shear factor 0.9 for the circle. Cowper 1966 (J. Appl. Mech. 33, Table 1)
// gives 6 (1 + nu) / (7 + 6 nu): 0.857 at nu = 0, 0.886 at nu = 0.3, 0.9 at
// nu = 0.5. 0.9, the top of that range, keeps the section purely geometric
// (the maker takes no nu) and errs on the safe side of the stable step: the
// shear-rotation frequency, the step limit of a slender rod, grows with the
// factor (element_stable_step). It changes GA by at most 5%, which matters
// only in stubby rods, where shear deformation is not small.
RodSection RodSection::circle(double r) {
  const double r2 = r * r;
  return {kPi * r2, kPi * r2 * r2 / 4, kPi * r2 * r2 / 4, kPi * r2 * r2 / 2, 0.9};
}

// Shear factor 5/6: the energy-consistent value of a rectangle under a
// parabolic shear stress (Timoshenko; Cowper 1966 gives 10 (1 + nu) /
// (12 + 11 nu), 0.833 to 0.85, for the rectangle).
RodSection RodSection::rectangle(double w, double h) {
  return {w * h, w * h * h * h / 12, h * w * w * w / 12, rectangle_torsion_constant(w, h),
          5.0 / 6.0};
}

RodStiffness RodStiffness::from(double young, double poisson, const RodSection& s) {
  const double G = young / (2 * (1 + poisson));
  const double GA = s.shear_factor * G * s.area;
  return {young * s.area, GA, GA, young * s.I1, young * s.I2, G * s.J};
}

// ---------------------------------------------------------------- reference

RodReference reference_state(const RodNode& a, const RodNode& b) {
  return reference_state(a, b, (b.x - a.x).norm());
}

RodReference reference_state(const RodNode& a, const RodNode& b, double L0) {
  const Kinematics k = kinematics(a, b, L0);
  return {L0, k.Gamma, k.kappa};
}

// ---------------------------------------------------------------- forces
//
// W = L0 [1/2 (Gamma - Gamma0).C_Gamma (Gamma - Gamma0) + 1/2 (kappa - kappa0).C_K (kappa -
// kappa0)], dW = L0 (N . dGamma + M . dkappa). The variations, with spatial virtual rotations (dR_i
// = hat(dtheta_i) R_i) and x' = (x_b - x_a) / L0:
// - dR_ab = R_a^T hat(dtheta_b - dtheta_a) R_b = hat(dphi) R_ab with
//   dphi = R_a^T (dtheta_b - dtheta_a); by the left Jacobian,
//   dpsi = J_l^-1(psi) dphi, and dkappa = dpsi / L0.
// - dR_m = hat(dtheta_a) R_m + R_a hat(J_l(psi/2) dpsi / 2) exp(psi/2)
//        = hat(dtheta_m) R_m, dtheta_m = dtheta_a + B (dtheta_b - dtheta_a),
//   B = 1/2 R_a J_l(psi/2) J_l^-1(psi) R_a^T.
// - dGamma = -R_m^T hat(dtheta_m) x' + R_m^T dx' = R_m^T (x' x dtheta_m + dx').
// Then, with n = R_m N, m = R_m M:
//   L0 N . dGamma = n . (dx_b - dx_a) + dtheta_m . (n x (x_b - x_a)),
//   L0 M . dkappa = (R_a J_l^-T(psi) M) . (dtheta_b - dtheta_a),
// so that, with g = n x (x_b - x_a) and t = R_a J_l^-T(psi) M + B^T g,
//   dW/dx_a = -n, dW/dx_b = n, dW/dtheta_a = g - t, dW/dtheta_b = t.
// Equilibrium holds by construction: the forces sum to zero, and
// (g - t) + t + x_a x (-n) + x_b x n = g + (x_b - x_a) x n = 0.
namespace {

// The element's state once for both the forces and the step: the
// kinematics and the two left Jacobians they use.
struct ElementState {
  Kinematics kin;
  Mat3 Jinv, Jhalf;  // J_l^-1(psi), J_l(psi / 2)
};
ElementState element_state(const RodNode& a, const RodNode& b, double L0) {
  ElementState e;
  e.kin = kinematics(a, b, L0);
  e.Jinv = left_jacobian_inverse(e.kin.psi);
  e.Jhalf = left_jacobian(0.5 * e.kin.psi);
  return e;
}

RodForces forces_of(const ElementState& es, const RodReference& ref, const RodStiffness& k) {
  const double L0 = ref.L0;
  const Kinematics& kin = es.kin;
  RodForces r;
  r.Gamma = kin.Gamma;
  r.kappa = kin.kappa;
  const Vec3 eG = kin.Gamma - ref.Gamma0, eK = kin.kappa - ref.kappa0;
  r.N = k.C_Gamma().cwiseProduct(eG);
  r.M = k.C_K().cwiseProduct(eK);
  r.n = kin.Rm * r.N;
  r.m = kin.Rm * r.M;
  r.W = 0.5 * L0 * (eG.dot(r.N) + eK.dot(r.M));

  const Mat3& Jinv = es.Jinv;
  const Mat3& Jhalf = es.Jhalf;
  const Vec3 g = r.n.cross(kin.dx);
  // B^T g = 1/2 R_a J_l^-T(psi) J_l(psi/2)^T R_a^T g.
  const Vec3 t =
      kin.Ra * (Jinv.transpose() * (r.M + 0.5 * (Jhalf.transpose() * (kin.Ra.transpose() * g))));
  r.f_a = -r.n;
  r.f_b = r.n;
  r.m_a = g - t;
  r.m_b = t;
  return r;
}

}  // namespace

RodForces element_forces(const RodNode& a, const RodNode& b, const RodReference& ref,
                         const RodStiffness& k) {
  return forces_of(element_state(a, b, ref.L0), ref, k);
}

// ---------------------------------------------------------------- masses
//
// Half the element to each node: rho A L0 / 2, and rho L0 / 2 times the
// section's second moments about d1, d2 and d3. About d3 that is the polar
// moment I1 + I2 (the mass moment of inertia of a thin disc), not the
// torsion constant J: J is a stiffness, smaller than I1 + I2 for every
// section but the circle because warping softens torsion, and it does not
// change the inertia. (J in the inertia would raise the torsional frequency
// by sqrt(Ip / J), 3.7x for a 10:1 strip, and couple the strip's tiny
// inertia about d3 into its bending modes once bent.)
RodNodeMass lumped_node_mass(double rho, const RodSection& s, double L0) {
  const double h = 0.5 * rho * L0;
  return {h * s.area, Vec3(h * s.I1, h * s.I2, h * s.polar())};
}

// ---------------------------------------------------------------- stable step
//
// The element eigenvalue inequality (Belytschko, Liu & Moran 2000, Sec. 6.3;
// Hughes 1987, Sec. 9.2): the assembled lumped system's omega_max is at most
// the largest element omega_max, so a bound per element bounds the rod.
//
// The element's tangent at a state is K = K_mat + K_geo, with
// K_mat = L0 D^T C D (D the 6 x 12 derivative of the strains (Gamma, kappa)
// with respect to (x_a, theta_a, x_b, theta_b), C = diag(C_Gamma, C_K)) and
// K_geo the stress terms L0 (N . d2 Gamma + M . d2 kappa). Then
// omega_max^2 <= lambda_max(M^-1/2 K_mat M^-1/2) + lambda_max(M^-1/2 K_geo M^-1/2).
//
// Material part, exact up to a 6 x 6 eigenvalue bound. The nonzero
// eigenvalues of M^-1/2 K_mat M^-1/2 are those of the 6 x 6
//   A = L0 C^1/2 D M^-1 D^T C^1/2,
// bounded by min(Gershgorin's max row sum of |A_ij|, the Frobenius norm).
// On a straight unstressed element A is diagonal (the six modes uncouple:
// the rotations' mean and difference are M-orthogonal) and the bound is
// exact:
//   axial   4 E / (rho L0^2)           (two masses, spring EA / L0; dt = L0 / c)
//   bending 4 E / (rho L0^2)           (equal and opposite end rotations, EI / L0)
//   torsion 4 G J / (rho Ip L0^2)      (GJ / L0 on the inertias rho L0 / 2 Ip;
//                                       4 G / (rho L0^2) for a circle, J = Ip)
//   shear   GA_1 / rho (4 / (A L0^2) + 1 / I2)   (the relative transverse
//           translation with the mean rotation about d2: a 2 x 2 with stiffness
//           L0 GA_1 [1 -1; -1 1] and masses rho A L0^3 / 4, rho I2 L0),
// and likewise GA_2 with I1. For a slender rod the last is the limit,
// omega^2 -> GA / (rho I): dt -> 2 sqrt(rho I / GA) = r / sqrt(k_s G / rho) for a
// circle, whatever L0. On a curved, twisted or deformed element A couples
// the modes; Gershgorin stays a bound (at most 6^(1/2) above lambda_max,
// 6^(1/4) = 1.57 in dt; measured below).
//
// Geometric part, from the leading terms of the second variation at small
// psi (along x + s dx, exp(s hat(dtheta)) R):
//   L0 N . d2 Gamma = -L0 n . (dtheta_m x (x' x dtheta_m)) + 2 n . ((dx_b - dx_a) x dtheta_m)
//                     + L0 n . (x' x d(dtheta_m)),
//   L0 M . d2 kappa = M . d2 psi = -m . (dtheta_a x dtheta_b) + O(|psi| |M| |dtheta|^2)
// (d2 psi from the Baker-Campbell-Hausdorff term 1/2 [-theta_a, theta_b] of
// exp(-s theta_a) exp(s theta_b); d(dtheta_m) = dB (dtheta_b - dtheta_a) is
// of order |psi| |dtheta|^2, B = I/2 + O(psi)). The first term is the form
// -(n.x') |t|^2 + (n.t)(x'.t) in t = dtheta_m, whose largest eigenvalue is
// (|n| |x'| - n.x') / 2: zero in tension along the axis (tension softens
// the shear-rotation mode), |n| |x'| in compression. With the mass-scaled
// |v|^2 = u.M u (|dtheta_m|^2 <= |v|^2 / (rho L0 I_min),
// |dx_b - dx_a|^2 <= 2 |v|^2 / m_node, I_min = min(I1, I2)) and
// Cauchy-Schwarz on the others,
//   lambda_geo <= (|n| |x'| - n.x') / (2 rho I_min) + 2 |n| / (rho L0 sqrt(A I_min))
//                 + |m| / (rho L0 I_min),
// times (1 + |psi|) for the terms of order |psi| (the variation of B and of
// J_l^-1) that the leading terms leave out. This part is an estimate, not a
// proof. Measured (test_rod.cpp, 32 named states and 400 random ones:
// stretch, compression and shear up to 8%, each node turned up to 0.8 rad,
// straight and helical references, circles and rectangles up to 6:1,
// L0 / r from 1 to 30): 2 / omega_true is 1.00 to 1.68 times the bound
// (1.85 over 4000 random states), never below it (closest 1.009); without
// the geometric part the bound would exceed 2 / omega_true by up to 25%
// (compressed and sheared states); without the (1 + |psi|) factor its
// closest margin was 0.3%. At about twice those amplitudes (15% strain,
// 1.3 rad a node) it stayed safe and up to 2.8x conservative.
//
// The result is 2 / sqrt(lambda_mat + lambda_geo). Cost: a 6 x 12 product,
// a few hundred flops, per element.
double element_stable_step(const RodNode& a, const RodNode& b, const RodReference& ref,
                           const RodStiffness& k, const RodSection& s, double rho) {
  return element_stable_step(a, b, ref, k, s, rho, element_forces(a, b, ref, k));
}

namespace {

double stable_step_of(const ElementState& es, const RodNode& b, const RodReference& ref,
                      const RodStiffness& k, const RodSection& s, double rho,
                      const RodForces& f) {
  const double L0 = ref.L0;
  const Kinematics& kin = es.kin;
  const RodNodeMass nm = lumped_node_mass(rho, s, L0);
  const Mat3 Rb = b.q.toRotationMatrix();
  const Mat3& Jinv = es.Jinv;
  const Mat3 Bm = 0.5 * kin.Ra * es.Jhalf * Jinv * kin.Ra.transpose();
  const Vec3 xp = kin.dx / L0;

  // D M^-1/2, column blocks (x_a, theta_a, x_b, theta_b): a translation
  // scaled by 1 / sqrt(m), a rotation by R_i diag(inertia)^-1/2 (the node's
  // inertia is diagonal in its own section frame).
  const double is_m = 1 / std::sqrt(nm.mass);
  const Mat3 Ta = kin.Ra * nm.inertia.cwiseSqrt().cwiseInverse().asDiagonal();
  const Mat3 Tb = Rb * nm.inertia.cwiseSqrt().cwiseInverse().asDiagonal();
  const Mat3 RmT = kin.Rm.transpose();
  const Mat3 P = RmT * hat(xp);
  const Mat3 JRa = Jinv * kin.Ra.transpose() / L0;
  Eigen::Matrix<double, 6, 12> G;
  G.block<3, 3>(0, 0) = -RmT * (is_m / L0);
  G.block<3, 3>(0, 3) = P * (Mat3::Identity() - Bm) * Ta;
  G.block<3, 3>(0, 6) = RmT * (is_m / L0);
  G.block<3, 3>(0, 9) = P * Bm * Tb;
  G.block<3, 3>(3, 0).setZero();
  G.block<3, 3>(3, 3) = -JRa * Ta;
  G.block<3, 3>(3, 6).setZero();
  G.block<3, 3>(3, 9) = JRa * Tb;
  Eigen::Matrix<double, 6, 1> c;
  c << k.C_Gamma(), k.C_K();
  G = (c * L0).cwiseSqrt().asDiagonal() * G;
  // Coefficient-wise (a lazy product): the general product's blocked
  // kernel costs more than the 432 multiply-adds at this size.
  const Eigen::Matrix<double, 6, 6> A = G.lazyProduct(G.transpose());
  const double gershgorin = A.cwiseAbs().rowwise().sum().maxCoeff();
  const double lam_mat = std::min(gershgorin, A.norm());

  const double Imin = std::min(s.I1, s.I2);
  const double nn = f.n.norm(), mm = f.m.norm();
  const double lam_geo = (1 + kin.psi.norm()) *
                         (0.5 * (nn * xp.norm() - f.n.dot(xp)) / (rho * Imin) +
                          2 * nn / (rho * L0 * std::sqrt(s.area * Imin)) + mm / (rho * L0 * Imin));
  return 2 / std::sqrt(lam_mat + lam_geo);
}

}  // namespace

double element_stable_step(const RodNode& a, const RodNode& b, const RodReference& ref,
                           const RodStiffness& k, const RodSection& s, double rho,
                           const RodForces& f) {
  return stable_step_of(element_state(a, b, ref.L0), b, ref, k, s, rho, f);
}

RodForces element_forces(const RodNode& a, const RodNode& b, const RodReference& ref,
                         const RodStiffness& k, const RodSection& s, double rho, double& dt) {
  const ElementState es = element_state(a, b, ref.L0);
  const RodForces f = forces_of(es, ref, k);
  dt = stable_step_of(es, b, ref, k, s, rho, f);
  return f;
}

// ---------------------------------------------------------------- SO(3)

Mat3 hat(const Vec3& v) {
  Mat3 h;
  h << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return h;
}

// q = (cos(t/2), sin(t/2) phi / t), t = |phi|. sin(t/2) / t has no
// cancellation; only t = 0 needs its series, 1/2 - t^2 / 48 (next term
// t^4 / 3840, below 1e-20 for t < 1e-4).
Quat quat_exp(const Vec3& phi) {
  const double t = phi.norm();
  const double s = t < 1e-4 ? 0.5 - t * t / 48 : std::sin(0.5 * t) / t;
  return Quat(std::cos(0.5 * t), s * phi.x(), s * phi.y(), s * phi.z());
}

// phi = 2 atan2(|v|, w) v / |v| with w >= 0 (q and -q are the same
// rotation; w >= 0 takes the angle in [0, pi]). atan2 is exact in the
// ratio, so the angle does not depend on |q| either. For |v| / w below
// 1e-8 the series 2 v / w (1 - |v|^2 / (3 w^2)) loses nothing to its
// first term alone (the next is 3e-17 relative).
Vec3 quat_log(const Quat& q) {
  Vec3 v = q.vec();
  double w = q.w();
  if (w < 0) {
    v = -v;
    w = -w;
  }
  const double s = v.norm();
  if (s < 1e-8 * w) return 2 * v / w;
  return 2 * std::atan2(s, w) / s * v;
}

Mat3 left_jacobian(const Vec3& phi) {
  const JacobianCoefficients c = jl_coefficients(phi.norm());
  const Mat3 P = hat(phi);
  return Mat3::Identity() + c.a * P + c.b * P * P;
}

Mat3 left_jacobian_inverse(const Vec3& phi) {
  const double c = jl_inverse_coefficient(phi.norm());
  const Mat3 P = hat(phi);
  return Mat3::Identity() - 0.5 * P + c * P * P;
}

// Renormalised: the product of two unit quaternions in floating point is
// unit only to a few ulp, and the error accumulates over the steps of a run
// (10^5 to 10^7); R(q) of a quaternion of norm 1 + e is a rotation scaled by
// 1 + 2e, which the element reads as a strain Gamma of 2e and turns into a
// spurious force 2e EA. Dividing by the norm (one square root) keeps
// |q| = 1 to an ulp and changes the rotation not at all.
Quat update_rotation(const Quat& q, const Vec3& omega, double dt) {
  return (quat_exp(dt * omega) * q).normalized();
}

}  // namespace impact::rod
