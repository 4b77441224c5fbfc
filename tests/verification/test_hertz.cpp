// Hertz impact (REFERENCES.md "Hertz impact"): Chung & Ooi (2011) test 1 as
// one glass sphere at 10 m/s on a rigid frictionless wall (the symmetry plane
// of the two-sphere test). R = 10 mm, E = 48 GPa, nu = 0.2, rho = 2800:
// E* = E / (1 - nu^2) = 50 GPa, m = 4/3 pi R^3 rho = 11.73 g,
// F_max = 10.70 kN, t_c = 40.3 us (closed form, the values of the paper).
//
// Measures. The peak is the largest contact force of any step (the pair's
// normal_force, the impulse over dt_n) and, beside it, the largest 1 us
// window average: the impulse of the steps within +-0.5 us of a step over
// the time they span, which is the sphere's momentum change over the window
// divided by it (the contact is the only force on the sphere). 1 us is t_c / 40:
// it lowers a Hertz peak by (pi^2 / 16) (w / t_c)^2 = 0.04%, and it spans
// 30 to 50 steps, so a one-step spike (a node stopped at once as it
// arrives) could not set it. Measured, the two agree within 0.2% on every mesh:
// at the peak no node arrives (the approach is stationary), and an arrival
// elsewhere is a kink in F(t), not a spike (the arriving node's neighbours
// already hold the surface around it: at radial 60 the per-step force never
// leaves the 1 us average by more than 60 N). The duration is the time from
// the first to the last step with a contact force. The first contact is at
// step 0: the initial gap is 0.1 um, closed within the first step (21 ns at
// radial 60), so it shifts nothing measurable (a zero gap gives the same peak
// and the duration within 0.03 us); the runs end at 60 us (3D: 46 us), after
// the last contact (39 us; 3D 41 us) and with the sphere flying off.
//
// Axisymmetric (half disc, quad4, the demo demos/hertz/hertz_axisymmetric.yaml),
// measured against 10.70 kN and 40.3 us (per-step peak, 1 us window, duration),
// `model: elastic` (Hencky):
//   radial  40: 11.41 kN (+6.7%), 11.41 (+6.6%), 38.94 us (-3.4%)
//   radial  60: 11.18 kN (+4.5%), 11.17 (+4.4%), 39.05 us (-3.1%)
//   radial  80: 11.33 kN (+5.9%), 11.32 (+5.8%), 38.95 us (-3.3%)
//   radial 100: 11.26 kN (+5.2%), radial 120: 11.30 (+5.6%), radial 160: 11.30 (+5.6%),
//   all 38.95..38.98 us (-3.3%).
// `model: linear_elastic` (Hooke's law, sigma = lambda tr(eps) I + 2 mu eps,
// eps = sym(F) - I: the law of Hertz's theory), the same meshes:
//   radial  40: 11.34 kN (+5.9%), 11.33 (+5.9%), 39.14 us (-2.9%)
//   radial  60: 11.17 kN (+4.4%), 11.17 (+4.3%), 39.18 us (-2.8%)
//   radial  80: 11.26 kN (+5.2%), 11.24 (+5.1%), 39.10 us (-3.0%)
//   radial 100: 11.23 kN (+5.0%), 11.22 (+4.9%), 39.13 us (-2.9%)
//   radial 120: 11.23 kN (+4.9%), 11.22 (+4.9%), 39.11 us (-2.9%)
//   radial 160: 11.23 kN (+4.9%), 11.22 (+4.8%), 39.12 us (-2.9%)
// (energy error below 7e-6, restitution 0.997..0.9998 on all of them).
// The peak is converged from radial 100 on (100, 120 and 160 agree to
// 0.06%, either law); below that it moves by +-1% with the mesh as a ring
// of nodes does or does not join the contact just before the peak (radial
// 60: rings join at 0.37, 1.6, 4.3, 8.5 and 17.7 us, the last one 2 us
// before the peak). Nothing else in the run moves it (radial 60, Hencky): no
// hourglass control 11.19 kN, stiffness hourglass 11.16, no bulk viscosity
// 11.18, cfl 0.5 11.18, zero initial gap 11.18.
//
// Why the converged peak is ~5% above Hertz's: the ball is not a half-space.
// Hertz's approach delta_H = (3 F / (4 E* sqrt(R)))^(2/3) is that of a
// half-space loaded at infinity; the ball is held by its own inertia within
// ~R of the contact, so its centre of mass approaches the wall by less at a
// given force (the half-space's far field at depth R alone, Boussinesq's
// u_z = F (1 + nu) (3 - 2 nu) / (2 pi E R) on the axis, Johnson, Contact
// Mechanics, 1985, Sec. 3.2, is 4% of delta_H at the peak). The correction
// is of order F / (E R delta_H) ~ a / R, 0.117 here. finite_ball.hpp
// computes it: Hertz's
// own quasi-static impact, linear elastic, on the finite ball (its own mesh,
// element and solver; FiniteBallReference below). It gives Hertz's figures
// where a / R -> 0 (+0.4% peak at 0.01 m/s, a / R = 0.007), and at 10 m/s
// a force-approach curve 10% stiffer than Hertz's at the peak (the engine's,
// measured from the centre of mass: 11%), a peak of 11.29 kN (+5.5%) and a
// duration of 38.8 us (-3.8%); at 1 m/s +1.8%. The engine's converged
// linear_elastic run is -0.6% and +0.8% from it (1 m/s, radial 160: +2.0%,
// +0.2% from it): what is left is what the reference leaves out, the ball's
// vibration (the engine's restitution 0.9997) and the finite-deformation
// kinematics (strain p0 / E* = 2 a / (pi R) = 7%). Hencky's law adds +0.8%
// to the converged peak (the 10% volume change under 3.7 GPa, where tau / J
// and Hooke's law differ); neo-Hookean, radial 100: +4.2%, -2.5%.
// So Hertz's closed form is itself 5.5% low for this ball at this speed,
// and the issue's 5% on the peak leaves a correct solver about a point: the
// engine's converged peak is +4.9% (AxisymmetricPeakForce holds it to the
// issue's 5% and to 1.5% of the finite ball). The duration is within 5% on
// every mesh (Hencky -3.1..-3.6% from radial 30 to 160, linear_elastic
// -2.8..-3.0% from 40 to 160).
//
// 3D (full sphere, hex8, cubed-sphere O-grid), measured:
//   radial  8: 9.07 kN (-15.2%), 47.98 us (+19.1%)
//   radial 12: 12.32 kN (+15.1%), 41.13 us (+2.1%)
//   radial 16: 11.59 kN (+8.3%), 39.53 us (-1.9%)
//   radial 20: 10.58 kN (-1.1%), 40.92 us (+1.5%)   <- the CI mesh
//              (linear_elastic: 10.45 kN (-2.3%), 41.33 us (+2.6%), 1 us window)
//   radial 24: 11.42 kN (+6.7%), 40.27 us (-0.1%)
//   radial 28: 11.37 kN (+6.3%), 39.48 us (-2.0%)
// The surface node spacing at the pole is pi R / (4k) = 0.79 mm at radial
// 20 against the contact radius 1.17 mm: 13 nodes in contact at the peak
// (9 at radial 12 and 16, 21 at 24 and 28). Below radial 24 the peak moves
// by up to 15% as whole rings of the node grid join the patch; from 24 on it
// settles towards the axisymmetric converged +5.6%. Radial 20 (32,000 hex8,
// 33,281 nodes, ~800 steps) is the largest mesh that runs in CI time (15-18 s
// measured on two shared, busy cores); it is within the issue's 10% with
// margin, as are 16, 24 and 28, but 12 and 8 are not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "finite_ball.hpp"
#include "verification_support.hpp"

namespace impact {
namespace {

using test::FiniteBall;

// Chung & Ooi (2011) test 1 (REFERENCES.md).
constexpr double kHertzForce = 10.70e3;     // N
constexpr double kHertzDuration = 40.3e-6;  // s
constexpr double kRadius = 0.010, kDensity = 2800, kSpeed = 10.0;

// demos/hertz/hertz_axisymmetric.yaml without its outputs.
const char* kAxisymmetric = R"(
dimension: axisymmetric
end_time: 60.0e-6
materials:
  glass: {model: elastic, density: 2800, young: 48.0e9, poisson: 0.2}
bodies:
  - name: ball
    type: deformable
    material: glass
    mesh: {generate: disc, radius: 0.010, cells: {radial: 60}, half: true, origin: [0, 0.0100001]}
    element: quad4
    initial_velocity: [0, -10.0]
  - name: wall
    type: surface
    shape: {plane: {point: [0, 0], normal: [0, 1]}}
contacts:
  - {pair: [ball, wall]}
output: {frames: 0}
)";

const char* kSphere = R"(
dimension: 3d
end_time: 46.0e-6
materials:
  glass: {model: elastic, density: 2800, young: 48.0e9, poisson: 0.2}
bodies:
  - name: ball
    type: deformable
    material: glass
    mesh: {generate: sphere, radius: 0.010, cells: {radial: 20}, origin: [0, 0, 0.0100001]}
    element: hex8
    initial_velocity: [0, 0, -10.0]
  - name: wall
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
contacts:
  - {pair: [ball, wall]}
output: {frames: 0}
)";

struct HertzResult {
  std::string status, diagnostic;
  double peak = 0;         // largest per-step contact force
  double peak_window = 0;  // largest 1 us window average
  double t_first = -1, t_last = -1;
  double impulse = 0;    // sum of F dt_n
  double momentum0 = 0;  // |m v| at t = 0
  double rebound = 0;    // mass-averaged velocity along the wall normal at the end
  double max_error = 0;  // largest |energy_error|
  double lowest = 0;     // lowest node coordinate along the wall normal (the wall is at 0)
  double wall_seconds = 0;
  double duration() const { return t_last - t_first; }
};

// Runs a scene (wall normal along `axis`) and applies the measures of the
// file comment.
HertzResult run_hertz(const char* yaml, int axis, const std::vector<std::string>& sets = {}) {
  HertzResult r;
  std::vector<double> t, f, w;
  bool first = true;
  const RunResult res = test::run_scene("hertz", yaml, sets, [&](const Simulation& s) {
    const Model& m = s.model();
    const double fn = m.contacts[0].normal_force;
    const double dtn = s.times().dt_n > 0 ? s.times().dt_n : s.times().dt_next;
    t.push_back(s.times().t);
    f.push_back(fn);
    w.push_back(dtn);
    if (fn > 0) {
      if (r.t_first < 0) r.t_first = s.times().t;
      r.t_last = s.times().t;
    }
    r.impulse += fn * dtn;
    const Vec3 v = test::body_velocity(s, 0);
    if (first) {
      double mass = 0;
      for (int i = 0; i < m.state.size(); ++i) mass += m.state.mass[i];
      r.momentum0 = mass * std::abs(v[axis]);
      r.lowest = m.state.x[0][axis];
      first = false;
    }
    r.rebound = v[axis];
    r.max_error = std::max(r.max_error, std::abs(s.energies().error));
    for (int i = 0; i < m.state.size(); ++i) r.lowest = std::min(r.lowest, m.state.x[i][axis]);
  });
  r.status = res.status;
  r.diagnostic = res.diagnostic;
  r.wall_seconds = res.wall_seconds;
  // 1 us window averages, by two pointers over the (increasing) step times.
  const double half = 0.5e-6;
  double sum_f = 0, sum_w = 0;
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    r.peak = std::max(r.peak, f[i]);
    while (hi < t.size() && t[hi] <= t[i] + half) {
      sum_f += f[hi] * w[hi];
      sum_w += w[hi];
      ++hi;
    }
    while (t[lo] < t[i] - half) {
      sum_f -= f[lo] * w[lo];
      sum_w -= w[lo];
      ++lo;
    }
    if (sum_w > 0) r.peak_window = std::max(r.peak_window, sum_f / sum_w);
  }
  std::printf(
      "%s: peak %.4g kN (%+.2f%%), 1 us window %.4g kN (%+.2f%%), duration %.4g us (%+.2f%%), "
      "impulse / (2 m v) %.4f, rebound %.4g m/s, max |energy error| %.2g, lowest node %.3g m, "
      "wall %.1f s\n",
      r.status.c_str(), r.peak / 1e3, 100 * (r.peak / kHertzForce - 1), r.peak_window / 1e3,
      100 * (r.peak_window / kHertzForce - 1), r.duration() * 1e6,
      100 * (r.duration() / kHertzDuration - 1), r.impulse / (2 * r.momentum0), r.rebound,
      r.max_error, r.lowest, r.wall_seconds);
  return r;
}

std::vector<std::string> radial(int n) {
  return {"bodies.0.mesh.cells.radial=" + std::to_string(n)};
}

// The finite-ball reference (finite_ball.hpp) of this case: Hertz's
// quasi-static impact with the ball's own elastic field in place of the
// half-space's. Its finest mesh is shared by the tests below.
const FiniteBall& finite_ball() {
  static const FiniteBall ball(kRadius, 48.0e9, 0.2, kDensity, {2.5e-5, 1.04, 0.03}, 3.5e-3);
  return ball;
}

// Its peak force and duration at 10 m/s, scaled to this file's Hertz figures
// (the reference's polygonal ball weighs 0.02% less than the ball).
FiniteBall::Point finite_ball_at_peak() {
  static const FiniteBall::Point peak = finite_ball().impact(kSpeed).back();
  return peak;
}
double finite_ball_peak() {
  return finite_ball_at_peak().force / finite_ball().hertz_peak(kSpeed) * kHertzForce;
}
double finite_ball_duration() {
  return 2 * finite_ball_at_peak().time / finite_ball().hertz_duration(kSpeed) * kHertzDuration;
}

// What the runs must do whatever the mesh: complete, lose no contact
// energy beyond what the wall takes (velocity-level impacts dissipate the
// arrival speed of each node, which the energy balance counts), never let
// a node through the wall, and send the sphere back.
void check_common(const HertzResult& r, double min_restitution) {
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  EXPECT_LT(r.max_error, 0.01);  // REFERENCES.md: balance within 1% for conservative runs
  // The velocity-level contact lands a node on the plane exactly (g^{n+1} =
  // 0 to round-off); 1e-12 m is 1e-10 R.
  EXPECT_GT(r.lowest, -1e-12);
  // The 0.1 um gap closes at 10 m/s in 10 ns: the first step at radial 60
  // (21 ns), the second at radial 120 (9.4 ns steps).
  EXPECT_LE(r.t_first, 1e-8);
  // Momentum: the wall's impulse is m v (1 + e), e the coefficient of
  // restitution; elastic Hertz has e = 1, the FE sphere keeps some energy in
  // vibration (measured e = 0.9986 axisymmetric radial 60, 0.978 3D radial 20).
  const double e = r.impulse / r.momentum0 - 1;
  EXPECT_GT(e, min_restitution);
  EXPECT_LE(e, 1.0 + 1e-3);
  EXPECT_GT(r.rebound, 0);
}

TEST(Hertz, AxisymmetricDurationReboundAndEnergy) {
  const HertzResult r = run_hertz(kAxisymmetric, 1);
  check_common(r, 0.99);
  // The issue's 5% on the duration (measured -3.1% here, -3.1..-3.6% on
  // every mesh from radial 30 to 160).
  EXPECT_NEAR(r.duration(), kHertzDuration, 0.05 * kHertzDuration);
  // The two peak measures agree (file comment: no spike sets the peak).
  EXPECT_NEAR(r.peak_window, r.peak, 0.005 * r.peak);
  // Against the finite ball (measured -1.1% here; Hencky converges to
  // +0.1% from it, radial 120 and 160): 2% for the +-1% that this mesh
  // moves the peak by (file comment) and as much again for what the
  // reference leaves out (AxisymmetricPeakForce) and Hencky's law puts in.
  const double ref_peak = finite_ball_peak();
  std::printf("finite ball: peak %.5g kN; engine %+.2f%% from it\n", ref_peak / 1e3,
              100 * (r.peak_window / ref_peak - 1));
  EXPECT_NEAR(r.peak_window, ref_peak, 0.02 * ref_peak);
}

TEST(Hertz, FiniteBallReference) {
  // Where Hertz's half-space holds (a / R -> 0) the reference is Hertz's:
  // at 0.01 m/s (peak 2.8 N, a / R = 0.007, 35 cells across a).
  {
    const FiniteBall small(kRadius, 48.0e9, 0.2, kDensity, {2e-6, 1.1, 0.04}, 0.3e-3);
    const FiniteBall::Point peak = small.impact(0.01, 0.01).back();
    std::printf(
        "0.01 m/s: quasi-static peak %.5g N against Hertz %.5g N (%+.2f%%), t_c %.5g us "
        "(%+.2f%%)\n",
        peak.force, small.hertz_peak(0.01), 100 * (peak.force / small.hertz_peak(0.01) - 1),
        2e6 * peak.time, 100 * (2 * peak.time / small.hertz_duration(0.01) - 1));
    // 1%: the finite-ball correction is still there, ~ a / R: +5.5% at a / R
    // = 0.117 scales to +0.34% at 0.007 (measured +0.42% and -0.21%).
    EXPECT_NEAR(peak.force, small.hertz_peak(0.01), 0.01 * small.hertz_peak(0.01));
    EXPECT_NEAR(2 * peak.time, small.hertz_duration(0.01), 0.01 * small.hertz_duration(0.01));
  }
  // At 10 m/s: converged (a coarser mesh gives the same peak) and stiffer
  // than Hertz's curve by an amount that grows with a / R.
  const FiniteBall coarse(kRadius, 48.0e9, 0.2, kDensity, {5e-5, 1.06, 0.04}, 3.5e-3);
  const std::vector<FiniteBall::Point> c = coarse.impact(kSpeed), f = finite_ball().impact(kSpeed);
  for (std::size_t i = 0; i < f.size(); i += 100)
    std::printf("F %8.1f N  a_H / R %.4f  delta / delta_H %.5f  F / F_H(delta) %.5f  nodes %d\n",
                f[i].force, std::sqrt(f[i].hertz_approach / kRadius),
                f[i].approach / f[i].hertz_approach,
                std::pow(f[i].hertz_approach / f[i].approach, 1.5), f[i].contact_nodes);
  const double hertz = finite_ball().hertz_peak(kSpeed);
  std::printf(
      "10 m/s: quasi-static peak %.5g N (%d nodes), %.5g N (%d nodes) against Hertz %.5g N "
      "(%+.2f%%); t_c %.5g us (%+.2f%%)\n",
      c.back().force, coarse.node_count(), f.back().force, finite_ball().node_count(), hertz,
      100 * (f.back().force / hertz - 1), 2e6 * f.back().time,
      100 * (2 * f.back().time / finite_ball().hertz_duration(kSpeed) - 1));
  // Converged: halving the cells moves the peak by 0.08% (measured; a
  // finer mesh still, 24,090 nodes, gives 11,275 N); 0.3% is a quarter of
  // the room AxisymmetricPeakForce leaves the engine.
  EXPECT_NEAR(c.back().force, f.back().force, 0.003 * f.back().force);
  EXPECT_NEAR(c.back().time, f.back().time, 0.003 * f.back().time);
}

// The issue's bound on a converged mesh (radial 120: the peak within 0.06%
// of radial 100 and 160), with the law of Hertz's theory. It is not
// hyperelastic at finite strain (materials/linear_elastic.cpp), so a strain
// cycle could make or lose energy; the restitution says it does not
// measurably here (e = 0.9997, check_common's e > 0.99), energy error 3e-7.
TEST(Hertz, AxisymmetricPeakForce) {
  std::vector<std::string> sets = radial(120);
  sets.emplace_back("materials.glass.model=linear_elastic");
  const HertzResult r = run_hertz(kAxisymmetric, 1, sets);
  check_common(r, 0.99);
  EXPECT_NEAR(r.peak_window, r.peak, 0.005 * r.peak);  // as the Hencky test
  const double ref_peak = finite_ball_peak(), ref_duration = finite_ball_duration();
  std::printf("finite ball: peak %.5g kN, duration %.5g us; engine %+.2f%%, %+.2f%% from it\n",
              ref_peak / 1e3, ref_duration * 1e6, 100 * (r.peak_window / ref_peak - 1),
              100 * (r.duration() / ref_duration - 1));
  // The issue's 5% against Hertz's closed form (measured +4.9% and -2.9%).
  EXPECT_NEAR(r.peak_window, kHertzForce, 0.05 * kHertzForce);
  EXPECT_NEAR(r.duration(), kHertzDuration, 0.05 * kHertzDuration);
  // Against the finite ball, which has the physics the closed form drops
  // (measured -0.6% and +0.8%): 1.5% for what the reference leaves out (the
  // ball's vibration, the finite-deformation kinematics: file comment),
  // each of the order of a / R times the ~5% that the ball's size makes.
  EXPECT_NEAR(r.peak_window, ref_peak, 0.015 * ref_peak);
  EXPECT_NEAR(r.duration(), ref_duration, 0.015 * ref_duration);
}

TEST(Hertz, Sphere3dHex8) {
  const HertzResult r = run_hertz(kSphere, 2);
  check_common(r, 0.95);
  // The issue's 10% on both (measured -1.1% and +1.5% at radial 20; the
  // file comment has the mesh sweep).
  EXPECT_NEAR(r.peak_window, kHertzForce, 0.10 * kHertzForce);
  EXPECT_NEAR(r.peak, kHertzForce, 0.10 * kHertzForce);
  EXPECT_NEAR(r.duration(), kHertzDuration, 0.10 * kHertzDuration);
  // The mesh is inside the ball (its surface quads are inscribed): its mass
  // is short by the volume deficit, 0.75% at radial 12 and 0.27% at 20
  // (test_mesh_generators); m v = 0.1173 kg m/s for the ball.
  const double ball = 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3) * kDensity * kSpeed;
  EXPECT_LT(r.momentum0, ball);
  EXPECT_GT(r.momentum0, 0.99 * ball);
}

}  // namespace
}  // namespace impact
