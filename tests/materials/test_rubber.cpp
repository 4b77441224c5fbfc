// Over 500 lines: one law (or family) per file, with the helpers its closed
// forms, finite-difference and wave-speed checks share; the sections below
// (one per property) are the unit of reading.
// Tests of the rubber models (materials/rubber.hpp): Mooney-Rivlin and Ogden.
// Closed forms in uniaxial stress (compressible, exact; and the classical
// incompressible limits), stress against the energy by finite differences,
// the Ogden form of Mooney-Rivlin, Mooney-Rivlin with c01 = 0 against the
// library's NeoHookean, objectivity, small-strain limit, repeated stretches,
// the wave-speed bound against a sampled acoustic tensor, bad parameters,
// span handling.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "material.hpp"
#include "rubber.hpp"

namespace impact::materials {
namespace {

// Rubber-like constants (SI). Mooney-Rivlin: a typical filled-rubber fit,
// mu0 = 2 (c10 + c01) = 0.8 MPa. Ogden: Ogden's 1972 three-term fit to
// Treloar's data, mu0 = 1/2 sum mu_p alpha_p = 0.4225 MPa.
constexpr double kRho = 1100;
constexpr double kC10 = 0.3e6, kC01 = 0.1e6;
const std::vector<double> kOgdenMu = {0.63e6, 0.0012e6, -0.01e6};
const std::vector<double> kOgdenAlpha = {1.3, 5.0, -2.0};
constexpr double kMuMR = 2 * (kC10 + kC01);
constexpr double kMuOgden = 0.5 * (0.63e6 * 1.3 + 0.0012e6 * 5.0 + 0.01e6 * 2.0);

// bulk / mu0 = 10 where the isochoric response must be visible (energy,
// wave speed), 1e4 for the incompressible limit.
MooneyRivlin mooney_rivlin(double bulk_over_mu = 10) {
  return MooneyRivlin({kRho, kC10, kC01, bulk_over_mu * kMuMR});
}
Ogden ogden(double bulk_over_mu = 10) {
  return Ogden({kRho, kOgdenMu, kOgdenAlpha, bulk_over_mu * kMuOgden});
}
// Mooney-Rivlin written as a two-term Ogden model.
Ogden ogden_as_mooney_rivlin(double bulk_over_mu = 10) {
  return Ogden({kRho, {2 * kC10, -2 * kC01}, {2, -2}, bulk_over_mu * kMuMR});
}

struct Result {
  Mat3 sigma;
  double c;
};
template <class M>
Result evaluate(const M& m, const Mat3& F) {
  Mat3 f[1] = {F};
  Vec6 s[1] = {Vec6::Zero()};
  double c[1] = {0};
  m.update(PointSpan{f, s, c, {}, 1e-7});
  return {from_voigt(s[0]), c[0]};
}
template <class M>
Mat3 cauchy(const M& m, const Mat3& F) {
  return evaluate(m, F).sigma;
}

Mat3 rotation(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}
Mat3 diag(double a, double b, double c) { return Eigen::Vector3d(a, b, c).asDiagonal(); }

// Moderate to large deformations (all with J > 0), as in test_material.cpp,
// plus a stretch of 2.5 for the rubber range.
std::vector<Mat3> deformations() {
  std::vector<Mat3> out;
  const Mat3 R = rotation({1, 2, 3}, 0.7);
  out.push_back(R * diag(0.6, 1.05, 1.05) * R.transpose());  // compression, two equal stretches
  out.push_back(diag(1.5, 0.9, 0.85));                       // tension
  Mat3 shear = Mat3::Identity();
  shear(0, 1) = 0.8;  // simple shear
  out.push_back(shear);
  out.push_back(R * diag(0.5, 0.7, 0.9) * R.transpose());    // strong compression
  out.push_back(R * diag(2.5, 0.65, 0.62) * R.transpose());  // large tension, near isochoric
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  for (int k = 0; k < 4; ++k) {
    Mat3 F = Mat3::Identity();
    for (int i = 0; i < 9; ++i) F(i / 3, i % 3) += u(gen);
    out.push_back(rotation({1, -1, 0.5}, 1.1 * k) * F);
  }
  return out;
}

// Root of an increasing function on [lo, hi] by bisection to the last bit.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// ---------------------------------------------------------------- parameters

template <class M, class P>
void expect_rejected(const P& p, const std::string& name) {
  try {
    M m(p);
    ADD_FAILURE() << name << " accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(Parameters, MooneyRivlinRejectsBadValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  using MR = MooneyRivlin;
  for (double rho : {0.0, -1.0, nan, inf})
    expect_rejected<MR>(MooneyRivlinParams{rho, kC10, kC01, 1e9}, "density");
  for (double c : {-1.0, nan, inf}) {
    expect_rejected<MR>(MooneyRivlinParams{kRho, c, kC01, 1e9}, "c10");
    expect_rejected<MR>(MooneyRivlinParams{kRho, kC10, c, 1e9}, "c01");
  }
  expect_rejected<MR>(MooneyRivlinParams{kRho, 0, 0, 1e9}, "c10 + c01");
  for (double k : {0.0, -1e9, nan, inf})
    expect_rejected<MR>(MooneyRivlinParams{kRho, kC10, kC01, k}, "bulk");
  // Accepted: either coefficient zero (c01 = 0 is neo-Hookean).
  EXPECT_NO_THROW(MR({kRho, kC10, 0, 1e9}));
  EXPECT_NO_THROW(MR({kRho, 0, kC01, 1e9}));
}

TEST(Parameters, OgdenRejectsBadValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto params = [](std::vector<double> mu, std::vector<double> alpha) {
    return OgdenParams{kRho, std::move(mu), std::move(alpha), 1e9};
  };
  for (double rho : {0.0, -1.0, nan, inf})
    expect_rejected<Ogden>(OgdenParams{rho, kOgdenMu, kOgdenAlpha, 1e9}, "density");
  for (double k : {0.0, -1e9, nan, inf})
    expect_rejected<Ogden>(OgdenParams{kRho, kOgdenMu, kOgdenAlpha, k}, "bulk");
  // Term counts: mu and alpha must match, 1 to 3.
  expect_rejected<Ogden>(params({}, {}), "mu and alpha");
  expect_rejected<Ogden>(params({1e6}, {2, 3}), "mu and alpha");
  expect_rejected<Ogden>(params({1e6, 1e6, 1e6, 1e6}, {1, 2, 3, 4}), "mu and alpha");
  // alpha = 0 (mu / alpha undefined), non-finite values.
  expect_rejected<Ogden>(params({1e6, 1e6}, {2, 0}), "alpha[1]");
  expect_rejected<Ogden>(params({1e6}, {nan}), "alpha[0]");
  expect_rejected<Ogden>(params({nan}, {2}), "mu[0]");
  expect_rejected<Ogden>(params({1e6, inf}, {2, 2}), "mu[1]");
  // Ogden's stability condition mu_p alpha_p > 0, term by term, even when
  // mu0 > 0 overall; mu_p = 0 is refused (the term must be left out).
  expect_rejected<Ogden>(params({1e6, 1e5}, {2, -2}), "mu[1] * alpha[1]");
  expect_rejected<Ogden>(params({-1e6}, {2}), "mu[0] * alpha[0]");
  expect_rejected<Ogden>(params({1e6, 0}, {2, 4}), "mu[1] * alpha[1]");
  EXPECT_NO_THROW(Ogden(params({1e6, -1e5}, {2, -2})));
  EXPECT_NO_THROW(ogden());
}

TEST(Parameters, ModuliAndAccessors) {
  const MooneyRivlin mr = mooney_rivlin();
  EXPECT_EQ(mr.density(), kRho);
  EXPECT_EQ(mr.state_size(), 0);
  EXPECT_EQ(mr.shear_modulus(), kMuMR);  // 2 (0.3e6 + 0.1e6): exact in binary
  EXPECT_EQ(mr.bulk_modulus(), 10 * kMuMR);
  const Ogden o = ogden();
  EXPECT_EQ(o.terms(), 3);
  EXPECT_EQ(o.state_size(), 0);
  EXPECT_EQ(o.mu(2), -0.01e6);
  EXPECT_EQ(o.alpha(1), 5.0);
  // mu0 = 1/2 sum mu_p alpha_p, a few roundings.
  EXPECT_NEAR(o.shear_modulus(), 0.4225e6, 1e-15 * 0.4225e6);
  EXPECT_NEAR(o.shear_modulus(), kMuOgden, 1e-15 * kMuOgden);
  EXPECT_NEAR(ogden_as_mooney_rivlin().shear_modulus(), kMuMR, 1e-15 * kMuMR);
}

// ---------------------------------------------------------------- F = I, rotations

template <class M>
void check_unstressed(const M& m) {
  const double scale = m.bulk_modulus() + 4.0 / 3.0 * m.shear_modulus();
  // Exact: H = F - I = 0 (and b - I = 0 exactly for the rotation by 90
  // degrees about z), so every stress term is a product with zero.
  EXPECT_EQ(cauchy(m, Mat3::Identity()), Mat3::Zero());
  EXPECT_EQ(m.strain_energy_density(Mat3::Identity()), 0.0);
  Mat3 Rz;
  Rz << 0, -1, 0,  //
      1, 0, 0,     //
      0, 0, 1;
  EXPECT_EQ(cauchy(m, Rz), Mat3::Zero());
  // Oblique axis: R R^T = I + O(1e-16), so the stress is the modulus times
  // a few 1e-16 (as for the models in test_material.cpp).
  const Mat3 R = rotation({1, 2, 3}, std::numbers::pi / 2);
  EXPECT_LT(cauchy(m, R).norm(), 1e-14 * scale);
  EXPECT_LT(std::abs(m.strain_energy_density(R)), 1e-15 * scale);
  const double c0 = m.reference_wave_speed();
  EXPECT_NEAR(evaluate(m, R).c, c0, 1e-14 * c0);
}

TEST(Stress, ZeroAtIdentityAndUnderRotation) {
  check_unstressed(mooney_rivlin());
  check_unstressed(mooney_rivlin(1e4));
  check_unstressed(ogden());
  check_unstressed(ogden(1e4));
  check_unstressed(ogden_as_mooney_rivlin());
}

// ---------------------------------------------------------------- small strain

// Linear elasticity with mu0 and bulk: sigma = bulk tr(eps) I + 2 mu0 dev(eps).
template <class M>
Mat3 linear_stress(const M& m, const Mat3& F) {
  const Mat3 H = F - Mat3::Identity();  // exact (Sterbenz)
  const Mat3 eps = 0.5 * (H + H.transpose());
  const Mat3 dev = eps - eps.trace() / 3 * Mat3::Identity();
  return m.bulk_modulus() * eps.trace() * Mat3::Identity() + 2 * m.shear_modulus() * dev;
}

// The departure from linear elasticity is second order in the strain, with
// the largest modulus as its scale: e.g. in pure shear J - 1 = -gamma^2/4,
// so sigma_xx = -bulk gamma^2/4, which for bulk/mu0 = 1e3 is 1e-3 of the
// shear stress at gamma = 1e-6. So the stress is checked to
// 20 (bulk + 4/3 mu0) eps^2 and the energy to 20 (bulk + 4/3 mu0) eps^3
// (measured at most 5.3 eps^2 and 2.5 eps^3 here, the random strains having
// components up to eps); a wrong shear modulus would be an error of
// mu0 eps, 50 times the tolerance even at bulk/mu0 = 1e3.
constexpr double kSmall = 1e-6;

template <class M>
void check_small_strain(const M& m) {
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(-kSmall, kSmall);
  std::vector<Mat3> Fs;
  Mat3 F = Mat3::Identity();
  F(0, 0) += kSmall;  // uniaxial strain
  Fs.push_back(F);
  F = Mat3::Identity();
  F(0, 1) = F(1, 0) = kSmall / 2;  // pure shear
  Fs.push_back(F);
  for (int k = 0; k < 20; ++k) {
    Mat3 eps;
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) eps(i, j) = eps(j, i) = u(gen);
    Fs.push_back(Mat3::Identity() + eps);
  }
  const double scale = m.bulk_modulus() + 4.0 / 3.0 * m.shear_modulus();
  double worst_s = 0, worst_w = 0;
  for (const Mat3& G : Fs) {
    const Mat3 lin = linear_stress(m, G);
    const double ds = (cauchy(m, G) - lin).norm();
    EXPECT_LT(ds, 20 * scale * kSmall * kSmall) << G;
    // The energy against 1/2 sigma_lin : eps. (Mooney-Rivlin forms
    // I1bar - 3 from first-order terms that cancel, as NeoHookean, which
    // costs ~1e-16 / eps = 1e-10 relative: far below this tolerance.)
    const Mat3 H = G - Mat3::Identity();
    const double w_lin = 0.5 * (lin.array() * (0.5 * (H + H.transpose())).array()).sum();
    const double dw = std::abs(m.strain_energy_density(G) - w_lin);
    EXPECT_LT(dw, 20 * scale * kSmall * kSmall * kSmall) << G;
    worst_s = std::max(worst_s, ds / (scale * kSmall * kSmall));
    worst_w = std::max(worst_w, dw / (scale * kSmall * kSmall * kSmall));
  }
  std::printf("  deviation / (bulk + 4/3 mu0): stress %.3f eps^2, energy %.3f eps^3\n", worst_s,
              worst_w);
  // And the shear modulus itself, on its own: sigma_xy = mu0 gamma to O(gamma).
  const double sxy = cauchy(m, Fs[1])(0, 1);
  EXPECT_NEAR(sxy, m.shear_modulus() * kSmall, 10 * kSmall * m.shear_modulus() * kSmall);
}

TEST(SmallStrain, IsLinearElasticityWithMu0AndBulk) {
  check_small_strain(mooney_rivlin());
  check_small_strain(mooney_rivlin(1e3));
  check_small_strain(ogden());
  check_small_strain(ogden(1e3));
}

// ---------------------------------------------------------------- objectivity

template <class M>
void check_objectivity(const M& m) {
  const Mat3 R = rotation({0.3, -1, 2}, 2.5);  // 143 degrees
  for (const Mat3& F : deformations()) {
    const Result a = evaluate(m, R * F), b = evaluate(m, F);
    // Rounding only: Jacobi is accurate to ~1e-15 of |b - I|, the products
    // with R round at 1e-16 (measured at most 6.5e-15); 1e-13 as in
    // test_material.cpp.
    EXPECT_LT((a.sigma - R * b.sigma * R.transpose()).norm(), 1e-13 * b.sigma.norm());
    EXPECT_NEAR(a.c, b.c, 1e-13 * b.c);
    EXPECT_NEAR(m.strain_energy_density(R * F), m.strain_energy_density(F),
                1e-13 * m.strain_energy_density(F));
  }
}

TEST(Objectivity, StressRotatesWithTheBody) {
  check_objectivity(mooney_rivlin());
  check_objectivity(ogden());
}

// ---------------------------------------------------------------- energy consistency

template <class M>
Mat3 piola_from_energy(const M& m, const Mat3& F, double step) {
  Mat3 P;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Mat3 Fp = F, Fm = F;
      Fp(i, j) += step;
      Fm(i, j) -= step;
      P(i, j) = (m.strain_energy_density(Fp) - m.strain_energy_density(Fm)) / (2 * step);
    }
  return P;
}

template <class M>
void check_energy_derivative(const M& m) {
  for (const Mat3& F : deformations()) {
    // sigma = P F^T / J with P = dW/dF by central differences, step 1e-6:
    // truncation ~ step^2 W''' ~ 1e-12 of the moduli, cancellation ~ 1e-16
    // W / step ~ 1e-10 of them; the stresses are ~0.1 of the moduli, so 1e-7
    // relative is a 100x margin (measured at most 2e-9). A wrong term (a
    // missing J power, the sign of the c01 term, a wrong deviator) is O(1).
    const Mat3 P = piola_from_energy(m, F, 1e-6);
    const Mat3 sigma_fd = P * F.transpose() / F.determinant();
    const Mat3 sigma = cauchy(m, F);
    EXPECT_LT((sigma - sigma_fd).norm(), 1e-7 * sigma.norm()) << F;
    EXPECT_GT(m.strain_energy_density(F), 0) << F;
  }
}

TEST(Energy, CauchyStressIsTheDerivativeOfTheEnergy) {
  check_energy_derivative(mooney_rivlin());
  check_energy_derivative(mooney_rivlin(1e3));
  check_energy_derivative(MooneyRivlin({kRho, 0, kC01, 10 * kC01}));  // the c01 term alone
  check_energy_derivative(ogden());
  check_energy_derivative(ogden(1e3));
  check_energy_derivative(Ogden({kRho, {-3e5}, {-4.0}, 5e6}));  // a negative exponent alone
}

// ---------------------------------------------------------------- Ogden form of Mooney-Rivlin

TEST(Equivalence, OgdenWithAlpha2AndMinus2IsMooneyRivlin) {
  for (double k : {10.0, 1e4}) {
    const MooneyRivlin mr = mooney_rivlin(k);
    const Ogden og = ogden_as_mooney_rivlin(k);
    std::vector<Mat3> Fs = deformations();
    Fs.push_back(diag(1.3, 1.3, 1.3));  // three equal stretches
    for (const Mat3& F : Fs) {
      const Result a = evaluate(mr, F), b = evaluate(og, F);
      // Two different evaluations of the same function: invariants and
      // A^2 against Jacobi eigenvalues and expm1; rounding of each ~1e-15
      // relative (measured at most 7e-16 for the stress, 1.1e-15 for the
      // energy).
      EXPECT_LT((a.sigma - b.sigma).norm(), 1e-13 * a.sigma.norm()) << F;
      const double wa = mr.strain_energy_density(F), wb = og.strain_energy_density(F);
      EXPECT_NEAR(wa, wb, 1e-13 * wa) << F;
      // The Mooney-Rivlin wave speed replaces the principal values in the
      // Ogden-form bound by invariant bounds on them, so it is never lower
      // (measured 1.00 to 1.08 times it).
      EXPECT_GE(a.c, b.c * (1 - 1e-14)) << F;
    }
    const double c0 = mr.reference_wave_speed();
    EXPECT_NEAR(evaluate(mr, Mat3::Identity()).c, c0, 1e-15 * c0);
    EXPECT_NEAR(evaluate(og, Mat3::Identity()).c, c0, 1e-15 * c0);
  }
}

TEST(Equivalence, MooneyRivlinWithoutC01IsTheNeoHookean) {
  const NeoHookean nh({kRho, 10e6, 0.45});
  const double mu = nh.shear_modulus(), kappa = nh.bulk_modulus();
  const MooneyRivlin mr({kRho, mu / 2, 0, kappa});
  EXPECT_NEAR(mr.shear_modulus(), mu, 1e-15 * mu);
  for (const Mat3& F : deformations()) {
    Mat3 f[1] = {F};
    Vec6 s[1];
    double c[1];
    nh.update(PointSpan{f, s, c, {}, 0});
    const Result a = evaluate(mr, F);
    // The same formula (sigma = mu J^(-5/3) dev A + kappa (J - 1) I) with
    // the same roundings (mu = 2 (mu/2) exactly): measured bitwise equal;
    // 1e-14 allows a compiler to reassociate differently.
    EXPECT_LT((a.sigma - from_voigt(s[0])).norm(), 1e-14 * a.sigma.norm()) << F;
    EXPECT_NEAR(mr.strain_energy_density(F), nh.strain_energy_density(F),
                1e-14 * nh.strain_energy_density(F));
    // The same invariant bound, tightened by the bbar^-1 bounds: not higher
    // (measured 0.994 to 1.000 times NeoHookean's).
    EXPECT_LE(a.c, c[0] * (1 + 1e-14)) << F;
  }
}

// ---------------------------------------------------------------- uniaxial closed forms

// Closed-form principal Cauchy stresses of F = diag(s, t, t), written
// independently of rubber.cpp (from bbar = J^(-2/3) diag(s^2, t^2, t^2)).
struct Principal {
  double xx, yy;
};
Principal mooney_rivlin_diag(double c10, double c01, double kappa, double s, double t) {
  const double J = s * t * t, j23 = std::cbrt(J) * std::cbrt(J);
  const double xs = s * s / j23, xt = t * t / j23;  // eigenvalues of bbar
  const double zs = 1 / xs, zt = 1 / xt;            // of bbar^-1
  const double i1 = xs + 2 * xt, i2 = zs + 2 * zt;
  auto sig = [&](double x, double z) {
    return 2 / J * (c10 * (x - i1 / 3) - c01 * (z - i2 / 3)) + kappa * (J - 1);
  };
  return {sig(xs, zs), sig(xt, zt)};
}
Principal ogden_diag(const std::vector<double>& mu, const std::vector<double>& alpha, double kappa,
                     double s, double t) {
  const double J = s * t * t, jm13 = 1 / std::cbrt(J);
  Principal r{kappa * (J - 1), kappa * (J - 1)};
  for (std::size_t p = 0; p < mu.size(); ++p) {
    const double ys = std::pow(s * jm13, alpha[p]), yt = std::pow(t * jm13, alpha[p]);
    const double mean = (ys + 2 * yt) / 3;
    r.xx += mu[p] * (ys - mean) / J;
    r.yy += mu[p] * (yt - mean) / J;
  }
  return r;
}

const std::vector<double> kStretches = {0.5, 0.8, 1.2, 2.0, 3.0};

TEST(ClosedForm, CompressibleUniaxialStress) {
  // The lateral stretch t with sigma_yy = 0 from the closed form, then the
  // material's stress at diag(s, t, t): sigma_yy = sigma_zz = 0 and sigma_xx
  // as the closed form, to rounding. The sum of terms of size bulk |J - 1|
  // ~ mu0 cancels in sigma_yy, so ~1e-15 mu0 (pow/cbrt/expm1 roundings;
  // measured at most 5e-15 mu0); 1e-12 mu0 leaves margin.
  const MooneyRivlin mr = mooney_rivlin();
  const Ogden og = ogden();
  for (double s : kStretches) {
    {
      const double k = mr.bulk_modulus();
      const double t =
          bisect([&](double t) { return mooney_rivlin_diag(kC10, kC01, k, s, t).yy; }, 0.1, 10);
      const Mat3 sigma = cauchy(mr, diag(s, t, t));
      EXPECT_NEAR(sigma(0, 0), mooney_rivlin_diag(kC10, kC01, k, s, t).xx, 1e-12 * kMuMR);
      EXPECT_NEAR(sigma(1, 1), 0, 1e-12 * kMuMR);
      EXPECT_NEAR(sigma(2, 2), 0, 1e-12 * kMuMR);
    }
    {
      const double k = og.bulk_modulus();
      const double t =
          bisect([&](double t) { return ogden_diag(kOgdenMu, kOgdenAlpha, k, s, t).yy; }, 0.1, 10);
      const Mat3 sigma = cauchy(og, diag(s, t, t));
      EXPECT_NEAR(sigma(0, 0), ogden_diag(kOgdenMu, kOgdenAlpha, k, s, t).xx, 1e-12 * kMuOgden);
      EXPECT_NEAR(sigma(1, 1), 0, 1e-12 * kMuOgden);
      EXPECT_NEAR(sigma(2, 2), 0, 1e-12 * kMuOgden);
      // Rotated: two equal stretches in a general frame, the case that needs
      // an accurate eigen-solver; 1e-12 of the stress (measured at most
      // 2.2e-14).
      const Mat3 R = rotation({2, -1, 1}, 0.9);
      Mat3 expected = Mat3::Zero();
      expected(0, 0) = sigma(0, 0);
      EXPECT_LT(
          (cauchy(og, R * diag(s, t, t) * R.transpose()) - R * expected * R.transpose()).norm(),
          1e-12 * std::abs(sigma(0, 0)));
    }
  }
}

TEST(ClosedForm, IncompressibleLimitNominalStress) {
  // bulk / mu0 = 1e4. The lateral stretch is found with the material itself
  // (sigma_yy(t) = 0 by bisection, sigma_yy increasing in t), the nominal
  // stress is P = J sigma_xx / s, and the incompressible closed forms are
  //   Mooney-Rivlin: P = 2 (s - s^-2)(c10 + c01 / s)     (Rivlin 1948),
  //   Ogden:         P = sum_p mu_p (s^(alpha_p - 1) - s^(-alpha_p/2 - 1)).
  // The compressible bar differs by O(mu0 / bulk) = 1e-4 relative, with a
  // coefficient growing with the stretch (J - 1 = -sigma_xx / (3 bulk) is
  // ~1e-4 and P ~ mu0 s^2 at s = 3); measured at most 1.6e-4 (MR, s = 3) and
  // 1.3e-4 (Ogden, s = 3). Tolerance 1e-3 = 10 mu0/bulk; a wrong closed form
  // or modulus is an O(1) error. Also t -> s^(-1/2), the isochoric limit
  // (measured within 1.2e-4 relative).
  const MooneyRivlin mr = mooney_rivlin(1e4);
  const Ogden og = ogden(1e4);
  for (double s : kStretches) {
    {
      const double t = bisect([&](double t) { return cauchy(mr, diag(s, t, t))(1, 1); }, 0.1, 10);
      EXPECT_NEAR(t, 1 / std::sqrt(s), 1e-3 / std::sqrt(s));
      const double P = s * t * t * cauchy(mr, diag(s, t, t))(0, 0) / s;
      const double expected = 2 * (s - 1 / (s * s)) * (kC10 + kC01 / s);
      EXPECT_NEAR(P, expected, 1e-3 * std::abs(expected)) << "s = " << s;
    }
    {
      const double t = bisect([&](double t) { return cauchy(og, diag(s, t, t))(1, 1); }, 0.1, 10);
      EXPECT_NEAR(t, 1 / std::sqrt(s), 1e-3 / std::sqrt(s));
      const double P = s * t * t * cauchy(og, diag(s, t, t))(0, 0) / s;
      double expected = 0;
      for (std::size_t p = 0; p < kOgdenMu.size(); ++p)
        expected +=
            kOgdenMu[p] * (std::pow(s, kOgdenAlpha[p] - 1) - std::pow(s, -kOgdenAlpha[p] / 2 - 1));
      EXPECT_NEAR(P, expected, 1e-3 * std::abs(expected)) << "s = " << s;
    }
  }
}

TEST(ClosedForm, OgdenRepeatedAndNearlyRepeatedStretches) {
  // Pure dilatation: three equal stretches, the isochoric stress is exactly
  // zero (e_a = 0 to rounding), sigma = bulk (J - 1) I (measured 7e-16
  // relative).
  const Ogden og = ogden();
  const double k = og.bulk_modulus();
  const Mat3 R = rotation({1, 1, -2}, 0.4);
  for (double s : {0.9, 1.1}) {
    const double J = s * s * s;
    const Mat3 sigma = cauchy(og, R * diag(s, s, s));  // R F: b = s^2 I
    EXPECT_LT((sigma - k * (J - 1) * Mat3::Identity()).norm(), 1e-13 * k * std::abs(J - 1));
  }
  // Two stretches a relative 0, 1e-12, 1e-8 apart: the stress is continuous
  // (to O(gap) of the stress) and the wave speed too (the s_ab limit);
  // measured 2.0 gap bulk and 0.84 gap c.
  const Mat3 F0 = R * diag(1.4, 0.9, 0.9) * R.transpose();
  const Result r0 = evaluate(og, F0);
  for (double gap : {1e-12, 1e-8}) {
    const Result r = evaluate(og, R * diag(1.4, 0.9 * (1 + gap), 0.9) * R.transpose());
    EXPECT_LT((r.sigma - r0.sigma).norm(), (10 * gap + 1e-13) * k);
    EXPECT_NEAR(r.c, r0.c, (10 * gap + 1e-13) * r0.c);
  }
}

// ---------------------------------------------------------------- inversion

template <class M>
void check_inversion(const M& m) {
  Mat3 reflect = Mat3::Identity();
  reflect(0, 0) = -1;  // J = -1
  Mat3 flat = Mat3::Identity();
  flat(2, 2) = 0;  // J = 0
  Mat3 bad_input = Mat3::Identity();
  bad_input(1, 2) = std::numeric_limits<double>::quiet_NaN();
  for (const Mat3& F : {reflect, flat, bad_input}) {
    const Result r = evaluate(m, F);
    EXPECT_TRUE(r.sigma.array().isNaN().all()) << r.sigma;
    EXPECT_TRUE(std::isnan(r.c));
    EXPECT_TRUE(std::isnan(m.strain_energy_density(F)));
  }
}

TEST(Inversion, NonPositiveJacobianGivesNaN) {
  check_inversion(mooney_rivlin());
  check_inversion(ogden());
}

// ---------------------------------------------------------------- spans, determinism

template <class M>
void check_span(const M& m) {
  // Each point's result is bitwise that of the point alone, whatever its
  // position in the span (Ogden solves 4 points at once); the previous
  // stress is ignored (hyperelastic).
  std::vector<Mat3> F = deformations();
  F.push_back(Mat3::Identity());
  Mat3 inverted = Mat3::Identity();
  inverted(0, 0) = -1;
  F.insert(F.begin() + 2, inverted);
  for (int shift = 0; shift < 4; ++shift) {
    std::vector<Mat3> G(shift, diag(1.1, 0.95, 1.0));
    G.insert(G.end(), F.begin(), F.end());
    const std::size_t n = G.size();
    std::vector<Vec6> s(n, Vec6::Constant(1e30));
    std::vector<double> c(n);
    m.update(PointSpan{G, s, c, {}, 0});
    for (std::size_t i = 0; i < n; ++i) {
      const Result alone = evaluate(m, G[i]);
      const Vec6 v = to_voigt(alone.sigma);
      for (int k = 0; k < 6; ++k) {
        if (std::isnan(v[k])) {
          EXPECT_TRUE(std::isnan(s[i][k]));
        } else {
          EXPECT_EQ(s[i][k], v[k]) << "point " << i;  // bitwise
        }
      }
      if (std::isnan(alone.c)) {
        EXPECT_TRUE(std::isnan(c[i]));
      } else {
        EXPECT_EQ(c[i], alone.c);
      }
    }
  }
  Mat3 f[2] = {Mat3::Identity(), Mat3::Identity()};
  Vec6 s1[1];
  double c2[2];
  EXPECT_THROW(m.update(PointSpan{f, s1, c2, {}, 0}), std::invalid_argument);
}

TEST(Update, PositionInTheSpanDoesNotChangeTheResult) {
  check_span(mooney_rivlin());
  check_span(ogden());
}

// ---------------------------------------------------------------- wave speed

// The fastest plane wave in the current state from the acoustic tensor of
// the implemented stress (as in test_material.cpp): A0 = dP/dF by central
// differences, Q(n)_ik = A0_iJkL (F^T n)_J (F^T n)_L / J, rho c^2 = max eig
// Q(n) over 3000 directions plus the principal axes, rho = rho0 / J.
template <class M>
double sampled_wave_speed(const M& m, const Mat3& F) {
  const double J = F.determinant();
  auto piola = [&](const Mat3& G) -> Mat3 {
    return G.determinant() * cauchy(m, G) * G.inverse().transpose();
  };
  double A0[3][3][3][3];
  const double step = 1e-6;
  for (int k = 0; k < 3; ++k)
    for (int L = 0; L < 3; ++L) {
      Mat3 Fp = F, Fm = F;
      Fp(k, L) += step;
      Fm(k, L) -= step;
      const Mat3 dP = (piola(Fp) - piola(Fm)) / (2 * step);
      for (int i = 0; i < 3; ++i)
        for (int I = 0; I < 3; ++I) A0[i][I][k][L] = dP(i, I);
    }
  auto rho_c2 = [&](const Eigen::Vector3d& n) {
    const Eigen::Vector3d N = F.transpose() * n;
    Mat3 Q = Mat3::Zero();
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k)
        for (int I = 0; I < 3; ++I)
          for (int L = 0; L < 3; ++L) Q(i, k) += A0[i][I][k][L] * N[I] * N[L];
    Q = (0.5 * (Q + Q.transpose()) / J).eval();
    return Eigen::SelfAdjointEigenSolver<Mat3>(Q).eigenvalues().maxCoeff();
  };
  double best = 0;
  const int samples = 3000;  // Fibonacci sphere, spacing ~4 degrees
  for (int s = 0; s < samples; ++s) {
    const double z = 1 - (2 * s + 1.0) / samples, r = std::sqrt(1 - z * z);
    const double phi = s * std::numbers::pi * (3 - std::sqrt(5.0));
    best = std::max(best, rho_c2(Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z)));
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> b(F * F.transpose());
  for (int a = 0; a < 3; ++a) best = std::max(best, rho_c2(b.eigenvectors().col(a)));
  return std::sqrt(best * J / m.density());
}

TEST(WaveSpeed, AtIdentityIsTheDilatationalSpeed) {
  auto check = [](const auto& m) {
    const double expected =
        std::sqrt((m.bulk_modulus() + 4.0 / 3.0 * m.shear_modulus()) / m.density());
    // A few roundings in the bound's arithmetic.
    EXPECT_NEAR(evaluate(m, Mat3::Identity()).c, expected, 1e-15 * expected);
    EXPECT_NEAR(m.reference_wave_speed(), expected, 1e-15 * expected);
    // The sampling itself, at F = I (FD tangent accurate to ~1e-9).
    EXPECT_NEAR(sampled_wave_speed(m, Mat3::Identity()), expected, 1e-7 * expected);
  };
  check(mooney_rivlin());
  check(mooney_rivlin(1e4));
  check(ogden());
  check(ogden(1e4));
  check(ogden_as_mooney_rivlin());
  // Rubber: bulk 2 GPa, rho 1100, about 1350 m/s.
  const MooneyRivlin r({kRho, kC10, kC01, 2e9});
  EXPECT_NEAR(r.reference_wave_speed(), std::sqrt((2e9 + 4.0 / 3.0 * kMuMR) / kRho), 1e-9);
}

template <class M>
void check_wave_bound(const M& m, double max_ratio) {
  double worst = 0;
  for (const Mat3& F : deformations()) {
    const double sampled = sampled_wave_speed(m, F);
    const double c = evaluate(m, F).c;
    EXPECT_GE(c, sampled * (1 - 1e-7)) << F;  // safe (1e-7 for the FD tangent)
    EXPECT_LE(c, max_ratio * sampled) << F;   // and useful
    worst = std::max(worst, c / sampled);
  }
  std::printf("  worst bound / sampled: %.4f\n", worst);
}

TEST(WaveSpeed, BoundsTheFastestWaveAndIsNotFarAbove) {
  // Measured ratio bound / fastest sampled wave on deformations() (up to 68%
  // volume loss, stretch 2.5, shear 0.8; printed by each check). bulk/mu0 =
  // 10 exposes the isochoric part: Mooney-Rivlin (invariant bounds on the
  // principal values) 1.138, and 1.170 with the c01 term alone; Ogden
  // (principal values, Gershgorin on M) 1.079, 1.087 in its Mooney-Rivlin
  // form. For rubber proper the dilatational term dominates: 1.0042 (MR) and
  // 1.0013 (Ogden) at bulk/mu0 = 1e3, closer still at 1e4. The upper limits
  // (about 10% above the measured worst; 1.01 for rubber proper) fail a
  // change that makes the bound loose, the lower check one that makes it
  // unsafe.
  check_wave_bound(mooney_rivlin(), 1.25);
  check_wave_bound(ogden(), 1.2);
  check_wave_bound(ogden_as_mooney_rivlin(), 1.2);
  check_wave_bound(MooneyRivlin({kRho, 0, kC01, 10 * kC01}), 1.25);
  check_wave_bound(mooney_rivlin(1e3), 1.01);
  check_wave_bound(ogden(1e3), 1.01);
  check_wave_bound(mooney_rivlin(1e4), 1.01);
  check_wave_bound(ogden(1e4), 1.01);
  // Low bulk (bulk < 2/3 mu0, Lame lambda < 0): still safe, not exact at
  // F = I (2 mu0 instead of bulk + 4/3 mu0); measured 1.33 (MR), 1.23 (Ogden).
  check_wave_bound(MooneyRivlin({kRho, kC10, kC01, 0.5 * kMuMR}), 1.5);
  check_wave_bound(Ogden({kRho, kOgdenMu, kOgdenAlpha, 0.5 * kMuOgden}), 1.5);
}

TEST(WaveSpeed, RandomLargeDeformations) {
  // 300 random F with entries of I +- 0.5 and J > 0.2, bulk/mu0 = 10: safe
  // on every one; not above 1.5 (measured worst 1.34 for Mooney-Rivlin,
  // 1.17 for Ogden).
  const MooneyRivlin mr = mooney_rivlin();
  const Ogden og = ogden();
  std::mt19937_64 gen(19);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  double worst_mr = 0, worst_og = 0;
  int done = 0;
  while (done < 300) {
    Mat3 F = Mat3::Identity();
    for (int i = 0; i < 9; ++i) F(i / 3, i % 3) += u(gen);
    if (F.determinant() < 0.2) continue;
    ++done;
    const double a = sampled_wave_speed(mr, F), b = sampled_wave_speed(og, F);
    const double ca = evaluate(mr, F).c, cb = evaluate(og, F).c;
    EXPECT_GE(ca, a * (1 - 1e-7)) << F;
    EXPECT_GE(cb, b * (1 - 1e-7)) << F;
    worst_mr = std::max(worst_mr, ca / a);
    worst_og = std::max(worst_og, cb / b);
  }
  std::printf("worst bound / sampled: MooneyRivlin %.3f, Ogden %.3f\n", worst_mr, worst_og);
  EXPECT_LT(worst_mr, 1.5);
  EXPECT_LT(worst_og, 1.5);
}

}  // namespace
}  // namespace impact::materials
