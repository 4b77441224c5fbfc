// Taylor bar, bilinear copper (REFERENCES.md, code-to-code): L0 = 32.4 mm,
// R0 = 3.2 mm, 227 m/s onto a rigid frictionless wall, 80 us. Converged
// codes: final length 21.42-21.48 mm, impact-face radius 7.11-7.22 mm.
// Issue 4 at CI-sized meshes: length within 0.7% of 21.45 mm, face radius
// within 3% of 7.17 mm, hourglass energy below 10% of internal, |energy
// error| below 2%. The scenes are demos/taylor_bar/ with coarser meshes.
#include <cmath>

#include "verification_support.hpp"
#include "setup/build_model.hpp"

#ifndef IMPACT_SOURCE_DIR
#error "IMPACT_SOURCE_DIR must be defined"
#endif

namespace impact {
namespace {

struct Taylor {
  double length = 0, face_radius = 0, hourglass_ratio = 0, max_error = 0;
};

Taylor run_taylor(const std::string& scene, const std::vector<std::string>& sets) {
  const SceneDef def = load_scene(std::string(IMPACT_SOURCE_DIR) + "/demos/taylor_bar/" + scene, sets);
  Simulation sim(build_model(def), RunOptions{"", true, false, 0});
  Taylor t;
  sim.on_step = [&](const Simulation& s) {
    t.max_error = std::max(t.max_error, std::abs(s.energies().error));
  };
  const RunResult r = sim.run();
  EXPECT_EQ(r.status, "completed") << r.diagnostic;
  const Model& m = sim.model();
  double ymin = 1e30, ymax = -1e30, y0 = 1e30;
  for (int i = 0; i < m.state.size(); ++i) {
    ymin = std::min(ymin, m.state.x[i].y());
    ymax = std::max(ymax, m.state.x[i].y());
    y0 = std::min(y0, m.info.X[i].y());
  }
  // The impact face: the nodes that started on the bar's end (y = y0); its
  // radius is the largest distance from the axis (y) among them.
  for (int i = 0; i < m.state.size(); ++i)
    if (m.info.X[i].y() == y0)
      t.face_radius = std::max(t.face_radius, std::hypot(m.state.x[i].x(), m.state.x[i].z()));
  t.length = ymax - ymin;
  t.hourglass_ratio = r.energies.hourglass / r.energies.internal;
  std::printf("%s: length %.4f mm, face radius %.4f mm, hourglass/internal %.4f, max |energy "
              "error| %.3g, %ld steps, dt %.3g..%.3g s\n",
              scene.c_str(), t.length * 1e3, t.face_radius * 1e3, t.hourglass_ratio, t.max_error,
              r.steps, r.dt_min, r.dt_max);
  return t;
}

void check(const Taylor& t) {
  EXPECT_NEAR(t.length, 21.45e-3, 0.007 * 21.45e-3);
  EXPECT_NEAR(t.face_radius, 7.17e-3, 0.03 * 7.17e-3);
  EXPECT_LT(t.hourglass_ratio, 0.10);
  EXPECT_LT(t.max_error, 0.02);
}

// The demo's own mesh (8 x 80 quad4): 1.6 s.
TEST(TaylorBar, Axisymmetric) { check(run_taylor("taylor_axisymmetric.yaml", {"output.frames=0"})); }

// radial 6, axial 45 (4,860 hex8) instead of the demo's 8 x 60: measured
// 21.53 mm / 7.21 mm here against 21.52 / 7.27 on the demo mesh; radial 4,
// axial 30 gives 21.58 mm, too close to the 0.7% bound to be a fair check.
TEST(TaylorBar, ThreeD) {
  check(run_taylor("taylor_3d.yaml", {"output.frames=0", "bodies.0.mesh.cells.radial=6",
                                      "bodies.0.mesh.cells.axial=45"}));
}

// The same mesh with the hypoelastic J2 update (formulation: hypoelastic,
// materials/plasticity.hpp): the same bounds; measured 21.524 mm / 7.315 mm
// against 21.534 / 7.309 for the finite-strain update (-0.05% / +0.08%),
// 9,766 steps against 9,654, at 0.6x its cost per element-cycle.
TEST(TaylorBar, ThreeDHypoelastic) {
  check(run_taylor("taylor_3d.yaml", {"output.frames=0", "bodies.0.mesh.cells.radial=6",
                                      "bodies.0.mesh.cells.axial=45",
                                      "materials.copper.formulation=hypoelastic"}));
}

// The same mesh with hex8_full (2x2x2 points, F-bar; no hourglass control):
// measured 21.527 mm / 7.25 mm (+0.36% / +1.2%), 9,094 steps (dt down to
// 4.2e-9 s as the face crushes), max |energy error| 1.8e-4. It costs about
// 13x the one-point element per element-cycle (8 plastic updates).
TEST(TaylorBar, ThreeDFullyIntegrated) {
  check(run_taylor("taylor_3d.yaml", {"output.frames=0", "bodies.0.mesh.cells.radial=6",
                                      "bodies.0.mesh.cells.axial=45", "bodies.0.element=hex8_full",
                                      "bodies.0.hourglass.model=none"}));
}

}  // namespace
}  // namespace impact
