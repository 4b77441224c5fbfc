// Over 500 lines: one law (or family) per file, with the helpers its closed
// forms, finite-difference and wave-speed checks share; the sections below
// (one per property) are the unit of reading.
// Tests of materials/plasticity: J2 with linear hardening and Johnson-Cook.
// Closed forms in uniaxial stress (logarithmic strain, Kirchhoff stress),
// unloading and reverse yield, rate and temperature dependence, objectivity
// under a superposed rotation history, the elastic limit against Elastic,
// bounded and finite state, position independence, bad inputs.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "eos.hpp"
#include "material.hpp"
#include "plasticity.hpp"

namespace impact::materials {
namespace {

// Bilinear copper of the Taylor bar (REFERENCES.md).
constexpr double kRho = 8930, kE = 117e9, kNu = 0.35, kYield = 400e6, kH = 100e6;
J2Plasticity copper() { return J2Plasticity({kRho, kE, kNu, kYield, kH}); }

// Johnson-Cook OFHC copper (Johnson & Cook 1983, Table 1; E, nu as above).
JohnsonCookParams jc_copper() {
  JohnsonCookParams p;
  p.density = 8960;
  p.young = kE;
  p.poisson = kNu;
  p.A = 90e6;
  p.B = 292e6;
  p.n = 0.31;
  p.C = 0.025;
  p.m = 1.09;
  p.reference_strain_rate = 1.0;
  p.melt_temperature = 1356;
  p.room_temperature = 293;
  p.specific_heat = 383;
  p.taylor_quinney = 0.9;
  return p;
}

Mat3 rotation(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}
Mat3 diag(double a, double b, double c) { return Eigen::Vector3d(a, b, c).asDiagonal(); }

// One integration point with its history.
template <class M>
struct Point {
  const M* m;
  std::vector<double> state;
  Vec6 stress = Vec6::Zero();
  double c = 0;
  explicit Point(const M& mat) : m(&mat), state(mat.state_size(), 0.0) {}
  void step(const Mat3& F, double dt) {
    Mat3 f[1] = {F};
    Vec6 s[1] = {stress};
    double cc[1] = {0};
    m->update(PointSpan{f, s, cc, state, dt});
    stress = s[0];
    c = cc[0];
  }
  double eps_p() const { return m->equivalent_plastic_strain(state, 0); }
  double work() const { return m->plastic_work(state, 0); }
};

// Uniaxial stress along x: finds the lateral stretch t (y and z) with
// sigma_yy = 0 by secant iteration on ln t, each trial from the state at the
// start of the step, then takes the step. Returns t. One ulp of t moves
// sigma_yy by about E 2.2e-16 = 2.6e-5 Pa, the floor of the residual; the
// iteration stops at 1e-4 Pa or when the secant stalls there, and must
// reach 1e-3 Pa (2.5e-12 of the yield stress).
template <class M>
double uniaxial_step(Point<M>& p, double stretch, double t_prev, double t_guess, double dt) {
  auto lateral = [&](double x) {
    Point<M> q = p;
    q.step(diag(stretch, std::exp(x), std::exp(x)), dt);
    return q.stress[1];
  };
  double x0 = std::log(t_prev), x1 = std::log(t_guess);
  double f0 = lateral(x0), f1 = lateral(x1);
  for (int it = 0; it < 100 && std::abs(f1) > 1e-4 && f1 != f0; ++it) {
    const double x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
    x0 = x1;
    f0 = f1;
    x1 = x2;
    f1 = lateral(x1);
    if (std::abs(f0) < std::abs(f1)) {  // keep the better one as x1
      std::swap(x0, x1);
      std::swap(f0, f1);
    }
  }
  EXPECT_LE(std::abs(f1), 1e-3) << "lateral iteration did not converge";
  p.step(diag(stretch, std::exp(x1), std::exp(x1)), dt);
  return std::exp(x1);
}

// A uniaxial-stress path through the axial log strains e[k]; records the
// Kirchhoff stress tau_xx = J sigma_xx and the state after each step.
template <class M>
struct UniaxialRun {
  std::vector<double> e, tau, eps_p, work, temperature;
  std::vector<Vec6> sigma;
};
template <class M>
UniaxialRun<M> run_uniaxial(const M& m, const std::vector<double>& e, double dt) {
  Point<M> p(m);
  UniaxialRun<M> r;
  double t_prev = 1.0, e_prev = 0.0;
  for (double ek : e) {
    const double stretch = std::exp(ek);
    // Elastic guess for the lateral stretch: d ln t = -nu d e; the secant
    // finds the plastic one (closer to -1/2 d e) from there.
    const double t = uniaxial_step(p, stretch, t_prev, t_prev * std::exp(-0.4 * (ek - e_prev)), dt);
    const double J = stretch * t * t;
    r.e.push_back(ek);
    r.tau.push_back(J * p.stress[0]);
    r.sigma.push_back(p.stress);
    r.eps_p.push_back(p.eps_p());
    r.work.push_back(p.work());
    if constexpr (std::is_same_v<M, JohnsonCook>)
      r.temperature.push_back(m.temperature(p.state, 0));
    t_prev = t;
    e_prev = ek;
  }
  return r;
}

std::vector<double> ramp(double from, double to, int steps) {
  std::vector<double> e;
  for (int k = 1; k <= steps; ++k) e.push_back(from + (to - from) * k / steps);
  return e;
}

// Closed form for monotone uniaxial stress with linear hardening, in log
// strain e and Kirchhoff stress tau (exact for this proportional path: the
// log strains add, e = tau / E + eps_p, and tau = yield + H eps_p):
//   |tau| = E |e|                          for |e| <= yield / E
//   |tau| = (E yield + E H |e|) / (E + H)  beyond.
double bilinear_tau(double e) {
  const double a = std::abs(e);
  const double t = a <= kYield / kE ? kE * a : (kE * kYield + kE * kH * a) / (kE + kH);
  return std::copysign(t, e);
}

// ---------------------------------------------------------------- J2: closed forms

TEST(J2Uniaxial, TensionAndCompressionMatchTheBilinearClosedForm) {
  const J2Plasticity m = copper();
  for (double e_end : {0.3, -0.8}) {
    const UniaxialRun<J2Plasticity> r = run_uniaxial(m, ramp(0, e_end, 300), 1e-7);
    for (std::size_t k = 0; k < r.e.size(); ++k) {
      // Rounding only: the return is exact for this path at any step, so
      // what is left is the lateral residual (1e-5 Pa), the eigen-solver
      // (1e-15 of the log strain, times E: 1e-4 Pa) and the rounding of
      // C_p^-1 carried over 300 steps. Measured 1e-4 Pa; 1e-11 of the
      // yield stress (4e-3 Pa) leaves a 40x margin. A wrong modulus,
      // factor 3 mu or hardening term would be O(1e-3) or more.
      EXPECT_NEAR(r.tau[k], bilinear_tau(r.e[k]), 1e-11 * kYield) << "step " << k;
      const double eps_p = std::max(0.0, std::abs(r.e[k]) - std::abs(bilinear_tau(r.e[k])) / kE);
      EXPECT_NEAR(r.eps_p[k], eps_p, 1e-13) << "step " << k;  // rounding of ln, as above
      // Uniaxial: the other stresses vanish (sigma_zz as sigma_yy, by
      // symmetry; the shear ones to rounding).
      EXPECT_LT(std::abs(r.sigma[k][2]), 1e-3);
      EXPECT_LT(r.sigma[k].tail<3>().cwiseAbs().maxCoeff(), 1e-3);
    }
  }
}

TEST(J2Uniaxial, YieldOnsetAtTheYieldStress) {
  const J2Plasticity m = copper();
  const double e_y = kYield / kE;
  // Just below: purely elastic, plastic strain exactly zero. Just above:
  // plastic, at the yield stress plus the hardening of that tiny strain.
  const UniaxialRun<J2Plasticity> below = run_uniaxial(m, {(1 - 1e-9) * e_y}, 1e-7);
  EXPECT_EQ(below.eps_p[0], 0.0);
  EXPECT_EQ(below.work[0], 0.0);
  EXPECT_NEAR(below.tau[0], kE * (1 - 1e-9) * e_y, 1e-12 * kYield);  // rounding
  const UniaxialRun<J2Plasticity> above = run_uniaxial(m, {(1 + 1e-6) * e_y}, 1e-7);
  EXPECT_GT(above.eps_p[0], 0.0);
  EXPECT_NEAR(above.tau[0], bilinear_tau((1 + 1e-6) * e_y), 1e-12 * kYield);
  EXPECT_GT(above.tau[0], kYield);
  EXPECT_LT(above.tau[0], kYield * (1 + 1e-8));  // H / (E + H) 1e-6 = 8.5e-10 relative
  // Along a ramp, the last elastic step is below yield and the first plastic
  // one is on the hardening line.
  const UniaxialRun<J2Plasticity> r = run_uniaxial(m, ramp(0, 3 * e_y, 30), 1e-7);
  for (std::size_t k = 0; k < r.e.size(); ++k) {
    if (r.e[k] <= e_y * (1 - 1e-12)) {
      EXPECT_EQ(r.eps_p[k], 0.0);
      EXPECT_LE(r.tau[k], kYield);
    } else {
      EXPECT_GT(r.eps_p[k], 0.0);
      EXPECT_NEAR(r.tau[k], kYield + kH * r.eps_p[k], 1e-11 * kYield);  // on the yield surface
    }
  }
}

TEST(J2Uniaxial, UnloadsWithSlopeEAndReyieldsAtTheHardenedStress) {
  const J2Plasticity m = copper();
  // Load to e = 0.05, unload to e = 0.04 (elastic), then on to -0.05
  // (reverse yield at -(yield + H eps_p): isotropic hardening, no Bauschinger).
  std::vector<double> e = ramp(0, 0.05, 100);
  const std::vector<double> back = ramp(0.05, -0.05, 400);
  e.insert(e.end(), back.begin(), back.end());
  const UniaxialRun<J2Plasticity> r = run_uniaxial(m, e, 1e-7);
  const std::size_t peak = 99;
  const double eps_p_peak = r.eps_p[peak];
  const double tau_peak = r.tau[peak];
  EXPECT_NEAR(tau_peak, bilinear_tau(0.05), 1e-11 * kYield);
  // 1D reference with the same history, exact for linear hardening on
  // each monotone step (the 1D radial return), independent of the step.
  double ep = 0, alpha = 0;
  bool reverse_yielded = false;
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double tr = kE * (e[k] - ep);
    const double f = std::abs(tr) - (kYield + kH * alpha);
    double tau = tr;
    if (f > 0) {
      const double dg = f / (kE + kH);
      ep += std::copysign(dg, tr);
      alpha += dg;
      tau = tr - std::copysign(kE * dg, tr);
    }
    // Same rounding budget as the monotone closed form.
    EXPECT_NEAR(r.tau[k], tau, 1e-11 * kYield) << "step " << k;
    EXPECT_NEAR(r.eps_p[k], alpha, 1e-13) << "step " << k;
    if (k > peak && r.eps_p[k] == eps_p_peak) {
      // Elastic unloading: slope E from the peak, exactly in log strain.
      EXPECT_NEAR(r.tau[k] - tau_peak, kE * (e[k] - e[peak]), 1e-11 * kYield);
    }
    if (k > peak && r.eps_p[k] > eps_p_peak && !reverse_yielded) {
      reverse_yielded = true;
      // First reverse-plastic step: |tau| on the hardened surface.
      EXPECT_NEAR(r.tau[k], -(kYield + kH * r.eps_p[k]), 1e-11 * kYield);
      EXPECT_LT(e[k], e[peak] - 2 * tau_peak / kE + 1e-12);  // unloaded through 2 tau / E
    }
  }
  EXPECT_TRUE(reverse_yielded);
}

TEST(J2Uniaxial, PlasticWorkIsTheDissipationOfTheReturn) {
  const J2Plasticity m = copper();
  const int steps = 400;
  const UniaxialRun<J2Plasticity> r = run_uniaxial(m, ramp(0, -0.4, steps), 1e-7);
  const double ep = r.eps_p.back();
  // Exact int sigma_y d eps_p = yield eps_p + H eps_p^2 / 2. The backward-Euler
  // sum sigma_y^{n+1} d eps_p exceeds it by H sum d eps_p^2 / 2 <= H eps_p
  // max(d eps_p) / 2 (plus rounding, 1e-13 relative).
  const double exact = kYield * ep + 0.5 * kH * ep * ep;
  double max_dg = 0;
  for (int k = 1; k < steps; ++k) max_dg = std::max(max_dg, r.eps_p[k] - r.eps_p[k - 1]);
  EXPECT_GE(r.work.back(), exact * (1 - 1e-13));
  EXPECT_LE(r.work.back(), exact + 0.5 * kH * ep * max_dg + 1e-13 * exact);
  // Energy balance: the work per reference volume, int tau de (uniaxial
  // stress: tau : d = tau_xx de), by the trapezoid rule, equals the stored
  // elastic energy tau^2 / (2E) plus the plastic work. The trapezoid is
  // exact on each linear piece; the step that crosses the yield point costs
  // at most E de^2 / 2, and the backward-Euler work the H term above.
  double w = 0, tau_prev = 0, e_prev = 0;
  for (int k = 0; k < steps; ++k) {
    w += 0.5 * (tau_prev + r.tau[k]) * (r.e[k] - e_prev);
    tau_prev = r.tau[k];
    e_prev = r.e[k];
  }
  const double de = 0.4 / steps;
  const double stored = r.tau.back() * r.tau.back() / (2 * kE);
  EXPECT_NEAR(w, stored + r.work.back(), 0.5 * kE * de * de + 0.5 * kH * ep * max_dg + 1e-12 * w);
}

// ---------------------------------------------------------------- elastic range

// Random deformation histories that stay below yield: strains up to 1e-3
// (von Mises stress at most ~2 mu 1.7e-3 = 150 MPa < 400 MPa), under a large
// and growing rotation.
std::vector<Mat3> elastic_history(unsigned seed, int steps) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  std::vector<Mat3> out;
  for (int k = 0; k < steps; ++k) {
    Mat3 Hm;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Hm(i, j) = u(gen);
    out.push_back(rotation({1, -2, 0.5}, 0.1 * k) * (Mat3::Identity() + Hm));
  }
  return out;
}

TEST(J2Elastic, BelowYieldIsElasticBitwiseAndLeavesTheStateZero) {
  const J2Plasticity j2 = copper();
  JohnsonCookParams pj = jc_copper();
  pj.A = 400e6;  // above the ~150 MPa of the history
  const JohnsonCook jc(pj);
  const Elastic el({kRho, kE, kNu});
  const Elastic el_jc({pj.density, kE, kNu});
  Point<J2Plasticity> a(j2);
  Point<JohnsonCook> b(jc);
  for (const Mat3& F : elastic_history(7, 60)) {
    a.step(F, 1e-7);
    b.step(F, 1e-7);
    Mat3 f[1] = {F};
    Vec6 s[1], s2[1];
    double c[1], c2[1];
    el.update(PointSpan{f, s, c, {}, 1e-7});
    el_jc.update(PointSpan{f, s2, c2, {}, 1e-7});
    // An elastic step never touches C_p^-1 (kept exactly I) and evaluates
    // the same expressions as Elastic, so the results are identical.
    for (int k = 0; k < 6; ++k) {
      EXPECT_EQ(a.stress[k], s[0][k]);
      EXPECT_EQ(b.stress[k], s2[0][k]);
    }
    EXPECT_EQ(a.c, c[0]);
    EXPECT_EQ(b.c, c2[0]);
    for (double x : a.state) EXPECT_EQ(x, 0.0);
    for (double x : b.state) EXPECT_EQ(x, 0.0);
  }
}

TEST(J2Elastic, IdentityAndZeroStepGiveZeroStressAndReferenceSpeed) {
  const J2Plasticity m = copper();
  Point<J2Plasticity> p(m);
  p.step(Mat3::Identity(), 0.0);
  EXPECT_EQ(p.stress.norm(), 0.0);
  EXPECT_DOUBLE_EQ(p.c, m.reference_wave_speed());  // exact at F = I up to one rounding
  EXPECT_DOUBLE_EQ(m.reference_wave_speed(),
                   std::sqrt((m.lame_lambda() + 2 * m.shear_modulus()) / kRho));
}

// ---------------------------------------------------------------- wave speed

TEST(J2WaveSpeed, IsTheElasticBoundAtTheElasticStretch) {
  const J2Plasticity m = copper();
  const Elastic el({kRho, kE, kNu});
  Point<J2Plasticity> p(m);
  Mat3 shear = Mat3::Identity();
  for (int k = 1; k <= 50; ++k) {
    shear(0, 1) = 0.02 * k;
    const Mat3 F = rotation({1, 1, 0}, 0.03 * k) * shear * diag(1 - 0.006 * k, 1, 1);
    p.step(F, 1e-7);
  }
  ASSERT_GT(p.eps_p(), 0.3);
  // b_e = F C_p^-1 F^T, V_e = b_e^(1/2): Elastic at F = V_e has the same
  // b and J (det C_p^-1 = 1), so the same bound, to the rounding of b_e and
  // of the square root (measured 2e-16, and 2e-15 for the stress; 1e-12
  // and 1e-10 relative leave margin).
  const Mat3 F = rotation({1, 1, 0}, 1.5) * shear * diag(0.7, 1, 1);
  Vec6 d;
  for (int k = 0; k < 6; ++k) d[k] = p.state[k];
  const Mat3 be = F * (Mat3::Identity() + from_voigt(d)) * F.transpose();
  Eigen::SelfAdjointEigenSolver<Mat3> es(be);
  const Mat3 Ve =
      es.eigenvectors() * es.eigenvalues().cwiseSqrt().asDiagonal() * es.eigenvectors().transpose();
  Mat3 f[1] = {Ve};
  Vec6 s[1];
  double c[1];
  el.update(PointSpan{f, s, c, {}, 1e-7});
  EXPECT_NEAR(p.c, c[0], 1e-12 * c[0]);
  // And the plastic stress is the elastic stress of V_e scaled by J_e / J = 1.
  EXPECT_LT((p.stress - s[0]).norm(), 1e-10 * s[0].norm());
  EXPECT_NEAR((Mat3::Identity() + from_voigt(d)).determinant(), 1.0, 1e-12);
}

// ---------------------------------------------------------------- objectivity

TEST(Objectivity, SuperposedRotationHistoryRotatesTheStress) {
  const J2Plasticity j2 = copper();
  const JohnsonCook jc(jc_copper());
  Point<J2Plasticity> a(j2), ar(j2);
  Point<JohnsonCook> b(jc), br(jc);
  Mat3 G;
  G << -0.4, 0.3, 0.05,  //
      0.1, 0.15, -0.2,   //
      0.0, 0.25, 0.1;
  const int steps = 200;
  const double dt = 1e-6;
  for (int k = 1; k <= steps; ++k) {
    const double t = double(k) / steps;
    const Mat3 F = Mat3::Identity() + t * G;
    const Mat3 Q = rotation({0.3, -1, 2}, 3.0 * t);  // up to 172 degrees
    a.step(F, dt);
    ar.step(Q * F, dt);
    b.step(F, dt);
    br.step(Q * F, dt);
    const Mat3 sa = from_voigt(a.stress), sb = from_voigt(b.stress);
    // Rounding only (Jacobi 1e-15 of |b - I|, the products with Q 1e-16, the
    // return as exact as for the unrotated point), carried by C_p^-1 over 200
    // steps; measured 2e-13, 1e-11 relative leaves a 50x margin. A model that
    // stored a spatial tensor without rotating it would be off by O(1).
    EXPECT_LT((from_voigt(ar.stress) - Q * sa * Q.transpose()).norm(), 1e-11 * sa.norm());
    EXPECT_LT((from_voigt(br.stress) - Q * sb * Q.transpose()).norm(), 1e-11 * sb.norm());
    EXPECT_NEAR(ar.c, a.c, 1e-12 * a.c);
    EXPECT_NEAR(br.c, b.c, 1e-12 * b.c);
    // The state is material (C_p^-1 lives in the reference configuration):
    // the same with and without the rotation.
    for (int i = 0; i < j2.state_size(); ++i)
      EXPECT_NEAR(ar.state[i], a.state[i],
                  1e-11 * (1 + std::abs(a.state[i])) * (i == 7 ? kYield : 1));
    for (int i = 0; i < jc.state_size(); ++i)
      EXPECT_NEAR(br.state[i], b.state[i],
                  1e-11 * (1 + std::abs(b.state[i])) * (i == 7 ? kYield : 1));
  }
  EXPECT_GT(a.eps_p(), 0.1);
  EXPECT_GT(b.eps_p(), 0.1);
}

// ---------------------------------------------------------------- Johnson-Cook

TEST(JohnsonCook, LinearCaseIsJ2) {
  // n = 1, C = 0, no heating: sigma_y = A + B eps_p, the J2 model with
  // yield A and H = B; the Newton on a linear equation converges in one step,
  // so the two differ by rounding (1e-15 of the stress per step, over 200 steps).
  JohnsonCookParams p = jc_copper();
  p.A = kYield;
  p.B = kH;
  p.n = 1;
  p.C = 0;
  p.taylor_quinney = 0;
  p.density = kRho;
  const JohnsonCook jc(p);
  const J2Plasticity j2 = copper();
  Point<JohnsonCook> a(jc);
  Point<J2Plasticity> b(j2);
  Mat3 G;
  G << 0.3, -0.2, 0.1,   //
      0.0, -0.25, 0.15,  //
      0.05, 0.1, -0.1;
  for (int k = 1; k <= 200; ++k) {
    const Mat3 F = Mat3::Identity() + (k / 200.0) * G;
    a.step(F, 1e-6);
    b.step(F, 1e-6);
    EXPECT_LT((a.stress - b.stress).norm(), 1e-12 * b.stress.norm());
    EXPECT_NEAR(a.eps_p(), b.eps_p(), 1e-12 * (1 + b.eps_p()));
  }
  EXPECT_GT(b.eps_p(), 0.1);
}

TEST(JohnsonCook, FlowStressRatioAtTwoStrainRates) {
  // Perfectly plastic in eps_p (B = 0), no heating: in steady uniaxial flow
  // the elastic strain is constant, so the plastic rate equals the imposed
  // log-strain rate and sigma_y = A (1 + C ln(rate / rate0)).
  JohnsonCookParams p = jc_copper();
  p.B = 0;
  p.taylor_quinney = 0;
  const JohnsonCook jc(p);
  const double de = 1e-4;
  const std::vector<double> e = ramp(0, 0.05, 500);
  auto steady = [&](double rate) {
    const UniaxialRun<JohnsonCook> r = run_uniaxial(jc, e, de / rate);
    // The transient after yield decays by alpha / (1 + alpha) per step,
    // alpha = A C / (E de) = 0.19: gone to rounding long before step 500.
    EXPECT_NEAR(r.eps_p.back() - r.eps_p[r.eps_p.size() - 2], de, 1e-12);
    return r.tau.back();
  };
  const double slow = steady(p.reference_strain_rate);
  const double fast = steady(1000 * p.reference_strain_rate);
  EXPECT_NEAR(slow, p.A, 1e-11 * p.A);  // rate factor 1 at rate0 (rounding)
  // Rounding of the Newton (1e-15 q) and of the lateral iteration (1e-5 Pa
  // of 9e7): 1e-11 relative.
  EXPECT_NEAR(fast / slow, 1 + p.C * std::log(1000.0), 1e-11);
  // Below the reference rate the factor is 1, as at the reference rate.
  EXPECT_NEAR(steady(0.01 * p.reference_strain_rate), slow, 1e-11 * p.A);
}

TEST(JohnsonCook, ReturnSatisfiesTheFlowRuleEveryStep) {
  // With hardening, rate and heating all active: after each plastic step
  // the von Mises Kirchhoff stress (|tau_xx| in uniaxial stress) equals
  // sigma_y(eps_p^{n+1}, d eps_p / dt, T^n).
  const JohnsonCook jc(jc_copper());
  const double dt = 1e-6;  // 1e-3 per step: rate 1000/s
  const UniaxialRun<JohnsonCook> r = run_uniaxial(jc, ramp(0, -0.5, 500), dt);
  int plastic = 0;
  for (std::size_t k = 1; k < r.e.size(); ++k) {
    const double dg = r.eps_p[k] - r.eps_p[k - 1];
    if (dg <= 0) continue;
    ++plastic;
    const double sy = jc.flow_stress(r.eps_p[k], dg / dt, r.temperature[k - 1]);
    // Newton to 1e-15 of q; the difference dg of two eps_p loses up to
    // 1e-16 eps_p / dg ~ 1e-13 of the rate, C times that in sigma_y.
    EXPECT_NEAR(std::abs(r.tau[k]), sy, 1e-11 * sy) << "step " << k;
  }
  EXPECT_GT(plastic, 450);
}

TEST(JohnsonCook, AdiabaticHeatingIsTaylorQuinneyTimesPlasticWork) {
  const JohnsonCookParams p = jc_copper();
  const JohnsonCook hot(p);
  JohnsonCookParams pc = p;
  pc.taylor_quinney = 0;
  const JohnsonCook cold(pc);
  const double dt = 1e-7;  // rate 1e4/s
  const std::vector<double> e = ramp(0, -1.0, 1000);
  const UniaxialRun<JohnsonCook> h = run_uniaxial(hot, e, dt);
  const UniaxialRun<JohnsonCook> c = run_uniaxial(cold, e, dt);
  for (std::size_t k = 0; k < e.size(); ++k) {
    // Both are sums of the same increments, beta w / (rho c) and w: they
    // agree to the rounding of 1000 additions (1e-13 relative), plus the
    // rounding of T = T_room + rise in the accessor (293 K x 2.2e-16).
    EXPECT_NEAR(h.temperature[k] - p.room_temperature,
                p.taylor_quinney * h.work[k] / (p.density * p.specific_heat),
                1e-13 * (h.temperature[k] - p.room_temperature) + 1e-13);
    EXPECT_EQ(c.temperature[k], p.room_temperature);
  }
  // About 0.9 * 4.5e8 J/m^3 / (8960 * 383) = 115 K at e = -1: well heated, and
  // thermal softening makes the hot flow stress the lower one.
  EXPECT_GT(h.temperature.back() - p.room_temperature, 80);
  EXPECT_LT(h.temperature.back() - p.room_temperature, 160);
  EXPECT_GT(h.tau.back(), c.tau.back());  // negative: less compressive stress
  // Softening by (1 - T*^m) with T* ~ 0.1: a few per cent.
  const double ts =
      (h.temperature.back() - p.room_temperature) / (p.melt_temperature - p.room_temperature);
  EXPECT_NEAR(h.tau.back() / c.tau.back(), 1 - std::pow(ts, p.m), 0.02);
}

TEST(JohnsonCook, MeltedMaterialCarriesNoDeviatoricStress) {
  JohnsonCookParams p = jc_copper();
  p.specific_heat = 1e-3;  // heats to the melt temperature in the first plastic steps
  const JohnsonCook jc(p);
  Point<JohnsonCook> pt(jc);
  for (int k = 1; k <= 100; ++k) pt.step(diag(1 - 0.003 * k, 1 + 0.001 * k, 1), 1e-6);
  EXPECT_GE(jc.temperature(pt.state, 0), p.melt_temperature);
  const Mat3 s = from_voigt(pt.stress);
  const Mat3 dev = s - s.trace() / 3 * Mat3::Identity();
  // Only the pressure is left: the deviator is rounding of the return
  // (1e-16 of the trial deviator, ~1e9 Pa).
  EXPECT_LT(dev.norm(), 1e-5);
  EXPECT_GT(std::abs(s.trace()), 1e8);
  for (double x : pt.state) EXPECT_TRUE(std::isfinite(x));
}

// ---------------------------------------------------------------- robustness

// A rough history like the impact face of the Taylor bar: compression to
// 30% of the length with shear and rotation, noise on every step.
std::vector<Mat3> rough_history(unsigned seed, int steps) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-2e-3, 2e-3);
  std::vector<Mat3> out;
  for (int k = 1; k <= steps; ++k) {
    const double t = double(k) / steps;
    Mat3 F = diag(1 - 0.7 * t, 1 / std::sqrt(1 - 0.7 * t), 1 / std::sqrt(1 - 0.7 * t));
    F(0, 1) += 0.8 * t;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) F(i, j) += u(gen);
    out.push_back(rotation({1, 0.2, -0.3}, 2 * t) * F);
  }
  return out;
}

template <class M>
void check_rough_history(const M& m) {
  Point<M> p(m);
  double eps_prev = 0, work_prev = 0;
  for (const Mat3& F : rough_history(11, 3000)) {
    p.step(F, 1e-8);
    for (double x : p.state) ASSERT_TRUE(std::isfinite(x));
    ASSERT_TRUE(p.stress.allFinite());
    ASSERT_TRUE(std::isfinite(p.c) && p.c > 0);
    EXPECT_GE(p.eps_p(), eps_prev);
    EXPECT_GE(p.work(), work_prev);
    eps_prev = p.eps_p();
    work_prev = p.work();
    Vec6 d;
    for (int k = 0; k < 6; ++k) d[k] = p.state[k];
    // Plastic incompressibility: det C_p^-1 = 1, kept by the exponential
    // map to the rounding of 3000 updates (measured 6e-14).
    EXPECT_NEAR((Mat3::Identity() + from_voigt(d)).determinant(), 1.0, 1e-11);
  }
  EXPECT_GT(p.eps_p(), 1.0);
}

TEST(Robustness, StateStaysFiniteAndPlasticallyIncompressible) {
  check_rough_history(copper());
  check_rough_history(JohnsonCook(jc_copper()));
}

TEST(Robustness, InvertedPointGetsNaNAndKeepsItsState) {
  const J2Plasticity m = copper();
  Point<J2Plasticity> p(m);
  p.step(diag(0.9, 1.2, 1.0) + Mat3::Constant(0.01), 1e-7);
  const std::vector<double> before = p.state;
  for (const Mat3& F : {diag(-0.5, 1, 1), Mat3::Zero().eval(),
                        Mat3::Constant(std::numeric_limits<double>::quiet_NaN()).eval()}) {
    Point<J2Plasticity> q = p;
    q.step(F, 1e-7);
    EXPECT_TRUE(std::isnan(q.stress[0]));
    EXPECT_TRUE(std::isnan(q.c));
    EXPECT_EQ(q.state, before);
  }
}

// ---------------------------------------------------------------- determinism

template <class M>
void check_position_independence(const M& m) {
  const int n = 11, steps = 40;
  const std::vector<Mat3> probe = rough_history(5, steps);
  std::vector<std::vector<Mat3>> others;
  for (int i = 0; i < n; ++i) others.push_back(rough_history(100 + i, steps));
  const int ss = m.state_size();
  // The probe alone.
  Point<M> alone(m);
  std::vector<Vec6> s_alone;
  std::vector<double> c_alone;
  std::vector<std::vector<double>> st_alone;
  for (int k = 0; k < steps; ++k) {
    alone.step(probe[k], 1e-7);
    s_alone.push_back(alone.stress);
    c_alone.push_back(alone.c);
    st_alone.push_back(alone.state);
  }
  for (int pos = 0; pos < n; ++pos) {
    std::vector<double> state(static_cast<std::size_t>(n) * ss, 0.0);
    std::vector<Vec6> stress(n, Vec6::Zero());
    std::vector<double> c(n, 0.0);
    for (int k = 0; k < steps; ++k) {
      std::vector<Mat3> F(n);
      for (int i = 0; i < n; ++i) F[i] = i == pos ? probe[k] : others[i][k];
      m.update(PointSpan{F, stress, c, state, 1e-7});
      // Bitwise: memcmp, so that even the sign of a zero counts.
      EXPECT_EQ(std::memcmp(stress[pos].data(), s_alone[k].data(), sizeof(Vec6)), 0) << pos;
      EXPECT_EQ(std::memcmp(&c[pos], &c_alone[k], sizeof(double)), 0) << pos;
      EXPECT_EQ(std::memcmp(state.data() + pos * ss, st_alone[k].data(), ss * sizeof(double)), 0)
          << pos;
    }
  }
}

TEST(Determinism, BitwiseTheSameWhateverThePositionInTheSpan) {
  check_position_independence(copper());
  check_position_independence(JohnsonCook(jc_copper()));
}

// ---------------------------------------------------------------- bad inputs

template <class F>
void expect_rejects(F make, const std::string& name) {
  try {
    make();
    ADD_FAILURE() << "accepted a bad " << name;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(Parameters, ConstructorsRejectBadValuesNamingThem) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const J2PlasticityParams good{kRho, kE, kNu, kYield, kH};
  EXPECT_NO_THROW(J2Plasticity{good});
  EXPECT_NO_THROW(J2Plasticity({kRho, kE, kNu, kYield, 0.0}));  // perfectly plastic
  auto j2 = [&](auto edit, const std::string& name) {
    J2PlasticityParams p = good;
    edit(p);
    expect_rejects([&] { return J2Plasticity(p); }, name);
  };
  j2([](auto& p) { p.density = 0; }, "density");
  j2([](auto& p) { p.young = -1; }, "young");
  j2([](auto& p) { p.poisson = 0.5; }, "poisson");
  j2([](auto& p) { p.yield = 0; }, "yield");
  j2([&](auto& p) { p.yield = nan; }, "yield");
  j2([](auto& p) { p.hardening = -1e6; }, "hardening");
  j2([](auto& p) { p.hardening = std::numeric_limits<double>::infinity(); }, "hardening");

  EXPECT_NO_THROW(JohnsonCook{jc_copper()});
  auto jc = [&](auto edit, const std::string& name) {
    JohnsonCookParams p = jc_copper();
    edit(p);
    expect_rejects([&] { return JohnsonCook(p); }, name);
  };
  jc([](auto& p) { p.density = -1; }, "density");
  jc([](auto& p) { p.A = 0; }, "A");
  jc([](auto& p) { p.B = -1; }, "B");
  jc([](auto& p) { p.n = 0; }, "n");
  jc([](auto& p) { p.C = -0.1; }, "C");
  jc([&](auto& p) { p.m = nan; }, "m");
  jc([](auto& p) { p.reference_strain_rate = 0; }, "reference_strain_rate");
  jc([](auto& p) { p.melt_temperature = 200; }, "melt_temperature");
  jc([](auto& p) { p.room_temperature = -1; }, "room_temperature");
  jc([](auto& p) { p.specific_heat = 0; }, "specific_heat");
  jc([](auto& p) { p.taylor_quinney = 1.1; }, "taylor_quinney");
}

TEST(Parameters, UpdateRejectsAStateOfTheWrongSize) {
  const J2Plasticity m = copper();
  Mat3 f[2] = {Mat3::Identity(), Mat3::Identity()};
  Vec6 s[2];
  double c[2];
  std::vector<double> state(m.state_size(), 0.0);  // one point's worth for two points
  EXPECT_THROW(m.update(PointSpan{f, s, c, state, 0.0}), std::invalid_argument);
  EXPECT_TRUE(std::isnan(m.strain_energy_density(Mat3::Identity())));
}

// ---------------------------------------------------------------- Mie-Gruneisen EOS

// Copper (Steinberg's table as used in hydrocodes: c0 = 3940 m/s, s = 1.49,
// Gamma0 = 2.02).
MieGruneisen eos_copper() { return MieGruneisen({8930, 3940, 1.49, 2.02}); }

TEST(MieGruneisen, OnTheHugoniotThePressureIsRankineHugoniot) {
  const MieGruneisen eos = eos_copper();
  const auto& q = eos.params();
  for (double up : {1.0, 100.0, 500.0, 1000.0, 2000.0}) {
    // Jump conditions from rest: mass rho0 Us = rho (Us - up), momentum
    // p = rho0 Us up, energy e = up^2 / 2 per unit mass (p0 = e0 = 0).
    const double us = q.c0 + q.s * up;
    const double rho = q.rho0 * us / (us - up);
    const double p = q.rho0 * us * up;
    const double energy = q.rho0 * 0.5 * up * up;  // per unit reference volume
    // The roundings of rho and of rho0 / rho (1.1e-16 each) are amplified
    // by 1 / eta in eta = 1 - rho0 / rho = up / Us: 7e-13 measured at
    // up = 1 m/s (eta = 2.5e-4). Tolerance 1e-15 / eta + 1e-14 relative
    // (4e-12 there, 6x the worst case).
    const double tol = (1e-15 * us / up + 1e-14) * p;
    EXPECT_NEAR(eos.hugoniot_pressure(rho), p, tol) << up;
    EXPECT_NEAR(eos.pressure(rho, energy), p, tol) << up;
  }
}

TEST(MieGruneisen, ReferenceStateAndLimits) {
  const MieGruneisen eos = eos_copper();
  const auto& q = eos.params();
  const double k = q.rho0 * q.c0 * q.c0;
  EXPECT_EQ(eos.pressure(q.rho0, 0.0), 0.0);
  EXPECT_NEAR(eos.sound_speed(q.rho0, 0.0), q.c0, 1e-15 * q.c0);  // one rounding of sqrt
  // Energy at fixed density adds Gamma0 E (linear in E; rounding of the sum).
  EXPECT_NEAR(eos.pressure(1.1 * q.rho0, 1e9) - eos.pressure(1.1 * q.rho0, 0.0), q.gamma0 * 1e9,
              1e-15 * eos.pressure(1.1 * q.rho0, 1e9));
  // Tension: the linear branch rho0 c0^2 eta (1 - Gamma0 eta / 2), rounding only.
  const double rho = 0.99 * q.rho0, eta = 1 - q.rho0 / rho;
  EXPECT_NEAR(eos.pressure(rho, 0.0), k * eta * (1 - 0.5 * q.gamma0 * eta),
              1e-14 * k * std::abs(eta));
  // Past the limiting compression eta = 1/s: NaN, not a clamped number.
  const double rho_lim = q.rho0 / (1 - 1 / q.s);
  EXPECT_TRUE(std::isnan(eos.pressure(1.01 * rho_lim, 0.0)));
  EXPECT_TRUE(std::isnan(eos.sound_speed(1.01 * rho_lim, 0.0)));
}

TEST(MieGruneisen, SoundSpeedIsTheIsentropicDerivative) {
  const MieGruneisen eos = eos_copper();
  const auto& q = eos.params();
  // Not at rho = rho0 itself: p is C1 there, not C2 (the tension branch is
  // linear), so a central difference across it is only O(h) accurate; the
  // value there is checked against c0 in ReferenceStateAndLimits.
  for (double ratio : {0.95, 1.02, 1.1, 1.3, 1.6}) {
    for (double energy : {0.0, 1e8, 1e9}) {
      const double rho = ratio * q.rho0;
      // dp/drho along the isentrope dE = rho0 p / rho^2 drho, by central
      // differences with h = 1e-5 rho: truncation ~ (h / rho)^2 = 1e-10 of
      // c^2, cancellation ~ 1e-16 p / (h c^2 / rho) ~ 1e-11 of it; 1e-7 is
      // a wide margin (dropping the Gamma0 p term is a 1e-2 error or more).
      const double h = 1e-5 * rho;
      const double dE = q.rho0 * eos.pressure(rho, energy) / (rho * rho) * h;
      const double c2 =
          (eos.pressure(rho + h, energy + dE) - eos.pressure(rho - h, energy - dE)) / (2 * h);
      const double c = eos.sound_speed(rho, energy);
      EXPECT_NEAR(c * c, c2, 1e-7 * c2) << ratio << " " << energy;
    }
  }
}

TEST(MieGruneisen, RejectsBadParameters) {
  expect_rejects([] { return MieGruneisen({0, 3940, 1.49, 2.02}); }, "rho0");
  expect_rejects([] { return MieGruneisen({8930, -1, 1.49, 2.02}); }, "c0");
  expect_rejects([] { return MieGruneisen({8930, 3940, -1, 2.02}); }, "s");
  expect_rejects([] { return MieGruneisen({8930, 3940, 1.49, std::nan("")}); }, "gamma0");
}

// ------------------------------------------- plasticity with the EOS pressure

J2Plasticity copper_with_eos() {
  J2PlasticityParams p{kRho, kE, kNu, kYield, kH};
  p.eos = MieGruneisenParams{0, 3940, 1.49, 2.02};  // rho0 0: the density
  return J2Plasticity(p);
}

// One point's update with the work of the step given.
template <class M>
Vec6 eos_step(const M& m, std::vector<double>& state, const Mat3& F, const PointWork& w,
              double& c) {
  Mat3 f[1] = {F};
  Vec6 s[1] = {Vec6::Zero()};
  double cc[1] = {0};
  PointWork work[1] = {w};
  m.update(PointSpan{f, s, cc, state, 1e-8, work});
  c = cc[0];
  return s[0];
}

TEST(PlasticityWithEos, ReferenceStateStateSizeAndWaveSpeed) {
  const J2Plasticity m = copper_with_eos();
  ASSERT_TRUE(m.eos().has_value());
  EXPECT_EQ(m.eos()->params().rho0, kRho);
  EXPECT_EQ(m.state_size(), J2Plasticity::kStateSize + 1);
  // At F = I with no work: no stress, no energy, and the dilatational speed
  // of the EOS bulk modulus, sqrt((rho0 c0^2 + 4/3 mu) / rho0) (one
  // rounding of each operation: 1e-15).
  std::vector<double> state(m.state_size(), 0.0);
  double c = 0;
  const Vec6 s = eos_step(m, state, Mat3::Identity(), PointWork{}, c);
  EXPECT_EQ(s.norm(), 0.0);
  EXPECT_EQ(m.internal_energy(state, 0), 0.0);
  const double expect = std::sqrt((kRho * 3940.0 * 3940.0 + 4.0 / 3.0 * m.shear_modulus()) / kRho);
  EXPECT_NEAR(c, expect, 1e-15 * expect);
  EXPECT_NEAR(m.reference_wave_speed(), expect, 1e-15 * expect);
  // Johnson-Cook takes the same eos, one state slot more.
  JohnsonCookParams jp = jc_copper();
  jp.eos = MieGruneisenParams{jp.density, 3940, 1.49, 2.02};
  const JohnsonCook jc(jp);
  EXPECT_EQ(jc.state_size(), JohnsonCook::kStateSize + 1);
  // A rho0 other than the density is refused, naming it.
  J2PlasticityParams bad{kRho, kE, kNu, kYield, kH};
  bad.eos = MieGruneisenParams{7800, 3940, 1.49, 2.02};
  expect_rejects([&] { return J2Plasticity(bad); }, "eos.rho0");
}

// The new stress is dev(J2) - p I with p the EOS pressure at the new energy,
// and the new energy is the old one plus the work of the step done by that
// same stress (the implicit p dV term of plasticity.cpp): both to rounding.
TEST(PlasticityWithEos, PressureIsTheEosAtTheEnergyOfItsOwnWork) {
  const J2Plasticity m = copper_with_eos();
  const J2Plasticity plain = copper();
  const MieGruneisen& eos = *m.eos();
  // 8% uniaxial compression with a little shear (plastic: q >> yield).
  Mat3 F = diag(1.0, 1.0, 0.92);
  F(0, 2) = 0.01;
  for (const auto& [E0, known, dz] : {std::tuple{0.0, 0.0, -0.004}, std::tuple{2e8, 5e6, -0.004},
                                      std::tuple{1e9, -3e6, 0.002}}) {
    std::vector<double> state(m.state_size(), 0.0), plain_state(plain.state_size(), 0.0);
    state[J2Plasticity::kInternalEnergy] = E0;
    PointWork w;
    w.known = known;
    w.strain << 1e-5, -2e-5, dz, 3e-4, 0, -1e-5;
    double c = 0, c_plain = 0;
    const Vec6 s = eos_step(m, state, F, w, c);
    const Vec6 sp = eos_step(plain, plain_state, F, PointWork{}, c_plain);
    const double E = m.internal_energy(state, 0);
    const double J = F.determinant();
    const double p = -(s[0] + s[1] + s[2]) / 3.0;
    // Pressures are ~1e10 Pa; rounding ~1e-15 of that per operation.
    EXPECT_NEAR(p, eos.pressure(kRho / J, E), 1e-12 * std::abs(p));
    EXPECT_NEAR(E, E0 + known + s.dot(w.strain), 1e-12 * std::max(std::abs(E), 1e6));
    // The deviator is J2's (same F, same virgin history): the EOS changes the
    // pressure only.
    const double pp = -(sp[0] + sp[1] + sp[2]) / 3.0;
    for (int k = 0; k < 6; ++k)
      EXPECT_NEAR(s[k] + (k < 3 ? p : 0.0), sp[k] + (k < 3 ? pp : 0.0), 1e-9 * kYield) << k;
    EXPECT_EQ(m.equivalent_plastic_strain(state, 0), plain.equivalent_plastic_strain(plain_state, 0));
    // The wave speed bound is at least the EOS bulk sound speed and at most
    // ~ sqrt(c_b^2 + 4/3 mu / rho) plus the bound's slack on the shear terms.
    const double cb = eos.sound_speed(kRho / J, E);
    EXPECT_GT(c, cb);
    EXPECT_LT(c, 1.2 * std::sqrt(cb * cb + 4.0 / 3.0 * m.shear_modulus() * J / kRho));
  }
}

// Johnson-Cook with the same EOS: with a purely volumetric work increment
// (strain = a I, on which any deviator does no work) the energy and so the
// pressure are J2's, whatever its flow stress; the deviators differ.
TEST(PlasticityWithEos, JohnsonCookTakesTheSamePressure) {
  const J2Plasticity j2 = copper_with_eos();
  JohnsonCookParams jp = jc_copper();
  jp.density = kRho;
  jp.eos = MieGruneisenParams{kRho, 3940, 1.49, 2.02};
  const JohnsonCook jc(jp);
  std::vector<double> s2(j2.state_size(), 0.0), sj(jc.state_size(), 0.0);
  s2[J2Plasticity::kInternalEnergy] = sj[JohnsonCook::kInternalEnergy] = 3e8;
  PointWork w;
  w.known = 2e6;
  w.strain << -0.003, -0.003, -0.003, 0, 0, 0;
  const Mat3 F = diag(1.0, 1.0, 0.9);
  double c2 = 0, cj = 0;
  const Vec6 a = eos_step(j2, s2, F, w, c2);
  const Vec6 b = eos_step(jc, sj, F, w, cj);
  const double pa = -(a[0] + a[1] + a[2]) / 3.0, pb = -(b[0] + b[1] + b[2]) / 3.0;
  EXPECT_NEAR(pa, pb, 1e-13 * pa);  // the deviator's trace is rounding only
  EXPECT_NEAR(j2.internal_energy(s2, 0), jc.internal_energy(sj, 0), 1e-6);
  EXPECT_NEAR(pb, j2.eos()->pressure(kRho / F.determinant(), jc.internal_energy(sj, 0)),
              1e-12 * pb);
  EXPECT_GT(std::abs((a[2] - a[0]) - (b[2] - b[0])), 1e6);  // different flow stresses
}

TEST(PlasticityWithEos, RefusesMissingWorkAndStopsPastTheLimitingCompression) {
  const J2Plasticity m = copper_with_eos();
  std::vector<double> state(m.state_size(), 0.0);
  Mat3 f[1] = {Mat3::Identity()};
  Vec6 s[1];
  double c[1];
  EXPECT_THROW(m.update(PointSpan{f, s, c, state, 1e-8}), std::invalid_argument);
  // J = 0.3 < 1 - 1 / s: no Hugoniot state there, NaN stress and speed.
  double cc = 0;
  const Vec6 nan_s = eos_step(m, state, diag(1.0, 1.0, 0.3), PointWork{}, cc);
  EXPECT_TRUE(std::isnan(nan_s[2]));
  EXPECT_TRUE(std::isnan(cc));
}

// ---------------------------------------------------------------- hypoelastic formulation

J2Plasticity hypo_copper() {
  J2PlasticityParams p{kRho, kE, kNu, kYield, kH};
  p.formulation = PlasticFormulation::hypoelastic;
  return J2Plasticity(p);
}

// Uniaxial stress along fixed axes: the hypoelastic form integrates the
// strain increment sym(G) on the mid-step configuration, the midpoint rule
// for d ln l = dl / l, and returns on the Cauchy stress with the moduli of
// the log-strain closed form above, so sigma_hypo = tau of that form but
// for the midpoint rule: per step (d e)^3 / 12 of log strain, over n steps
// n (d e)^3 / 12, relative to e = n d e that is (d e)^2 / 12 = 8.3e-8 at
// d e = 1e-3. Measured 8.33e-8. Bound 1.2e-7; G on the start configuration
// instead of the mid-step one would be d e / 2 = 5e-4, a wrong modulus 1e-2.
TEST(Hypoelastic, UniaxialStressIsTheBilinearClosedFormToTheMidpointRule) {
  const J2Plasticity m = hypo_copper();
  EXPECT_EQ(m.state_size(), J2Plasticity::kStateSize + kHypoelasticShift);
  for (double e_end : {0.3, -0.3}) {
    const UniaxialRun<J2Plasticity> r = run_uniaxial(m, ramp(0, e_end, 300), 1e-7);
    double worst = 0;
    for (std::size_t k = 0; k < r.e.size(); ++k) {
      const double tau = bilinear_tau(r.e[k]);
      worst = std::max(worst, std::abs(r.sigma[k][0] - tau) / std::abs(tau));
      // eps_p from the shifted slot: the closed form's e - tau / E, to the
      // midpoint rule's absolute log-strain error, n (d e)^3 / 12 = 2.5e-8
      // at the end (bound 3e-8).
      const double eps_p = std::max(0.0, std::abs(r.e[k]) - std::abs(tau) / kE);
      EXPECT_NEAR(r.eps_p[k], eps_p, 3e-8) << "step " << k;
    }
    std::printf("hypoelastic uniaxial to e = %+.1f: max |sigma - tau| / |tau| = %.2e\n", e_end,
                worst);
    EXPECT_LT(worst, 1.2e-7);
  }
}

// Hughes & Winget: for a rigid rotation F1 = Q F0 the step's G is the
// Cayley form of Q exactly, so R = Q and d eps = 0: the stress rotates as
// Q sigma Q^T, to rounding (1e-15 relative per step; 1e-12 over the 9
// steps of 10 degrees leaves a 100x margin), and nothing yields.
TEST(Hypoelastic, RigidRotationRotatesTheStressExactly) {
  const J2Plasticity m = hypo_copper();
  Point<J2Plasticity> p(m);
  const Mat3 U = diag(1.002, 0.9995, 1.0);  // elastic: 234 MPa of axial stress
  p.step(U, 1e-7);
  const Mat3 s0 = from_voigt(p.stress);
  for (int k = 1; k <= 9; ++k) {
    const Mat3 Q = rotation(Eigen::Vector3d(1, 2, 3), k * M_PI / 18);
    p.step(Q * U, 1e-7);
    const Mat3 expected = Q * s0 * Q.transpose();
    EXPECT_LT((from_voigt(p.stress) - expected).norm(), 1e-12 * s0.norm()) << "step " << k;
  }
  EXPECT_EQ(p.eps_p(), 0.0);
}

TEST(Hypoelastic, RefusesAnEquationOfState) {
  J2PlasticityParams p{kRho, kE, kNu, kYield, kH, MieGruneisenParams{kRho, 3940, 1.49, 2.0}};
  p.formulation = PlasticFormulation::hypoelastic;
  EXPECT_THROW(J2Plasticity{p}, std::invalid_argument);
}

}  // namespace
}  // namespace impact::materials
