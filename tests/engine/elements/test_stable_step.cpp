// The element stable step against the true largest frequency of single
// distorted elements (engine/elements/element_kernel.hpp, stable_length_*), and a run
// on a mesh that the face estimate alone would blow up.
//
// For one element with its lumped masses, K is built column by column by
// central differences of the real element code (compute_internal_forces at
// rest, so no bulk viscosity), plus for hex8 and quad4 the stiffness-form
// hourglass matrix (its force is K_hg v dt, so one unit step with a unit
// velocity gives a column of K_hg). omega_max^2 is the largest eigenvalue of
// M^-1/2 K M^-1/2 (a dense symmetric eigensolver on a 24 x 24 matrix: exact
// where a power iteration would need a convergence tolerance).
//
// What is asserted. For a uniform-strain element the estimate satisfies
// dt_est omega_max / 2 <= r = sqrt((D lambda + 2 mu) / (lambda + 2 mu)) (D = 3,
// or 2 in plane strain), with equality for a free rectangular element's
// breathing mode (element_kernel.hpp). r = 1 for nu = 0: there the assertion is
// literally dt_est <= 2 / omega_max. For nu = 0.3, r is the ratio that V / A_max
// already has on a cube, which regular meshes run at (their highest mode is
// the 1D one, dt = h / c). Tolerance 1e-6: the finite-difference stiffness
// (step 1e-6 of the element size, O(h^2) truncation, round-off 1e-10) and the
// (1 + 1e-12) slack of the estimate. hex8_full is not a uniform-strain
// element: for it the same r is a measured property of its calibrated
// estimate (engine/hex8_full.cpp, kFullScale), which this test checks.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <optional>
#include <random>
#include <fstream>
#include <string>
#include <vector>

#include "elements/element_kernel.hpp"
#include "elements/hex8.hpp"
#include "elements/simplex.hpp"
#include "run/simulation.hpp"
#include "step/stages.hpp"
#include "test_support.hpp"
#include "setup/build_model.hpp"
#include "elements/reference_geometry.hpp"

namespace impact {
namespace {

namespace fs = std::filesystem;

struct Shape {
  std::string name;
  std::vector<Vec3> nodes;
};

int vtk_type(ElementType t) {
  switch (t) {
    case ElementType::hex8: return 12;
    case ElementType::quad4: return 9;
    case ElementType::tet4: return 10;
    case ElementType::tri3: return 5;
  }
  return 0;
}

// A one-element scene from a legacy VTK file written here.
Model single_element(const std::string& element, ElementType type, const Shape& s, double nu,
                     HourglassDef::Model hg = HourglassDef::Model::stiffness) {
  const fs::path dir = fs::temp_directory_path() / "impact_test_stable_step";
  fs::create_directories(dir);
  const fs::path file = dir / (element + "_" + s.name + ".vtk");
  {
    std::ofstream o(file);
    o.precision(17);
    o << "# vtk DataFile Version 3.0\none element\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS "
      << s.nodes.size() << " double\n";
    for (const Vec3& p : s.nodes) o << p.x() << " " << p.y() << " " << p.z() << "\n";
    o << "CELLS 1 " << s.nodes.size() + 1 << "\n" << s.nodes.size();
    for (std::size_t i = 0; i < s.nodes.size(); ++i) o << " " << i;
    o << "\nCELL_TYPES 1\n" << vtk_type(type) << "\n";
  }
  const bool two_d = is_planar(type);
  SceneDef def = test::block_scene(two_d ? Dimension::plane_strain : Dimension::three_d,
                                   Vec3(1, 1, 1), {1, 1, 1},
                                   test::material("elastic", 1000, 1e9, nu));
  def.bodies[0].mesh.generate.clear();
  def.bodies[0].mesh.file = file.string();
  def.bodies[0].element = element;
  def.bodies[0].hourglass.model = hg;
  return build_model(def);
}

struct Measure {
  double dt_est = 0;      // the engine's element step at rest
  double dt_true = 0;     // 2 / omega_max
  double c = 0;           // wave speed
  double asymmetry = 0;   // |K - K^T| / |K| (Frobenius)
};

Measure measure(Model m) {
  const int n = m.state.size();
  const bool two_d = is_planar(m.batches[0].type);
  const int dim = two_d ? 2 : 3;
  ElementBatch& b = m.batches[0];
  compute_internal_forces(m, 0.0);
  Measure r;
  r.dt_est = b.dt_element[0];
  r.c = b.wave_speed[0];
  double size = 0;
  for (int i = 0; i < n; ++i) size = std::max(size, (m.info.X[i] - m.info.X[0]).norm());
  const double h = 1e-6 * size;
  const int dofs = dim * n;
  Eigen::MatrixXd K(dofs, dofs);
  for (int j = 0; j < dofs; ++j) {
    const int node = j / dim, comp = j % dim;
    Eigen::VectorXd col(dofs);
    std::vector<Vec3> fp(n), fm(n);
    for (int side : {1, -1}) {
      for (int i = 0; i < n; ++i) m.state.x[i] = m.info.X[i];
      m.state.x[node][comp] += side * h;
      compute_internal_forces(m, 0.0);
      for (int i = 0; i < n; ++i) (side > 0 ? fp : fm)[i] = m.state.f_int[i];
    }
    for (int i = 0; i < dofs; ++i) col[i] = (fp[i / dim][i % dim] - fm[i / dim][i % dim]) / (2 * h);
    K.col(j) = col;
  }
  for (int i = 0; i < n; ++i) m.state.x[i] = m.info.X[i];
  if (!b.hg_force.empty()) {
    // Stiffness hourglass: f_hg = K_hg v dt with the history reset.
    for (int j = 0; j < dofs; ++j) {
      std::fill(b.hg_force.begin(), b.hg_force.end(), 0.0);
      for (Vec3& v : m.state.v) v.setZero();
      m.state.v[j / dim][j % dim] = 1.0;
      compute_internal_forces(m, 1.0);
      for (int i = 0; i < dofs; ++i) K(i, j) += m.state.f_hg[i / dim][i % dim];
    }
  }
  r.asymmetry = (K - K.transpose()).norm() / K.norm();
  Eigen::VectorXd s(dofs);
  for (int i = 0; i < dofs; ++i) s[i] = 1.0 / std::sqrt(m.state.mass[i / dim]);
  Eigen::MatrixXd A = s.asDiagonal() * (0.5 * (K + K.transpose())) * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A, Eigen::EigenvaluesOnly);
  r.dt_true = 2.0 / std::sqrt(eig.eigenvalues().maxCoeff());
  return r;
}

// sqrt((D lambda + 2 mu) / (lambda + 2 mu)) for Poisson's ratio nu.
double bound_ratio(double nu, int D) {
  const double lam_over_mu = 2 * nu / (1 - 2 * nu);
  return std::sqrt((D * lam_over_mu + 2) / (lam_over_mu + 2));
}

std::vector<Vec3> cube() {
  std::vector<Vec3> p;
  for (const auto& c : hex8::kCorner) p.emplace_back(0.5 * (1 + c[0]), 0.5 * (1 + c[1]), 0.5 * (1 + c[2]));
  return p;
}

std::vector<Shape> hex_shapes() {
  std::vector<Shape> s;
  s.push_back({"cube", cube()});
  {
    Shape t{"sheared", cube()};
    for (Vec3& p : t.nodes) p.x() += 1.5 * p.z();
    s.push_back(t);
  }
  {
    Shape t{"flattened", cube()};
    for (Vec3& p : t.nodes) p.z() *= 0.05;
    s.push_back(t);
  }
  {
    Shape t{"tapered", cube()};  // the top face shrunk to 0.1 of its side
    for (Vec3& p : t.nodes)
      if (p.z() > 0.5) p.head<2>() = Eigen::Vector2d(0.5, 0.5) + 0.1 * (p.head<2>() - Eigen::Vector2d(0.5, 0.5));
    s.push_back(t);
  }
  {
    Shape t{"wedge", cube()};  // the top edge at y = 1 pulled down to 0.05 of the height
    for (Vec3& p : t.nodes)
      if (p.z() > 0.5 && p.y() > 0.5) p.z() = 0.05;
    s.push_back(t);
  }
  {
    Shape t{"crushed_corner", cube()};  // node 6 pushed towards node 0
    t.nodes[6] = Vec3(0.35, 0.35, 0.35);
    s.push_back(t);
  }
  {
    Shape t{"needle", cube()};  // long and thin, then sheared in its plane
    for (Vec3& p : t.nodes) {
      p.x() *= 8;
      p.y() += 0.9 * p.x() / 8;
      p.z() *= 0.3;
    }
    s.push_back(t);
  }
  return s;
}

std::vector<Shape> quad_shapes() {
  const std::vector<Vec3> sq{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  std::vector<Shape> s;
  s.push_back({"square", sq});
  s.push_back({"sheared", {{0, 0, 0}, {1, 0, 0}, {2.5, 1, 0}, {1.5, 1, 0}}});
  s.push_back({"flattened", {{0, 0, 0}, {1, 0, 0}, {1, 0.05, 0}, {0, 0.05, 0}}});
  s.push_back({"tapered", {{0, 0, 0}, {1, 0, 0}, {0.55, 1, 0}, {0.45, 1, 0}}});
  s.push_back({"triangle_like", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.95, 0.95, 0}}});
  s.push_back({"kite", {{0, 0, 0}, {1, 0.2, 0}, {1.1, 1.1, 0}, {0.2, 1, 0}}});
  s.push_back({"crushed_corner", {{0, 0, 0}, {1, 0, 0}, {0.55, 0.55, 0}, {0, 1, 0}}});
  return s;
}

std::vector<Shape> tet_shapes() {
  const double a = 1.0;
  std::vector<Shape> s;
  s.push_back({"regular",
               {{0, 0, 0}, {a, 0, 0}, {a / 2, a * std::sqrt(3.0) / 2, 0},
                {a / 2, a * std::sqrt(3.0) / 6, a * std::sqrt(2.0 / 3.0)}}});
  s.push_back({"corner", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
  s.push_back({"flattened", {{0, 0, 0}, {1, 0, 0}, {0.5, 0.9, 0}, {0.5, 0.3, 0.04}}});
  s.push_back({"sliver", {{0, 0, 0}, {1, 0, 0.02}, {1, 1, 0}, {0, 1, 0.02}}});
  s.push_back({"needle", {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0.05, 0.05, 3}}});
  s.push_back({"cap", {{0, 0, 0}, {1, 0, 0}, {0.5, 0.9, 0}, {0.5, 0.3, 0.9}}});
  return s;
}

std::vector<Shape> tri_shapes() {
  std::vector<Shape> s;
  s.push_back({"equilateral", {{0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(3.0) / 2, 0}}});
  s.push_back({"right", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}});
  s.push_back({"flattened", {{0, 0, 0}, {1, 0, 0}, {0.5, 0.03, 0}}});
  s.push_back({"obtuse", {{0, 0, 0}, {1, 0, 0}, {1.9, 0.1, 0}}});
  s.push_back({"needle", {{0, 0, 0}, {0.1, 0, 0}, {0.05, 3, 0}}});
  return s;
}

// The face estimate alone (V / A_max, A / l_max, the shortest altitude), from
// the geometry: what the step was before the bound.
double face_length(ElementType t, const std::vector<Vec3>& p) {
  double x[8], y[8], z[8], bx[8], by[8], bz[8];
  for (std::size_t i = 0; i < p.size(); ++i) {
    x[i] = p[i].x();
    y[i] = p[i].y();
    z[i] = p[i].z();
  }
  switch (t) {
    case ElementType::hex8: {
      const double V = hex8::volume_gradient(x, y, z, bx, by, bz);
      return V / hex8::max_face_area(x, y, z);
    }
    case ElementType::tet4: {
      const double V = tet4::volume_gradient(x, y, z, bx, by, bz);
      return tet4::shortest_altitude(bx, by, bz, V);
    }
    case ElementType::tri3: {
      const double A = tri3::area_gradient(x, y, bx, by);
      return tri3::shortest_altitude(bx, by, A);
    }
    case ElementType::quad4: {
      const double A = 0.5 * ((x[2] - x[0]) * (y[3] - y[1]) - (x[3] - x[1]) * (y[2] - y[0]));
      double lmax = 0;
      for (int i = 0; i < 4; ++i) lmax = std::max(lmax, (p[(i + 1) % 4] - p[i]).norm());
      return A / lmax;
    }
  }
  return 0;
}

struct Family {
  std::string element;
  ElementType type;
  std::vector<Shape> shapes;
  std::string naive_fails_on;  // a shape on which the face estimate alone is not a bound
};

std::vector<Family> families() {
  return {{"hex8", ElementType::hex8, hex_shapes(), "crushed_corner"},
          {"hex8_full", ElementType::hex8, hex_shapes(), "wedge"},
          {"quad4", ElementType::quad4, quad_shapes(), "sheared"},
          {"tet4", ElementType::tet4, tet_shapes(), "sliver"},
          {"tri3", ElementType::tri3, tri_shapes(), "needle"}};
}

TEST(StableStep, BoundsTheLargestFrequencyOfDistortedElements) {
  for (double nu : {0.0, 0.3, 0.45}) {
    for (const Family& f : families()) {
      const int D = is_planar(f.type) ? 2 : 3;
      const double r = bound_ratio(nu, D);
      for (const Shape& s : f.shapes) {
        Model model;
        try {
          model = single_element(f.element, f.type, s, nu);
        } catch (const SceneError& e) {
          // hex8_full refuses an element with a non-positive Jacobian at a
          // Gauss point (the crushed corner): nothing to run there.
          ASSERT_EQ(f.element, "hex8_full") << e.what();
          std::printf("%-9s %-15s refused: %s\n", f.element.c_str(), s.name.c_str(), e.what());
          continue;
        }
        const Measure me = measure(std::move(model));
        const double ratio = me.dt_est / me.dt_true;
        const double naive = face_length(f.type, s.nodes) / me.c / me.dt_true;
        std::printf("%-9s %-15s nu %.2f  dt_est/dt_true %.4f  face/dt_true %.4f  bound %.4f\n",
                    f.element.c_str(), s.name.c_str(), nu, ratio, naive, r);
        EXPECT_LE(ratio, r * (1 + 1e-6)) << f.element << " " << s.name << " nu " << nu;
        // Every family's force is the gradient of a stored energy (F-bar
        // included: hex8_full.cpp derives its forces from W), so K is
        // symmetric: 1e-6 is the finite-difference noise (step 1e-6).
        EXPECT_LT(me.asymmetry, 1e-6) << f.element << " " << s.name << " nu " << nu;
        if (s.name == f.naive_fails_on && nu == 0.0) {
          // The face estimate alone is above 2 / omega_max here (nu = 0, r = 1):
          // the assertion above would fail with it, by 5% or more (measured:
          // hex8 crushed corner +43%, hex8_full wedge +9%, quad4 sheared +11%,
          // tet4 sliver +100%, tri3 needle +22%), far above its 1e-6.
          EXPECT_GT(naive, 1.05 * r) << f.element << " " << s.name;
        }
      }
    }
  }
}

}  // namespace
}  // namespace impact

namespace impact {
namespace {

// largest_eigenvalue_bound against Eigen's solver on random positive
// semi-definite matrices (G = sum of 8 outer products, as in the kernels):
// not below the eigenvalue by more than 1e-8 (the closed form's conditioning
// at a double largest eigenvalue, engine/elements/element_kernel.hpp), and within
// 1e-10 above it on these random ones (the interpolant's 2e-11 margin times
// 2 p / lambda <= 2, plus 1e-13; the worst measured here is printed). Also
// the interpolant of cos(acos(r) / 3) itself on a fine grid of r, against
// libm: above it, by less than its margin plus its error, 3.3e-11.
TEST(StableStep, EigenvalueIsAccurate) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  double worst = 0;
  for (int t = 0; t < 20000; ++t) {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    const double squash = t % 3 == 0 ? 1e-3 : 1.0;  // some nearly rank-deficient
    for (int k = 0; k < 8; ++k) {
      Vec3 b(g(rng), g(rng), squash * g(rng));
      A += b * b.transpose();
    }
    if (t % 5 == 0) A = Eigen::Matrix3d::Identity() * 2.5 + 1e-14 * A;  // near-isotropic
    const double lam = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(A).eigenvalues().maxCoeff();
    const double u = kernel::largest_eigenvalue_bound(A(0, 0), A(1, 1), A(2, 2), A(0, 1), A(1, 2), A(0, 2));
    ASSERT_GE(u, lam * (1 - 1e-8)) << t;
    worst = std::max(worst, u / lam - 1);
  }
  std::printf("largest relative excess of the bound: %.3g\n", worst);
  EXPECT_LT(worst, 1e-10);
  double worst_t = 0;
  for (int i = 0; i <= 200000; ++i) {
    const double r = -1 + 2.0 * i / 200000;
    const double exact = std::cos(std::acos(r) / 3), t = kernel::cos_third_acos_bound(r);
    ASSERT_GE(t, exact) << r;
    worst_t = std::max(worst_t, t - exact);
  }
  EXPECT_LT(worst_t, 3.3e-11);
  // Matrices with a double top eigenvalue (a square-section brick, rotated):
  // the case a Newton iteration would converge slowly on, and where round-off
  // in r costs up to 1e-8 (measured 4.2e-9).
  for (int t = 0; t < 1000; ++t) {
    const Eigen::Matrix3d Q =
        Eigen::AngleAxisd(0.01 * t, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Matrix3d A = Q * Vec3(2.0, 2.0, 0.3 + 1e-3 * t).asDiagonal() * Q.transpose();
    const double u = kernel::largest_eigenvalue_bound(A(0, 0), A(1, 1), A(2, 2), A(0, 1), A(1, 2), A(0, 2));
    EXPECT_LT(std::abs(u / 2.0 - 1), 1e-8) << t;
  }
}

}  // namespace
}  // namespace impact

namespace impact {
namespace {

// A 4 x 4 x 4 hex8 block (nu = 0, stiffness hourglass) sheared by 45
// degrees (x += z): every element a parallelepiped. omega_max of the whole
// lumped system by the same finite differences; with nu = 0 the bound is
// strict (r = 1), and the element eigenvalue inequality carries it from the
// elements to the mesh. (A random distortion of the interior nodes by 0.4
// of a cell does not do it: its neighbours' masses calm the worst element,
// and the mesh's 2 / omega_max stays near h / c, twice either estimate.)
struct MeshCase {
  Model model;
  double dt_est = 0, dt_face = 0, dt_true = 0;
};

MeshCase distorted_block() {
  SceneDef def = test::block_scene(Dimension::three_d, Vec3(0.04, 0.04, 0.04), {4, 4, 4},
                                   test::material("elastic", 2700, 70e9, 0.0));
  def.bodies[0].hourglass.model = HourglassDef::Model::stiffness;
  def.end_time = 8e-4;  // ~600 steps: a mode 2% over the limit grows by e^~170
  Model m = build_model(def);
  for (Vec3& p : m.info.X) p.x() += p.z();  // shear 1 (45 degrees)
  init_reference(m);
  MeshCase mc;
  Measure me = measure(m);  // the whole mesh: measure() works on any model
  mc.dt_est = 1e30;
  compute_internal_forces(m, 0.0);
  const ElementBatch& b = m.batches[0];
  for (double d : b.dt_element) mc.dt_est = std::min(mc.dt_est, d);
  mc.dt_face = 1e30;
  for (int e = 0; e < b.size(); ++e) {
    std::vector<Vec3> p;
    for (int i = 0; i < 8; ++i) p.push_back(m.info.X[b.conn[8 * e + i]]);
    mc.dt_face = std::min(mc.dt_face, face_length(ElementType::hex8, p) / me.c);
  }
  mc.dt_true = me.dt_true;
  mc.model = std::move(m);
  return mc;
}

// The engine's step is below the mesh's 2 / omega_max (tolerance 1e-6 as
// above; measured 11% below); the face estimate alone is above it (measured
// +2.0%, asserted +1%: 1e4 times the finite-difference tolerance).
// Run at cfl 0.9 the block, thrown at 50 m/s with a spin, completes with the
// energy balance closed to 1% (REFERENCES.md, conservative runs); run at the
// face estimate's step (a fixed step, allow_unstable) it is stopped as unstable.
TEST(StableStep, DistortedMeshRunsWhereTheFaceEstimateBlowsUp) {
  MeshCase mc = distorted_block();
  std::printf("distorted mesh: dt_est %.4g, face estimate %.4g, 2/omega_max %.4g s\n", mc.dt_est,
              mc.dt_face, mc.dt_true);
  EXPECT_LE(mc.dt_est, mc.dt_true * (1 + 1e-6));
  EXPECT_GT(mc.dt_face, 1.01 * mc.dt_true);

  const auto run = [&](std::optional<double> fixed) {
    Model m = mc.model;
    for (int i = 0; i < m.state.size(); ++i) {
      m.state.x[i] = m.info.X[i];
      m.state.v[i] = Vec3(0, 0, -50) + Vec3(0, 0, 2000).cross(m.info.X[i] - Vec3(0.02, 0.02, 0.02));
    }
    m.def.time_step.fixed = fixed;
    m.def.time_step.allow_unstable = fixed.has_value();
    Simulation sim(std::move(m), RunOptions{"", true, false, 1});
    return sim.run();
  };
  const RunResult ok = run(std::nullopt);
  EXPECT_EQ(ok.status, "completed") << ok.diagnostic;
  EXPECT_LT(ok.energies.max_abs_error, 0.01);
  const RunResult bad = run(mc.dt_face);
  EXPECT_EQ(bad.status, "unstable");
  std::printf("at the face estimate: %s after %ld steps: %s\n", bad.status.c_str(), bad.steps,
              bad.diagnostic.c_str());
}

}  // namespace
}  // namespace impact
