// Over 500 lines: one law (or family) per file, with the helpers its closed
// forms, finite-difference and wave-speed checks share; the sections below
// (one per property) are the unit of reading.
// Tests of materials/: closed forms, small-strain limits, objectivity,
// finite-difference checks of the stress against the strain energy and of
// the wave-speed bound against the acoustic tensor, bad inputs.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "material_model.hpp"
#include "sym_eigen.hpp"

namespace impact::materials {
namespace {

// Steel-like and rubber-like constants (SI).
constexpr double kRhoSteel = 7850, kESteel = 210e9, kNuSteel = 0.3;
constexpr double kRhoRubber = 1100, kERubber = 10e6, kNuRubber = 0.45;

Material steel_elastic() { return Elastic({kRhoSteel, kESteel, kNuSteel}); }
Material steel_linear() { return LinearElastic({kRhoSteel, kESteel, kNuSteel}); }
Material steel_neo_hookean() { return NeoHookean({kRhoSteel, kESteel, kNuSteel}); }
Material rubber_neo_hookean() { return NeoHookean({kRhoRubber, kERubber, kNuRubber}); }

// The objective hyperelastic models (Hencky, neo-Hookean).
std::vector<Material> all_materials() {
  return {steel_elastic(), steel_neo_hookean(), rubber_neo_hookean(),
          Elastic({kRhoRubber, kERubber, kNuRubber})};
}

// With the small-strain LinearElastic, which is neither objective nor
// hyperelastic at finite strain: for the tests that hold for any model
// (spans, F = I, inversion, determinism); its own tests are below.
std::vector<Material> every_model() {
  std::vector<Material> m = all_materials();
  m.push_back(steel_linear());
  m.push_back(LinearElastic({kRhoRubber, kERubber, kNuRubber}));
  return m;
}

struct Lame {
  double lambda, mu;
};
Lame lame_of(const Material& m) {
  if (const auto* e = std::get_if<Elastic>(&m)) return {e->lame_lambda(), e->shear_modulus()};
  if (const auto* e = std::get_if<LinearElastic>(&m)) return {e->lame_lambda(), e->shear_modulus()};
  const auto& n = std::get<NeoHookean>(m);
  return {n.bulk_modulus() - 2.0 / 3.0 * n.shear_modulus(), n.shear_modulus()};
}

struct Result {
  Mat3 sigma;
  double c;
};
// One point through the engine's entry point (the variant dispatch).
Result evaluate(const Material& m, const Mat3& F) {
  Mat3 f[1] = {F};
  Vec6 s[1] = {Vec6::Zero()};
  double c[1] = {0};
  update(m, PointSpan{f, s, c, {}, 1e-7});
  return {from_voigt(s[0]), c[0]};
}
Mat3 cauchy(const Material& m, const Mat3& F) { return evaluate(m, F).sigma; }

Mat3 rotation(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// The small strain of the F actually stored: F - I is exact (Sterbenz), so
// the reference does not inherit the rounding of I + eps.
Mat3 small_strain(const Mat3& F) {
  const Mat3 H = F - Mat3::Identity();
  return 0.5 * (H + H.transpose());
}

Mat3 linear_stress(const Lame& l, const Mat3& eps) {
  return l.lambda * eps.trace() * Mat3::Identity() + 2 * l.mu * eps;
}

// Moderate to large deformations used by several tests (all with J > 0).
std::vector<Mat3> deformations() {
  std::vector<Mat3> out;
  const Mat3 R = rotation({1, 2, 3}, 0.7);
  out.push_back(R * Eigen::Vector3d(0.6, 1.05, 1.05).asDiagonal() * R.transpose());  // compression
  out.push_back(Eigen::Vector3d(1.5, 0.9, 0.85).asDiagonal());                       // tension
  Mat3 shear = Mat3::Identity();
  shear(0, 1) = 0.8;  // simple shear
  out.push_back(shear);
  out.push_back(R * Eigen::Vector3d(0.5, 0.7, 0.9).asDiagonal() *
                R.transpose());  // strong compression
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  for (int k = 0; k < 4; ++k) {
    Mat3 F = Mat3::Identity();
    for (int i = 0; i < 9; ++i) F(i / 3, i % 3) += u(gen);
    out.push_back(rotation({1, -1, 0.5}, 1.1 * k) * F);
  }
  return out;
}

// ---------------------------------------------------------------- Voigt

TEST(Voigt, OrderAndRoundTrip) {
  Mat3 s;
  s << 1, 4, 6,  //
      4, 2, 5,   //
      6, 5, 3;
  const Vec6 v = to_voigt(s);
  // Exact: the conversions only copy (and average equal numbers).
  EXPECT_EQ(v, (Vec6() << 1, 2, 3, 4, 5, 6).finished());
  EXPECT_EQ(from_voigt(v), s);
}

// ---------------------------------------------------------------- bad inputs

template <class M, class P>
void expect_rejected(P p, const std::string& name) {
  try {
    M m(p);
    ADD_FAILURE() << name << " accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

template <class M, class P>
void check_rejections() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double rho : {0.0, -1.0, nan, std::numeric_limits<double>::infinity()})
    expect_rejected<M>(P{rho, 1e9, 0.3}, "density");
  for (double e : {0.0, -1e9, nan}) expect_rejected<M>(P{1000, e, 0.3}, "young");
  for (double nu : {-1.0, -1.5, 0.5, 0.7, nan}) expect_rejected<M>(P{1000, 1e9, nu}, "poisson");
  EXPECT_NO_THROW(M(P{1000, 1e9, -0.99}));
  EXPECT_NO_THROW(M(P{1000, 1e9, 0.4999}));
}

TEST(Parameters, ConstructorsRejectBadValues) {
  check_rejections<Elastic, ElasticParams>();
  check_rejections<LinearElastic, LinearElasticParams>();
  check_rejections<NeoHookean, NeoHookeanParams>();
}

TEST(Parameters, ModuliFromYoungAndPoisson) {
  const Elastic e({kRhoSteel, kESteel, kNuSteel});
  const NeoHookean n({kRhoSteel, kESteel, kNuSteel});
  // A few ulps of the closed forms (one or two roundings each).
  EXPECT_NEAR(e.lame_lambda(), 121.15384615384615e9, 1e-15 * kESteel);
  EXPECT_NEAR(e.shear_modulus(), 80.769230769230769e9, 1e-15 * kESteel);
  EXPECT_NEAR(n.shear_modulus(), e.shear_modulus(), 1e-15 * kESteel);
  EXPECT_NEAR(n.bulk_modulus(), 175e9, 1e-15 * kESteel);
  EXPECT_NEAR(e.bulk_modulus(), n.bulk_modulus(), 1e-15 * kESteel);
  EXPECT_EQ(density(Material(e)), kRhoSteel);
  EXPECT_EQ(state_size(Material(e)), 0);
  EXPECT_EQ(state_size(Material(n)), 0);
  // LinearElastic: the same constants as Elastic, bitwise (detail::lame).
  const LinearElastic l({kRhoSteel, kESteel, kNuSteel});
  EXPECT_EQ(l.lame_lambda(), e.lame_lambda());
  EXPECT_EQ(l.shear_modulus(), e.shear_modulus());
  EXPECT_EQ(l.reference_wave_speed(), e.reference_wave_speed());
  EXPECT_EQ(density(Material(l)), kRhoSteel);
  EXPECT_EQ(state_size(Material(l)), 0);
}

TEST(Update, RejectsSpansOfDifferentSizes) {
  Mat3 f[2] = {Mat3::Identity(), Mat3::Identity()};
  Vec6 s[1];
  double c[2];
  for (const Material& m : every_model())
    EXPECT_THROW(update(m, PointSpan{f, s, c, {}, 0}), std::invalid_argument);
}

// ---------------------------------------------------------------- F = I, rotations

TEST(Stress, ZeroAtIdentity) {
  for (const Material& m : every_model()) {
    const Result r = evaluate(m, Mat3::Identity());
    // Exact: H = F - I = 0, so every stress term is a product with zero.
    EXPECT_EQ(r.sigma, Mat3::Zero());
    EXPECT_EQ(strain_energy_density(m, Mat3::Identity()), 0.0);
  }
}

TEST(Stress, ZeroUnderRigidRotationOf90Degrees) {
  for (const Material& m : all_materials()) {
    const double scale = lame_of(m).lambda + 2 * lame_of(m).mu;
    // About z, entries 0 and +-1: b - I = H + H^T + H H^T is exactly zero.
    Mat3 Rz;
    Rz << 0, -1, 0,  //
        1, 0, 0,     //
        0, 0, 1;
    EXPECT_EQ(cauchy(m, Rz), Mat3::Zero());
    // About an oblique axis: R has rounded entries, R R^T = I + O(1e-16),
    // so the stress is (lambda + 2 mu) times a few 1e-16.
    const Mat3 R = rotation({1, 2, 3}, std::numbers::pi / 2);
    EXPECT_LT(cauchy(m, R).norm(), 1e-14 * scale);
    // Hencky's energy is quadratic in that 1e-16 strain, but the neo-Hookean
    // J^(-2/3) tr b - 3 is a sum of terms that cancel only to the rounding
    // of each, so first order: mu times a few 1e-16.
    EXPECT_LT(std::abs(strain_energy_density(m, R)), 1e-15 * scale);
    // The wave speed of a rotated, unstrained body is the reference speed
    // (to the same 1e-14 relative rounding).
    EXPECT_NEAR(evaluate(m, R).c, reference_wave_speed(m), 1e-14 * reference_wave_speed(m));
  }
}

// ---------------------------------------------------------------- small strain

// Relative size of the nonlinear terms at strain eps: O(eps) with a
// coefficient of a few for both models (e.g. uniaxial strain, Hencky:
// sigma_xx = (lambda + 2 mu)(eps - 3/2 eps^2 + ...)); measured up to 1.5 eps
// for the axis cases and 6 eps for random strains with components up to
// eps. 10 eps leaves margin; a wrong modulus would be an O(1) error.
constexpr double kSmall = 1e-6;
constexpr double kSmallTol = 10 * kSmall;

TEST(SmallStrain, UniaxialStrainIsLinearElastic) {
  for (const Material& m : all_materials()) {
    const Lame l = lame_of(m);
    Mat3 F = Mat3::Identity();
    F(0, 0) += kSmall;
    const Mat3 eps = small_strain(F);
    const Mat3 sigma = cauchy(m, F);
    EXPECT_NEAR(sigma(0, 0), (l.lambda + 2 * l.mu) * kSmall, kSmallTol * std::abs(sigma(0, 0)));
    EXPECT_NEAR(sigma(1, 1), l.lambda * kSmall, kSmallTol * std::abs(sigma(0, 0)));
    EXPECT_NEAR((sigma - linear_stress(l, eps)).norm(), 0, kSmallTol * sigma.norm());
  }
}

TEST(SmallStrain, PureShearIsLinearElastic) {
  for (const Material& m : all_materials()) {
    const Lame l = lame_of(m);
    Mat3 F = Mat3::Identity();
    F(0, 1) = F(1, 0) = kSmall / 2;  // engineering shear strain gamma = kSmall
    const Mat3 sigma = cauchy(m, F);
    EXPECT_NEAR(sigma(0, 1), l.mu * kSmall, kSmallTol * l.mu * kSmall);
    // The normal stresses are second order: mu gamma^2 times O(1).
    EXPECT_LT(sigma.diagonal().cwiseAbs().maxCoeff(), 10 * (l.lambda + 2 * l.mu) * kSmall * kSmall);
  }
}

TEST(SmallStrain, GeneralSmallStrainIsLinearElastic) {
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(-kSmall, kSmall);
  for (const Material& m : all_materials()) {
    for (int k = 0; k < 20; ++k) {
      Mat3 eps;
      for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j) eps(i, j) = eps(j, i) = u(gen);
      const Mat3 F = Mat3::Identity() + eps;
      const Mat3 sigma = cauchy(m, F);
      const Mat3 lin = linear_stress(lame_of(m), small_strain(F));
      EXPECT_LT((sigma - lin).norm(), kSmallTol * lin.norm());
    }
  }
}

TEST(SmallStrain, ErrorIsSecondOrder) {
  // The deviation from linear elasticity must fall by 100 when the strain
  // falls by 10 (second order), so the relative deviation by 10. This also
  // shows that the material adds no rounding at eps = 1e-7: forming F F^T - I
  // by subtraction would add ~2e-16 / 1e-7 = 2e-9 relative to the stress,
  // 2% of the 1e-7 relative deviation, and fail the 0.5% tolerance.
  Mat3 dir;
  dir << 1, 0.3, -0.2,  //
      0.3, -0.5, 0.1,   //
      -0.2, 0.1, 0.7;
  for (const Material& m : all_materials()) {
    const Lame l = lame_of(m);
    auto deviation = [&](double e) {
      const Mat3 F = Mat3::Identity() + e * dir;
      const Mat3 lin = linear_stress(l, small_strain(F));
      return (cauchy(m, F) - lin).norm() / lin.norm();
    };
    const double ratio = deviation(1e-6) / deviation(1e-7);
    EXPECT_NEAR(ratio, 10, 0.05);  // relative deviation ~ eps: 10x for 10x; 0.5% allows O(eps^2)
  }
}

// ---------------------------------------------------------------- objectivity

TEST(Objectivity, StressRotatesWithTheBody) {
  const Mat3 R = rotation({0.3, -1, 2}, 2.5);  // 143 degrees
  for (const Material& m : all_materials()) {
    for (const Mat3& F : deformations()) {
      const Result a = evaluate(m, R * F), b = evaluate(m, F);
      const Mat3 expected = R * b.sigma * R.transpose();
      // Rounding only: Jacobi is accurate to ~1e-15 of |b - I| and the
      // products with R round at 1e-16; the largest error seen is 6e-15,
      // so 1e-13 leaves a 15x margin.
      EXPECT_LT((a.sigma - expected).norm(), 1e-13 * b.sigma.norm());
      EXPECT_NEAR(a.c, b.c, 1e-13 * b.c);
      EXPECT_NEAR(strain_energy_density(m, R * F), strain_energy_density(m, F),
                  1e-13 * strain_energy_density(m, F));
    }
  }
}

// ---------------------------------------------------------------- energy consistency

// First Piola-Kirchhoff stress P = dW/dF by central differences.
Mat3 piola_from_energy(const Material& m, const Mat3& F, double step) {
  Mat3 P;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Mat3 Fp = F, Fm = F;
      Fp(i, j) += step;
      Fm(i, j) -= step;
      P(i, j) = (strain_energy_density(m, Fp) - strain_energy_density(m, Fm)) / (2 * step);
    }
  return P;
}

TEST(Energy, CauchyStressIsTheDerivativeOfTheEnergy) {
  for (const Material& m : all_materials()) {
    for (const Mat3& F : deformations()) {
      // sigma = P F^T / J. With step 1e-6: truncation ~ step^2 W''' ~ 1e-12
      // of the modulus, cancellation ~ 1e-16 W / step ~ 1e-10 of it; the
      // stresses here are ~0.1 of the modulus, so 1e-7 relative is a 100x
      // margin. An error in the formula (a missing J, a wrong deviator)
      // would be O(1).
      const Mat3 P = piola_from_energy(m, F, 1e-6);
      const Mat3 sigma_fd = P * F.transpose() / F.determinant();
      const Mat3 sigma = cauchy(m, F);
      EXPECT_LT((sigma - sigma_fd).norm(), 1e-7 * sigma.norm());
    }
  }
}

TEST(Energy, PositiveAwayFromIdentity) {
  for (const Material& m : all_materials())
    for (const Mat3& F : deformations()) EXPECT_GT(strain_energy_density(m, F), 0);
}

// ---------------------------------------------------------------- closed forms

TEST(ClosedForm, HenckyUniaxialStress) {
  // Hencky is linear in the logarithmic strain, so uniaxial Kirchhoff stress
  // has the lateral log strain -nu times the axial one, exactly:
  // F = diag(s, s^-nu, s^-nu) gives tau_xx = E ln s, tau_yy = tau_zz = 0,
  // J = s^(1 - 2 nu), sigma_xx = E ln(s) / J.
  const Elastic e({kRhoSteel, kESteel, kNuSteel});
  const Mat3 R = rotation({2, -1, 1}, 0.9);
  for (double s : {0.6, 0.95, 1.05, 1.5}) {
    const Mat3 F = Eigen::Vector3d(s, std::pow(s, -kNuSteel), std::pow(s, -kNuSteel)).asDiagonal();
    const double expected = kESteel * std::log(s) / std::pow(s, 1 - 2 * kNuSteel);
    Mat3 sigma_expected = Mat3::Zero();
    sigma_expected(0, 0) = expected;
    // Axis-aligned: no rotations in the solver, rounding of log and pow only
    // (measured 3e-15).
    EXPECT_LT((cauchy(e, F) - sigma_expected).norm(), 1e-14 * std::abs(expected));
    // Rotated: two equal stretches, the case that needs an accurate
    // eigen-solver (closed-form cubic roots lose 8 digits here); measured
    // 2e-14 including the rounding of R F R^T here, so 1e-13.
    EXPECT_LT((cauchy(e, R * F * R.transpose()) - R * sigma_expected * R.transpose()).norm(),
              1e-13 * std::abs(expected));
  }
}

// Lateral stretch of a neo-Hookean bar in uniaxial stress, from the closed
// form sigma_yy = mu J^(-5/3) (t^2 - (s^2 + 2 t^2)/3) + kappa (J - 1) = 0,
// J = s t^2, solved by bisection (sigma_yy increases with t).
double neo_hookean_lateral_stretch(double mu, double kappa, double s) {
  auto syy = [&](double t) {
    const double J = s * t * t;
    return mu * std::pow(J, -5.0 / 3.0) * (t * t - (s * s + 2 * t * t) / 3) + kappa * (J - 1);
  };
  double lo = 0.1, hi = 10;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (syy(mid) > 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(ClosedForm, NeoHookeanUniaxialStress) {
  const NeoHookean n({kRhoRubber, kERubber, kNuRubber});
  const double mu = n.shear_modulus(), kappa = n.bulk_modulus();
  for (double s : {0.5, 0.8, 1.2, 2.0}) {
    const double t = neo_hookean_lateral_stretch(mu, kappa, s);
    const Mat3 F = Eigen::Vector3d(s, t, t).asDiagonal();
    const double J = s * t * t;
    // sigma_xx - sigma_yy = mu J^(-5/3) (s^2 - t^2), with sigma_yy = 0.
    const double expected = mu * std::pow(J, -5.0 / 3.0) * (s * s - t * t);
    const Mat3 sigma = cauchy(n, F);
    // Bisection to the last bit leaves t exact to ~1 ulp; sigma_yy is then a
    // difference of terms of size kappa |J - 1| ~ mu, so ~1e-15 mu (measured
    // 5e-15 mu); 1e-12 allows for the pow/cbrt roundings.
    EXPECT_NEAR(sigma(0, 0), expected, 1e-12 * mu);
    EXPECT_NEAR(sigma(1, 1), 0, 1e-12 * mu);
    EXPECT_NEAR(sigma(2, 2), 0, 1e-12 * mu);
  }
}

TEST(ClosedForm, NeoHookeanIncompressibleLimitIsTreloar) {
  // For kappa >> mu the bar is isochoric, t = s^(-1/2), and the uniaxial
  // stress is the classical mu (s^2 - 1/s) (Treloar, The Physics of Rubber
  // Elasticity). The departure from the limit is O(mu/kappa) relative, with
  // a coefficient that grows with the stretch (measured 5 at s = 3).
  // nu = 0.49999 gives mu/kappa = 2e-5, so 1e-3 = 50 mu/kappa.
  const NeoHookean n({kRhoRubber, kERubber, 0.49999});
  const double mu = n.shear_modulus(), kappa = n.bulk_modulus();
  for (double s : {0.5, 1.5, 3.0}) {
    const double t = neo_hookean_lateral_stretch(mu, kappa, s);
    EXPECT_NEAR(t, 1 / std::sqrt(s), 1e-3 / std::sqrt(s));
    const Mat3 sigma = cauchy(n, Eigen::Vector3d(s, t, t).asDiagonal());
    const double treloar = mu * (s * s - 1 / s);
    EXPECT_NEAR(sigma(0, 0), treloar, 1e-3 * std::abs(treloar));
  }
}

// ---------------------------------------------------------------- inversion

TEST(Inversion, NonPositiveJacobianGivesNaN) {
  Mat3 reflect = Mat3::Identity();
  reflect(0, 0) = -1;  // J = -1
  Mat3 flat = Mat3::Identity();
  flat(2, 2) = 0;  // J = 0
  Mat3 crushed = Mat3::Identity();
  crushed(2, 2) = -0.2;
  Mat3 bad_input = Mat3::Identity();
  bad_input(1, 2) = std::numeric_limits<double>::quiet_NaN();
  for (const Material& m : every_model()) {
    for (const Mat3& F : {reflect, flat, crushed, bad_input}) {
      const Result r = evaluate(m, F);
      EXPECT_TRUE(r.sigma.array().isNaN().all()) << r.sigma;
      EXPECT_TRUE(std::isnan(r.c));
      EXPECT_TRUE(std::isnan(strain_energy_density(m, F)));
    }
  }
}

// ---------------------------------------------------------------- spans, determinism

TEST(Update, BlockPositionDoesNotChangeTheResult) {
  // The Hencky update solves kLanes points at once; each point's result must
  // be bitwise that of the point alone (thread-count independence).
  std::vector<Mat3> F = deformations();
  F.push_back(Mat3::Identity());
  Mat3 inverted = Mat3::Identity();
  inverted(0, 0) = -1;
  F.push_back(inverted);
  const std::size_t n = F.size();
  for (const Material& m : every_model()) {
    std::vector<Vec6> s(n);
    std::vector<double> c(n);
    update(m, PointSpan{F, s, c, {}, 0});
    for (std::size_t i = 0; i < n; ++i) {
      const Result alone = evaluate(m, F[i]);
      const Vec6 v = to_voigt(alone.sigma);
      for (int k = 0; k < 6; ++k) {
        if (std::isnan(v[k])) {
          EXPECT_TRUE(std::isnan(s[i][k]));
        } else {
          EXPECT_EQ(s[i][k], v[k]) << "point " << i;  // bitwise
        }
      }
      if (!std::isnan(alone.c)) {
        EXPECT_EQ(c[i], alone.c);
      }
    }
  }
}

TEST(Update, ElasticIgnoresThePreviousStress) {
  // Hyperelastic (and LinearElastic): the new stress depends on F only.
  for (const Material& m : {steel_elastic(), steel_linear()}) {
    Mat3 f[1] = {deformations()[0]};
    Vec6 s[1];
    s[0].setConstant(1e30);
    double c[1];
    update(m, PointSpan{f, s, c, {}, 1e-6});
    EXPECT_EQ(from_voigt(s[0]), cauchy(m, f[0]));
  }
}

// ---------------------------------------------------------------- wave speed

TEST(WaveSpeed, AtIdentityIsTheDilatationalSpeed) {
  const Elastic e({kRhoSteel, kESteel, kNuSteel});
  const double expected = std::sqrt((e.lame_lambda() + 2 * e.shear_modulus()) / kRhoSteel);
  // A few roundings in the bound's arithmetic: 1e-15 relative.
  EXPECT_NEAR(evaluate(e, Mat3::Identity()).c, expected, 1e-15 * expected);
  EXPECT_NEAR(e.reference_wave_speed(), expected, 1e-15 * expected);
  EXPECT_NEAR(expected, 6000.98, 0.01);  // steel: sqrt(210e9 * 0.7 / (1.3 * 0.4) / 7850)
  const NeoHookean n({kRhoRubber, kERubber, kNuRubber});
  const double expected_nh =
      std::sqrt((n.bulk_modulus() + 4.0 / 3.0 * n.shear_modulus()) / kRhoRubber);
  EXPECT_NEAR(evaluate(n, Mat3::Identity()).c, expected_nh, 1e-15 * expected_nh);
  EXPECT_NEAR(n.reference_wave_speed(), expected_nh, 1e-15 * expected_nh);
}

// The fastest plane wave in the current state, from the acoustic tensor of
// the implemented stress: A0 = dP/dF by central differences (P = J sigma
// F^-T), A_ijkl = F_jJ F_lL A0_iJkL / J, Q(n)_ik = A_ijkl n_j n_l,
// rho c^2 = max eig Q(n), rho = rho0 / J, maximised over sampled n.
struct Acoustic {
  double c_max;           // over all sampled directions
  double c_longitudinal;  // along n = e_x, polarisation e_x
};
Acoustic sampled_wave_speed(const Material& m, const Mat3& F) {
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
  auto rho_c2 = [&](const Eigen::Vector3d& n, Mat3* Qout) {
    const Eigen::Vector3d N = F.transpose() * n;  // F_jJ n_j
    Mat3 Q = Mat3::Zero();
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k)
        for (int I = 0; I < 3; ++I)
          for (int L = 0; L < 3; ++L) Q(i, k) += A0[i][I][k][L] * N[I] * N[L];
    Q = (0.5 * (Q + Q.transpose()) / J).eval();
    if (Qout) *Qout = Q;
    return Eigen::SelfAdjointEigenSolver<Mat3>(Q).eigenvalues().maxCoeff();
  };
  const double rho = density(m) / J;
  double best = 0;
  const int samples = 3000;  // Fibonacci sphere, spacing ~4 degrees
  for (int s = 0; s < samples; ++s) {
    const double z = 1 - (2 * s + 1.0) / samples, r = std::sqrt(1 - z * z);
    const double phi = s * std::numbers::pi * (3 - std::sqrt(5.0));
    best =
        std::max(best, rho_c2(Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z), nullptr));
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> b(F * F.transpose());
  for (int a = 0; a < 3; ++a) best = std::max(best, rho_c2(b.eigenvectors().col(a), nullptr));
  Mat3 Qx;
  rho_c2(Eigen::Vector3d::UnitX(), &Qx);
  return {std::sqrt(best / rho), std::sqrt(Qx(0, 0) / rho)};
}

TEST(WaveSpeed, AcousticTensorCheckAtIdentity) {
  // Validates the sampling itself: at F = I the fastest wave is the
  // dilatational one. FD of P with step 1e-6 is accurate to ~1e-9 relative.
  for (const Material& m : every_model()) {
    const Acoustic a = sampled_wave_speed(m, Mat3::Identity());
    EXPECT_NEAR(a.c_max, reference_wave_speed(m), 1e-7 * reference_wave_speed(m));
  }
}

TEST(WaveSpeed, BoundsTheFastestWaveAndIsNotFarAbove) {
  for (const Material& m : all_materials()) {
    for (const Mat3& F : deformations()) {
      const Acoustic a = sampled_wave_speed(m, F);
      const double c = evaluate(m, F).c;
      // Safe: at least the fastest sampled wave (1e-7 for the FD tangent).
      EXPECT_GE(c, a.c_max * (1 - 1e-7)) << F;
      // Useful: the bound is not much above it. Measured on these
      // deformations (up to 68% volume loss, 80% shear): Hencky 1.000 on all
      // of them (the fastest wave is longitudinal along a principal axis,
      // where the bound is exact); neo-Hookean, whose bound uses invariants
      // only, 1.02 to 1.31. On 1200 random F (entries of I +- 0.5, J > 0.2)
      // the range was 1.00 to 1.40. Hence 1.05 and 1.5: fails a change that
      // makes the bound loose, or unsafe.
      const bool hencky = std::holds_alternative<Elastic>(m);
      EXPECT_LE(c, (hencky ? 1.05 : 1.5) * a.c_max) << F;
    }
  }
}

TEST(WaveSpeed, NaiveEstimateIsUnsafeInCompression) {
  // Why the dilatational formula with the current density was rejected for
  // Hencky: in uniaxial strain with stretch s the exact longitudinal speed is
  // sqrt((lambda + 2 mu)(1 - ln s) / rho0) (1D: P = (lambda + 2 mu) ln(s)/s),
  // while sqrt((lambda + 2 mu) / (rho0 / J)) = sqrt((lambda + 2 mu) s / rho0).
  const Elastic e({kRhoSteel, kESteel, kNuSteel});
  const double m = e.lame_lambda() + 2 * e.shear_modulus();
  for (double s : {0.5, 0.8}) {
    const Mat3 F = Eigen::Vector3d(s, 1, 1).asDiagonal();
    const Acoustic a = sampled_wave_speed(e, F);
    const double exact = std::sqrt(m * (1 - std::log(s)) / kRhoSteel);
    EXPECT_NEAR(a.c_longitudinal, exact, 1e-7 * exact);  // FD tangent accuracy
    const double naive = std::sqrt(m * s / kRhoSteel);
    EXPECT_LT(naive, 0.9 * exact);                     // 0.54 at s = 0.5, 0.81 at s = 0.8
    EXPECT_GE(evaluate(e, F).c, exact * (1 - 1e-12));  // the bound is safe (rounding only)
  }
}

// ---------------------------------------------------------------- LinearElastic

// A finite strain, well outside the small-strain range (10% to 30%).
TEST(LinearElastic, ExactLinearResponseAtFiniteStrain) {
  const LinearElastic m({kRhoSteel, kESteel, kNuSteel});
  const Lame l{m.lame_lambda(), m.shear_modulus()};
  // Uniaxial strain: sigma_xx = (lambda + 2 mu) e, sigma_yy = sigma_zz =
  // lambda e, no shear. F(0, 0) - 1 = e exactly for these e (Sterbenz), so
  // only the products round: 2 ulps of the modulus times e (1e-15).
  for (double e : {-0.3, -0.1, 0.1, 0.3}) {
    Mat3 F = Mat3::Identity();
    F(0, 0) += e;
    const Mat3 sigma = cauchy(m, F);
    const double sxx = (l.lambda + 2 * l.mu) * e;
    EXPECT_NEAR(sigma(0, 0), sxx, 1e-15 * std::abs(sxx));
    EXPECT_NEAR(sigma(1, 1), l.lambda * e, 1e-15 * std::abs(sxx));
    EXPECT_NEAR(sigma(2, 2), l.lambda * e, 1e-15 * std::abs(sxx));
    EXPECT_EQ(sigma(0, 1), 0.0);
    EXPECT_EQ(sigma(1, 2), 0.0);
    EXPECT_EQ(sigma(0, 2), 0.0);
    // W = 1/2 sigma : eps = (lambda + 2 mu) e^2 / 2, to the same rounding.
    EXPECT_NEAR(m.strain_energy_density(F), 0.5 * sxx * e, 1e-15 * std::abs(sxx * e));
  }
  // Any F, symmetric or not (the large deformations of the other tests):
  // sigma = C : sym(F - I). Measured identical to the reference (the same
  // operations); 1e-15 allows a compiler's reordering of the sums.
  for (const Mat3& F : deformations()) {
    const Mat3 lin = linear_stress(l, small_strain(F));
    EXPECT_LT((cauchy(m, F) - lin).norm(), 1e-15 * lin.norm()) << F;
  }
}

TEST(LinearElastic, MatchesHenckyToSecondOrderAtSmallStrain) {
  // Hencky is sigma = C : eps + O(eps^2) (elastic.cpp), so the relative
  // difference of the two models is O(eps): below kSmallTol at eps =
  // 1e-6 (the bound of the SmallStrain tests, same reason), and falling by
  // 10 when the strain falls by 10 (0.5% for the O(eps^2) part, as
  // SmallStrain.ErrorIsSecondOrder).
  Mat3 dir;
  dir << 1, 0.3, -0.2,  //
      0.3, -0.5, 0.1,   //
      -0.2, 0.1, 0.7;
  for (const auto& [rho, E, nu] :
       {std::tuple{kRhoSteel, kESteel, kNuSteel}, std::tuple{kRhoRubber, kERubber, kNuRubber}}) {
    const Material lin = LinearElastic({rho, E, nu}), hencky = Elastic({rho, E, nu});
    auto difference = [&](double e) {
      const Mat3 F = Mat3::Identity() + e * dir;
      const Mat3 a = cauchy(lin, F);
      return (a - cauchy(hencky, F)).norm() / a.norm();
    };
    EXPECT_LT(difference(kSmall), kSmallTol);
    EXPECT_NEAR(difference(1e-6) / difference(1e-7), 10, 0.05);
    // Same wave speed at F = I, bitwise (the same expression).
    EXPECT_EQ(evaluate(lin, Mat3::Identity()).c, reference_wave_speed(hencky));
  }
}

TEST(LinearElastic, NotObjectiveRigidRotationGivesSecondOrderStress) {
  // The documented limitation: F = R about z by t gives eps = diag(cos t - 1,
  // cos t - 1, 0) (the off-diagonal -sin t, +sin t cancel in sym), so
  // sigma_xx = sigma_yy = 2 (lambda + mu)(cos t - 1), sigma_zz = 2 lambda
  // (cos t - 1), no shear. R is written out so that its off-diagonal
  // entries are exactly opposite; cos t - 1 is then exact (Sterbenz) and
  // the stress rounds at 1e-15.
  const LinearElastic m({kRhoSteel, kESteel, kNuSteel});
  const double lam = m.lame_lambda(), mu = m.shear_modulus();
  for (double t : {1e-3, 0.1, 0.5}) {
    const double c = std::cos(t), s = std::sin(t);
    Mat3 R;
    R << c, -s, 0,  //
        s, c, 0,    //
        0, 0, 1;
    const Mat3 sigma = cauchy(m, R);
    const double sxx = 2 * (lam + mu) * (c - 1);
    EXPECT_NEAR(sigma(0, 0), sxx, 1e-15 * std::abs(sxx));
    EXPECT_NEAR(sigma(1, 1), sxx, 1e-15 * std::abs(sxx));
    EXPECT_NEAR(sigma(2, 2), 2 * lam * (c - 1), 1e-15 * std::abs(sxx));
    EXPECT_EQ(sigma(0, 1), 0.0);
    // Second order: about (lambda + mu) t^2, 2e5 Pa for steel at 1 mrad,
    // the stress of a 1e-6 strain.
    EXPECT_NEAR(sxx, -(lam + mu) * t * t, 0.1 * (lam + mu) * t * t);
  }
}

TEST(LinearElastic, EnergyDerivativeIsTheStress) {
  // dW/dF = C : sym(F - I) = sigma, exactly (W is quadratic in F, so the
  // central difference has no truncation error; the cancellation error is
  // ~1e-16 W / step, W / sigma ~ 0.1 here, so ~1e-11 of sigma with step
  // 1e-6: 1e-9 is a 100x margin).
  const Material m = steel_linear();
  for (const Mat3& F : deformations()) {
    const Mat3 P = piola_from_energy(m, F, 1e-6);
    const Mat3 sigma = cauchy(m, F);
    EXPECT_LT((P - sigma).norm(), 1e-9 * sigma.norm()) << F;
  }
}

// The engine's work of the stress along F(t) = I + t H, t from 0 to 1,
// per unit reference volume: int P : H dt with P = J sigma F^-T, the first
// Piola stress of the Cauchy stress (what the nodal forces' work is at the
// point). Gauss-Legendre, 5 points on each of 20 intervals: the integrand is
// smooth (rational in t), so the rule is exact to rounding here.
double engine_work(const Material& m, const Mat3& H) {
  const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                       0.9061798459386640};
  const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                       0.4786286704993665, 0.2369268850561891};
  const int n = 20;
  double work = 0;
  for (int k = 0; k < n; ++k)
    for (int q = 0; q < 5; ++q) {
      const double t = (k + 0.5 + 0.5 * x[q]) / n;
      const Mat3 F = Mat3::Identity() + t * H;
      const Mat3 P = F.determinant() * cauchy(m, F) * F.inverse().transpose();
      work += 0.5 * w[q] / n * (P.array() * H.array()).sum();
    }
  return work;
}

TEST(LinearElastic, EngineWorkIsTheEnergyToFirstOrder) {
  const Material m = steel_linear();
  const Lame l = lame_of(m);
  // Uniaxial strain along an axis: P_xx = J sigma_xx / F_xx = sigma_xx, so
  // the work is W exactly, at any strain (rounding and quadrature: 1e-13).
  for (double e : {-0.2, 0.2}) {
    Mat3 H = Mat3::Zero();
    H(0, 0) = e;
    const double W = strain_energy_density(m, Mat3::Identity() + H);
    EXPECT_NEAR(engine_work(m, H), W, 1e-13 * W);
  }
  // Any other path: W (1 + 2/3 (tr H - sigma:H^2 / sigma:H) + O(|H|^2))
  // (linear_elastic.cpp). The first-order term (1e-4 to 2e-2 here) is
  // checked against the measured difference, the remainder bounded by
  // |H|^2 (|H| the Frobenius norm, |H|^2 ~ 3e-6 and 3e-4): measured up to
  // 0.17 |H|^2 on these paths, so a 6x margin, and a wrong first-order
  // term would miss by more than the bound.
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (double size : {1e-3, 1e-2}) {
    for (int k = 0; k < 10; ++k) {
      Mat3 H;
      for (int i = 0; i < 9; ++i) H(i / 3, i % 3) = size * u(gen);
      const double W = strain_energy_density(m, Mat3::Identity() + H);
      const Mat3 s1 = linear_stress(l, small_strain(Mat3::Identity() + H));
      const double sH = (s1.array() * H.array()).sum();
      const double sH2 = (s1.array() * (H * H).array()).sum();
      const double first = 2.0 / 3.0 * (H.trace() - sH2 / sH);
      const double relative = engine_work(m, H) / W - 1;
      EXPECT_NEAR(relative, first, H.squaredNorm());
    }
  }
}

TEST(LinearElastic, WaveSpeedBoundsTheFastestWave) {
  const Material m = steel_linear();
  const Lame l = lame_of(m);
  const double m11 = l.lambda + 2 * l.mu;
  // Uniaxial strain along x, stretch s: exact. Tension: the longitudinal
  // wave along x, rho c^2 = (lambda + 2 mu) s, rho = rho0 / s; compression:
  // the one along y, rho c^2 = lambda + 2 mu (linear_elastic.cpp). A few
  // roundings: 1e-15.
  for (double s : {0.7, 1.3}) {
    const Mat3 F = Eigen::Vector3d(s, 1, 1).asDiagonal();
    const double exact = std::sqrt(m11 * s * std::max(s, 1.0) / kRhoSteel);
    EXPECT_NEAR(evaluate(m, F).c, exact, 1e-15 * exact);
    const Acoustic a = sampled_wave_speed(m, F);
    EXPECT_NEAR(a.c_max, exact, 1e-7 * exact);  // the sampled tensor agrees (FD tangent)
  }
  // The large deformations: safe (at least the fastest sampled wave, 1e-7
  // for the FD tangent), and not far above it: measured 1.00 to 1.19 (the
  // Gershgorin bound on s_max and n.F n <= s_max are loose for the sheared
  // and rotated states), so 1.3: fails a change that makes it loose.
  for (const Mat3& F : deformations()) {
    const Acoustic a = sampled_wave_speed(m, F);
    const double c = evaluate(m, F).c;
    EXPECT_GE(c, a.c_max * (1 - 1e-7)) << F;
    EXPECT_LE(c, 1.3 * a.c_max) << F;
  }
  // A rigid rotation: b - I and J - 1 are zero to rounding, so the speed is
  // the reference one to 1e-14, though the stress is not zero.
  const Mat3 R = rotation({1, 2, 3}, 0.8);
  EXPECT_NEAR(evaluate(m, R).c, reference_wave_speed(m), 1e-14 * reference_wave_speed(m));
}

// ---------------------------------------------------------------- the eigen-solver

TEST(SymEigen, AccurateForCloseAndEqualEigenvalues) {
  // Against a long-double reference, matrices with two eigenvalues 0, 1e-3,
  // 1e-9 or exactly 0 apart (relative), at strains 0.3 and 1e-6:
  // reconstruction V diag(d) V^T = A and orthogonality to 1e-14 (measured
  // ~2e-15), eigenvalues to 1e-14 of ||A||.
  using Mat3l = Eigen::Matrix<long double, 3, 3>;
  std::mt19937_64 gen(11);
  std::normal_distribution<double> g(0, 1);
  for (double gap : {1.0, 1e-3, 1e-9, 0.0})
    for (double scale : {0.3, 1e-6})
      for (int k = 0; k < 50; ++k) {
        Eigen::Quaterniond q(g(gen), g(gen), g(gen), g(gen));
        const Mat3 Q = q.normalized().toRotationMatrix();
        Eigen::Vector3d ev(scale * g(gen), 0, scale * g(gen));
        ev[1] = ev[0] + gap * scale * g(gen);
        Mat3 A = Q * ev.asDiagonal() * Q.transpose();
        A = (0.5 * (A + A.transpose())).eval();
        detail::SymEigenLanes e{};
        for (int l = 0; l < detail::kLanes; ++l) {
          e.d[0][l] = A(0, 0), e.d[1][l] = A(1, 1), e.d[2][l] = A(2, 2);
          e.o[0][l] = A(1, 2), e.o[1][l] = A(0, 2), e.o[2][l] = A(0, 1);
        }
        detail::sym_eigen(e);
        Mat3 V;
        Eigen::Vector3d d;
        for (int i = 0; i < 3; ++i) {
          d[i] = e.d[i][0];
          for (int j = 0; j < 3; ++j) V(i, j) = e.v[i][j][0];
        }
        const double norm = A.norm();
        EXPECT_LT((V * d.asDiagonal() * V.transpose() - A).norm(), 1e-14 * norm);
        EXPECT_LT((V.transpose() * V - Mat3::Identity()).norm(), 1e-14);
        const Mat3l Al = A.cast<long double>();
        Eigen::Matrix<long double, 3, 1> ref =
            Eigen::SelfAdjointEigenSolver<Mat3l>(Al).eigenvalues();
        std::sort(d.data(), d.data() + 3);
        for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(double(d[i] - ref[i])), 1e-14 * norm);
      }
}

}  // namespace
}  // namespace impact::materials
