// Fixed and prescribed-velocity boundary conditions: the constrained
// components follow their values exactly, and the work the prescribed
// motion does (external_work, from the reaction forces) is what the body
// stores and carries (internal + kinetic).
#include <gtest/gtest.h>

#include "run/simulation.hpp"
#include "test_support.hpp"
#include "setup/build_model.hpp"

namespace impact {
namespace {

TEST(BoundaryConditions, PrescribedVelocityDoesTheWorkTheBodyStores) {
  // A 1 x 1 x 4 cm column, base fixed, top pulled up at 1 m/s for 40 us:
  // about 3 wave transits (c = 1160 m/s), a tensile strain of 1e-3.
  SceneDef def = test::block_scene(Dimension::three_d, Vec3(0.01, 0.01, 0.04), {2, 2, 8});
  def.end_time = 40e-6;
  BoundaryConditionDef base, top;
  base.nodes.body = top.nodes.body = "block";
  base.nodes.has_box = top.nodes.has_box = true;
  base.nodes.box_min = Vec3(-1, -1, -1);
  base.nodes.box_max = Vec3(1, 1, 0);
  base.fix = {true, true, true};
  top.nodes.box_min = Vec3(-1, -1, 0.04);
  top.nodes.box_max = Vec3(1, 1, 1);
  top.has_velocity = true;
  top.velocity = Vec3(0, 0, 1.0);
  def.boundary_conditions = {base, top};
  Simulation sim(build_model(def), RunOptions{"", true, false, 1});
  double worst_fixed = 0, worst_prescribed = 0;
  sim.on_step = [&](const Simulation& s) {
    const Model& m = s.model();
    for (int i = 0; i < m.state.size(); ++i) {
      if (m.info.X[i].z() == 0.0)
        worst_fixed = std::max(worst_fixed, (m.state.x[i] - m.info.X[i]).norm());
      if (m.info.X[i].z() == 0.04)
        worst_prescribed = std::max(
            worst_prescribed,
            std::abs(m.state.x[i].z() - (0.04 + 1.0 * s.times().t)) +
                std::abs(m.state.x[i].x() - m.info.X[i].x()));
    }
  };
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  EXPECT_EQ(worst_fixed, 0.0);  // fixed nodes never move, exactly
  // Prescribed nodes: x = X + v t up to the round-off of summing the steps
  // (about 300 steps of 1.3e-7 m on 0.04 m: 1e-15 m).
  EXPECT_LT(worst_prescribed, 1e-12);
  const Energies& e = r.energies;
  std::printf("external work %.6g J, internal %.6g J, kinetic %.6g J, hourglass %.3g J\n",
              e.external, e.internal, e.kinetic, e.hourglass);
  EXPECT_GT(e.external, 0.0);
  // E_0 is the kinetic energy of the top nodes, moving from t = 0. Balance
  // within 1% of the work done: the trapezoidal rule is second order in dt.
  EXPECT_NEAR(e.internal + e.kinetic + e.hourglass - e.initial, e.external, 0.01 * e.external);
  // Not asserted on max_abs_energy_error: the impulsive start of the top
  // nodes makes the first step's v^n overshoot (24% of the tiny energies at
  // t = 1 step, 2% by step 6); the run's final balance is what is checked.
  EXPECT_LT(std::abs(r.energies.error), 0.01);
}

}  // namespace
}  // namespace impact
