// Rigid bodies (type: rigid, issue 3): mass and inertia from the density
// over the mesh, six degrees of freedom, and frictional impact at the
// velocity level through the body's lever arms.
//
// A rigid sphere thrown obliquely onto a rigid plane (REFERENCES.md
// "Coulomb friction"): in full sliding (tan theta >= 3.5 mu (1 + e)) the
// tangential restitution is e_t = 1 - mu (1 + e) / tan(theta) and the spin
// omega' = 2.5 mu (1 + e) v_n / R; tan(theta) = v_t / v_n. A rigid impact
// at the velocity level ends with u_n = 0: e = 0 (perfectly plastic along
// the normal; the bi-potential law has no restitution of its own). Below
// the sliding limit the contact point sticks: v_t' = 5/7 v_t (a solid
// sphere starting to roll).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "contact/contact_geometry.hpp"
#include "verification_support.hpp"

namespace impact {
namespace {

const char* kBall = R"(
end_time: 3.0e-5
time_step: {fixed: 1.0e-6}
materials:
  steel: {model: rigid, density: 7800}
bodies:
  - name: ball
    type: rigid
    material: steel
    mesh: {generate: sphere, radius: 0.01, cells: {radial: 8}, origin: [0, 0, 0.010005]}
    initial_velocity: [1.0, 0, -1.0]
  - name: floor
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
contacts:
  - {pair: [ball, floor], friction: 0.1}
output: {frames: 0}
)";

// The same throws with the ball as a rigid ball (`shape: {sphere}`): an
// exact sphere, I = 2/5 M R^2, so the closed forms hold exactly (to the
// solve's tolerance): e_t = 1 - mu / tan(theta), omega' = 2.5 mu v_n / R,
// and below the sliding limit v_t' = 5/7 v_t with the contact point at rest.
const char* kRigidBall = R"(
end_time: 3.0e-5
time_step: {fixed: 1.0e-6}
materials:
  steel: {model: rigid, density: 7800}
bodies:
  - name: ball
    type: rigid
    material: steel
    shape: {sphere: {center: [0, 0, 0.010005], radius: 0.01}}
    initial_velocity: [1.0, 0, -1.0]
  - name: floor
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
contacts:
  - {pair: [ball, floor], friction: 0.1}
output: {frames: 0}
)";

struct Rebound {
  Vec3 velocity, omega;
  double max_energy_error = 0;
};

// Throws the ball of `scene` (kBall or kRigidBall) at tan(theta) = v_t / v_n.
Rebound throw_ball(double tan_theta, double mu, const char* scene) {
  Rebound out;
  const RunResult r = test::run_scene("rigid_ball", scene,
                                      {"bodies.0.initial_velocity.0=" + std::to_string(tan_theta),
                                       "contacts.0.friction=" + std::to_string(mu)},
                                      [&](const Simulation& s) {
                                        out.velocity = s.model().rigid[0].velocity;
                                        out.omega = s.model().rigid[0].omega;
                                        out.max_energy_error = s.energies().max_abs_error;
                                      });
  EXPECT_EQ(r.status, "completed") << r.diagnostic;
  return out;
}

TEST(RigidBody, ObliqueImpactInFullSlidingRebounds) {
  const double mu = 0.1, v_n = 1.0, R = 0.01;
  for (const double tan_theta : {1.0, 0.5}) {
    const Rebound b = throw_ball(tan_theta, mu, kBall);
    const double e_t = b.velocity.x() / tan_theta;
    const double expected = 1 - mu / tan_theta;
    std::printf("tan theta %.2f, mu %.2f: e_t %.6f (closed form %.6f), v_n' %.3g m/s, spin %.4f rad/s "
                "(closed form %.4f), max |energy error| %.2g\n",
                tan_theta, mu, e_t, expected, b.velocity.z(), b.omega.y(), 2.5 * mu * v_n / R,
                b.max_energy_error);
    // The issue's bound is 3%; the impact of a single node is exact here (a
    // node at the sphere's pole, below the centre), to the solve's tolerance.
    EXPECT_NEAR(e_t, expected, 1e-5);
    EXPECT_NEAR(b.velocity.z(), 0.0, 1e-4);  // e = 0: no normal rebound (the gap closes at 1e-4 m/s)
    // The spin takes the mesh's inertia, not the ideal sphere's: the
    // polyhedron inscribed in the sphere (radial 8) lacks mass at the
    // radius, I / (M R^2) below 2/5, so omega is above 2.5 mu v_n / R
    // (measured +1.13%: I / (M R^2) = 0.3955); within 3%.
    EXPECT_NEAR(b.omega.y(), 2.5 * mu * v_n / R, 0.03 * 2.5 * mu * v_n / R);
    EXPECT_GT(b.omega.y(), 2.5 * mu * v_n / R);
    EXPECT_LT(b.max_energy_error, 1e-4);  // impulse work = kinetic energy lost, to round-off
  }
}

TEST(RigidBody, ObliqueImpactBelowTheSlidingLimitSticks) {
  // tan theta = 1 < 3.5 mu = 1.75: the contact point stops, v_t' = 5/7 v_t
  // for a solid sphere (I = 2/5 M R^2); in general v_t / (1 + I / (M R^2)),
  // and the mesh's I / (M R^2) = 0.3955 (radial 8) gives 0.7166, measured
  // (the 1% bound holds both). The contact point's velocity v_t - omega R
  // is zero.
  const Rebound b = throw_ball(1.0, 0.5, kBall);
  std::printf("sticking: v_t' %.5f (5/7 = %.5f), contact point %.3g m/s\n", b.velocity.x(), 5.0 / 7.0,
              b.velocity.x() - b.omega.y() * 0.01);
  EXPECT_NEAR(b.velocity.x(), 5.0 / 7.0, 0.01 * 5.0 / 7.0);
  EXPECT_NEAR(b.velocity.x() - b.omega.y() * 0.01, 0.0, 1e-5);
}

// A rigid body that lands after the energy check's first 20 steps: its
// whole normal momentum stops in one step. The balance takes its kinetic
// energy in the product form of the half steps (account_energy.cpp), which
// the trapezoidal work of an impulse matches exactly; the interpolated
// velocity at t^n would show a quarter of the landing energy as a one-step
// error (measured 12.9% here: the run was stopped as unstable at the
// landing, step 100). Both balls, 100 um above the floor at 1 m/s.
TEST(RigidBody, LandingAfterTheFirstStepsKeepsTheBalance) {
  for (const char* scene : {kBall, kRigidBall}) {
    Rebound b;
    const std::string lift = scene == kBall ? "bodies.0.mesh.origin=[0, 0, 0.0101]"
                                            : "bodies.0.shape.sphere.center=[0, 0, 0.0101]";
    const RunResult r = test::run_scene("rigid_landing", scene, {lift, "end_time=2.0e-4"},
                                        [&](const Simulation& s) {
                                          b.velocity = s.model().rigid[0].velocity;
                                          b.max_energy_error = s.energies().max_abs_error;
                                        });
    ASSERT_EQ(r.status, "completed") << r.diagnostic;
    std::printf("%s landing at step 100: e_t %.6f, max |energy error| %.2g\n",
                scene == kBall ? "meshed" : "analytic", b.velocity.x(), b.max_energy_error);
    EXPECT_NEAR(b.velocity.x(), 0.9, 1e-5);  // it did land (e_t of the throws above)
    EXPECT_LT(b.max_energy_error, 1e-9);     // exact, to round-off
  }
}

const char* kBox = R"(
end_time: 1.0e-3
time_step: {fixed: 1.0e-5}
materials:
  al: {model: rigid, density: 2700}
bodies:
  - name: brick
    type: rigid
    material: al
    mesh: {generate: box, size: [0.3, 0.2, 0.1], cells: [3, 2, 1], origin: [0, 0, 0]}
    initial_velocity: [1.0, 2.0, 3.0]
    initial_angular_velocity: [0, 0, 40.0]
output: {frames: 0}
)";

TEST(RigidBody, BoxMassInertiaAndTorqueFreeSpin) {
  Vec3 omega0 = Vec3::Zero(), omega1 = Vec3::Zero(), c1 = Vec3::Zero();
  double max_error = 0;
  Mat3 I0 = Mat3::Zero();
  double mass = 0;
  const RunResult r = test::run_scene("rigid_box", kBox, {}, [&](const Simulation& s) {
    const RigidBody& rb = s.model().rigid[0];
    if (s.times().step == 0) {
      omega0 = rb.omega;
      I0 = rb.inertia0;
      mass = rb.mass;
    }
    omega1 = rb.omega;
    c1 = rb.centre;
    max_error = s.energies().max_abs_error;
  });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  // M = rho a b c, I_zz = M (a^2 + b^2) / 12 ...: the Gauss rule is exact
  // on a box (round-off only).
  const double M = 2700 * 0.3 * 0.2 * 0.1;
  EXPECT_NEAR(mass, M, 1e-12 * M);
  EXPECT_NEAR(I0(0, 0), M * (0.04 + 0.01) / 12, 1e-12 * M * 0.1);
  EXPECT_NEAR(I0(1, 1), M * (0.09 + 0.01) / 12, 1e-12 * M * 0.1);
  EXPECT_NEAR(I0(2, 2), M * (0.09 + 0.04) / 12, 1e-12 * M * 0.1);
  EXPECT_NEAR(I0(0, 1), 0.0, 1e-12 * M * 0.1);
  // About a principal axis the spin stays (to round-off) and the centre
  // moves at V: after 1 ms it is at (0.15, 0.1, 0.05) + V t.
  EXPECT_NEAR((omega1 - omega0).norm(), 0.0, 1e-9 * 40);
  EXPECT_NEAR((c1 - Vec3(0.151, 0.102, 0.053)).norm(), 0.0, 1e-12);
  EXPECT_LT(max_error, 1e-12);  // kinetic energy constant: nothing acts on the box
}

// A free rigid block dropped on a deformable one: the impulses pass through
// the rigid body's six degrees of freedom in the coupled solve. Momentum
// is conserved through the impact (no external force; the lower block is
// free), and the energy balance holds.
const char* kDrop = R"(
end_time: 2.0e-5
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.3}
  steel: {model: rigid, density: 7800}
bodies:
  - name: slab
    type: deformable
    material: al
    mesh: {generate: box, size: [0.02, 0.02, 0.005], cells: [8, 8, 2], origin: [0, 0, 0]}
    element: hex8
  - name: weight
    type: rigid
    material: steel
    mesh: {generate: box, size: [0.01, 0.01, 0.005], cells: [3, 3, 1], origin: [0.004, 0.005, 0.0050001]}
    initial_velocity: [0.5, 0, -2.0]
contacts:
  - {pair: [weight, slab], friction: 0.3}
output: {frames: 0}
)";

TEST(RigidBody, RigidOnDeformableConservesMomentum) {
  Vec3 p0 = Vec3::Zero(), p1 = Vec3::Zero();
  double max_error = 0, fn_max = 0;
  int sweeps = 0;
  const RunResult r = test::run_scene("rigid_drop", kDrop, {}, [&](const Simulation& s) {
    const Model& m = s.model();
    const Body& slab = m.bodies[0];
    Vec3 p = m.rigid[0].mass * m.rigid[0].velocity;  // V^{n+1/2}: the momentum after the step
    for (int i = slab.first_node; i < slab.first_node + slab.node_count; ++i) p += m.state.mass[i] * m.state.v[i];
    if (s.times().step == 0) p0 = p;
    p1 = p;
    max_error = s.energies().max_abs_error;
    fn_max = std::max(fn_max, m.contacts[0].normal_force);
    sweeps = std::max(sweeps, s.contact_stats().sweeps);
  });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  std::printf("rigid on deformable: momentum %.6g %.6g %.6g -> %.6g %.6g %.6g kg m/s, peak force %.4g N, "
              "max sweeps %d, max |energy error| %.3g\n",
              p0.x(), p0.y(), p0.z(), p1.x(), p1.y(), p1.z(), fn_max, sweeps, max_error);
  EXPECT_GT(fn_max, 100.0);  // they did collide
  // Impulses are equal and opposite: momentum to round-off of the sums.
  EXPECT_NEAR((p1 - p0).norm(), 0.0, 1e-9 * p0.norm());
  // The energy balance: measured 1.35%. The same scene with the weight an
  // elastic steel block measures 1.43% (frictionless rigid 1.22%): it is
  // the coarse slab (2.5 mm hex8, hourglass 11% of E0) struck by the
  // block's edges, not the rigid coupling. Bound 2%, the issue's bound for
  // contact scenes.
  EXPECT_LT(max_error, 0.02);
}

TEST(RigidBody, RigidBallObliqueImpactMatchesTheClosedForms) {
  const double v_n = 1.0, R = 0.01;
  for (const double tan_theta : {1.0, 0.5}) {
    const double mu = 0.1;
    const Rebound b = throw_ball(tan_theta, mu, kRigidBall);
    std::printf(
        "ball, tan theta %.2f: e_t %.9f (closed form %.9f), spin %.9f rad/s (closed form %.9f), "
        "max |energy error| %.2g\n",
        tan_theta, b.velocity.x() / tan_theta, 1 - mu / tan_theta, b.omega.y(), 2.5 * mu * v_n / R,
        b.max_energy_error);
    // One contact, solved exactly: 1e-9 relative is round-off over the
    // sweeps (the meshed sphere's spin was +1.13% off, its inertia's).
    EXPECT_NEAR(b.velocity.x() / tan_theta, 1 - mu / tan_theta, 1e-9);
    EXPECT_NEAR(b.omega.y(), 2.5 * mu * v_n / R, 1e-9 * 2.5 * mu * v_n / R);
    EXPECT_NEAR(b.velocity.z(), 0.0, 1e-9);
    // The friction term includes the torque's work on the spin (the node
    // is the centre): without it the balance would miss I omega^2 / 2.
    EXPECT_LT(b.max_energy_error, 1e-12);
  }
  const Rebound b = throw_ball(1.0, 0.5, kRigidBall);  // tan theta 1 < 3.5 mu: sticks
  std::printf("ball, sticking: v_t' %.9f (5/7 = %.9f), contact point %.3g m/s\n", b.velocity.x(),
              5.0 / 7.0, b.velocity.x() - b.omega.y() * R);
  EXPECT_NEAR(b.velocity.x(), 5.0 / 7.0, 1e-9);
  EXPECT_NEAR(b.velocity.x() - b.omega.y() * R, 0.0, 1e-9);
}

// A spinning rigid ball thrown obliquely onto a free deformable slab, with
// friction: the impulses reach the ball's six degrees of freedom through
// its contact points R from the centre. Nothing acts from outside, so the
// linear momentum and the angular momentum about the origin (the slab's
// nodes' m x x v, the ball's M c x V + I omega) are conserved through the
// impact; the energy balance holds.
const char* kBallDrop = R"(
end_time: 2.0e-5
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.3}
  steel: {model: rigid, density: 7800}
bodies:
  - name: slab
    type: deformable
    material: al
    mesh: {generate: box, size: [0.02, 0.02, 0.005], cells: [10, 10, 3], origin: [0, 0, 0]}
    element: hex8
  - name: ball
    type: rigid
    material: steel
    shape: {sphere: {center: [0.0103, 0.0097, 0.0100001], radius: 0.005}}
    initial_velocity: [1.0, 0.5, -2.0]
    initial_angular_velocity: [0, 300, 100]
contacts:
  - {pair: [ball, slab], friction: 0.3}
output: {frames: 0}
)";

// The momentum and the angular momentum about the origin of kBallDrop's
// slab (body 0) and ball (rigid body 0) after the step's solve: V^{n+1/2},
// omega^{n+1/2} and the nodes' v^{n+1/2}, at x^n.
struct Momenta {
  Vec3 p, l;
};
Momenta ball_and_slab_momenta(const Model& m) {
  const Body& slab = m.bodies[0];
  const RigidBody& rb = m.rigid[0];
  Momenta out{rb.mass * rb.velocity,
              rb.centre.cross(rb.mass * rb.velocity) +
                  rb.rotation * rb.inertia0 * rb.rotation.transpose() * rb.omega};
  for (int i = slab.first_node; i < slab.first_node + slab.node_count; ++i) {
    out.p += m.state.mass[i] * m.state.v[i];
    out.l += m.state.x[i].cross(m.state.mass[i] * m.state.v[i]);
  }
  return out;
}

TEST(RigidBody, RigidBallOnDeformableConservesMomenta) {
  Vec3 p0, p1, l0, l1;
  double max_error = 0, fn_max = 0, ft_max = 0;
  const RunResult r = test::run_scene("rigid_ball_drop", kBallDrop, {}, [&](const Simulation& s) {
    const Model& m = s.model();
    const Momenta now = ball_and_slab_momenta(m);
    if (s.times().step == 0) {
      p0 = now.p;
      l0 = now.l;
    }
    p1 = now.p;
    l1 = now.l;
    max_error = s.energies().max_abs_error;
    fn_max = std::max(fn_max, m.contacts[0].normal_force);
    ft_max = std::max(ft_max, m.contacts[0].tangential_force.norm());
  });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  std::printf(
      "ball on deformable: momentum %.6g %.6g %.6g -> %.6g %.6g %.6g kg m/s; angular momentum "
      "%.6g %.6g %.6g -> %.6g %.6g %.6g kg m^2/s; peak forces %.4g N normal, %.4g N tangential; "
      "max |energy error| %.3g; relative changes %.2g, %.2g\n",
      p0.x(), p0.y(), p0.z(), p1.x(), p1.y(), p1.z(), l0.x(), l0.y(), l0.z(), l1.x(), l1.y(),
      l1.z(), fn_max, ft_max, max_error, (p1 - p0).norm() / p0.norm(),
      (l1 - l0).norm() / l0.norm());
  EXPECT_GT(fn_max, 100.0);  // they did collide
  EXPECT_GT(ft_max, 10.0);   // and rubbed
  // Equal and opposite impulses: round-off of the sums.
  EXPECT_NEAR((p1 - p0).norm(), 0.0, 1e-9 * p0.norm());
  // Angular momentum: the ball's torque comes from the arm R n of its
  // contact points. Measured 3.6e-9 of |L0| (not round-off: the impulses
  // act at x^n and the sum mixes x^n with v^{n+1/2}); without the arm (the
  // force at the centre) it is 1.4e-2, so 1e-6 tells the two apart.
  EXPECT_NEAR((l1 - l0).norm(), 0.0, 1e-6 * l0.norm());
  // Measured 2.6e-4 (5.2e-2 without the arm); the issue's bound for
  // contact scenes is 2%.
  EXPECT_LT(max_error, 0.02);
}

// A ball much smaller than the elements it strikes: R = 1 mm on a face of
// 10 mm hex8 (hex8_full: one-point hex8 this coarse, struck at a face's
// middle, loses 1% of the energy to its hourglass control's accounting),
// between the face's nodes. The body's nodes never reach the
// sphere; the ball's own contact point against the facet (the second pass
// of detect_contacts.cpp) is what stops it. Checked at every step: the
// ball's distance to that facet less R (exact closest point on the
// bilinear face) never below -0.1 um, i.e. the second-order error of the
// velocity-level gap (dt v)^2 / L ~ 1e-4 um plus the sweep tolerance; and
// the ball is stopped.
//
// The scene: kBallDrop with the small ball on the coarse slab.
const std::vector<std::string> kSmall = {"end_time=1.2e-4",
                                         "bodies.0.mesh.size=[0.02, 0.02, 0.004]",
                                         "bodies.0.mesh.cells=[2, 2, 1]",
                                         "bodies.0.element=hex8_full",
                                         "bodies.1.shape.sphere.center=[0.004, 0.0055, 0.0051]",
                                         "bodies.1.shape.sphere.radius=0.001",
                                         "bodies.1.initial_velocity=[0.5, 0, -2.0]",
                                         "bodies.1.initial_angular_velocity=[0, 0, 0]",
                                         "contacts.0.friction=0.2"};

TEST(RigidBody, SmallRigidBallMeetsAFacetBetweenItsNodes) {
  double lowest = 1, max_error = 0, fn_max = 0, vz_end = 0;
  Vec3 p0 = Vec3::Zero(), p1 = Vec3::Zero();
  const RunResult r = test::run_scene("small_ball", kBallDrop, kSmall, [&](const Simulation& s) {
    const Model& m = s.model();
    const Body& slab = m.bodies[0];
    const RigidBody& rb = m.rigid[0];
    // The top face of the cell under the ball: the slab's top nodes at
    // x, y in {0, 0.01} (box nodes: x fastest, then y, then z; 3 x 3 x 2).
    const int top = slab.first_node + 9;
    const Vec3 corners[4] = {m.state.x[top + 0], m.state.x[top + 1], m.state.x[top + 4],
                             m.state.x[top + 3]};
    const ClosestPoint q = closest_point(rb.centre, std::span<const Vec3>(corners, 4));
    lowest = std::min(lowest, q.gap - 0.001);
    const Vec3 p = ball_and_slab_momenta(m).p;
    if (s.times().step == 0) p0 = p;
    p1 = p;
    max_error = s.energies().max_abs_error;
    fn_max = std::max(fn_max, m.contacts[0].normal_force);
    vz_end = rb.velocity.z();
  });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  std::printf(
      "small ball: lowest gap to the facet %.3g m, peak force %.4g N, final v_z %.4g m/s, "
      "momentum change %.2g, max |energy error| %.3g\n",
      lowest, fn_max, vz_end, (p1 - p0).norm() / p0.norm(), max_error);
  EXPECT_GT(fn_max, 10.0);  // it struck
  EXPECT_GT(lowest, -1e-7);
  // Stopped: the normal impact is inelastic at the velocity level, and the
  // free slab (130 times the ball's mass) moves on with it at 0.015 m/s.
  EXPECT_GT(vz_end, -0.05 * 2.0);
  EXPECT_NEAR((p1 - p0).norm(), 0.0, 1e-9 * p0.norm());
  // Measured 0.63% (one-step spikes of the masters' kinetic energy, the
  // ball being stopped against four heavy nodes at once); the issue's bound
  // for contact scenes is 2%.
  EXPECT_LT(max_error, 0.02);
}

}  // namespace
}  // namespace impact
