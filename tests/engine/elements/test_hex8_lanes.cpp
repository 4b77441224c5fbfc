// The one-point hex8 kernel's three builds (elements/hex8_lanes.hpp): four
// lanes with the build's instruction set (portable), four with AVX2, and
// one lane (scalar), must give bitwise the same corner forces, nodal forces,
// element steps, stresses, wave speeds, material states and stiffness
// hourglass forces. Each lane runs the scalar kernel's operations in the
// same order, so the comparison is exact (EXPECT_EQ on doubles, no
// tolerance): a difference of one ulp is a reordering bug.
//
// The model: a 3 x 3 x 3 block (27 elements: six full groups of four and a
// last group of three, so the padding lanes are used), every node moved at
// random by up to 0.15 of a cell, random velocities, five steps of
// compute_internal_forces with a moving mesh (x += dt v), so that stresses,
// plastic states and stiffness hourglass forces build up. Cases: elastic,
// j2_plasticity (finite strain and hypoelastic) loaded into yield, the
// Mie-Gruneisen eos path, each hourglass form; one case with an inverted
// element (the kernel's zero corners and dt 0 for it).
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "elements/compute_internal_forces.hpp"
#include "elements/element_kernel.hpp"
#include "elements/reference_geometry.hpp"
#include "setup/build_model.hpp"
#include "test_support.hpp"

namespace impact {
namespace {

constexpr double kCell = 1e-3;

struct Case {
  std::string material;  // elastic | j2 | j2_hypoelastic | eos
  HourglassDef::Model hourglass;
  bool invert = false;
};

Model make_model(const Case& c) {
  MaterialDef mat = test::material(c.material == "elastic" ? "elastic" : "j2_plasticity", 8930,
                                   117e9, 0.35);
  mat.yield = 4e8;
  mat.hardening = 1e8;
  if (c.material == "j2_hypoelastic") mat.formulation = "hypoelastic";
  if (c.material == "eos") mat.eos = EosDef{"mie_gruneisen", 3940, 1.49, 2.0, {}};
  SceneDef def = test::block_scene(Dimension::three_d, Vec3(3 * kCell, 3 * kCell, 3 * kCell),
                                   {3, 3, 3}, mat);
  def.bodies[0].hourglass.model = c.hourglass;
  def.bodies[0].hourglass.coefficient = 0.1;
  Model m = build_model(def);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.15 * kCell, 0.15 * kCell);
  for (Vec3& p : m.info.X)
    for (int k = 0; k < 3; ++k) p[k] += u(rng);
  init_reference(m);
  m.state.x = m.info.X;
  // Velocities of up to 200 m/s over five steps of 10 ns: nodal moves of up
  // to 1% of a cell, strains of a few percent, past the yield strain (0.34%)
  // of the plastic cases.
  std::uniform_real_distribution<double> v(-200, 200);
  for (Vec3& w : m.state.v) w = Vec3(v(rng), v(rng), v(rng));
  if (c.invert) m.state.x[0] = m.state.x[m.state.x.size() - 1] + Vec3(kCell, kCell, kCell);
  return m;
}

// Five steps with the given kernel; the model's arrays after them.
Model run(const Case& c, Hex8Kernel k) {
  set_hex8_kernel(k);
  Model m = make_model(c);
  const double dt = 1e-8;
  for (int step = 0; step < 5; ++step) {
    compute_internal_forces(m, step == 0 ? 0.0 : dt);
    for (std::size_t i = 0; i < m.state.x.size(); ++i) m.state.x[i] += dt * m.state.v[i];
  }
  set_hex8_kernel(Hex8Kernel::automatic);
  return m;
}

// Bitwise equality of two arrays of doubles (memcmp: NaN compares too).
template <class T>
void expect_same(const std::vector<T>& a, const std::vector<T>& b, const char* what,
                 const std::string& label) {
  ASSERT_EQ(a.size(), b.size()) << what;
  if (a.empty()) return;  // (memcmp takes no null pointer, even for 0 bytes)
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(T)), 0)
      << what << " differ (" << label << ")";
}

void expect_same_model(const Model& a, const Model& b, const std::string& label) {
  expect_same(a.corner_f_int, b.corner_f_int, "corner_f_int", label);
  expect_same(a.corner_f_hg, b.corner_f_hg, "corner_f_hg", label);
  expect_same(a.state.f_int, b.state.f_int, "f_int", label);
  expect_same(a.state.f_hg, b.state.f_hg, "f_hg", label);
  const ElementBatch &p = a.batches[0], &q = b.batches[0];
  expect_same(p.F, q.F, "F", label);
  expect_same(p.stress, q.stress, "stress", label);
  expect_same(p.wave_speed, q.wave_speed, "wave_speed", label);
  expect_same(p.state, q.state, "state", label);
  expect_same(p.hg_force, q.hg_force, "hg_force", label);
  expect_same(p.dt_element, q.dt_element, "dt_element", label);
}

std::vector<Case> cases() {
  using H = HourglassDef::Model;
  return {{"elastic", H::viscous},        {"elastic", H::stiffness},
          {"elastic", H::none},           {"j2", H::viscous},
          {"j2", H::stiffness},           {"j2_hypoelastic", H::stiffness},
          {"eos", H::viscous},            {"elastic", H::stiffness, true}};
}

std::string label(const Case& c) {
  const char* h = c.hourglass == HourglassDef::Model::viscous     ? "viscous"
                  : c.hourglass == HourglassDef::Model::stiffness ? "stiffness"
                                                                  : "none";
  return c.material + ", " + h + (c.invert ? ", one inverted element" : "");
}

TEST(Hex8Lanes, PortableLanesAreBitwiseTheScalarKernel) {
  for (const Case& c : cases()) {
    const Model s = run(c, Hex8Kernel::scalar), p = run(c, Hex8Kernel::portable);
    expect_same_model(s, p, label(c));
  }
}

TEST(Hex8Lanes, Avx2LanesAreBitwiseTheScalarKernel) {
  if (!kernel::avx2_supported()) GTEST_SKIP() << "this processor has no AVX2";
  for (const Case& c : cases()) {
    const Model s = run(c, Hex8Kernel::scalar), v = run(c, Hex8Kernel::avx2);
    expect_same_model(s, v, label(c));
  }
}

// The cases exercise what they claim: plastic flow in the j2 cases, a
// stiffness hourglass force, the inverted element's zero step. Without
// these the comparisons above could pass on states that never left zero.
TEST(Hex8Lanes, TheCasesReachPlasticFlowAndHourglassForces) {
  const Model j2 = run({"j2", HourglassDef::Model::stiffness}, Hex8Kernel::scalar);
  double eps_max = 0;
  const auto& mat = std::get<materials::J2Plasticity>(j2.materials[0]);
  for (int e = 0; e < j2.batches[0].size(); ++e)
    eps_max = std::max(eps_max, mat.equivalent_plastic_strain(j2.batches[0].state, e));
  EXPECT_GT(eps_max, 1e-3);  // the velocities of make_model strain past yield
  double hg = 0;
  for (double h : j2.batches[0].hg_force) hg = std::max(hg, std::abs(h));
  EXPECT_GT(hg, 0.0);
  const Model inv = run({"elastic", HourglassDef::Model::stiffness, true}, Hex8Kernel::scalar);
  int zero_steps = 0;
  for (double d : inv.batches[0].dt_element) zero_steps += d == 0;
  EXPECT_GE(zero_steps, 1);  // the inverted element (and any it drags along)
}

}  // namespace
}  // namespace impact
