// The physical range of every scene constant that has one (scene/ranges.hpp,
// issue 14 defect 9): one value past each bound, given by --set so that the
// message is "--set KEY: must be in RANGE, got VALUE" exactly, and the
// bounds themselves accepted. Before the ranges every value below was
// accepted except those that were <= 0.
#include "scene/scene_fixture.hpp"

namespace impact::scene_test {
namespace {

// kFull with one material of each remaining model (unused by the bodies,
// read all the same) and a rigid ball, to reach every ranged key.
const std::string kRanged = replaced(
    replaced(
        kFull, "    young: 5.0e6\n    poisson: 0.45\n",
        "    young: 5.0e6\n    poisson: 0.45\n"
        "  j2: {model: j2_plasticity, density: 8930, young: 117.0e9, poisson: 0.35,\n"
        "       yield: 400.0e6, hardening: 100.0e6,\n"
        "       eos: {model: mie_gruneisen, c0: 3940, s: 1.49, gamma0: 2.0}}\n"
        "  jc: {model: johnson_cook, density: 7830, young: 200.0e9, poisson: 0.29, A: 792.0e6,\n"
        "       B: 510.0e6, n: 0.26, C: 0.014, m: 1.03, reference_strain_rate: 2.0,\n"
        "       melt_temperature: 1793, room_temperature: 300, specific_heat: 477}\n"
        "  mr: {model: mooney_rivlin, density: 1100, c10: 0.3e6, c01: 0.1e6, bulk: 1.0e9}\n"
        "  og: {model: ogden, density: 1100, mu: [0.63e6], alpha: [1.3], bulk: 2.0e9}\n"
        "  tungsten: {model: rigid, density: 19300}\n"),
    "  - name: wall\n",
    "  - name: ball\n    type: rigid\n    material: tungsten\n"
    "    shape: {sphere: {center: [1, 1, 1], radius: 0.01}}\n  - name: wall\n");

struct Case {
  std::string set;    // KEY=VALUE
  std::string range;  // the accepted range as the message gives it
};

const std::string kLength = "[1e-09, 1e+06] m (from 1 nm to 1000 km)";
const std::string kModulus = "[1, 1e+13] Pa (from 1 Pa to ten times diamond's modulus)";
const std::string kModulusOrZero = "[0, 1e+13] Pa (from 0 to ten times diamond's modulus)";
const std::string kCoordinate = "[-1e+06, 1e+06] m (within 1000 km of the origin)";

const std::vector<Case> kScalars{
    {"materials.copper.density=1e9", "[0.001, 1e+08] kg/m^3 (from below any gas to 1e8)"},
    {"materials.copper.density=1e-4", "[0.001, 1e+08] kg/m^3 (from below any gas to 1e8)"},
    {"materials.copper.young=1e14", kModulus},
    {"materials.copper.young=0.5", kModulus},
    {"materials.j2.hardening=1e14", kModulusOrZero},
    {"materials.j2.eos.c0=2e5", "(0, 100000] m/s (the fastest, diamond's, is 12 km/s)"},
    {"materials.j2.eos.s=11", "[0, 10] (tabulated slopes are 0.5 to 3)"},
    {"materials.j2.eos.gamma0=11", "[0, 10] (tabulated values are 0.5 to 3)"},
    {"materials.jc.A=1e14", kModulus},
    {"materials.jc.B=1e14", kModulusOrZero},
    {"materials.jc.n=11", "(0, 10] (exponents of real fits are 0.1 to 1.5)"},
    {"materials.jc.m=11", "(0, 10] (exponents of real fits are 0.1 to 1.5)"},
    {"materials.jc.C=2", "[0, 1] (fits give 0.001 to 0.1)"},
    {"materials.jc.reference_strain_rate=1e13", "[1e-12, 1e+12] 1/s (from creep to shock rates)"},
    {"materials.jc.melt_temperature=2e4", "[0, 10000] K (from 0 K to above any melting point)"},
    {"materials.jc.room_temperature=2e4", "[0, 10000] K (from 0 K to above any melting point)"},
    {"materials.jc.specific_heat=0.5", "[1, 1e+06] J/(kg K) (real ones are 100 to 14300)"},
    {"materials.mr.c10=1e14", kModulusOrZero},
    {"materials.mr.c01=1e14", kModulusOrZero},
    {"materials.mr.bulk=1e14", kModulus},
    {"materials.og.bulk=0.5", kModulus},
    {"materials.og.alpha.0=101", "[-100, 100] (fits give |alpha| up to about 20)"},
    {"materials.og.mu.0=1e14", "[-1e+13, 1e+13] Pa (a modulus: |mu| up to ten times diamond's)"},
    {"materials.tungsten.density=1e9", "[0.001, 1e+08] kg/m^3 (from below any gas to 1e8)"},
    {"bulk_viscosity.linear=1.5", "[0, 1] (0.06 by default; 1 is about critical damping)"},
    {"bulk_viscosity.quadratic=11", "[0, 10] (1.5 by default)"},
    {"bodies.0.mesh.radius=2e6", kLength},
    {"bodies.0.mesh.length=1e-10", kLength},
    {"bodies.0.hourglass.coefficient=1.5", "[0, 1] (0.05 to 0.15 in practice; above 1 unstable)"},
    {"bodies.1.mesh.size.2=1e7", kLength},
    {"bodies.1.mesh.origin.0=2e6", kCoordinate},
    {"bodies.0.translate.2=-2e6", kCoordinate},
    {"bodies.2.shape.sphere.radius=1e-10", kLength},
    {"bodies.2.shape.sphere.center.1=1e7", kCoordinate},
    {"bodies.3.shape.plane.point.2=1e7", kCoordinate},
    {"contacts.0.friction=11", "[0, 10] (real pairs are below about 2)"},
    {"contacts.1.friction.1=11", "[0, 10] (real pairs are below about 2)"},
};

TEST_F(SceneLoader, EveryRangedScalarIsRefusedPastItsBound) {
  ASSERT_NO_THROW(load_scene(write(kRanged)));
  for (const Case& c : kScalars) {
    SCOPED_TRACE(c.set);
    const std::string key = c.set.substr(0, c.set.find('='));
    const std::string value = c.set.substr(c.set.find('=') + 1);
    EXPECT_EQ(error_of(kRanged, {c.set}),
              "--set " + key + ": must be in " + c.range + ", got " + value);
  }
}

// Vectors whose magnitude is bounded: the message gives the magnitude.
TEST_F(SceneLoader, VelocitiesAndGravityAreRefusedPastTheirMagnitude) {
  const std::string speed = "[0, 100000] m/s (up to 100 km/s, above meteoroid impacts)";
  const std::vector<Case> cases{
      {"gravity=[0, 6e7, -8.1e7]", "[0, 1e+08] m/s^2 (up to 1e7 g), got 1.00802e+08"},
      {"bodies.0.initial_velocity=[3e5, 0, 4e5]", speed + ", got 500000"},
      {"bodies.0.initial_angular_velocity=[0, 0, 2e7]",
       "[0, 1e+07] rad/s (up to 1e7 rad/s), got 2e+07"},
      {"bodies.4.motion.velocity=[0, 0, -2e5]", speed + ", got 200000"},
      {"boundary_conditions.1.velocity=[0, 0, -2e5]", speed + ", got 200000"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.set);
    const std::string key = c.set.substr(0, c.set.find('='));
    EXPECT_EQ(error_of(kRanged, {c.set}), "--set " + key + ": magnitude must be in " + c.range);
  }
}

// On the bound is accepted: |(0, 6e7, -8e7)| = 1e8 exactly (the scaled norm
// 8e7 sqrt(0.75^2 + 1) = 8e7 x 1.25 has no rounding), and so are the other
// bounds of the ranges above.
TEST_F(SceneLoader, BoundsThemselvesAreAccepted) {
  const SceneDef d =
      load_scene(write(kRanged), {"gravity=[0, 6e7, -8e7]", "materials.copper.density=1e8",
                                  "materials.copper.young=1e13", "bodies.0.mesh.radius=1e-9",
                                  "bodies.0.hourglass.coefficient=1", "contacts.0.friction=10"});
  EXPECT_EQ(d.gravity.z(), -8e7);
  EXPECT_EQ(d.materials[0].density, 1e8);
  EXPECT_EQ(d.bodies[0].hourglass.coefficient, 1.0);
}

}  // namespace
}  // namespace impact::scene_test
