// Over 500 lines: one law per section, each with its closed forms, its
// fixed-point checks and the reasons for its tolerances.
// The local contact laws of engine/contact/contact_laws.hpp on their own:
// the projection on the Coulomb cone, the exact radial return of an
// isolated contact with isotropic W, the bi-potential iteration (adaptive
// rho) with isotropic, lever-arm and badly conditioned W, the same law
// by its cases (bipotential_cases) against the iteration, orthotropic
// friction, and the lever-arm flexibility of a rigid body.
//
// Every result is checked three ways where it applies: against its closed
// form; in the cone (|r_t| <= mu r_n); and as a fixed point of the
// bi-potential law of De Saxce & Feng (1991),
//   r = proj_K(r - rho (u + mu |u_t| n)),  u = q + W r,
// through its residual |proj_K(r - rho (u + mu |u_t| n)) - r| and the
// complementarity r . (u + mu |u_t| n) = 0 (each of r_n u_n and
// r_t . u_t + mu r_n |u_t| is >= 0 in and on the cone, so both vanish:
// no normal velocity under a pressure, and a slip u_t against r_t with
// |r_t| = mu r_n), plus for slip that u_t is opposite to r_t.
//
// Scales: errors are relative to the impulse scale P = |q| / lambda_min(W)
// (P = m |q| for W = 1 / m) and the velocity scale V = |q|. eps is the
// double precision unit round-off, 2.2e-16.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "contact/contact_laws.hpp"

namespace impact {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  Vec3 v(g(rng), g(rng), g(rng));
  return v.normalized();
}

// A unit tangent of n at a random angle.
Vec3 random_tangent(std::mt19937& rng, const Vec3& n) {
  const Vec3 t = random_unit(rng);
  return (t - t.dot(n) * n).normalized();
}

Mat3 random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::Quaterniond r(g(rng), g(rng), g(rng), g(rng));
  r.normalize();
  return r.toRotationMatrix();
}

// W = Q diag(w, w / sqrt(cond), w / cond) Q^T: symmetric positive definite,
// condition number cond, its axes at random to n.
Mat3 conditioned_w(std::mt19937& rng, double w, double cond) {
  const Mat3 Q = random_rotation(rng);
  return Q * Vec3(w, w / std::sqrt(cond), w / cond).asDiagonal() * Q.transpose();
}

struct Scales {
  double P, V;
};
Scales scales(const Vec3& q, const Mat3& W) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(W, Eigen::EigenvaluesOnly);
  return {q.norm() / eig.eigenvalues()(0), q.norm()};
}

// How far r is from the Coulomb solution of (q, n, W, mu), dimensionless.
struct CoulombErrors {
  double cone = 0;        // max(|r_t| - mu r_n, -r_n, 0) / P
  double residual = 0;    // |proj_K(r - rho (u + mu |u_t| n)) - r| / P
  double gap = 0;         // |r . (u + mu |u_t| n)| / (P V)
  double normal = 0;      // -u_n / V where the contact closes (u_n < 0), else 0
  bool slipping = false;  // u_t and r_t both well above round-off
  double alignment = 0;   // slipping: 1 + cos(r_t, u_t), 0 when opposite
  double largest() const { return std::max({cone, residual, gap, normal, alignment}); }
};
CoulombErrors coulomb_errors(const Vec3& q, const Vec3& n, const Mat3& W, double mu, const Vec3& r,
                             double rho) {
  const Scales sc = scales(q, W);
  const Vec3 u = q + W * r;
  const double un = u.dot(n), rn = r.dot(n);
  const Vec3 ut = u - un * n, rt = r - rn * n;
  const Vec3 modified = u + mu * ut.norm() * n;
  CoulombErrors e;
  e.cone = std::max({rt.norm() - mu * rn, -rn, 0.0}) / sc.P;
  e.residual = (project_on_cone(r - rho * modified, n, mu) - r).norm() / sc.P;
  e.gap = std::abs(r.dot(modified)) / (sc.P * sc.V);
  e.normal = std::max(0.0, -un) / sc.V;
  // Slipping: a tangential velocity and impulse both well above round-off.
  e.slipping = ut.norm() > 1e-9 * sc.V && rt.norm() > 1e-9 * sc.P;
  if (e.slipping) e.alignment = std::abs(1 + rt.dot(ut) / (rt.norm() * ut.norm()));
  return e;
}

// The checks of a result that should be the exact Coulomb solution up to
// `tol` (relative to P, V, P V; for the alignment, an angle^2/2); returns
// the largest error, for the figures a test prints.
double expect_coulomb(const CoulombErrors& e, double tol, const char* what) {
  EXPECT_LE(e.cone, tol) << what;
  EXPECT_LE(e.residual, tol) << what;
  EXPECT_LE(e.gap, tol) << what;
  EXPECT_LE(e.normal, tol) << what;
  EXPECT_LE(e.alignment, tol) << what;
  return e.largest();
}

// ------------------------------------------------------------- the cone

// Moreau's decomposition characterises the projection p = proj_K(x): p in
// K, x - p in the polar cone K° = {v_n + mu |v_t| <= 0}, and p . (x - p) = 0
// (e.g. Hiriart-Urruty & Lemarechal 1993, III.3.2). Checked on random x for
// mu from 0 to 5, so the closed form of DESIGN.md is checked against a
// definition that does not use it.
TEST(ConeProjection, MoreauDecomposition) {
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  int branches[3] = {0, 0, 0};  // 0, x, onto the cone's edge
  for (int c = 0; c < 2000; ++c) {
    const Vec3 n = random_unit(rng);
    const Vec3 x = Vec3(g(rng), g(rng), g(rng)) * std::exp(3 * g(rng));  // sizes over 1e-4..1e4
    const double mu = (c % 5 == 0) ? 0.0 : std::abs(g(rng)) * (c % 2 ? 0.3 : 3.0);
    const Vec3 p = project_on_cone(x, n, mu);
    const Vec3 d = x - p;
    const double pn = p.dot(n), dn = d.dot(n);
    const double pt = (p - pn * n).norm(), dt = (d - dn * n).norm();
    // Each of p and d is a few rounded operations on x (a dot product, a
    // difference, a norm, a division by 1 + mu^2): 16 eps of |x| (1 + mu)
    // bounds their round-off, the factor 1 + mu for the mu-weighted sums.
    const double tol = 16 * kEps * x.norm() * (1 + mu);
    EXPECT_LE(pt - mu * pn, tol) << "case " << c;
    EXPECT_GE(pn, -tol) << "case " << c;
    EXPECT_LE(dn + mu * dt, tol) << "case " << c;
    EXPECT_LE(std::abs(p.dot(d)), tol * x.norm()) << "case " << c;
    ++branches[p.isZero(0) ? 0 : (p == x ? 1 : 2)];
  }
  // All three branches of the closed form were taken (else some went untested).
  EXPECT_GT(branches[0], 200);
  EXPECT_GT(branches[1], 200);
  EXPECT_GT(branches[2], 200);
}

// Inside K the projection returns x itself, in the polar cone exactly 0, on
// the cone's surface x to round-off; with mu = 0 it is max(0, x_n) n.
TEST(ConeProjection, InsideOnThePolarAndFrictionless) {
  const Vec3 n = Vec3(1, 2, 2) / 3, t = Vec3(2, 1, -2) / 3;  // orthonormal
  const double mu = 0.4;
  EXPECT_EQ(project_on_cone(2 * n + 0.7 * t, n, mu), Vec3(2 * n + 0.7 * t));  // |x_t| 0.7 < 0.8
  EXPECT_EQ(project_on_cone(-2 * n + 0.1 * t, n, mu), Vec3::Zero());          // polar
  EXPECT_EQ(project_on_cone(-2 * n + 5.0 * t, n, mu), Vec3::Zero());          // polar: mu 5 <= 2
  // On the cone: |x_t| = mu x_n, up to the round-off of n and t (a few eps).
  const Vec3 on = 3 * n + 3 * mu * t;
  EXPECT_LE((project_on_cone(on, n, mu) - on).norm(), 8 * kEps * on.norm());
  // Frictionless: the normal part if it presses, else nothing.
  EXPECT_LE((project_on_cone(2 * n + 5 * t, n, 0.0) - 2 * n).norm(), 8 * kEps * 5);
  EXPECT_EQ(project_on_cone(-2 * n + 5 * t, n, 0.0), Vec3::Zero());
}

// ------------------------------------------------- isotropic W: radial return

// radial_return computes r from q in about ten rounded operations (a dot
// product, a difference, a norm, two scalings), each costing at most eps of
// P = m |q|; the closed forms below are written from the q_n, q_t, n and t
// that q was made of, which q holds to its own few roundings: each side
// ~16 eps of P; 64 eps leaves room (seen 25 eps).
constexpr double kRadialTol = 64 * kEps;
// The fixed-point residual and the complementarity recompute u = q + W r,
// which cancels to ~0 when sticking (eps V lost), then scale it by rho up
// to 1.9 m and by 1 + mu: (1 + 1.9 (1 + mu)) 16 eps, with mu <= 2 below,
// is under 128 eps.
constexpr double kFixedPointTol = 128 * kEps;

// q_n >= 0: the contact opens (or just touches without approaching): r = 0.
TEST(RadialReturn, SeparatingGivesNothing) {
  const Vec3 n(0, 0, 1);
  EXPECT_EQ(radial_return(Vec3(0.3, -0.2, 1e-12), n, 2.0, 0.5), Vec3::Zero());
  EXPECT_EQ(radial_return(Vec3(0.3, -0.2, 0.0), n, 2.0, 0.5), Vec3::Zero());
  EXPECT_EQ(radial_return(Vec3(0.3, -0.2, 4.0), n, 2.0, 1e6), Vec3::Zero());
  // And r = 0 is the Coulomb solution there (u = q, u_n >= 0).
  const Mat3 W = Mat3::Identity() / 2.0;
  expect_coulomb(coulomb_errors(Vec3(0.3, -0.2, 4.0), n, W, 0.5, Vec3::Zero(), 2.0), kFixedPointTol,
                 "separating");
}

// Random contacts against the closed forms, r_n = -m q_n and either
// r_t = -m q_t (stick, |q_t| <= mu |q_n|) or r_t = -mu r_n q_t / |q_t|
// (slip); mu = 0 gives r_t = 0 exactly, mu = 1e8 always sticks. Each is a
// fixed point of the bi-potential law for rho far below, at and far above
// the optimal m (0.01 m, m, 1.9 m: the law's fixed point does not depend on
// rho), and slips against its velocity.
TEST(RadialReturn, ClosedFormAndFixedPoint) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> unit(0, 1);
  int stick = 0, slip = 0;
  double worst_value = 0, worst_fixed_point = 0;
  for (int c = 0; c < 3000; ++c) {
    const Vec3 n = random_unit(rng), t = random_tangent(rng, n);
    const double m = std::exp(4 * (unit(rng) - 0.5));  // 0.13 .. 7.4
    const double mu = c % 10 == 0 ? 0.0 : c % 10 == 1 ? 1e8 : 2 * unit(rng);
    const double qn = -unit(rng) - 1e-3, qt = 3 * unit(rng) * std::abs(qn);
    const Vec3 q = qn * n + qt * t;
    const Vec3 r = radial_return(q, n, m, mu);
    const double P = m * q.norm();
    const bool sticks = qt <= mu * std::abs(qn);
    const Vec3 expected = sticks ? Vec3(-m * q) : Vec3(-m * qn * n - mu * (-m * qn) * t);
    EXPECT_LE((r - expected).norm(), kRadialTol * P) << "case " << c;
    worst_value = std::max(worst_value, (r - expected).norm() / P);
    // Frictionless, r_t is scaled by exactly 0: r is r_n n bit for bit.
    if (mu == 0) {
      EXPECT_EQ(r, Vec3((-m * q.dot(n)) * n)) << "case " << c;
    }
    (sticks ? stick : slip) += 1;
    const Mat3 W = Mat3::Identity() / m;
    for (const double rho : {0.01 * m, m, 1.9 * m}) {
      // mu = 1e8 makes mu |u_t| of a sticking contact's round-off
      // (eps V) a 1e8 eps term: it is checked against the closed form only.
      if (mu > 2) continue;
      worst_fixed_point = std::max(
          worst_fixed_point,
          expect_coulomb(coulomb_errors(q, n, W, mu, r, rho), kFixedPointTol, "random isotropic"));
    }
  }
  std::cout << "[ worst      ] radial return: against the closed form " << worst_value / kEps
            << " eps P, as a fixed point " << worst_fixed_point / kEps << " eps; " << stick
            << " stick, " << slip << " slip\n";
  EXPECT_GT(stick, 500);
  EXPECT_GT(slip, 500);
}

// The stick/slip boundary |q_t| = mu |q_n|: a relative 1e-9 below it the
// contact sticks (r = -m q, u = 0); 1e-9 above it slips with |r_t| = mu r_n
// and u_t = (|q_t| - mu |q_n|) t, along q_t, against r_t; on it (as exactly
// as doubles allow) both formulas agree, r = -m q.
TEST(RadialReturn, StickSlipBoundary) {
  const Vec3 n = Vec3(2, -1, 2) / 3, t = Vec3(1, 2, 0) / std::sqrt(5.0);  // orthonormal
  const double m = 3.0, mu = 0.35, qn = -2.0;
  const Mat3 W = Mat3::Identity() / m;
  for (const double side : {-1e-9, 0.0, 1e-9}) {
    const double qt = mu * std::abs(qn) * (1 + side);
    const Vec3 q = qn * n + qt * t;
    const Vec3 r = radial_return(q, n, m, mu);
    const double P = m * q.norm(), V = q.norm();
    const Vec3 u = q + r / m;
    const Vec3 ut = u - u.dot(n) * n;
    if (side <= 0) {
      EXPECT_LE((r + m * q).norm(), kRadialTol * P) << side;
      EXPECT_LE(u.norm(), kRadialTol * V) << side;  // sticks: no velocity left
    } else {
      const double rn = r.dot(n);
      EXPECT_NEAR(rn, -m * qn, kRadialTol * P);
      EXPECT_NEAR((r - rn * n).norm(), mu * rn, kRadialTol * P);  // on the cone
      // |u_t| = 1e-9 mu |q_n| = 7e-10 V, computed through a cancellation
      // that leaves eps V of error: 16 eps V bounds it, and its direction
      // to 16 eps / 7e-10 = 5e-6 rad.
      EXPECT_NEAR(ut.norm(), qt - mu * std::abs(qn), 16 * kEps * V);
      EXPECT_LE((ut.normalized() - t).norm(), 16 * kEps * V / ut.norm());
      EXPECT_LE(((r - rn * n).normalized() + t).norm(), 16 * kEps);  // r_t against u_t
    }
    for (const double rho : {0.01 * m, m, 1.9 * m})
      expect_coulomb(coulomb_errors(q, n, W, mu, r, rho), kFixedPointTol, "boundary");
  }
}

// ------------------------------------------------ the bi-potential iteration

// Isotropic W = w 1 from r = 0 with rho far from the optimal 1 / w, 0.01 / w
// and 1.9 / w, with rho adapted (the engine's rule) and fixed: every run
// converges to the same fixed point, the radial return. The iteration stops
// when |dr| <= 1e-13 P; with a contraction factor c per iteration the
// error left is at most |dr| c / (1 - c): c = 1 - 0.01 at rho = 0.01 / w
// gives 1e-11 P, and the slip term mu |u_t| slows it a little more (seen
// 2e-11 P): 1e-10 P.
// Adapted, rho grows by 3/2 per iteration from 0.01 / w to near 1 / w in
// about ten, and the run then takes what one from a good start takes (seen
// at most 147 iterations, against 4906 at the fixed 0.01 / w): 300 bounds it.
TEST(BipotentialIteration, IsotropicFromFarOffRho) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  int worst_adapted = 0, worst_fixed = 0;
  double worst_value = 0, worst_residual = 0;
  for (int c = 0; c < 150; ++c) {
    const double w = 1e-3 * (1 + unit(rng));
    const Mat3 W = w * Mat3::Identity();
    const Vec3 n = random_unit(rng);
    const Vec3 q(sym(rng), sym(rng), sym(rng));
    const double mu = c % 3 == 0 ? 0.0 : c % 3 == 1 ? 0.3 : 1.0;
    const Vec3 expected = radial_return(q, n, 1 / w, mu);
    const double P = q.norm() / w;
    for (const double start : {0.01, 1.9})
      for (const bool adapt : {true, false}) {
        BipotentialOptions o;
        o.rho = start / w;
        o.adapt_rho = adapt;
        o.max_iterations = 20000;  // fixed rho = 0.01 / w needs ~5000 (seen 4906)
        const BipotentialResult b = bipotential_iteration(q, n, W, mu, Vec3::Zero(), o);
        ASSERT_TRUE(b.converged) << "case " << c << " rho " << start << " adapt " << adapt;
        EXPECT_LE((b.r - expected).norm(), 1e-10 * P)
            << "case " << c << " rho " << start << " adapt " << adapt;
        (adapt ? worst_adapted : worst_fixed) =
            std::max(adapt ? worst_adapted : worst_fixed, b.iterations);
        worst_value = std::max(worst_value, (b.r - expected).norm() / P);
        // A fixed point of the law to the same 1e-10: the residual at
        // rho = 1 / w is Lipschitz in r with constant 1 + rho w (1 + mu) <= 3
        // (mu <= 1), times the error of r.
        const CoulombErrors e = coulomb_errors(q, n, W, mu, b.r, 1 / w);
        EXPECT_LE(e.cone, 1e-10) << "case " << c;
        EXPECT_LE(e.residual, 1e-10) << "case " << c;
        worst_residual = std::max(worst_residual, e.residual);
      }
  }
  std::cout << "[ iterations ] isotropic W from rho 0.01/w and 1.9/w: adapted at most "
            << worst_adapted << ", fixed at most " << worst_fixed
            << "; |r - radial return| at most " << worst_value << " P, residual at most "
            << worst_residual << " P\n";
  EXPECT_LE(worst_adapted, 300);
}

// A lever-arm W: a free rigid ball of mass M and radius R (I = 2/5 M R^2)
// touched at its surface, whose W = 1/M along the arm and 3.5 / M across it
// (condition number 3.5; add_rigid_body_flexibility), the case the engine
// iterates. Closed forms made by choosing the solution first: a sticking r*
// inside the cone (u* = 0) or a slipping one on it (r*_t = -mu r*_n t,
// u* = s t with s > 0), and q = u* - W r*; frictionless, r = -q_n / W_nn n;
// separating, r = 0. The iteration's stop (|dr| <= 1e-13 P) leaves
// |dr| c / (1 - c), with c <= 1 - rho lambda_min and rho >= 0.6 / lambda_max
// (the adaptive rule keeps rho lambda_max in 0.6 .. 0.9): c <= 1 - 0.6 / 3.5,
// 5e-13 P; the slip term slows it a little (seen 5.9e-13 P): 1e-11 P. The
// velocities err by at most lambda_max times that, 3.5e-11 V: also 1e-11 of
// the P V and V scales is the fixed-point tolerance (seen 4.2e-13).
// Case c of the lever-arm closed forms (a ball of mass M = 2, radius
// R = 0.01, touched at -R n): stick, slip or separating by c % 3, mu by
// c % 4, the solution r* built first and q from it.
struct LeverArmCase {
  Vec3 n, q, r_star;
  Mat3 W;
  double mu;
  int kind;  // 0 stick, 1 slip, 2 separating
};
LeverArmCase lever_arm_case(std::mt19937& rng, int c) {
  std::uniform_real_distribution<double> unit(0, 1);
  const double M = 2.0, R = 0.01;
  const Mat3 inv_inertia = Mat3::Identity() / (0.4 * M * R * R);
  LeverArmCase k;
  k.n = random_unit(rng);
  const Vec3 t = random_tangent(rng, k.n);
  k.W = Mat3::Zero();
  add_rigid_body_flexibility(k.W, 1.0, -R * k.n, M, inv_inertia);
  k.mu = c % 4 == 0 ? 0.0 : c % 4 == 1 ? 0.1 : c % 4 == 2 ? 0.5 : 1.0;
  const double rn = 0.5 + unit(rng);
  k.kind = c % 3;
  if (k.kind == 0) {
    k.r_star = rn * k.n + 0.6 * k.mu * rn * t;
    k.q = -k.W * k.r_star;
  } else if (k.kind == 1) {
    k.r_star = rn * k.n - k.mu * rn * t;
    k.q = (0.1 + unit(rng)) * t / M - k.W * k.r_star;
  } else {
    k.r_star = Vec3::Zero();
    k.q = unit(rng) * k.n / M + random_tangent(rng, k.n) / M;
  }
  if (k.mu == 0 && k.kind != 2)  // frictionless: only the normal closed form holds
    k.r_star = std::max(0.0, -k.q.dot(k.n) / k.n.dot(k.W * k.n)) * k.n;
  return k;
}

TEST(BipotentialIteration, LeverArmClosedForms) {
  std::mt19937 rng(4);
  int worst = 0;
  double worst_value = 0, worst_fixed_point = 0;
  for (int c = 0; c < 300; ++c) {
    const LeverArmCase lc = lever_arm_case(rng, c);
    const Vec3 &n = lc.n, &q = lc.q, &r_star = lc.r_star;
    const Mat3& W = lc.W;
    const double mu = lc.mu;
    const int kind = lc.kind;
    const BipotentialResult b = bipotential_iteration(q, n, W, mu, Vec3::Zero());
    ASSERT_TRUE(b.converged) << "case " << c;
    worst = std::max(worst, b.iterations);
    const double P = scales(q, W).P;
    EXPECT_LE((b.r - r_star).norm(), 1e-11 * P) << "case " << c << " kind " << kind << " mu " << mu;
    worst_value = std::max(worst_value, (b.r - r_star).norm() / P);
    const CoulombErrors e = coulomb_errors(q, n, W, mu, b.r, 1 / W.norm());
    worst_fixed_point = std::max(worst_fixed_point, expect_coulomb(e, 1e-11, "lever arm"));
    if (kind == 1 && mu > 0) {
      EXPECT_TRUE(e.slipping) << "case " << c;  // it slips (against r_t: expect_coulomb)
    }
  }
  std::cout << "[ iterations ] lever-arm W (condition 3.5): at most " << worst
            << "; |r - r*| at most " << worst_value << " P, as a fixed point " << worst_fixed_point
            << "\n";
  // Well within the engine's budget of 2000 iterations (seen 177).
  EXPECT_LE(worst, 1000);
}

// W with condition number 1e6 (eigenvalues w, w 1e-3, w 1e-6 at random to
// n). The iteration's stop |dr| <= 1e-13 P is relative to P = |q| /
// lambda_min, here 1e6 |q| / w: what it guarantees is a velocity
// residual, 1e-13 P lambda_max = 1e-7 V, not the impulse along the soft
// axes. Frictionless the problem is one-dimensional, r_n = -q_n / W_nn,
// which the iteration reaches to about 1e-7 r_n (the stop's velocity
// residual 1e-7 V over |q_n| ~ V; seen 1.2e-7): 1e-6 r_n. But it takes up
// to 2224 iterations here (the 1D contraction is 1 - rho W_nn with
// rho ~ 1 / |W n|):
// more than the engine's budget of 2000, so this test gives 20000. With friction
// every run that reports convergence must satisfy the Coulomb conditions in
// velocity (normal and slip, 10 x 1e-7 V) and lie in the cone; how many do
// is printed, not asserted (see AdaptiveRhoStallsOnSomeIllConditionedSticking).
TEST(BipotentialIteration, IllConditionedW) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> sym(-1, 1);
  const double w = 1e-3, cond = 1e6;
  int converged = 0, runs = 0, worst_frictionless = 0;
  double worst_rn = 0, worst_un = 0, worst_alignment = 0, worst_on_cone = 0;
  for (int c = 0; c < 200; ++c) {
    const Mat3 W = conditioned_w(rng, w, cond);
    const Vec3 n = random_unit(rng);
    const Vec3 q = Vec3(sym(rng), sym(rng), sym(rng)) - 1.5 * n;  // mostly approaching
    const double mu = c % 2 == 0 ? 0.0 : 0.3;
    BipotentialOptions o;
    o.max_iterations = 20000;  // frictionless needs up to 2224 here
    const BipotentialResult b = bipotential_iteration(q, n, W, mu, Vec3::Zero(), o);
    const double V = q.norm();
    if (mu == 0) {
      ASSERT_TRUE(b.converged) << "case " << c;
      worst_frictionless = std::max(worst_frictionless, b.iterations);
      const double rn = std::max(0.0, -q.dot(n) / n.dot(W * n));
      EXPECT_LE((b.r - rn * n).norm(), 1e-6 * rn) << "case " << c;
      if (rn > 0) worst_rn = std::max(worst_rn, (b.r - rn * n).norm() / rn);
      continue;
    }
    ++runs;
    if (!b.converged) continue;
    ++converged;
    const Vec3 u = q + W * b.r;
    const double un = u.dot(n), rn = b.r.dot(n);
    const Vec3 ut = u - un * n, rt = b.r - rn * n;
    // In the cone: r is a projection on it, to the round-off of its input
    // (|x| up to P = 1e6 V / w, i.e. 1e-9 of r_n-sized values).
    EXPECT_LE(rt.norm() - mu * rn, 1e-9 * rn) << "case " << c;
    EXPECT_GE(rn, 0.0) << "case " << c;
    if (rn > 0) {
      EXPECT_LE(std::abs(un), 1e-6 * V) << "case " << c;  // pressed: no normal velocity
      worst_un = std::max(worst_un, std::abs(un) / V);
    } else {
      EXPECT_GE(un, -1e-6 * V) << "case " << c;  // free: separating
    }
    if (ut.norm() > 1e-6 * V) {  // slipping: against r_t, on the cone
      const double alignment = 1 + rt.dot(ut) / (rt.norm() * ut.norm());
      EXPECT_LE(alignment, 1e-6) << "case " << c;
      EXPECT_NEAR(rt.norm(), mu * rn, 1e-6 * rn) << "case " << c;
      worst_alignment = std::max(worst_alignment, alignment);
      worst_on_cone = std::max(worst_on_cone, std::abs(rt.norm() - mu * rn) / rn);
    }
  }
  std::cout << "[ iterations ] condition 1e6: frictionless at most " << worst_frictionless
            << " (|r - r*| at most " << worst_rn << " r_n); mu = 0.3: " << converged << " of "
            << runs << " converged in 20000, |u_n| at most " << worst_un
            << " V, 1 + cos(r_t, u_t) at most " << worst_alignment
            << ", | |r_t| - mu r_n | at most " << worst_on_cone << " r_n\n";
}

// Sticking contacts with W of condition 100: r* inside the cone, q = -W r*.
std::vector<std::pair<Mat3, Vec3>> ill_conditioned_sticking(std::vector<Vec3>& normals) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<std::pair<Mat3, Vec3>> cases;
  for (int c = 0; c < 200; ++c) {
    const Mat3 W = conditioned_w(rng, 1e-3, 100);
    const Vec3 n = random_unit(rng), t = random_tangent(rng, n);
    const double rn = 0.5 + unit(rng);
    cases.push_back({W, rn * n + 0.5 * 0.3 * rn * t});
    normals.push_back(n);
  }
  return cases;
}

// Known limit, measured: with the engine's adaptive rho and budget (2000
// iterations), 27 of these 200 sticking contacts at mu = 0.3 do not
// converge: rho grows on the slow axis until the fast one diverges, shrinks,
// and cycles (the next test converges them all at a fixed rho). The engine's
// W (a ball's lever arm, condition 3.5) is far from this; the solve reports
// an unconverged contact (summary.json contact_unconverged_steps). Asserted:
// no more than the 27 measured (more would be a regression of the adaptive
// rule; fewer, an improvement to record here), and those that report
// convergence are at r* (to 1e-8 |r*|, the next test's bound).
TEST(BipotentialIteration, AdaptiveRhoStallsOnSomeIllConditionedSticking) {
  std::vector<Vec3> normals;
  const auto cases = ill_conditioned_sticking(normals);
  int unconverged = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const auto& [W, r_star] = cases[c];
    const BipotentialResult b =
        bipotential_iteration(-W * r_star, normals[c], W, 0.3, Vec3::Zero());
    if (!b.converged) {
      ++unconverged;
      continue;
    }
    EXPECT_LE((b.r - r_star).norm(), 1e-8 * r_star.norm()) << "case " << c;
  }
  std::cout << "[ iterations ] condition 100, sticking, adaptive rho: " << unconverged << " of "
            << cases.size() << " unconverged in the engine's budget\n";
  EXPECT_LE(unconverged, 27);
}

// The same contacts at a fixed rho = 1 / lambda_max converge, to r*: the
// contraction is 1 - lambda_min / lambda_max = 0.99 per iteration, so the
// stop (|dr| <= 1e-13 P, P = |q| / lambda_min <= 100 |r*|) leaves at most
// 99 x 1e-13 x 100 |r*| = 1e-9 |r*| from the linear part; the slip term
// mu |u_t| n adds to each step's change (seen 1.05e-9 |r*|): 1e-8 |r*|.
TEST(BipotentialIteration, SticksWithIllConditionedWAtFixedRho) {
  std::vector<Vec3> normals;
  const auto cases = ill_conditioned_sticking(normals);
  int worst = 0;
  double worst_error = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const auto& [W, r_star] = cases[c];
    BipotentialOptions o;
    o.adapt_rho = false;
    o.rho = 1e3;  // 1 / lambda_max
    o.max_iterations = 10000;
    const BipotentialResult b =
        bipotential_iteration(-W * r_star, normals[c], W, 0.3, Vec3::Zero(), o);
    ASSERT_TRUE(b.converged) << "case " << c;
    EXPECT_LE((b.r - r_star).norm(), 1e-8 * r_star.norm()) << "case " << c;
    worst = std::max(worst, b.iterations);
    worst_error = std::max(worst_error, (b.r - r_star).norm() / r_star.norm());
  }
  std::cout << "[ iterations ] condition 100, sticking, fixed rho: at most " << worst
            << ", |r - r*| at most " << worst_error << " |r*|\n";
}

// ------------------------------------------------- the law by its cases

// bipotential_cases on the lever-arm cases of LeverArmClosedForms: the
// constructed stick, slip and separating solutions r* within 1e-14 P (no
// iteration's stop: the stick case is one 3x3 solve, the slip root is
// refined to the last bits of its angle, so the error is round-off of
// terms of size P, times the condition 3.5: measured 4e-16), and the
// Coulomb conditions to 1e-13.
TEST(BipotentialCases, LeverArmClosedForms) {
  std::mt19937 rng(4);
  double worst_value = 0;
  for (int c = 0; c < 300; ++c) {
    const LeverArmCase lc = lever_arm_case(rng, c);
    const Vec3 &n = lc.n, &q = lc.q, &r_star = lc.r_star;
    const Mat3& W = lc.W;
    const double mu = lc.mu;
    const int kind = lc.kind;
    Vec3 r;
    ASSERT_TRUE(bipotential_cases(q, n, W, mu, r)) << "case " << c;
    const double P = scales(q, W).P;
    EXPECT_LE((r - r_star).norm(), 1e-14 * P) << "case " << c << " kind " << kind << " mu " << mu;
    worst_value = std::max(worst_value, (r - r_star).norm() / P);
    expect_coulomb(coulomb_errors(q, n, W, mu, r, 1 / W.norm()), 1e-13, "cases, lever arm");
  }
  std::cout << "[ cases ] lever-arm W: |r - r*| at most " << worst_value << " P\n";
}

// Random W = A A^T + 0.3 1 (conditions up to ~40) and a rod section's W
// (two nodes, each with its lever arm r n: condition ~ 5), mu from 0 to 1,
// q at random: where the cases find the solution it is a Coulomb solution
// to 1e-13 (the residuals' round-off, times the condition: measured
// 2.9e-15) and agrees
// with a converged iteration to 1e-10 P (the iteration's own stop, 1e-13
// P per step, leaves up to ~1e-11 after its slow last contractions:
// measured 1.0e-11). The cases miss a few slip roots of badly conditioned
// W with large mu (two roots within one pi / 16 bracket: the iteration
// takes them); at most 0.1% of the draws (measured 8 of 20,000; they
// were of conditions 26 to 37 and mu >= 0.5 in a first sample).
TEST(BipotentialCases, AgreeWithTheIteration) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  int misses = 0, compared = 0;
  double worst = 0, worst_coulomb = 0;
  const int draws = 20000;
  for (int c = 0; c < draws; ++c) {
    const Vec3 n = random_unit(rng);
    Mat3 W;
    if (c % 3 == 0) {
      const Vec3 axis = random_unit(rng);  // the rod's tangent
      const Mat3 inv_inertia = 4 * Mat3::Identity() - 2 * axis * axis.transpose();
      W = 2 * Mat3::Identity() - cross_matrix(-n) * inv_inertia * cross_matrix(-n) -
          cross_matrix(n) * inv_inertia * cross_matrix(n);
    } else {
      Mat3 A;
      for (int i = 0; i < 9; ++i) A(i) = g(rng);
      W = A * A.transpose() + 0.3 * Mat3::Identity();
    }
    const double mu = 0.25 * (c % 5);
    const Vec3 q(g(rng), g(rng), g(rng));
    Vec3 r;
    if (!bipotential_cases(q, n, W, mu, r)) {
      ++misses;
      continue;
    }
    worst_coulomb = std::max(worst_coulomb,
                             expect_coulomb(coulomb_errors(q, n, W, mu, r, 1 / W.norm()), 1e-13,
                                            "cases, random W"));
    const BipotentialResult b = bipotential_iteration(q, n, W, mu, Vec3::Zero());
    if (!b.converged) continue;
    ++compared;
    const double d = (r - b.r).norm() / scales(q, W).P;
    EXPECT_LE(d, 1e-10) << "draw " << c << " mu " << mu;
    worst = std::max(worst, d);
  }
  std::cout << "[ cases ] random W: " << misses << " of " << draws
            << " without a root (the iteration then runs); against " << compared
            << " converged iterations |r - r_it| at most " << worst
            << " P; Coulomb conditions at most " << worst_coulomb << "\n";
  EXPECT_LE(misses, draws / 1000);
}

// ------------------------------------------------------ orthotropic friction

// The elliptic cone (r_t1 / mu1)^2 + (r_t2 / mu2)^2 <= r_n^2, t1 the
// friction direction on the tangent plane, t2 = n x t1. The radial return
// in the scaled metric keeps the trial's direction: r_t = -k m q_t with
// k = min(1, r_n / |(m q_t1 / mu1, m q_t2 / mu2)|), r_n = -m q_n. So a
// slipping contact is on the ellipse and against its slip, with the
// coefficient of its direction, mu(theta) = (cos^2 / mu1^2 + sin^2 /
// mu2^2)^(-1/2); in the plane of n and u_t it is a Coulomb contact of that
// coefficient, whose bi-potential fixed point it is. Round-off as for the
// isotropic radial return, with the test's own t1, t2: 32 eps of P. The
// slip direction is known to eps |q| / |u_t| <= 2.2e-7 rad where
// |u_t| > 1e-9 |q|; 1 + cos is half its square, 2.5e-14, so 1e-12 bounds the
// alignment (and the other fixed-point errors, round-off sized).
TEST(RadialReturnOrthotropic, EllipticCone) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  int stick = 0, slip = 0;
  for (int c = 0; c < 2000; ++c) {
    const Vec3 n = random_unit(rng);
    const Vec3 direction = random_unit(rng);  // any, projected on the tangent plane
    const Vec3 t1 = (direction - direction.dot(n) * n).normalized(), t2 = n.cross(t1);
    const double m = 0.5 + unit(rng), mu1 = 0.1 + 0.3 * unit(rng), mu2 = 0.5 + unit(rng);
    const double qn = -0.1 - unit(rng);
    const double angle = 6.283185307179586 * unit(rng), size = 2 * unit(rng) * std::abs(qn);
    const Vec3 q = qn * n + size * (std::cos(angle) * t1 + std::sin(angle) * t2);
    const Vec3 r = radial_return_orthotropic(q, n, m, mu1, mu2, direction);
    const double P = m * q.norm(), rn = -m * qn;
    const Vec3 trial = -m * (q - qn * n);
    const double scaled = std::hypot(trial.dot(t1) / mu1, trial.dot(t2) / mu2);
    const double k = std::min(1.0, rn / scaled);
    EXPECT_LE((r - (rn * n + k * trial)).norm(), 32 * kEps * P) << "case " << c;
    const Vec3 rt = r - r.dot(n) * n;
    const double a = rt.dot(t1), b = rt.dot(t2);
    EXPECT_LE(std::hypot(a / mu1, b / mu2), rn * (1 + 32 * kEps))
        << "case " << c;  // in the ellipse
    const Vec3 u = q + r / m;
    const Vec3 ut = u - u.dot(n) * n;
    EXPECT_LE(std::abs(u.dot(n)), 32 * kEps * q.norm()) << "case " << c;  // pressed: u_n = 0
    if (k < 1) {
      ++slip;
      EXPECT_NEAR(std::hypot(a / mu1, b / mu2), rn, 32 * kEps * P)
          << "case " << c;  // on the ellipse
      const double cs = a / rt.norm(), sn = b / rt.norm();
      const double mu_theta = 1 / std::sqrt(cs * cs / (mu1 * mu1) + sn * sn / (mu2 * mu2));
      EXPECT_NEAR(rt.norm(), mu_theta * rn, 32 * kEps * P) << "case " << c;
      if (ut.norm() > 1e-9 * q.norm()) {  // well above round-off: its direction is known
        EXPECT_LE(1 + rt.dot(ut) / (rt.norm() * ut.norm()), 1e-12) << "case " << c;  // against u_t
      }
      const Mat3 W = Mat3::Identity() / m;
      expect_coulomb(coulomb_errors(q, n, W, mu_theta, r, m), 1e-12, "orthotropic slip");
    } else {
      ++stick;
      EXPECT_LE((r + m * q).norm(), 32 * kEps * P) << "case " << c;
      EXPECT_LE(ut.norm(), 32 * kEps * q.norm()) << "case " << c;
    }
  }
  EXPECT_GT(stick, 300);
  EXPECT_GT(slip, 300);
}

// mu1 = mu2 is isotropic friction: the same impulse as radial_return to
// round-off; a zero coefficient holds nothing along its direction, the
// other is limited alone; a friction direction along n takes some tangent
// and still gives an impulse between the two coefficients' cones.
// Round-off: both sides radial returns, 32 eps of P as above.
TEST(RadialReturnOrthotropic, SpecialCoefficients) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int c = 0; c < 500; ++c) {
    const Vec3 n = random_unit(rng), direction = random_unit(rng);
    const Vec3 t1 = (direction - direction.dot(n) * n).normalized(), t2 = n.cross(t1);
    const double m = 0.5 + unit(rng), mu = 0.1 + unit(rng);
    const Vec3 q = (-0.1 - unit(rng)) * n + 2 * unit(rng) * random_tangent(rng, n);
    const double P = m * q.norm();
    EXPECT_LE(
        (radial_return_orthotropic(q, n, m, mu, mu, direction) - radial_return(q, n, m, mu)).norm(),
        32 * kEps * P)
        << "case " << c;
    // mu2 = 0: r_t2 = 0, |r_t1| = min(m |q_t1|, mu r_n).
    const Vec3 r = radial_return_orthotropic(q, n, m, mu, 0.0, direction);
    const double rn = -m * q.dot(n);
    EXPECT_NEAR(r.dot(n), rn, 32 * kEps * P);
    EXPECT_LE(std::abs(r.dot(t2)), 32 * kEps * P) << "case " << c;
    EXPECT_NEAR(std::abs(r.dot(t1)), std::min(m * std::abs(q.dot(t1)), mu * rn), 32 * kEps * P)
        << "case " << c;
    // The direction along n: some tangent; the impulse is within the
    // larger coefficient's cone and, slipping, outside the smaller's.
    const Vec3 along = radial_return_orthotropic(q, n, m, 0.2, 0.6, -n);
    const Vec3 rt = along - along.dot(n) * n;
    EXPECT_LE(rt.norm(), 0.6 * rn * (1 + 32 * kEps)) << "case " << c;
    // Slipping: shorter than the trial -m q_t by more than round-off.
    if (rt.norm() < m * (q - q.dot(n) * n).norm() * (1 - 1e-12)) {
      EXPECT_GE(rt.norm(), 0.2 * rn * (1 - 32 * kEps)) << "case " << c;
    }
  }
}

// ---------------------------------------------------- the lever-arm W

// add_rigid_body_flexibility against its definition: an impulse p at arms
// with weights summing to C and weighted arm R changes V by C p / M and
// omega by I^-1 (R x p), so the contact's velocity by
// C dV + d omega x R. W_body is symmetric positive semi-definite, and it
// adds to what W held. Round-off: two 3 x 3 products and a sum, relative
// to |W_body| |p|: 16 eps; and W - before loses eps of |before|.
TEST(RigidBodyFlexibility, VelocityChangeOfTheContactPoint) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  for (int c = 0; c < 500; ++c) {
    const double M = 0.1 + 10 * unit(rng), C = sym(rng) * 2;
    const Vec3 R(sym(rng), sym(rng), sym(rng));
    const Mat3 Q = random_rotation(rng);
    const Mat3 I =
        Q * Vec3(0.1 + unit(rng), 0.1 + unit(rng), 0.1 + unit(rng)).asDiagonal() * Q.transpose();
    const Mat3 inv_inertia = I.inverse();
    const Mat3 before = 0.3 * Mat3::Identity();
    Mat3 W = before;
    add_rigid_body_flexibility(W, C, R, M, inv_inertia);
    const Mat3 body = W - before;
    const Vec3 p(sym(rng), sym(rng), sym(rng));
    const Vec3 du = C * (C * p / M) + (inv_inertia * R.cross(p)).cross(R);
    const double scale = (C * C / M + inv_inertia.norm() * R.squaredNorm()) * p.norm();
    EXPECT_LE((body * p - du).norm(), 16 * kEps * scale + 4 * kEps * 0.3 * p.norm())
        << "case " << c;
    EXPECT_LE((body - body.transpose()).norm(), 16 * kEps * scale / p.norm()) << "case " << c;
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (body + body.transpose()),
                                                  Eigen::EigenvaluesOnly);
    EXPECT_GE(eig.eigenvalues()(0), -16 * kEps * scale / p.norm()) << "case " << c;
  }
}

}  // namespace
}  // namespace impact
