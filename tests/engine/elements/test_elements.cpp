// Element tests: patch test on distorted meshes, rigid rotation, hourglass
// modes (hex8 and quad4 one-point elements, engine/compute_internal_forces).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "elements/hex8.hpp"
#include "run/simulation.hpp"
#include "step/stages.hpp"
#include "test_support.hpp"
#include "setup/build_model.hpp"
#include "elements/reference_geometry.hpp"

namespace impact {
namespace {

// Moves every node not on the boundary by up to `amount` of the cell size,
// reproducibly, then recomputes the reference geometry.
void distort(Model& m, double h, double amount, bool two_d) {
  Vec3 lo = m.info.X[0], hi = lo;
  for (const Vec3& p : m.info.X) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-amount * h, amount * h);
  const double eps = 1e-12;
  for (Vec3& p : m.info.X) {
    bool interior = true;
    for (int k = 0; k < (two_d ? 2 : 3); ++k)
      interior = interior && p[k] > lo[k] + eps && p[k] < hi[k] - eps;
    if (!interior) continue;
    for (int k = 0; k < (two_d ? 2 : 3); ++k) p[k] += u(rng);
  }
  init_reference(m);
}

Vec6 material_stress(const Model& m, const Mat3& F) {
  Mat3 Fs[1] = {F};
  Vec6 s[1] = {Vec6::Zero()};
  double c[1];
  materials::PointSpan pts{std::span<const Mat3>(Fs, 1), std::span<Vec6>(s, 1),
                           std::span<double>(c, 1), std::span<double>(), 0.0};
  materials::update(m.materials[0], pts);
  return s[0];
}

struct Patch {
  double max_stress_error = 0;   // relative to |sigma_exact|
  double max_interior_force = 0; // relative to |sigma| h^2
};

Patch run_patch(Dimension dim, const std::string& element = "", double amount = 0.2) {
  const bool two_d = dim != Dimension::three_d;
  SceneDef def = test::block_scene(dim, Vec3(1, 1, 1), {4, 4, 4});
  if (!element.empty()) def.bodies[0].element = element;
  if (element == "tet4" || element == "tri3" || element == "hex8_full")
    def.bodies[0].hourglass.model = HourglassDef::Model::none;
  Model m = build_model(def);
  distort(m, 0.25, amount, two_d);
  Mat3 A;
  if (two_d)
    A << 1.02, 0.03, 0, -0.01, 0.97, 0, 0, 0, 1;
  else
    A << 1.02, 0.03, -0.02, -0.01, 0.97, 0.04, 0.015, 0.02, 1.01;
  for (int i = 0; i < m.state.size(); ++i) m.state.x[i] = A * m.info.X[i] + Vec3(0.3, -0.2, two_d ? 0 : 0.1);
  compute_internal_forces(m, 0.0);
  const Vec6 exact = material_stress(m, A);
  Patch p;
  for (const Vec6& s : m.batches[0].stress)
    p.max_stress_error = std::max(p.max_stress_error, (s - exact).norm() / exact.norm());
  Vec3 lo = m.info.X[0], hi = lo;
  for (const Vec3& q : m.info.X) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  for (int i = 0; i < m.state.size(); ++i) {
    bool interior = true;
    for (int k = 0; k < (two_d ? 2 : 3); ++k)
      interior = interior && m.info.X[i][k] > lo[k] + 1e-9 && m.info.X[i][k] < hi[k] - 1e-9;
    if (interior)
      p.max_interior_force = std::max(
          p.max_interior_force, m.state.f_int[i].norm() / (exact.norm() * 0.25 * 0.25));
  }
  return p;
}

// A linear displacement field on a distorted mesh: every element gets
// exactly the material's stress for F = A, interior nodes are in equilibrium.
// Tolerance 1e-12: both are exact in exact arithmetic (uniform-gradient
// elements, FB 1981); what remains is round-off on O(1) coordinates.
TEST(PatchTest, Hex8DistortedMesh) {
  const Patch p = run_patch(Dimension::three_d);
  EXPECT_LT(p.max_stress_error, 1e-12);
  EXPECT_LT(p.max_interior_force, 1e-12);
}

TEST(PatchTest, Quad4PlaneStrainDistortedMesh) {
  const Patch p = run_patch(Dimension::plane_strain);
  EXPECT_LT(p.max_stress_error, 1e-12);
  EXPECT_LT(p.max_interior_force, 1e-12);
}

// The same for the constant-strain tet4 (box split into 6 tets per cell) and
// tri3 (2 per cell), and for hex8_full at every one of its 8 points (F_bar =
// F for a linear field: the element mean and the point dilatation agree).
// Interior moves of 0.1 of the cell for the tets (a Kuhn tet's shortest
// altitude is 0.41 of the cell; 0.2 could invert one), 0.2 otherwise.
TEST(PatchTest, Tet4DistortedMesh) {
  const Patch p = run_patch(Dimension::three_d, "tet4", 0.1);
  EXPECT_LT(p.max_stress_error, 1e-12);
  EXPECT_LT(p.max_interior_force, 1e-12);
}

TEST(PatchTest, Tri3PlaneStrainDistortedMesh) {
  const Patch p = run_patch(Dimension::plane_strain, "tri3");
  EXPECT_LT(p.max_stress_error, 1e-12);
  EXPECT_LT(p.max_interior_force, 1e-12);
}

TEST(PatchTest, Hex8FullDistortedMesh) {
  const Patch p = run_patch(Dimension::three_d, "hex8_full");
  EXPECT_LT(p.max_stress_error, 1e-12);
  EXPECT_LT(p.max_interior_force, 1e-12);
}

// A rigid rotation of 90 degrees gives no stress. Bound 1e-9 E: the Hencky
// strain of an exact rotation is zero up to round-off in ln(eigenvalues ~ 1).
TEST(RigidRotation, NinetyDegreesGivesNoStress) {
  for (Dimension dim : {Dimension::three_d, Dimension::plane_strain}) {
    SceneDef def = test::block_scene(dim, Vec3(1, 1, 1), {3, 3, 3});
    Model m = build_model(def);
    const Mat3 R = dim == Dimension::three_d
                       ? Eigen::AngleAxisd(M_PI / 2, Vec3(1, 1, 1).normalized()).toRotationMatrix()
                       : Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
    for (int i = 0; i < m.state.size(); ++i) m.state.x[i] = R * m.info.X[i];
    compute_internal_forces(m, 0.0);
    for (const Vec6& s : m.batches[0].stress) EXPECT_LT(s.norm(), 1e-9 * 1e9);
  }
}

// Hourglass forces see only what is not linear: a linear velocity field
// (any rigid motion or uniform strain rate) on a distorted mesh gives no
// hourglass force, viscous or stiffness. Bound: 1e-12 of the force the same
// velocity would give in a pure hourglass mode (round-off).
TEST(Hourglass, LinearVelocityFieldGivesNoHourglassForce) {
  for (Dimension dim : {Dimension::three_d, Dimension::plane_strain}) {
    for (auto model : {HourglassDef::Model::viscous, HourglassDef::Model::stiffness}) {
      const bool two_d = dim != Dimension::three_d;
      SceneDef def = test::block_scene(dim, Vec3(1, 1, 1), {4, 4, 4});
      def.bodies[0].hourglass.model = model;
      Model m = build_model(def);
      distort(m, 0.25, 0.2, two_d);
      Mat3 B;
      B << 0.3, -1.2, 0.4, 1.1, 0.2, -0.7, -0.5, 0.6, 0.1;
      if (two_d) B.row(2).setZero(), B.col(2).setZero();
      for (int i = 0; i < m.state.size(); ++i) m.state.v[i] = B * m.info.X[i] + Vec3(1, 2, two_d ? 0 : 3);
      compute_internal_forces(m, 1e-3);
      double worst = 0;
      for (const Vec3& f : m.state.f_hg) worst = std::max(worst, f.norm());
      // Scale: a unit hourglass velocity on a 0.25 m element, kappa rho c V^(2/3).
      const double scale = 0.1 * 1000 * 1160 * 0.0625;
      EXPECT_LT(worst, 1e-12 * scale) << (two_d ? "quad4" : "hex8");
    }
  }
}

// The exact hex volume and its gradient: a unit cube has V = 1 and
// dV/dx_I = +-1/4 on each face normal; a skewed hex's V matches the 2x2x2
// Gauss integral of det J (both exact, so only round-off: 1e-14).
TEST(Hex8Geometry, VolumeAndGradient) {
  double x[8], y[8], z[8], dx[8], dy[8], dz[8];
  for (int i = 0; i < 8; ++i) {
    x[i] = 0.5 * (1 + hex8::kCorner[i][0]);
    y[i] = 0.5 * (1 + hex8::kCorner[i][1]);
    z[i] = 0.5 * (1 + hex8::kCorner[i][2]);
  }
  EXPECT_NEAR(hex8::volume_gradient(x, y, z, dx, dy, dz), 1.0, 1e-14);
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(dx[i], 0.25 * hex8::kCorner[i][0], 1e-14);
    EXPECT_NEAR(dz[i], 0.25 * hex8::kCorner[i][2], 1e-14);
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int i = 0; i < 8; ++i) {
    x[i] += u(rng);
    y[i] += u(rng);
    z[i] += u(rng);
  }
  double w[8], wsum = 0;
  hex8::mass_weights(x, y, z, w);
  for (double v : w) wsum += v;
  const double V = hex8::volume_gradient(x, y, z, dx, dy, dz);
  EXPECT_NEAR(V, wsum, 1e-14);  // sum of int N_I dV = int dV
  // dV/dx_I by central differences of V (V is cubic: the difference is exact
  // up to round-off, 1e-9 for a step of 1e-5).
  for (int i = 0; i < 8; ++i) {
    const double h = 1e-5, xi = x[i];
    double d0[8], d1[8], d2[8];
    x[i] = xi + h;
    const double vp = hex8::volume_gradient(x, y, z, d0, d1, d2);
    x[i] = xi - h;
    const double vm = hex8::volume_gradient(x, y, z, d0, d1, d2);
    x[i] = xi;
    EXPECT_NEAR((vp - vm) / (2 * h), dx[i], 1e-9);
  }
}

// A single element moving in a pure hourglass mode: the one-point stress does
// not see it; the hourglass force resists it and its work shows in
// `hourglass`. Viscous: the mode's kinetic energy goes into E_hg; the balance
// closes within 1e-3 of E_0 (the trapezoidal work is second order in dt).
double run_hourglass_mode(HourglassDef::Model model, double* e_hg, double* kin, double* err,
                          double* e_hg_max = nullptr) {
  // nu = 0: a single free element's breathing mode has omega^2 =
  // 4 (3 lambda + 2 mu) / (rho h^2), above the L / c estimate when nu > 0 (in a
  // mesh that mode does not tile and L / c holds); nu = 0 keeps it at L / c.
  SceneDef def = test::block_scene(Dimension::three_d, Vec3(0.01, 0.01, 0.01), {1, 1, 1},
                                   test::material("elastic", 1000, 1e9, 0.0));
  def.bodies[0].hourglass.model = model;
  def.bodies[0].hourglass.coefficient = 0.1;
  def.end_time = 2e-4;
  // cfl 0.2: the kinetic energy at t^n from averaged half-step velocities
  // differs from the central-difference invariant by (omega dt)^2 / 4 of the
  // mode's energy; at cfl 0.2 that is below 0.1% for the stiffness mode
  // (omega dt = 0.07), so the balance tolerance below is about the accounting.
  def.time_step.cfl = 0.2;
  Model m = build_model(def);
  // The xi-eta mode on the element's corners (node ids are the mesh's own).
  for (int i = 0; i < 8; ++i) m.state.v[m.batches[0].conn[i]] = Vec3(hex8::kHourglass[2][i], 0, 0);
  Simulation sim(std::move(m), RunOptions{"", true, false, 1});
  const double e0 = sim.energies().initial;
  double peak = 0;
  sim.on_step = [&](const Simulation& s) { peak = std::max(peak, s.energies().hourglass); };
  while (sim.step()) {
  }
  EXPECT_EQ(sim.result().status, "completed") << sim.result().diagnostic;
  if (e_hg_max) *e_hg_max = peak;
  *e_hg = sim.energies().hourglass;
  *kin = sim.energies().kinetic;
  *err = sim.energies().max_abs_error;
  return e0;
}

TEST(Hourglass, ViscousResistsAndAccounts) {
  double ehg, kin, err;
  const double e0 = run_hourglass_mode(HourglassDef::Model::viscous, &ehg, &kin, &err);
  EXPECT_GT(ehg, 0.05 * e0);       // the mode is damped: a visible share of E_0
  EXPECT_LT(kin, 0.95 * e0);
  EXPECT_LT(err, 2e-3);  // see the cfl comment: the measure's own error is < 0.1%
}

TEST(Hourglass, StiffnessStoresEnergy) {
  double ehg, kin, err, peak;
  const double e0 = run_hourglass_mode(HourglassDef::Model::stiffness, &ehg, &kin, &err, &peak);
  // The mode oscillates between kinetic and stored hourglass energy: at its
  // turning point nearly all of E_0 is in E_hg (0.9: the element's own
  // stress takes a little as the geometry changes).
  EXPECT_GT(peak, 0.9 * e0);
  EXPECT_LT(err, 2e-3);
  (void)kin;
  (void)ehg;
}

TEST(Hourglass, NoneLeavesTheModeFree) {
  double ehg, kin, err;
  const double e0 = run_hourglass_mode(HourglassDef::Model::none, &ehg, &kin, &err);
  EXPECT_EQ(ehg, 0.0);
  // Zero-energy mode: nothing resists it, the kinetic energy stays within
  // 1% (the mode's motion distorts the element slightly, coupling to strain).
  EXPECT_NEAR(kin, e0, 1e-2 * e0);
}

}  // namespace
}  // namespace impact
