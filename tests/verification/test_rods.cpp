// Rods (element: rod, issue 15) run as scenes: the kernel of
// elements/rod.hpp wired into the step (setup/rod_setup.cpp,
// elements/rod_forces.cpp, step/rod_rotations.cpp, the energy account).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "contact/rod_contact.hpp"
#include "study/measures.hpp"
#include "verification_support.hpp"

namespace impact {
namespace {

constexpr double kE = 2.1e11, kNu = 0.3, kRho = 7800;

// A cantilever, clamped at x = 0 (positions and rotations), whose tip is
// moved sideways by delta along y by a velocity table (up and back down to
// 0 over 2T: the tip comes to rest at delta with a vibration of relative
// amplitude ~ 4 / (omega_1 T)^2 ~ 1e-3). The tip's reaction (the force the
// boundary condition applies) against Euler-Bernoulli 3 EI delta / L^3.
const char* kCantilever = R"(
end_time: 0.3
materials:
  steel: {model: elastic, young: 2.1e11, poisson: 0.3, density: 7800}
bodies:
  - name: rod
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.02}
    mesh: {generate: rod, length: 1.0, cells: 20, axis: x}
boundary_conditions:
  - nodes: {body: rod, group: start}
    fix: [x, y, z, rx, ry, rz]
  - nodes: {body: rod, group: end}
    motion: {table: [[0, 0, 0, 0], [0.1, 0, 0.002, 0], [0.2, 0, 0, 0]]}
output: {frames: 0}
)";

TEST(Rods, CantileverTipLoadMatchesEulerBernoulli) {
  // r / L = 0.02: Timoshenko's shear term 3 EI / (k G A L^2) = 9e-4 of the
  // deflection; the linear elements' one-point error 1 / (4 n^2) = 6e-4
  // (n = 20); delta / L = 2e-4 keeps the tension of the held tip's x
  // (second order, ~ 1e-7 of the force) out. Tolerance 1%, as issue 15 asks.
  Vec3 reaction = Vec3::Zero(), tip = Vec3::Zero();
  const RunResult r = test::run_scene("rod_cantilever", kCantilever, {}, [&](const Simulation& s) {
    const Model& m = s.model();
    const int i = m.bodies[0].first_node + m.bodies[0].node_count - 1;
    reaction = m.state.f_ext_old[i];  // swapped in by account_energy: this step's
    tip = m.state.x[i] - m.info.X[i];
  });
  ASSERT_EQ(r.status, "completed");
  const double r0 = 0.02, L = 1.0;
  const double EI = kE * std::numbers::pi * std::pow(r0, 4) / 4;
  const double delta = 0.002 * 0.1;  // the table's area
  EXPECT_NEAR(tip.y(), delta, 1e-9 * delta + 1e-12);
  const double P = 3 * EI * delta / (L * L * L);
  std::printf("cantilever: reaction %.6g N, Euler-Bernoulli %.6g N, ratio %.5f\n", reaction.y(), P,
              reaction.y() / P);
  EXPECT_NEAR(reaction.y() / P, 1.0, 0.01);
  EXPECT_LT(std::abs(r.energies.error), 1e-3);
}

// A stubby cantilever (L / r = 5, 20 cells): the same tip displacement,
// now over 2T = 20 ms (its first mode, ~ 1.5e4 rad/s, rings at
// 4 / (omega T)^2 ~ 2e-4). Shear adds P L / (k_s G A) to Euler-Bernoulli's
// P L^3 / (3 E I): 8% here, with the section's k_s = 0.9 (rod.cpp). The
// reaction against Timoshenko's P = delta / (L^3 / (3 E I) + L / (k_s G A))
// within 1% (the one-point bending error 1 / (4 n^2) = 6e-4 of the
// bending part; the vibration, 2e-4), and visibly off Euler-Bernoulli's.
TEST(Rods, StubbyCantileverMatchesTimoshenko) {
  std::string scene = kCantilever;
  const std::string table = "[[0, 0, 0, 0], [0.1, 0, 0.002, 0], [0.2, 0, 0, 0]]";
  scene.replace(scene.find(table), table.size(), "[[0, 0, 0, 0], [0.01, 0, 0.002, 0], [0.02, 0, 0, 0]]");
  Vec3 reaction = Vec3::Zero(), tip = Vec3::Zero();
  const RunResult r = test::run_scene(
      "rod_stubby_cantilever", scene,
      {"end_time=0.021", "bodies.0.mesh.length=0.1"}, [&](const Simulation& s) {
        const Model& m = s.model();
        const int i = m.bodies[0].first_node + m.bodies[0].node_count - 1;
        reaction = m.state.f_ext_old[i];
        tip = m.state.x[i] - m.info.X[i];
      });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  const double r0 = 0.02, L = 0.1, A = std::numbers::pi * r0 * r0;
  const double EI = kE * std::numbers::pi * std::pow(r0, 4) / 4, G = kE / (2 * (1 + kNu));
  const double delta = 0.002 * 0.01;
  EXPECT_NEAR(tip.y(), delta, 1e-9 * delta + 1e-12);
  const double P_eb = 3 * EI * delta / (L * L * L);
  const double P = delta / (L * L * L / (3 * EI) + L / (0.9 * G * A));
  std::printf(
      "stubby cantilever: reaction %.6g N, Timoshenko %.6g N (ratio %.5f), Euler-Bernoulli %.6g N "
      "(ratio %.5f)\n",
      reaction.y(), P, reaction.y() / P, P_eb, reaction.y() / P_eb);
  EXPECT_NEAR(reaction.y() / P, 1.0, 0.01);
  EXPECT_LT(reaction.y() / P_eb, 0.95);  // shear matters here: the test can tell the two apart
}

// `impact check` names the rod element that sets the step (the rods'
// step used to be reported as "no element limits it"), and the body line
// counts its rod elements (it said "deformable, 0 , 21 nodes").
TEST(Rods, CheckNamesTheRodElementThatSetsTheStep) {
  const std::string scene = test::write_temp_scene("rod_check", kCantilever);
  std::ostringstream o, e;
  ASSERT_EQ(cli_main({"check", scene}, o, e), 0) << e.str();
  EXPECT_NE(o.str().find("s (rod element "), std::string::npos) << o.str();
  EXPECT_NE(o.str().find("rod: deformable, 20 rod, 21 nodes"), std::string::npos) << o.str();
  EXPECT_NE(o.str().find(" of body 'rod'"), std::string::npos) << o.str();
  EXPECT_EQ(o.str().find("no element limits it"), std::string::npos) << o.str();
}

// The same cantilever through the CLI with reaction probes (SCENE.md
// "Additions of the second wave"): at rest, the clamp holds the tip's load
// and its moment, -P along y and -P L about z (the tip force P y at x = L
// has the moment L x P y = P L z about the clamp), within the 1% of the
// test above (the vibration left, ~1e-3, and the shear and one-point
// terms, < 1e-3); the tip's rotations are free, so its moment is exactly 0.
TEST(Rods, ReactionProbesHoldTheTipLoadAndItsMoment) {
  namespace fs = std::filesystem;
  std::string text = kCantilever;
  const std::string output = "output: {frames: 0}";
  text.replace(text.find(output), output.size(), R"(output:
  frames: 0
  probes:
    - {nodes: {body: rod, group: start}, quantity: reaction}
    - {nodes: {body: rod, group: end}, quantity: reaction})");
  const std::string scene = test::write_temp_scene("rod_reactions", text);
  const fs::path out = fs::temp_directory_path() / "impact_tests" / "rod_reactions";
  fs::remove_all(out);
  std::ostringstream o, e;
  ASSERT_EQ(cli_main({"run", scene, "--out", out.string(), "--quiet"}, o, e), 0) << e.str();
  const History h = read_history((out / "history.csv").string());
  const std::vector<double>& last = h.rows.back();
  auto at = [&](const char* c) {
    const int k = h.column(c);
    EXPECT_GE(k, 0) << c;
    return k >= 0 ? last[k] : 0.0;
  };
  const double r0 = 0.02, L = 1.0;
  const double EI = kE * std::numbers::pi * std::pow(r0, 4) / 4;
  const double P = 3 * EI * (0.002 * 0.1) / (L * L * L);
  std::printf("rod reactions: end fy %.6g, start fy %.6g, start mz %.6g; P %.6g N, P L %.6g N m\n",
              at("rod.end.fy"), at("rod.start.fy"), at("rod.start.mz"), P, P * L);
  EXPECT_NEAR(at("rod.end.fy") / P, 1.0, 0.01);
  EXPECT_NEAR(at("rod.start.fy") / P, -1.0, 0.01);
  EXPECT_NEAR(at("rod.start.mz") / (P * L), -1.0, 0.01);
  for (const char* c : {"rod.end.mx", "rod.end.my", "rod.end.mz"}) EXPECT_EQ(at(c), 0.0) << c;
}

// A bar fixed at x = 0 and moving at V along its axis: the fixed end stops
// it, the front runs to the free end and back; the tip velocity flips sign
// at t = L/c, 3L/c, 5L/c, ... The times between the first and the fourth
// flips give c against sqrt(E / rho). 100 elements: the front's dispersion
// moves the mean crossing by ~ (k h)^2 / 24 of the low modes (< 1e-4).
const char* kBar = R"(
end_time: 1.4e-3
materials:
  steel: {model: elastic, young: 2.1e11, poisson: 0.3, density: 7800}
bodies:
  - name: rod
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.005}
    mesh: {generate: rod, length: 1.0, cells: 100, axis: x}
    initial_velocity: [1.0, 0, 0]
boundary_conditions:
  - nodes: {body: rod, group: start}
    fix: [x, y, z]
output: {frames: 0}
)";

// The wave speed from the sign flips of `value` at the bar's free end
// (L = 1 m): the first and the fourth flip are 6 L / c apart. Each flip at
// the linear interpolation between the steps around it.
double wave_speed(const std::string& name, const std::string& scene,
                  const std::function<double(const Simulation&)>& value) {
  std::vector<double> flips;
  double last_t = 0, last = 1;
  const RunResult r = test::run_scene(name, scene, {}, [&](const Simulation& s) {
    const double now = value(s), t = s.times().t;
    if ((now < 0) != (last < 0)) flips.push_back(last_t + (t - last_t) * last / (last - now));
    last_t = t;
    last = now;
  });
  EXPECT_EQ(r.status, "completed") << r.diagnostic;
  EXPECT_GE(flips.size(), 4u);
  return flips.size() < 4 ? 0.0 : 6.0 * 1.0 / (flips[3] - flips[0]);
}

TEST(Rods, AxialWaveSpeed) {
  const double c = wave_speed("rod_bar", kBar, [](const Simulation& s) {
    const Model& m = s.model();
    return s.velocity_at_n(m.bodies[0].first_node + m.bodies[0].node_count - 1).x();
  });
  std::printf("axial wave: c %.6g m/s, sqrt(E/rho) %.6g m/s\n", c, std::sqrt(kE / kRho));
  EXPECT_NEAR(c / std::sqrt(kE / kRho), 1.0, 0.01);
}

// Torsion waves: the same bar clamped at x = 0 (rotations too), its
// sections spinning at 1 rad/s about the axis, its nodes at rest (the spin
// axis is the centreline). The clamp stops the spin; the end's spin flips
// sign at L/c, 3L/c, ... with c = sqrt(G J / (rho I_p)) = sqrt(G / rho) for
// the circle (J = I_p = pi r^4 / 2). Discretisation as the axial case.
TEST(Rods, TorsionalWaveSpeed) {
  std::string scene = kBar;
  const std::string v = "initial_velocity: [1.0, 0, 0]", fix = "fix: [x, y, z]";
  scene.replace(scene.find(v), v.size(), "initial_angular_velocity: [1.0, 0, 0]");
  scene.replace(scene.find(fix), fix.size(), "fix: [x, y, z, rx, ry, rz]");
  scene.replace(scene.find("end_time: 1.4e-3"), 16, "end_time: 2.4e-3");
  const double c = wave_speed("rod_torsion", scene, [](const Simulation& s) {
    const RodNodes& rn = s.model().rod_nodes;
    return rn.omega[rn.size() - 1].x();
  });
  const double G = kE / (2 * (1 + kNu));
  std::printf("torsion wave: c %.6g m/s, sqrt(G/rho) %.6g m/s\n", c, std::sqrt(G / kRho));
  EXPECT_NEAR(c / std::sqrt(G / kRho), 1.0, 0.01);
}

// Bending waves: a pinned-pinned beam (positions held at both ends, the
// end along x free to slide, rotations free) set moving sideways at a
// uniform 1 cm/s. Its modes are sin(n pi x / L), so the first one's period
// measures the flexural dispersion relation omega = k^2 sqrt(E I / (rho A))
// at k = pi / L (Euler-Bernoulli). Two lengths, so two wavenumbers a factor
// 4 apart: omega grows 16-fold. Rotary inertia and shear lower omega by
// (k r)^2 (1 + E / (k_s G)) / 8 (Timoshenko 1921): 1.2e-4 at L = 1 and 1.9e-3
// at L = 0.25 (r = 5 mm, k_s = 0.9); 40 elements, (k h)^2 / 12 ~ 5e-4. The
// uniform start also excites modes 3, 5, ... at 1/27, 1/125 of mode 1's
// amplitude, at frequencies 9, 25 times as high: the midpoint's zero
// crossings sit at the half periods of mode 1 where omega_n = n^2 omega_1,
// which the discrete beam keeps to its (k h)^2: tolerance 1%.
const char* kPinnedBeam = R"(
end_time: 0.11
materials:
  steel: {model: elastic, young: 2.1e11, poisson: 0.3, density: 7800}
bodies:
  - name: rod
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.005}
    mesh: {generate: rod, length: 1.0, cells: 40, axis: x}
    initial_velocity: [0, 0.01, 0]
boundary_conditions:
  - nodes: {body: rod, group: start}
    fix: [x, y, z]
  - nodes: {body: rod, group: end}
    fix: [y, z]
output: {frames: 0}
)";

// The first-mode angular frequency of the pinned beam of length L, from
// the midpoint's zero crossings (the first and third: one period).
double pinned_beam_frequency(double L) {
  std::vector<double> crossings;
  double last_t = 0, last_u = 0;
  const std::string len = std::to_string(L);
  const RunResult r = test::run_scene(
      "rod_pinned_beam", kPinnedBeam,
      {"bodies.0.mesh.length=" + len, "end_time=" + std::to_string(0.11 * L * L)},
      [&](const Simulation& s) {
        const Model& m = s.model();
        const int mid = m.bodies[0].first_node + 20;
        const double u = m.state.x[mid].y() - m.info.X[mid].y(), t = s.times().t;
        if (last_u != 0 && u != 0 && (u < 0) != (last_u < 0))
          crossings.push_back(last_t + (t - last_t) * last_u / (last_u - u));
        last_t = t;
        last_u = u;
      });
  EXPECT_EQ(r.status, "completed") << r.diagnostic;
  EXPECT_GE(crossings.size(), 3u);
  if (crossings.size() < 3) return 0;
  return 2 * std::numbers::pi / (crossings[2] - crossings[0]);
}

TEST(Rods, BendingWavesFollowTheFlexuralDispersion) {
  const double r0 = 0.005, A = std::numbers::pi * r0 * r0;
  const double I = std::numbers::pi * std::pow(r0, 4) / 4;
  for (const double L : {1.0, 0.25}) {
    const double k = std::numbers::pi / L;
    const double expected = k * k * std::sqrt(kE * I / (kRho * A));
    const double omega = pinned_beam_frequency(L);
    std::printf("bending wave, L %.3g m: omega %.6g rad/s, k^2 sqrt(EI / rho A) %.6g, ratio %.5f\n",
                L, omega, expected, omega / expected);
    EXPECT_NEAR(omega / expected, 1.0, 0.01) << "L = " << L;
  }
}

// A free rod tumbling about an oblique axis (spin about its own axis and
// end over end): the centrifugal load sets it vibrating. Over 10^4 steps
// the energy balance holds within 0.1%, the total angular momentum
// sum m x^{n+1} x v^{n+1/2} + L^{n+1/2} is conserved (to rounding: the
// element's moments balance its forces), and |q| = 1 to 1e-12.
const char* kSpin = R"(
end_time: 4.0e-3
materials:
  steel: {model: elastic, young: 2.1e11, poisson: 0.3, density: 7800}
bodies:
  - name: rod
    type: deformable
    material: steel
    element: rod
    section: {width: 0.004, height: 0.002}
    mesh: {generate: rod, length: 0.2, cells: 16, axis: x}
    initial_angular_velocity: [300, 200, 50]
output: {frames: 0}
)";

Vec3 total_angular_momentum(const Model& m) {
  Vec3 H = Vec3::Zero();
  for (int i = 0; i < m.state.size(); ++i) H += m.state.mass[i] * m.state.x[i].cross(m.state.v[i]);
  for (int r = 0; r < m.rod_nodes.size(); ++r) H += m.rod_nodes.L[r];
  return H;
}

TEST(Rods, FreeSpinningRodConservesEnergyAndMomentum) {
  Vec3 H0 = Vec3::Zero();
  double dH = 0, dq = 0, worst_error = 0, max_strain = 0;
  const RunResult r = test::run_scene("rod_spin", kSpin, {}, [&](const Simulation& s) {
    const Model& m = s.model();
    const Vec3 H = total_angular_momentum(m);
    if (s.times().step == 0) H0 = H;
    dH = std::max(dH, (H - H0).norm() / H0.norm());
    for (const auto& q : m.rod_nodes.q) dq = std::max(dq, std::abs(q.norm() - 1));
    if (s.times().step > 0) worst_error = std::max(worst_error, std::abs(s.energies().error));
    max_strain = std::max(max_strain, s.energies().internal);
  });
  ASSERT_EQ(r.status, "completed");
  std::printf(
      "spinning rod: %ld steps, |dH|/|H| %.3g, |q|-1 %.3g, worst energy_error %.3g, "
      "largest strain energy %.3g J of kinetic %.3g J\n",
      static_cast<long>(r.steps), dH, dq, worst_error, max_strain, r.energies.kinetic);
  EXPECT_GE(r.steps, 10000);
  EXPECT_LT(dH, 1e-3);
  EXPECT_LT(dq, 1e-12);
  EXPECT_LT(worst_error, 1e-3);
  EXPECT_GT(max_strain, 0);  // it does vibrate
}

// Roll-up (Simo & Vu-Quoc 1986, the end-moment example): a straight rod
// clamped at x = 0 whose end turns about z at a steady rate. A pure end
// moment bends it uniformly, M = EI theta / L at end rotation theta, into
// an arc of radius L / theta, with no shear or axial force, so a stubby rod
// (L / r = 20) is as exact as a slender one, and so is the discrete rod
// (equal chords turning by equal angles). The turn starts at once
// (angular_velocity has no ramp): the rod rings at its lowest frequency,
// omega_1 = 3.516 sqrt(EI / rho A) / L^2 = 456 rad/s, 2.8% of Omega. The
// slope of M against theta over the run (least squares through 0)
// averages that out, within 1%; the tip against the arc's end within 1% of
// L (the ringing's deflection). The run stops at theta = 7 pi / 4: turned
// by the end's rotation alone, the rod near 2 pi can also sit straight (its
// end frame is then the reference one, the tip free), and the loop snaps
// out of plane, as a loop of wire does; measured here at 0.98 x 2 pi,
// energy still balanced (error below 4e-6).
const char* kRollUp = R"(
end_time: 0.4375
materials:
  steel: {model: elastic, young: 2.1e11, poisson: 0.3, density: 7800}
bodies:
  - name: rod
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.05}
    mesh: {generate: rod, length: 1.0, cells: 20, axis: x}
boundary_conditions:
  - nodes: {body: rod, group: start}
    fix: [x, y, z, rx, ry, rz]
  - nodes: {body: rod, group: end}
    angular_velocity: [0, 0, 12.566370614359172]
output: {frames: 0}
)";

TEST(Rods, EndMomentRollsTheRodIntoAnArc) {
  const double Omega = 4 * std::numbers::pi, L = 1.0, r0 = 0.05;
  const double EI = kE * std::numbers::pi * std::pow(r0, 4) / 4;
  // Least squares of M (the drive's moment about z) and of -M at the clamp
  // against theta = Omega t, through the origin.
  double tt = 0, tm_end = 0, tm_start = 0, theta = 0;
  Vec3 tip = Vec3::Zero();
  const RunResult r = test::run_scene("rod_roll_up", kRollUp, {}, [&](const Simulation& s) {
    const Model& m = s.model();
    const RodNodes& rn = m.rod_nodes;
    const int last = rn.size() - 1;
    theta = Omega * s.times().t;
    tt += theta * theta;
    tm_end += theta * rn.m_ext_old[last].z();  // swapped in by account_energy: this step's
    tm_start += theta * rn.m_ext_old[0].z();
    tip = m.state.x[rn.node[last]];
  });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  const double slope_end = tm_end / tt, slope_start = tm_start / tt;
  const double R = L / theta;
  const Vec3 arc_end(R * std::sin(theta), R * (1 - std::cos(theta)), 0);
  std::printf(
      "roll-up to %.4g pi: dM/dtheta %.6g (end), %.6g (clamp), EI / L %.6g; tip %.3g L "
      "from the arc's end; energy error %.2g\n",
      theta / std::numbers::pi, slope_end, slope_start, EI / L, (tip - arc_end).norm() / L,
      r.energies.error);
  EXPECT_NEAR(theta, 1.75 * std::numbers::pi, 1e-9);
  EXPECT_NEAR(slope_end / (EI / L), 1.0, 0.01);
  EXPECT_NEAR(slope_start / (EI / L), -1.0, 0.01);
  EXPECT_LT((tip - arc_end).norm() / L, 0.01);
  EXPECT_LT(std::abs(r.energies.error), 1e-3);
}

// A rod against an analytic surface (issue 15, frictionless): dropped at
// 1 m/s under gravity, tilted by 2 mm over its 0.5 m, its low end 1 mm
// above a plane. The centreline meets the plane at the section's radius:
// the first contact comes when the low end has fallen 1 mm, t* = (sqrt(1 +
// 2 g h) - 1) / g = 0.995 ms (within a step; without the radius it would
// be 6 mm), and the centreline never comes nearer than r (the
// velocity-level solve keeps g^{n+1} >= 0 exactly on a plane: 1e-12 of r
// is rounding). The rod lands node after node and flexes off again. Each
// node's landing is plastic (a line has no compliance across: Moreau's
// law, e = 0). The balance, with the product-form kinetic energy
// (account_energy.cpp), within 2% (measured: 0.39% at the worst step; the
// interpolated v^n of before showed 1.4%); the flat drop below lands every
// node at once.
std::string drop_scene(double slope = 0.004) {
  std::string points;
  for (int k = 0; k <= 25; ++k)
    points += (k ? ", [" : "[") + std::to_string(0.5 * k / 25) + ", 0, " +
              std::to_string(0.006 + slope * 0.5 * k / 25) + "]";
  return R"(
end_time: 4.0e-3
gravity: [0, 0, -9.81]
materials:
  steel: {model: elastic, young: 2.1e11, poisson: 0.3, density: 7800}
bodies:
  - name: rod
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.005}
    mesh: {generate: rod, points: [)" +
         points + R"(]}
    initial_velocity: [0, 0, -1.0]
  - name: floor
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
contacts:
  - {pair: [rod, floor]}
output: {frames: 0}
)";
}

TEST(Rods, DroppedOnAPlaneItsCentrelineStaysARadiusAway) {
  const double r0 = 0.005, g = 9.81, h = 0.001;
  double lowest = 1e9, first_contact = -1, worst_error = 0, dt = 0;
  const RunResult r = test::run_scene("rod_drop", drop_scene(), {}, [&](const Simulation& s) {
    const Model& m = s.model();
    const Body& b = m.bodies[0];
    for (int i = b.first_node; i < b.first_node + b.node_count; ++i)
      lowest = std::min(lowest, m.state.x[i].z());
    if (first_contact < 0 && m.contacts[0].active > 0) first_contact = s.times().t;
    worst_error = std::max(worst_error, std::abs(s.energies().error));
    dt = std::max(dt, s.times().dt_next);
  });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  const double t_star = (std::sqrt(1 + 2 * g * h) - 1) / g;
  std::printf(
      "rod drop: first contact %.6g ms (ballistic %.6g ms, step %.3g us), lowest "
      "centreline %.12g m (radius %g), contact work %.4g J, worst energy error %.2g\n",
      first_contact * 1e3, t_star * 1e3, dt * 1e6, lowest, r0, r.energies.contact_work,
      worst_error);
  EXPECT_NEAR(first_contact, t_star, 2 * dt);
  EXPECT_GT(lowest, r0 * (1 - 1e-12));
  EXPECT_GT(r.energies.contact_work, 0.0);
  EXPECT_LT(worst_error, 0.02);
}

// The same rod dropped flat: every node lands in the same step, which
// stops the whole rod at once. The kinetic energy of the interpolated v^n
// counted m |dv|^2 / 8 of that impulse twice over (19% of the energy in
// one step: the run stopped as unstable at its landing); the product form
// 1/2 m v^{n-1/2} . v^{n+1/2} (account_energy.cpp) balances the trapezoidal
// contact work of the impulse to round-off.
TEST(Rods, FlatRodLandingKeepsTheBalance) {
  const RunResult r = test::run_scene("rod_drop_flat", drop_scene(0.0), {}, {});
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  std::printf("flat rod drop: max |energy error| %.3g, contact work %.4g J\n",
              r.energies.max_abs_error, r.energies.contact_work);
  EXPECT_GT(r.energies.contact_work, 0.0);
  EXPECT_LT(r.energies.max_abs_error, 1e-9);  // measured 4.9e-11
}

// Two crossing rods pressed together: a beam along x on supports at both
// ends (one of them free to slide along x, so no membrane force), and a
// shorter rod across it along y, 1 um above it, whose ends are moved down by
// delta along a velocity table (up and back to 0 over 2T, as kCantilever:
// at rest after it, with a vibration of relative amplitude ~ 4 / (omega T)^2
// ~ 1e-3 of the beam's first mode, 204 Hz). 21 and 11 cells: the crossing is
// inside a segment of each. Three-point bending of both spans in series:
// F = delta / (L_a^3 + L_b^3) * 48 EI less the 1 um closed first.
std::string crossing_scene(double mu, double slide_speed) {
  // The cross's ends: down by delta = 100 um over 2T = 0.12 s; then, when
  // sliding, along x from 0.14 s (a ramp to slide_speed over 0.01 s), their
  // sections held (a rod free to turn about its axis would roll, not slide).
  const std::string v = std::to_string(slide_speed);
  const std::string held = slide_speed > 0 ? "\n    fix: [rx, ry, rz]" : "";
  const std::string table = slide_speed > 0
                                ? "[[0, 0, 0, 0], [0.06, 0, 0, -0.00166666667], [0.12, 0, 0, 0], "
                                  "[0.14, 0, 0, 0], [0.15, " +
                                      v + ", 0, 0], [0.19, " + v + ", 0, 0]]"
                                : "[[0, 0, 0, 0], [0.06, 0, 0, -0.00166666667], [0.12, 0, 0, 0]]";
  return std::string(R"(
end_time: )") +
         (slide_speed > 0 ? "0.19" : "0.14") + R"(
materials:
  steel: {model: elastic, young: 2.1e11, poisson: 0.3, density: 7800}
bodies:
  - name: beam
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.002}
    mesh: {generate: rod, length: 0.2, cells: 21, axis: x, origin: [-0.1, 0, 0]}
  - name: cross
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.002}
    mesh: {generate: rod, length: 0.1, cells: 11, axis: y, origin: [0, -0.05, 0.004001]}
contacts:
  - pair: [beam, cross]
    friction: )" +
         std::to_string(mu) + R"(
boundary_conditions:
  - nodes: {body: beam, group: start}
    fix: [x, y, z]
  - nodes: {body: beam, group: end}
    fix: [y, z]
  - nodes: {body: cross, group: start}
    motion: {table: )" +
         table + "}" + held + R"(
  - nodes: {body: cross, group: end}
    motion: {table: )" +
         table + "}" + held + R"(
output: {frames: 0}
)";
}

// The closest distance between the centrelines of bodies 0 and 1.
double closest_centrelines(const Model& m) {
  const Body &a = m.bodies[0], &b = m.bodies[1];
  double closest = 1e9;
  for (int i = a.first_node; i + 1 < a.first_node + a.node_count; ++i)
    for (int j = b.first_node; j + 1 < b.first_node + b.node_count; ++j)
      closest = std::min(
          closest,
          closest_points(m.state.x[i], m.state.x[i + 1], m.state.x[j], m.state.x[j + 1]).distance);
  return closest;
}

TEST(Rods, CrossingRodsPressedTogetherBalanceTheLoad) {
  const double r0 = 0.002, La = 0.2, Lb = 0.1, T = 0.06, vz = 0.00166666667;
  const double delta = vz * T;  // the ends' travel, 100 um
  const double EI = kE * std::numbers::pi * std::pow(r0, 4) / 4;
  const double F_expected = (delta - 1e-6) * 48 * EI / (La * La * La + Lb * Lb * Lb);
  double closest = 1e9, contact = 0, support = 0;
  const RunResult r =
      test::run_scene("rod_crossing", crossing_scene(0, 0), {}, [&](const Simulation& s) {
        const Model& m = s.model();
        const Body& a = m.bodies[0];
        closest = std::min(closest, closest_centrelines(m));
        contact = m.contacts[0].normal_force;
        // The supports' reaction: f_ext at t^n on the beam's held ends (no
        // gravity here), as the reaction probe reads it.
        support = m.state.f_ext_old[a.first_node].z() +
                  m.state.f_ext_old[a.first_node + a.node_count - 1].z();
      });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  std::printf(
      "crossing rods: contact %.6g N, supports %.6g N, 3-point bending in series %.6g N; "
      "closest centrelines %.9g mm (2r %.9g), max |energy error| %.2g, %ld steps\n",
      contact, support, F_expected, closest * 1e3, 2 * r0 * 1e3, r.energies.max_abs_error, r.steps);
  // At rest: the supports hold the contact force (vibration ~1e-3).
  EXPECT_NEAR(support / contact, 1.0, 0.01);
  // Euler-Bernoulli (shear adds 0.1%, the rods' discretisation less).
  EXPECT_NEAR(contact / F_expected, 1.0, 0.02);
  // The velocity-level solve holds the predicted gap at 0: what is left is
  // the change of the closest points over a step (second order).
  EXPECT_GT(closest, 2 * r0 * (1 - 1e-6));
  // 1%, as the other contact tests: the balance's second-order error
  // (measured 0.03-0.05%).
  EXPECT_LT(r.energies.max_abs_error, 0.01);
}

// The same crossing with friction, then the cross pulled along the beam's
// axis at 10 mm/s: once it slides, the tangential force is mu times the
// normal one (the bi-potential law's Coulomb cone) and friction dissipates
// mu F_n times the distance slid.
TEST(Rods, CrossingRodsSlideAtMuTimesTheNormalForce) {
  const double mu = 0.3, r0 = 0.002, speed = 0.01;
  // The ends' travel along x: the ramp from 0.14 to 0.15 s, then the speed
  // to 0.19 s (crossing_scene's table).
  const double slid = 0.5 * speed * 0.01 + speed * 0.04;
  double closest = 1e9, ratio_lo = 1e9, ratio_hi = 0, fn_end = 0;
  const RunResult r =
      test::run_scene("rod_sliding", crossing_scene(mu, speed), {}, [&](const Simulation& s) {
        const Model& m = s.model();
        closest = std::min(closest, closest_centrelines(m));
        // Sliding from 0.155 s (the ramp done): the last 35 ms.
        const ContactPair& p = m.contacts[0];
        if (s.times().t > 0.155 && p.normal_force > 0) {
          const double ratio = p.tangential_force.norm() / p.normal_force;
          ratio_lo = std::min(ratio_lo, ratio);
          ratio_hi = std::max(ratio_hi, ratio);
          fn_end = p.normal_force;
        }
      });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  std::printf(
      "rods sliding: |F_t| / F_n in [%.6g, %.6g] (mu %g) at F_n %.4g N; friction %.4g J; "
      "closest centrelines %.9g mm; max |energy error| %.2g; %ld steps\n",
      ratio_lo, ratio_hi, mu, fn_end, r.energies.friction, closest * 1e3, r.energies.max_abs_error,
      r.steps);
  // Sliding: on the cone's edge (the local solve's tolerance, 1e-6).
  EXPECT_NEAR(ratio_lo / mu, 1.0, 0.01);
  EXPECT_NEAR(ratio_hi / mu, 1.0, 0.01);
  // Dissipated: mu F_n times the distance slid (4.5e-4 m); the cross bends
  // 3 um along x before it slides and F_n changes a little while it does: 2%.
  EXPECT_NEAR(r.energies.friction / (mu * fn_end * slid), 1.0, 0.02);
  EXPECT_GT(closest, 2 * r0 * (1 - 1e-6));
  // 1%, as the other contact tests: the balance's second-order error
  // (measured 0.03-0.05%).
  EXPECT_LT(r.energies.max_abs_error, 0.01);
}

// Self-contact: a soft rod bent into a hairpin in the x-z plane, one leg
// (80 mm) on a floor, the other 2 R0 = 10 mm above it, joined by a half
// circle of radius R0; under gravity the upper leg sags onto the lower one
// (a cantilever of this stiffness would sag 20 mm statically; the gap is 8
// mm) and lies along it: parallel segments in contact, friction 0.3 on both
// pairs. Segments with less than pi r of rod between them are not tested
// (contact/rod_contact.hpp); the legs are a half circle (pi R0 = 5 pi r)
// apart at the bend.
std::string hairpin_scene() {
  const double r0 = 0.005, L = 0.08;
  std::string points;
  auto add = [&](double x, double z) {
    points +=
        (points.empty() ? "[" : ", [") + std::to_string(x) + ", 0, " + std::to_string(z) + "]";
  };
  for (int k = 0; k <= 30; ++k) add(L * (30 - k) / 30, 2 * r0);  // the upper leg, towards the bend
  for (int k = 1; k < 16; ++k) {  // the half circle about (0, R0), through x < 0
    const double a = std::numbers::pi / 2 + std::numbers::pi * k / 16;
    add(r0 * std::cos(a), r0 + r0 * std::sin(a));
  }
  for (int k = 0; k <= 30; ++k) add(L * k / 30, 0);  // the lower leg
  return R"(
end_time: 0.4
gravity: [0, 0, -9.81]
materials:
  soft: {model: elastic, young: 1.0e7, poisson: 0.45, density: 1000}
bodies:
  - name: pin
    type: deformable
    material: soft
    element: rod
    section: {radius: 0.001}
    mesh: {generate: rod, points: [)" +
         points + R"(]}
  - name: floor
    type: surface
    shape: {plane: {point: [0, 0, -0.001], normal: [0, 0, 1]}}
contacts:
  - {pair: [pin, pin], friction: 0.3}
  - {pair: [pin, floor], friction: 0.3}
output: {frames: 0}
)";
}

// The closest distance between the centrelines of a rod's segments that
// self-contact tests (more than pi r of rod between them).
double closest_self(const Model& m, double r0) {
  const Body& b = m.bodies[0];
  const int n = b.node_count - 1;  // an open rod's segments, in order
  std::vector<double> arc(static_cast<std::size_t>(n) + 1, 0.0);
  for (int e = 0; e < n; ++e)
    arc[e + 1] = arc[e] + (m.info.X[b.first_node + e + 1] - m.info.X[b.first_node + e]).norm();
  double closest = 1e9;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (arc[j] - arc[i + 1] < std::numbers::pi * r0) continue;
      const int a = b.first_node + i, c = b.first_node + j;
      closest = std::min(
          closest,
          closest_points(m.state.x[a], m.state.x[a + 1], m.state.x[c], m.state.x[c + 1]).distance);
    }
  return closest;
}

TEST(Rods, HairpinLegsMeetWithoutSelfPenetration) {
  const double r0 = 0.001;
  double closest = 1e9, first = -1;
  const RunResult r = test::run_scene("rod_hairpin", hairpin_scene(), {}, [&](const Simulation& s) {
    const Model& m = s.model();
    closest = std::min(closest, closest_self(m, r0));
    if (first < 0 && m.contacts[0].active > 0) first = s.times().t;
  });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  std::printf(
      "hairpin: legs first touch at %.4g s; closest centrelines %.9g mm (2r %g); friction "
      "%.4g J, contact work %.4g J; max |energy error| %.2g; %ld steps, %ld with the contact "
      "sweeps unconverged\n",
      first, closest * 1e3, 2 * r0 * 1e3, r.energies.friction, r.energies.contact_work,
      r.energies.max_abs_error, r.steps, r.contact_unconverged_steps);
  EXPECT_GT(first, 0.0);  // the legs met
  // The solve holds the gap of the two segments' closest points at x^n; the
  // segments turn relative to each other during the step, which moves
  // those points: a penetration of second order in the step that the next
  // step's gap takes back (measured 3e-4 of 2r as the sagging leg lands,
  // where it arrives at 0.4 m/s, 3.5 um a step).
  EXPECT_GT(closest, 2 * r0 * (1 - 1e-3));
  EXPECT_GE(r.energies.friction, 0.0);
  // 2%, as the issue's self-contact bound (measured 0.064%).
  EXPECT_LT(r.energies.max_abs_error, 0.02);
}

// Which contacts detect reports for two rods of radius 1 mm whose
// centrelines come 2r + 1 um apart, rod A moving onto rod B at 1 m/s (so
// that the 1 ms step's predicted gap closes): the given centreline
// points of each, all at rest but A.
struct Detected {
  std::vector<ContactPoint> contacts;
  int b_first = 0;  // B's first node
  // The nodes of B that contact k acts on (its masters after A's other node).
  std::vector<int> b_nodes(std::size_t k) const {
    std::vector<int> nodes;
    const ContactPoint& cp = contacts[k];
    for (int i = cp.same_side; i < cp.masters; ++i) nodes.push_back(cp.master_node[i] - b_first);
    return nodes;
  }
};

// A YAML list of points.
std::string point_list(const std::vector<Vec3>& points) {
  std::ostringstream o;
  o.precision(17);
  for (std::size_t k = 0; k < points.size(); ++k)
    o << (k ? ", [" : "[") << points[k].x() << ", " << points[k].y() << ", " << points[k].z()
      << "]";
  return o.str();
}

Detected detected(const std::vector<Vec3>& points_a, const std::vector<Vec3>& points_b) {
  std::ostringstream scene;
  scene << R"(
end_time: 1.0e-3
materials:
  soft: {model: elastic, young: 1.0e7, poisson: 0.3, density: 1000}
bodies:
  - name: a
    type: deformable
    material: soft
    element: rod
    section: {radius: 0.001}
    mesh: {generate: rod, points: [)"
        << point_list(points_a) << R"(]}
    initial_velocity: [0, 0, -1.0]
  - name: b
    type: deformable
    material: soft
    element: rod
    section: {radius: 0.001}
    mesh: {generate: rod, points: [)"
        << point_list(points_b) << R"(]}
contacts:
  - {pair: [a, b]}
output: {frames: 0}
)";
  const Model m = build_model(load_scene(test::write_temp_scene("rod_detect", scene.str())));
  RodContactSearch search(m);
  StepTimes st;
  st.dt_next = 1e-3;
  Detected out;
  out.b_first = m.bodies[1].first_node;
  search.detect(m, st, out.contacts);
  return out;
}

// A bent away from B at its middle node by a slope eps (its ends lower),
// B straight and crossing under it at phi = 30 degrees: each of A's
// segments has its closest point inside it, eps Dn / (sin^2 phi + eps^2)
// from the node (the closest points of skew lines). eps = 0.01: 0.08 mm either side, one touch (two
// contacts there would be nearly parallel constraints, which the sweeps
// trade impulses between), reported once; eps = 0.1: 0.78 mm either
// side, beyond half a radius, two touches, both reported.
TEST(RodContactDetect, OneTouchAtABendIsOneContact) {
  const double D = 0.002001;
  for (const double eps : {0.01, 0.1}) {
    // The node at Dn = D sqrt(s^2 + eps^2) / s (s = sin phi), so that the
    // closest distance, Dn s / sqrt(s^2 + eps^2), is D.
    const double s = std::sin(std::numbers::pi / 6), Dn = D * std::sqrt(s * s + eps * eps) / s;
    const std::vector<Vec3> a = {{-0.01, 0, Dn - eps * 0.01}, {0, 0, Dn}, {0.01, 0, Dn - eps * 0.01}};
    const Vec3 dir(std::cos(std::numbers::pi / 6), s, 0);
    const std::vector<Vec3> b = {-0.01 * dir, 0.01 * dir};
    const std::size_t found = detected(a, b).contacts.size();
    std::printf("A bent by %.2g over B: %zu contacts\n", eps, found);
    EXPECT_EQ(found, eps < 0.05 ? 1u : 2u) << "eps " << eps;
  }
}

// A straight, B flat up to its middle node and then rising towards A by a
// slope 0.1: B's first segment's closest point is clamped at that node,
// but the distance still falls into the second segment, whose closest
// point (eps D / (1 + eps^2) = 0.2 mm past the node) is the touch. Only
// the second segment's contact is reported.
TEST(RodContactDetect, AnEndPointWhereTheNextSegmentIsNearerIsNotAContact) {
  const std::vector<Vec3> a = {{0, -0.01, 0.002001}, {0, 0.01, 0.002001}};
  const std::vector<Vec3> b = {{-0.01, 0, 0}, {0, 0, 0}, {0.01, 0, 0.001}};
  const Detected found = detected(a, b);
  ASSERT_EQ(found.contacts.size(), 1u);
  EXPECT_EQ(found.b_nodes(0), (std::vector<int>{1, 2}));
}

// A plectoneme (demos/rods/plectoneme.yaml, its own CI size: 40 cells): a
// soft arch clamped at both ends, the end turned about the line of the
// ends at 1 turn/s. It writhes into a loop that closes on itself at about
// 1.1 turns and winds on, with friction 0.3. Run to 1.6 turns: half a turn
// of winding in self-contact. The centrelines never come nearer than 2r
// less 1e-3 of 2r (the hairpin's bound and its reason: the closest points
// move as the segments turn within a step); friction takes energy out and
// the balance holds within the issue's 2%.
TEST(Rods, PlectonemeWindsWithoutSelfPenetration) {
  const double r0 = 0.001;
  double closest = 1e9, first = -1, moment_at_first = 0;
  const SceneDef def = load_scene(std::string(IMPACT_SOURCE_DIR) + "/demos/rods/plectoneme.yaml",
                                  {"end_time=1.6", "output.frames=0"});
  Simulation sim(build_model(def), RunOptions{"", true, false, 1});
  sim.on_step = [&](const Simulation& s) {
    const Model& m = s.model();
    closest = std::min(closest, closest_self(m, r0));
    if (first < 0 && m.contacts[0].active > 0) {
      first = s.times().t;
      moment_at_first = m.rod_nodes.m_ext_old[m.rod_nodes.size() - 1].z();
    }
  };
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  const double G = 1e7 / (2 * 1.3), GJ = G * std::numbers::pi * std::pow(r0, 4) / 2;
  std::printf(
      "plectoneme: first self-contact at %.4g turns, end moment then %.4g N m (GJ 2 pi / L %.4g); "
      "closest centrelines %.9g mm (2r %g); friction %.4g J, contact work %.4g J, internal %.4g "
      "J; max |energy error| %.2g; %ld steps, %ld with the contact sweeps unconverged\n",
      first, moment_at_first, GJ * 2 * std::numbers::pi / 0.1, closest * 1e3, 2 * r0 * 1e3,
      r.energies.friction, r.energies.contact_work, r.energies.internal, r.energies.max_abs_error,
      r.steps, r.contact_unconverged_steps);
  EXPECT_GT(first, 0.5);  // it writhes before it touches: the loop needs a turn or so
  EXPECT_LT(first, 1.5);
  EXPECT_GT(closest, 2 * r0 * (1 - 1e-3));
  EXPECT_GT(r.energies.friction, 0.0);
  EXPECT_LT(r.energies.max_abs_error, 0.02);
}

// A helical spring held at one end (positions and rotations) and driven at
// the other, for the curved reference: 1 and 2 threads give the same bits.
// Run (Rods.OneAndTwoThreadsBitwise) at 1200 cells, over the grains of the
// rod elements' (256) and the rod nodes' (1024) parallel loops.
const char* kHelix = R"(
end_time: 1.0e-3
materials:
  steel: {model: elastic, young: 2.1e11, poisson: 0.3, density: 7800}
bodies:
  - name: spring
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.001}
    mesh: {generate: rod, helix: {radius: 0.01, pitch: 0.005, turns: 4, axis: z}, cells: 200}
boundary_conditions:
  - nodes: {body: spring, group: start}
    fix: [x, y, z, rx, ry, rz]
  - nodes: {body: spring, group: end}
    velocity: [0, 0, 0.5]
    angular_velocity: [0, 0, 20]
output: {frames: 0}
)";

TEST(Rods, OneAndTwoThreadsBitwise) {
  // 1200 cells (0.21 mm, dt 36 ns) to 50 us: 1373 steps.
  const std::vector<std::string> sets = {"bodies.0.mesh.cells=1200", "end_time=5.0e-5"};
  double before_last = 0;  // the largest |energy_error| over the first 99% of the run
  const auto early = [&](const Simulation& s) {
    if (s.times().t < 0.99 * 5.0e-5)
      before_last = std::max(before_last, std::abs(s.energies().error));
  };
  const test::Snapshot a = test::run_threads("rod_helix", kHelix, sets, 1, early);
  const test::Snapshot b = test::run_threads("rod_helix", kHelix, sets, 2);
  test::expect_bitwise(a, b);
  std::printf("helix: energy_error %.3g at the end, at most %.3g over the first 99%%\n", a.error,
              before_last);
  // Constant steps (36.4 ns) until the last few: the product-form balance
  // (step/account_energy.cpp) is exact for them but for the trapezoidal
  // work's miss on the rod's non-linear (finite rotation) terms, second
  // order in the step: measured 1.7e-7 of the energies in the first steps
  // (the driven end starting at full speed), below 3e-8 from 1 us on: 1e-6.
  EXPECT_LT(before_last, 1e-6);
  // The time left before end_time is split into two equal last steps
  // (21.5 ns here), a varying step that the product form does not balance:
  // a fraction of dt / T = 7e-4 of the energies (measured 1.1e-4; 8e-6 to
  // 1.1e-4 at end times of 50 to 200 us, 1.3e-5 at 200 cells to 1 ms): 1e-3.
  EXPECT_LT(std::abs(a.error), 1e-3);
}

// The hairpin to 0.05 s: self-contact with friction since 0.034 s.
TEST(Rods, SelfContactOneAndTwoThreadsBitwise) {
  const std::vector<std::string> sets = {"end_time=0.05"};
  test::expect_bitwise(test::run_threads("rod_hairpin_1", hairpin_scene(), sets, 1),
                       test::run_threads("rod_hairpin_2", hairpin_scene(), sets, 2));
}

}  // namespace
}  // namespace impact
