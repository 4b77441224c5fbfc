// Finite-difference checks of the element forces against the stored energy
// (STYLE.md 9), per element family, on distorted elements, for the two
// hyperelastic laws (elastic = Hencky, neo_hookean).
//
// For a hyperelastic law the internal force is the gradient of the stored
// energy: f_I = dW/dx_I with
//   W(x) = sum over integration points of w0_q psi(F_q(x))
// (w0_q the point's reference volume: V0 of a one-point element, 2 pi R0 A0
// axisymmetric, det J0_q for a hex8_full Gauss point: ElementBatch::
// point_weight; psi the material's own stored energy,
// materials::strain_energy_density; F_q the deformation gradient the engine
// hands the material, ElementBatch::F, whose correctness the patch tests of
// test_elements.cpp check; hex8_full's is F-bar, so W is the F-bar energy).
// The force is the engine's, compute_internal_forces at rest (v = 0, and the
// bulk viscosity coefficients 0 besides, so no bulk viscosity enters);
// dW/dx_I is the central difference of W, every node, every component.
//
// Meshes: a 2 x 2 (x 2) block of cells of h = 5 mm with every node (boundary
// too) moved at random by up to 0.15 h per component (0.1 h for the Kuhn
// tets, whose shortest altitude is 0.41 h), well away from inversion
// (init_reference throws on a non-positive volume or corner mass). Deformed
// by x = A X + c + r: a rotation of 0.5 rad times a stretch (strains to 8%),
// plus an independent random nodal move r of up to 0.03 h per component, so
// that the deformed state is not a linear map of the distorted reference.
//
// Error budget (relative to max_I |f_I|) of the central difference with step
// d = 3e-6 h, both terms measured on these cases with steps from 1e-3 h to
// 1e-7 h (the difference divides by the steps actually taken, x + d and
// x - d rounded, so that the rounding of x +- d does not enter):
// - truncation (d^2 / 6) W''' = C_t (d / h)^2 with C_t <= 12.5 (tri3 plane
//   strain, 1.25e-5 at d = 1e-3 h, falling 100x per decade): 1.1e-10;
// - round-off of W (sums of logarithms and eigenvalues, a few eps of |W|,
//   over 2 d): C_r eps h / d with C_r <= 1.8 (hex8_full, 3.9e-9 at
//   d = 1e-7 h, rising 10x per decade): 1.3e-10.
// d = 3e-6 h is near the optimum (C_r eps / (2 C_t))^(1/3) h = 2.5e-6 h.
// Tolerance 5e-9: 20x that budget (the largest error measured at this step
// is 1.3e-10), and 4 decades below the smallest defect this test is meant
// to see (the one-point hex8's, 2.7e-4 at a non-affine move of 0.001 h, the
// first-order mismatch asserted below).
//
// The hourglass force of the one-point hex8 and quad4 (stiffness form) is
// incremental, Q += C_s (gamma . v) dt with gamma and C_s at the current
// geometry (compute_internal_forces.cpp; Flanagan & Belytschko 1981, Sec. 5):
// it is the gradient of no function of x alone. What is derivable: one
// increment into x* from a state x0 where Q = 0 (v = (x* - x0) / dt) leaves
// the force at x* equal to the gradient at x* of the frozen springs
//   W_hg(x) = 1/2 sum_e C_s(x*) sum_a |sum_I gamma_aI(x*) (x_I - x0_I)|^2.
// The test computes W_hg itself from the FB formulas as the engine documents
// them (gamma_aI = (h_aI - (h_a . x_J) b_JI) / |h_a|, b_I = dV/dx_I / V,
// C_s = kappa rho c^2 V (b:b) / 8 in 3D; in 2D |h| = 2 and / 4) and checks
// f_int + f_hg against d(W + W_hg)/dx at x*, and f_hg alone against dW_hg/dx.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "elements/compute_internal_forces.hpp"
#include "elements/hex8.hpp"
#include "elements/quad4.hpp"
#include "elements/reference_geometry.hpp"
#include "setup/build_model.hpp"
#include "test_support.hpp"

namespace impact {
namespace {

constexpr double kCell = 5e-3;          // cell size h (m)
constexpr double kStep = 3e-6 * kCell;  // central-difference step (file comment)
constexpr double kTolerance = 5e-9;     // relative to max |f| (file comment)
constexpr double kNonAffine = 0.03;     // largest random move r, in cells
constexpr double kTwoPi = 6.283185307179586476925286766559;

struct Case {
  std::string element;  // the scene's name: hex8, hex8_full, tet4, quad4, tri3
  Dimension dim = Dimension::three_d;
  std::string material;  // elastic | neo_hookean
  int dims() const { return dim == Dimension::three_d ? 3 : 2; }
  std::string label() const {
    const char* f = dim == Dimension::three_d        ? ""
                    : dim == Dimension::plane_strain ? " plane strain"
                                                     : " axisymmetric";
    return element + f + ", " + material;
  }
};

// The distorted block of the file comment.
Model make_model(const Case& c, HourglassDef::Model hg) {
  SceneDef def = test::block_scene(c.dim, Vec3(2 * kCell, 2 * kCell, 2 * kCell), {2, 2, 2},
                                   test::material(c.material, 1000, 1e9, 0.3));
  def.bodies[0].element = c.element;
  def.bodies[0].hourglass.model = hg;
  // Axisymmetric: the section from r = h to r = 3 h, off the axis.
  if (c.dim == Dimension::axisymmetric) def.bodies[0].mesh.origin = Vec3(kCell, 0, 0);
  def.bulk_viscosity.linear = 0;
  def.bulk_viscosity.quadratic = 0;
  Model m = build_model(def);
  const double amount = c.element == "tet4" ? 0.1 : 0.15;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-amount * kCell, amount * kCell);
  for (Vec3& p : m.info.X)
    for (int k = 0; k < c.dims(); ++k) p[k] += u(rng);
  init_reference(m);
  return m;
}

// x = A X + c + r (the file comment); r of up to `nonaffine` cells.
std::vector<Vec3> deformed(const Model& m, const Case& c, double nonaffine) {
  Mat3 U;
  U << 1.06, 0.03, -0.02, 0.03, 0.95, 0.04, -0.02, 0.04, 1.08;
  Mat3 R = Eigen::AngleAxisd(0.5, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  Vec3 t(1e-3, -2e-3, 3e-3);
  if (c.dims() == 2) {
    U.row(2).setZero();
    U.col(2).setZero();
    U(2, 2) = 1;
    R = Eigen::AngleAxisd(0.5, Vec3::UnitZ()).toRotationMatrix();
    t.z() = 0;
  }
  // Axisymmetric: the stretch alone (a rotation in the r-z plane would take
  // the section towards the axis).
  if (c.dim == Dimension::axisymmetric) R.setIdentity();
  const Mat3 A = R * U;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-nonaffine * kCell, nonaffine * kCell);
  std::vector<Vec3> x(m.info.X.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = A * m.info.X[i] + t;
    for (int k = 0; k < c.dims(); ++k) x[i][k] += u(rng);
  }
  return x;
}

// W(x) = sum_q w0_q psi(F_q(x)), with the engine's F at x: a pass at rest
// with no hourglass history, so that it leaves f_int (stress only) and
// f_hg = 0 in the model.
double stored_energy(Model& m, const std::vector<Vec3>& x) {
  m.state.x = x;
  for (Vec3& v : m.state.v) v.setZero();
  for (ElementBatch& b : m.batches) std::fill(b.hg_force.begin(), b.hg_force.end(), 0.0);
  compute_internal_forces(m, 0.0);
  double w = 0;
  for (const ElementBatch& b : m.batches)
    for (int e = 0; e < b.size(); ++e)
      for (int q = 0; q < b.points; ++q)
        w += b.point_weight(e, q) *
             materials::strain_energy_density(m.materials[b.material],
                                              b.F[static_cast<std::size_t>(e) * b.points + q]);
  return w;
}

// max_I,k |dW/dx_Ik (central difference, step kStep) - f_Ik| / max |f|.
double fd_error(const std::function<double(const std::vector<Vec3>&)>& W,
                const std::vector<Vec3>& x0, const std::vector<Vec3>& f, int dim) {
  double fmax = 0, err = 0;
  for (const Vec3& v : f) fmax = std::max(fmax, v.cwiseAbs().maxCoeff());
  std::vector<Vec3> x = x0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int k = 0; k < dim; ++k) {
      // The steps actually taken, x +- d rounded (exact differences):
      // dividing by 2 d instead would add eps |x| / d to the error.
      x[i][k] = x0[i][k] + kStep;
      const double wp = W(x), dp = x[i][k] - x0[i][k];
      x[i][k] = x0[i][k] - kStep;
      const double wm = W(x), dm = x0[i][k] - x[i][k];
      x[i][k] = x0[i][k];
      err = std::max(err, std::abs((wp - wm) / (dp + dm) - f[i][k]));
    }
  return err / fmax;
}

// The stress-force check of one case at a deformed state with a random move
// of `nonaffine` cells.
double internal_force_error(const Case& c, double nonaffine) {
  Model m = make_model(c, HourglassDef::Model::none);
  const std::vector<Vec3> x = deformed(m, c, nonaffine);
  stored_energy(m, x);
  const std::vector<Vec3> f = m.state.f_int;
  const double err =
      fd_error([&](const std::vector<Vec3>& y) { return stored_energy(m, y); }, x, f, c.dims());
  std::printf("%-32s |dW/dx - f_int| / max |f_int| = %.3e\n", c.label().c_str(), err);
  return err;
}

void check_family(const std::string& element, Dimension dim) {
  for (const char* material : {"elastic", "neo_hookean"}) {
    const Case c{element, dim, material};
    EXPECT_LT(internal_force_error(c, kNonAffine), kTolerance) << c.label();
  }
}

TEST(InternalForces, Hex8FullIsTheGradientOfTheFbarEnergy) {
  check_family("hex8_full", Dimension::three_d);
}
TEST(InternalForces, Tet4IsTheGradientOfTheEnergy) { check_family("tet4", Dimension::three_d); }
// The one-point quad4 is exact for any deformation: F = sum x_I (x) b0_I is the
// linear map that takes the reference diagonals to the current ones, so the
// area A = (d1 x d2) / 2 is A0 det F exactly and dA/dx_I = A0 cof(F) b0_I.
TEST(InternalForces, Quad4PlaneStrainIsTheGradientOfTheEnergy) {
  check_family("quad4", Dimension::plane_strain);
}
TEST(InternalForces, Quad4AxisymmetricIsTheGradientOfTheEnergy) {
  check_family("quad4", Dimension::axisymmetric);
}
TEST(InternalForces, Tri3PlaneStrainIsTheGradientOfTheEnergy) {
  check_family("tri3", Dimension::plane_strain);
}
TEST(InternalForces, Tri3AxisymmetricIsTheGradientOfTheEnergy) {
  check_family("tri3", Dimension::axisymmetric);
}

// The one-point hex8's force f_I = sigma(F) dV/dx_I (F = sum x_I (x) b0_I) is
// the gradient V0 P b0_I of V0 psi(F) (P = J sigma F^-T) where
// dV/dx_I = V0 cof(F) b0_I: at states that are a linear map of the
// (distorted) reference, where the trilinear volume is V0 det F. That is
// checked here, every nodal direction of the difference (non-affine ones
// too) probed at such a state. Elsewhere it is not (the volume has terms in
// the hourglass modes that det F does not see): the next test.
TEST(InternalForces, Hex8OnePointAtAnAffineStateIsTheGradientOfTheEnergy) {
  for (const char* material : {"elastic", "neo_hookean"}) {
    const Case c{"hex8", Dimension::three_d, material};
    EXPECT_LT(internal_force_error(c, 0.0), kTolerance) << c.label();
  }
}

// At a non-affine state the one-point hex8's force is not the gradient of
// the energy it stores, f_I = sigma dV/dx_I != V0 P b0_I: the trilinear
// volume has terms in the hourglass modes that det F of the mean gradient
// does not see (Flanagan & Belytschko 1981 take the mean stress on the exact
// volume's gradient; the element is conservative only where the two agree).
// The engine's energy account integrates the work of the forces it applies,
// so its balance is unaffected; what differs is that a hyperelastic hex8
// body's internal energy is that work, not psi. Measured: 2.7e-4 at a random
// move of 0.001 h, 9.1e-3 (elastic) and 9.5e-3 (neo_hookean) at 0.03 h,
// independent of the difference step (1e-3 h to 1e-7 h); the
// total-Lagrangian force V0 P b0_I matches the difference to 9e-11 on the
// same states. Asserted: the mismatch is real (far above the difference's
// 5e-9), below 2% at 0.03 h, and first order in the non-affine move (the
// ratio of the errors at 0.03 h and 0.001 h within 20% of the ratio 30 of
// the moves, the margin for its second-order part).
TEST(InternalForces, Hex8OnePointMismatchIsFirstOrderInTheNonAffineMove) {
  for (const char* material : {"elastic", "neo_hookean"}) {
    const Case c{"hex8", Dimension::three_d, material};
    constexpr double kSmall = 0.001, kLarge = 0.03;  // the non-affine moves, in cells
    const double small = internal_force_error(c, kSmall), large = internal_force_error(c, kLarge);
    std::printf("hex8 one-point, %s: force vs energy gradient %.3g at 0.001 h, %.3g at 0.03 h\n",
                material, small, large);
    EXPECT_GT(small, 1000 * kTolerance) << c.label();
    EXPECT_LT(large, 0.02) << c.label();
    EXPECT_NEAR(large / small, kLarge / kSmall, 0.2 * kLarge / kSmall) << c.label();
  }
}

// ------------------------------------------------------------ hourglass

// The frozen springs of the file comment, measured at x* after the pass.
struct HourglassSprings {
  std::vector<double> cs;                  // per element
  std::vector<std::vector<double>> gamma;  // per element: 4 x 8 (hex8) or 1 x 4 (quad4)
  std::vector<Vec3> x0;                    // where Q = 0
};

HourglassSprings hourglass_springs(const Model& m, const std::vector<Vec3>& x0) {
  HourglassSprings s;
  s.x0 = x0;
  const ElementBatch& b = m.batches[0];
  const double kappa = b.hourglass.coefficient;
  const double rho0 = materials::density(m.materials[b.material]);
  const Vec3* x = m.state.x.data();
  for (int e = 0; e < b.size(); ++e) {
    const int* c = &b.conn[static_cast<std::size_t>(b.npe) * e];
    const double ce = b.wave_speed[e];
    if (b.type == ElementType::hex8) {
      double px[8], py[8], pz[8], dx[8], dy[8], dz[8];
      for (int i = 0; i < 8; ++i) px[i] = x[c[i]].x(), py[i] = x[c[i]].y(), pz[i] = x[c[i]].z();
      const double V = hex8::volume_gradient(px, py, pz, dx, dy, dz);
      double bb = 0;
      for (int i = 0; i < 8; ++i) bb += (dx[i] * dx[i] + dy[i] * dy[i] + dz[i] * dz[i]) / (V * V);
      // C_s = kappa rho c^2 V (b:b) / 8, rho = rho0 V0 / V.
      s.cs.push_back(kappa * (rho0 * b.volume0[e] / V) * ce * ce * V * bb / 8);
      std::vector<double> g(32);
      for (int a = 0; a < 4; ++a) {
        const auto& h = hex8::kHourglass[a];
        Vec3 hx = Vec3::Zero();
        for (int i = 0; i < 8; ++i) hx += h[i] * x[c[i]];
        // |h_a| = sqrt(8) on the parent element.
        for (int i = 0; i < 8; ++i)
          g[8 * a + i] =
              (h[i] - (hx.x() * dx[i] + hx.y() * dy[i] + hx.z() * dz[i]) / V) / std::sqrt(8.0);
      }
      s.gamma.push_back(g);
    } else {
      double px[4], py[4], dx[4], dy[4];
      for (int i = 0; i < 4; ++i) px[i] = x[c[i]].x(), py[i] = x[c[i]].y();
      const double A = quad4::area_gradient(px, py, dx, dy);
      // Out of plane: the thickness, or 2 pi r at the corners' mean radius.
      const double t = b.formulation == Formulation::axisymmetric
                           ? kTwoPi * 0.25 * (px[0] + px[1] + px[2] + px[3])
                           : m.def.thickness;
      double bb = 0;
      for (int i = 0; i < 4; ++i) bb += (dx[i] * dx[i] + dy[i] * dy[i]) / (A * A);
      const double V = A * t;
      s.cs.push_back(kappa * (rho0 * b.volume0[e] / V) * ce * ce * V * bb / 4);
      std::vector<double> g(4);
      const auto& h = quad4::kHourglass;
      double hx = 0, hy = 0;
      for (int i = 0; i < 4; ++i) hx += h[i] * px[i], hy += h[i] * py[i];
      // |h| = 2 on the parent element.
      for (int i = 0; i < 4; ++i) g[i] = 0.5 * (h[i] - (hx * dx[i] + hy * dy[i]) / A);
      s.gamma.push_back(g);
    }
  }
  return s;
}

double hourglass_energy(const Model& m, const HourglassSprings& s, const std::vector<Vec3>& x) {
  const ElementBatch& b = m.batches[0];
  const int modes = b.type == ElementType::hex8 ? 4 : 1;
  double w = 0;
  for (int e = 0; e < b.size(); ++e) {
    const int* c = &b.conn[static_cast<std::size_t>(b.npe) * e];
    for (int a = 0; a < modes; ++a) {
      Vec3 q = Vec3::Zero();
      for (int i = 0; i < b.npe; ++i) q += s.gamma[e][b.npe * a + i] * (x[c[i]] - s.x0[c[i]]);
      w += 0.5 * s.cs[e] * q.squaredNorm();
    }
  }
  return w;
}

struct HourglassErrors {
  double total = 0;      // |d(W + W_hg)/dx - (f_int + f_hg)| / max |f_int + f_hg|
  double hourglass = 0;  // |dW_hg/dx - f_hg| / max |f_hg|
  double share = 0;      // max |f_hg| / max |f_int|
};

// One increment into x* from x0 (v = (x* - x0) / dt, no history), then the
// two differences of the file comment. The one-point hex8's x* is affine
// (its stress force is the energy's gradient only there, the test above),
// and its x0 = x* less a random move of 0.03 h, so that the increment has
// hourglass content; the quad4's x* is the non-affine state and x0 = X (one
// increment from the reference).
HourglassErrors hourglass_errors(const Case& c) {
  Model m = make_model(c, HourglassDef::Model::stiffness);
  const bool hex = c.element == "hex8";
  const std::vector<Vec3> x = deformed(m, c, hex ? 0.0 : kNonAffine);
  std::vector<Vec3> x0 = m.info.X;
  if (hex) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-kNonAffine * kCell, kNonAffine * kCell);
    for (std::size_t i = 0; i < x.size(); ++i) x0[i] = x[i] + Vec3(u(rng), u(rng), u(rng));
  }
  const double dt = 1e-7;
  m.state.x = x;
  for (std::size_t i = 0; i < x.size(); ++i) m.state.v[i] = (x[i] - x0[i]) / dt;
  std::fill(m.batches[0].hg_force.begin(), m.batches[0].hg_force.end(), 0.0);
  compute_internal_forces(m, dt);
  const std::vector<Vec3> f_int = m.state.f_int, f_hg = m.state.f_hg;
  std::vector<Vec3> f_total(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) f_total[i] = f_int[i] + f_hg[i];
  const HourglassSprings springs = hourglass_springs(m, x0);
  HourglassErrors r;
  double fi = 0, fh = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    fi = std::max(fi, f_int[i].cwiseAbs().maxCoeff());
    fh = std::max(fh, f_hg[i].cwiseAbs().maxCoeff());
  }
  r.share = fh / fi;
  r.total = fd_error(
      [&](const std::vector<Vec3>& y) {
        return stored_energy(m, y) + hourglass_energy(m, springs, y);
      },
      x, f_total, c.dims());
  r.hourglass =
      fd_error([&](const std::vector<Vec3>& y) { return hourglass_energy(m, springs, y); }, x, f_hg,
               c.dims());
  std::printf(
      "%-32s stiffness hourglass (max |f_hg| %.3f of max |f_int|): total %.3e, "
      "hourglass alone %.3e\n",
      c.label().c_str(), r.share, r.total, r.hourglass);
  return r;
}

// Tolerances: the total carries the stress part's budget (kTolerance, file
// comment). W_hg is quadratic in x, so its central difference has no
// truncation error, only round-off: C eps h / d relative to max |f_hg|,
// C = 0.2 measured (the 1 / d slope from d = 1e-4 h to 1e-7 h), 1.5e-11 at
// d = 3e-6 h; bound 3e-10, 20x that as for the stress part.
void check_hourglass(const std::string& element, Dimension dim) {
  for (const char* material : {"elastic", "neo_hookean"}) {
    const Case c{element, dim, material};
    const HourglassErrors r = hourglass_errors(c);
    // The springs must carry a visible share of the force, or the total
    // would not see them: measured 0.9% to 3.8%, asserted above 0.5%.
    EXPECT_GT(r.share, 5e-3) << c.label();
    EXPECT_LT(r.total, kTolerance) << c.label();
    EXPECT_LT(r.hourglass, 3e-10) << c.label();
  }
}

TEST(InternalForces, Hex8StiffnessHourglassIsTheGradientOfItsFrozenSprings) {
  check_hourglass("hex8", Dimension::three_d);
}
TEST(InternalForces, Quad4StiffnessHourglassIsTheGradientOfItsFrozenSprings) {
  check_hourglass("quad4", Dimension::plane_strain);
  check_hourglass("quad4", Dimension::axisymmetric);
}

}  // namespace
}  // namespace impact
