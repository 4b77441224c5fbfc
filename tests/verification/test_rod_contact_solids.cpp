// Rods against rigid balls and solids' facets (element: rod bodies in
// ContactPair::Kind::ball and Kind::bodies): a rod's centreline segments
// against the ball at R + r (contact/detect_contacts.cpp, detect_rod_ball)
// and its nodes, spheres of the section's radius r, against the solid's
// boundary facets (contact/body_contact.cpp), with Coulomb friction turning
// the sections (contact/solve_contacts.cpp, "Rod sections").
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "contact/contact_geometry.hpp"
#include "model/boundary.hpp"
#include "verification_support.hpp"

namespace impact {
namespace {

constexpr double kE = 2.1e11, kRho = 7800, kG = 9.81;

// ------------------------------------------------------------ rod on a ball

// A beam along x, 0.2 m, 21 cells (the ball's top is inside segment 10,
// half-way between two nodes), r = 2 mm, 1 um above a fixed rigid ball of
// R = 10 mm under its middle. Its ends are moved down by delta = 100 um
// along a velocity table (up and back to 0 over 2T = 0.12 s, as the
// crossing rods of test_rods.cpp), their sections free: three-point
// bending of a simply supported span on the ball. Sliding: then the ends
// move along x from 0.14 s (a ramp to `slide_speed` over 10 ms), so that
// the contact runs along the rod across node 10 into segment 9.
std::string ball_scene(double mu, double slide_speed, double end_time) {
  const std::string v = std::to_string(slide_speed);
  const std::string table = slide_speed > 0
                                ? "[[0, 0, 0, 0], [0.06, 0, 0, -0.00166666667], [0.12, 0, 0, 0], "
                                  "[0.14, 0, 0, 0], [0.15, " +
                                      v + ", 0, 0], [1.0, " + v + ", 0, 0]]"
                                : "[[0, 0, 0, 0], [0.06, 0, 0, -0.00166666667], [0.12, 0, 0, 0]]";
  return R"(
end_time: )" +
         std::to_string(end_time) +
         R"(
materials:
  steel: {model: elastic, young: 2.1e11, poisson: 0.3, density: 7800}
  hard: {model: rigid, density: 7800}
bodies:
  - name: beam
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.002}
    mesh: {generate: rod, length: 0.2, cells: 21, axis: x, origin: [-0.1, 0, 0.012001]}
  - name: ball
    type: rigid
    material: hard
    shape: {sphere: {center: [0, 0, 0], radius: 0.01}}
    motion: fixed
contacts:
  - pair: [beam, ball]
    friction: )" +
         std::to_string(mu) + R"(
boundary_conditions:
  - nodes: {body: beam, group: start}
    motion: {table: )" +
         table + R"(}
  - nodes: {body: beam, group: end}
    motion: {table: )" +
         table + R"(}
output: {frames: 0}
)";
}

// The midspan stiffness of the beam as the engine meshes it, over 48 EI /
// L^3: `cells` linear Timoshenko elements of one-point (midpoint)
// integration (elements/rod.hpp), pinned ends, under a tension N (its
// geometric stiffness N / h per element), the load shared by nodes
// `loaded` and `loaded` + 1 (a segment's closest point at its middle), the
// deflection their mean. Linear: small slopes.
double discrete_three_point_ratio(double EI, double GA, double N, double L, int cells, int loaded) {
  const double h = L / cells;
  const int n = 2 * (cells + 1);  // w, theta per node
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  for (int e = 0; e < cells; ++e) {
    const Eigen::Vector4d bend(0, -1 / h, 0, 1 / h);         // theta'
    const Eigen::Vector4d shear(-1 / h, -0.5, 1 / h, -0.5);  // w' - theta at the midpoint
    const Eigen::Vector4d slope(-1 / h, 0, 1 / h, 0);        // w'
    K.block<4, 4>(2 * e, 2 * e) +=
        h * (EI * bend * bend.transpose() + GA * shear * shear.transpose() +
             N * slope * slope.transpose());
  }
  for (int d : {0, n - 2}) {  // the ends' w held
    K.row(d).setZero();
    K.col(d).setZero();
    K(d, d) = 1;
  }
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  f(2 * loaded) = f(2 * loaded + 2) = 0.5;
  const Eigen::VectorXd u = K.ldlt().solve(f);
  const double deflection = 0.5 * (u(2 * loaded) + u(2 * loaded + 2));
  return 1 / deflection / (48 * EI / (L * L * L));
}

// The distance from the ball's centre (body 1's node) to the nearest
// point of the rod's (body 0's) centreline segments.
double centreline_from_centre(const Model& m) {
  const Body& rod = m.bodies[0];
  const Vec3& c = m.state.x[m.bodies[1].first_node];
  double closest = std::numeric_limits<double>::infinity();
  for (int i = rod.first_node; i + 1 < rod.first_node + rod.node_count; ++i) {
    closest =
        std::min(closest, (closest_on_segment(c, m.state.x[i], m.state.x[i + 1]).point - c).norm());
  }
  return closest;
}

TEST(RodContactSolids, RodPressedOnABallBalancesTheLoad) {
  const double r0 = 0.002, R = 0.01, L = 0.2, delta = 0.00166666667 * 0.06;
  const double EI = kE * std::numbers::pi * std::pow(r0, 4) / 4;
  // The span's middle held at its height (less the 1 um closed first):
  // three-point bending, a simply supported beam under a load P at midspan
  // deflects there by delta = P L^3 / (48 E I) (Timoshenko & Gere,
  // Mechanics of Materials, the table of deflections of simply supported
  // beams; from E I w'' = -P x / 2 on [0, L/2], w(0) = 0 and w'(L/2) = 0:
  // w(L/2) = P L^3 / (48 E I)), so P = 48 E I delta / L^3.
  const double F_expected = 48 * EI * (delta - 1e-6) / (L * L * L);
  double closest = 1e9, contact_sum = 0, support_sum = 0, tension_sum = 0;
  long samples = 0;
  const RunResult r =
      test::run_scene("rod_on_ball", ball_scene(0, 0, 0.14), {}, [&](const Simulation& s) {
        const Model& m = s.model();
        const Body& a = m.bodies[0];
        closest = std::min(closest, centreline_from_centre(m));
        // At rest from 0.12 s: the last 10 ms, every step.
        if (s.times().t < 0.13) return;
        contact_sum += m.contacts[0].normal_force;
        tension_sum += m.state.f_ext_old[a.first_node + a.node_count - 1].x();
        support_sum -= m.state.f_ext_old[a.first_node].z() +
                       m.state.f_ext_old[a.first_node + a.node_count - 1].z();
        ++samples;
      });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  ASSERT_GT(samples, 1000);
  const double contact = contact_sum / samples, support = support_sum / samples;
  const double tension = tension_sum / samples;
  const double GA = 0.9 * kE / 2.6 * std::numbers::pi * r0 * r0;  // 0.9 G A, nu = 0.3
  const double discrete = discrete_three_point_ratio(EI, GA, tension, L, 21, 10);
  std::printf(
      "rod on a ball: mean contact %.6g N, mean supports %.6g N (ratio %.6f), 3-point bending "
      "%.6g N (ratio %.7f; the 21 elements under the ends' tension %.6g N: %.7f); closest "
      "centreline %.9g mm (R + r %.9g); max |energy error| %.2g; %ld steps\n",
      contact, support, support / contact, F_expected, contact / F_expected, tension, discrete,
      closest * 1e3, (R + r0) * 1e3, r.energies.max_abs_error, r.steps);
  // At rest the supports hold the contact force. The point on the rigid
  // ball rings at the rod's high modes (+-2% from step to step, measured),
  // so the means over the last 10 ms (17,000 steps) are compared: 1%.
  EXPECT_NEAR(support / contact, 1.0, 0.01);
  // Three-point bending as the beam is meshed, 1.0104 of the closed form
  // (measured 1.01037): the load on nodes 10 and 11, h/2 either side of the
  // middle (h = L / 21), +0.66% for a continuous beam (two loads P/2 there,
  // the deflection under them); the one-point elements, stiffer than the
  // beam they mesh (a chord's bending, h / L = 1/21), +0.22%; the held
  // ends' tension (N = 1.560 N, their x reaction), +2 u^2 / 5 with u^2 =
  // N L^2 / (4 EI) for a continuous beam, +0.24%; shear, 12 EI / (0.9 G A
  // L^2), -0.08%. Together (the linear model above, with the measured N)
  // 1.010363. Left out: the geometric non-linearity beyond the tension
  // (slopes of 1.5e-3: 1e-6) and the means' steadiness over 10 ms (the
  // supports agree with them to 6e-6): 1e-4 (measured 7e-6).
  EXPECT_NEAR(contact / (discrete * F_expected), 1.0, 1e-4);
  // The ball's top is half-way between two nodes: node spheres alone would
  // hold the nodes at rho = R + r from the centre and let the segment's
  // middle 0.99 mm closer: the sagitta of a chord h = L / 21 across a circle
  // of radius rho (its middle at d from the centre, d^2 + (h/2)^2 = rho^2 by
  // Pythagoras, s = rho - d = rho - sqrt(rho^2 - h^2 / 4), which is
  // h^2 / (8 rho) = 0.94 mm to first order in h^2 / rho^2). The solve holds
  // the segment's predicted gap at 0, less the closest point's drift along
  // it over a step (second order): 1e-6 of R + r.
  EXPECT_GT(closest, (R + r0) * (1 - 1e-6));
  EXPECT_LT(r.energies.max_abs_error, 0.01);  // as the other contact tests (1%)
}

// The beam on the ball with friction 0.3, pulled along its axis at 0.1
// m/s: the contact point runs along the rod, from segment 10 across node 10
// into segment 9; sliding, the tangential force is mu times the normal one.
TEST(RodContactSolids, RodSlidingOverABallAtMuTimesTheNormalForce) {
  const double mu = 0.3, r0 = 0.002, R = 0.01, speed = 0.1, end = 0.22;
  const double slid = 0.5 * speed * 0.01 + speed * (end - 0.15);  // the table's x travel
  double closest = 1e9, ratio_lo = 1e9, ratio_hi = 0, fn_sum = 0;
  long samples = 0;
  bool segment_9 = false;  // node 9 carried contact force
  const RunResult r = test::run_scene(
      "rod_sliding_on_ball", ball_scene(mu, speed, end), {}, [&](const Simulation& s) {
        const Model& m = s.model();
        closest = std::min(closest, centreline_from_centre(m));
        if (m.state.f_contact[m.bodies[0].first_node + 9].norm() > 0) segment_9 = true;
        const ContactPair& p = m.contacts[0];
        if (s.times().t > 0.155 && p.normal_force > 0) {  // the ramp done
          const double ratio = p.tangential_force.norm() / p.normal_force;
          ratio_lo = std::min(ratio_lo, ratio);
          ratio_hi = std::max(ratio_hi, ratio);
          fn_sum += p.normal_force;
          ++samples;
        }
      });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  ASSERT_GT(samples, 1000);
  const double fn = fn_sum / samples;
  std::printf(
      "rod sliding on a ball: |F_t| / F_n in [%.9g, %.9g] (mu %g) at mean F_n %.5g N; friction "
      "%.5g J against mu F_n x slid %.5g J; closest centreline %.9g mm (R + r %.9g); max "
      "|energy error| %.2g; %ld steps\n",
      ratio_lo, ratio_hi, mu, fn, r.energies.friction, mu * fn * slid, closest * 1e3,
      (R + r0) * 1e3, r.energies.max_abs_error, r.steps);
  EXPECT_TRUE(segment_9);  // the contact crossed node 10 (7.5 mm slid, the node 4.8 mm off)
  // Sliding: on the cone's edge, to the solve's tolerance: its sweeps stop
  // when they change a contact velocity by less than 1e-6 of the largest
  // (solve_contacts.cpp, kVelocityTolerance): 1e-6 (measured 9e-9).
  EXPECT_NEAR(ratio_lo / mu, 1.0, 1e-6);
  EXPECT_NEAR(ratio_hi / mu, 1.0, 1e-6);
  // Dissipated: mu F_n times the distance slid, with F_n's mean over the
  // slide (the rod bends along x before it slides: 2%).
  EXPECT_NEAR(r.energies.friction / (mu * fn * slid), 1.0, 0.02);
  EXPECT_GT(closest, (R + r0) * (1 - 1e-6));  // as RodPressedOnABallBalancesTheLoad
  EXPECT_LT(r.energies.max_abs_error, 0.01);
}

// ------------------------------------------------------- rod on a block

// A steel rod (r = 2 mm, 0.1 m, 20 cells) along `axis` over the top face
// (z = 0) of a steel block, 10 mm thick, held at its bottom; gravity.
// `block` is the block's body text after its name and type.
std::string block_scene(const std::string& rod_axis, const std::string& rod_origin,
                        const std::string& rod_velocity, const std::string& block_size,
                        const std::string& block_cells, const std::string& block_origin, double mu,
                        double end_time, const std::string& block_type, const std::string& extra) {
  const bool rigid = block_type == "rigid";
  return R"(
end_time: )" +
         std::to_string(end_time) +
         R"(
gravity: [0, 0, -9.81]
materials:
  steel: {model: elastic, young: 2.1e11, poisson: 0.3, density: 7800}
  hard: {model: rigid, density: 7800}
bodies:
  - name: rod
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.002}
    mesh: {generate: rod, length: 0.1, cells: 20, axis: )" +
         rod_axis + ", origin: " + rod_origin + R"(}
    initial_velocity: )" +
         rod_velocity + R"(
  - name: block
    type: )" +
         block_type +
         R"(
    material: )" +
         (rigid ? "hard\n    motion: fixed" : "steel") +
         R"(
    element: hex8
    mesh: {generate: box, size: )" +
         block_size + ", cells: " + block_cells + ", origin: " + block_origin + R"(}
contacts:
  - pair: [rod, block]
    friction: )" +
         std::to_string(mu) + R"(
)" + (rigid ? std::string() : R"(boundary_conditions:
  - nodes: {body: block, group: zmin}
    fix: [x, y, z]
)" + extra) +
         R"(output: {frames: 0}
)";
}

// The signed distance of x from the top face of the block (body 1) at its
// current position: the closest point on the facets facing up (outward
// normal within 45 degrees of +z) that x projects into.
double above_top_face(const Model& m, const std::vector<broadphase::Facet>& top, const Vec3& x) {
  const Body& b = m.bodies[1];
  double best = std::numeric_limits<double>::infinity();
  for (const auto& f : top) {
    Vec3 c[4];
    for (int k = 0; k < 4; ++k) c[k] = m.state.x[b.first_node + f[k]];
    const ClosestPoint cp = closest_point(x, std::span<const Vec3>(c, 4));
    if (cp.inside && std::abs(cp.gap) < std::abs(best)) best = cp.gap;
  }
  return best;
}

std::vector<broadphase::Facet> top_facets(const Model& m) {
  const Body& b = m.bodies[1];
  std::vector<broadphase::Facet> top;
  for (const auto& f : body_boundary(m, b).facets) {
    Vec3 c[4];
    for (int k = 0; k < 4; ++k) c[k] = m.info.X[b.first_node + f[k]];
    if (facet_area_vector(c, 4).normalized().z() > 0.7) top.push_back(f);
  }
  return top;
}

// The nearest any rod node (body 0) comes to the block's top face.
double lowest_over_face(const Model& m, const std::vector<broadphase::Facet>& top) {
  const Body& rod = m.bodies[0];
  double lowest = std::numeric_limits<double>::infinity();
  for (int i = rod.first_node; i < rod.first_node + rod.node_count; ++i)
    lowest = std::min(lowest, above_top_face(m, top, m.state.x[i]));
  return lowest;
}

// The rod along x dropped flat from 0.1 mm above the face at 1 m/s (every
// node lands in the same step), frictionless: the deformable block rings
// and throws it back up; the centreline stays r above the moving face.
TEST(RodContactSolids, RodDroppedFlatOnABlockStaysARadiusAbove) {
  const double r0 = 0.002;
  const std::string scene =
      block_scene("x", "[0, 0, 0.0021]", "[0, 0, -1.0]", "[0.14, 0.04, 0.01]", "[14, 4, 2]",
                  "[-0.02, -0.02, -0.01]", 0.0, 0.004, "deformable", "");
  std::vector<broadphase::Facet> top;
  double lowest = 1e9, first = -1;
  const RunResult r = test::run_scene("rod_drop_block", scene, {}, [&](const Simulation& s) {
    const Model& m = s.model();
    if (top.empty()) top = top_facets(m);
    lowest = std::min(lowest, lowest_over_face(m, top));
    if (first < 0 && m.contacts[0].active > 0) first = s.times().t;
  });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  ASSERT_EQ(top.size(), 14u * 4u);
  // Ballistic arrival at the face: 0.1 mm at 1 m/s (gravity adds 5e-7 of it).
  const double t_star = 1e-4 / 1.0;
  std::printf(
      "rod dropped on a block: first contact %.6g ms (ballistic %.6g), lowest centreline over "
      "the face %.12g mm (r %g), contact work %.4g J, max |energy error| %.3g, %ld steps\n",
      first * 1e3, t_star * 1e3, lowest * 1e3, r0 * 1e3, r.energies.contact_work,
      r.energies.max_abs_error, r.steps);
  EXPECT_NEAR(first, t_star, 2e-6);  // within about three steps (0.55 us each)
  // The velocity-level solve holds the predicted gap of each node at 0
  // against its facet at x^n; the facet's own turn and strain over the step
  // leave a second-order remainder, dt^2 |a| / 2 of the face's acceleration
  // (the block rings, ~1e4 m/s^2 at dt = 0.55 us: 1.5 nm), which the next
  // step takes back: 1e-6 of r, 2 nm (measured 0.4 pm).
  EXPECT_GT(lowest, r0 * (1 - 1e-6));
  // The sign is the claim: the velocity-level contact closes the gap
  // perfectly plastically, so a landing only takes energy. How much has no
  // closed form: the block's face rings, throws the rod back up and catches
  // it again, node by node. At most what the rod brought: 1/2 m v0^2 and
  // gravity's work over the 0.1 mm to the face (the rod ends above it, the
  // face moving by microns) (measured 71% of it).
  const double m_rod = kRho * std::numbers::pi * r0 * r0 * 0.1;
  EXPECT_GT(r.energies.contact_work, 0.0);
  EXPECT_LT(r.energies.contact_work, 0.5 * m_rod * 1.0 * 1.0 + m_rod * kG * 1e-4);
  EXPECT_LT(r.energies.max_abs_error, 0.02);  // the issue's bound for contact runs (2%)
}

// The same rod lying on a fixed rigid hex8 block (a meshed rigid body, the
// facets of its mesh): at rest the contact carries the rod's weight.
TEST(RodContactSolids, RodRestingOnARigidBlockCarriesItsWeight) {
  const double r0 = 0.002;
  const std::string scene =
      block_scene("x", "[0, 0, 0.0020001]", "[0, 0, 0]", "[0.14, 0.04, 0.01]", "[14, 4, 2]",
                  "[-0.02, -0.02, -0.01]", 0.0, 0.002, "rigid", "");
  std::vector<broadphase::Facet> top;
  double lowest = 1e9, fn = 0;
  const RunResult r = test::run_scene("rod_rest_rigid", scene, {}, [&](const Simulation& s) {
    const Model& m = s.model();
    if (top.empty()) top = top_facets(m);
    lowest = std::min(lowest, lowest_over_face(m, top));
    fn = m.contacts[0].normal_force;
  });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  const double weight = kRho * std::numbers::pi * r0 * r0 * 0.1 * kG;
  std::printf("rod on a rigid block: contact %.9g N, weight %.9g N, lowest centreline %.12g mm\n",
              fn, weight, lowest * 1e3);
  // Fixed facets: each node's contact alone on its facet (frictionless, the
  // masters fixed), its impulse the exact one that stops the node's weight
  // over the step, summed over 21 nodes: round-off. The solve stops at 1e-12
  // of the impulses' change (solve_contacts.cpp, kTolerance): 1e-12
  // (measured 1e-16).
  EXPECT_NEAR(fn / weight, 1.0, 1e-12);
  // A fixed flat face: the velocity-level gap is exact to round-off (1e-9 of r).
  EXPECT_GT(lowest, r0 * (1 - 1e-9));
  EXPECT_LT(r.energies.max_abs_error, 0.02);
}

// The rod along x, lying on the deformable block (0.1 um above its face),
// held along x and y at its start node; the block's bottom is dragged
// along +x at 50 mm/s (a ramp over 2 ms), so the face slides under the
// rod: its friction pulls the rod, which its held node keeps in place.
// Every contact slides: |F_t| / F_n = mu.
std::string drag_scene(double end_time) {
  const std::string drag = R"(  - nodes: {body: block, group: zmin}
    motion: {table: [[0, 0, 0, 0], [0.002, 0.05, 0, 0], [1.0, 0.05, 0, 0]]}
  - nodes: {body: rod, group: start}
    fix: [x, y]
)";
  std::string s =
      block_scene("x", "[0, 0, 0.0020001]", "[0, 0, 0]", "[0.14, 0.04, 0.01]", "[14, 4, 2]",
                  "[-0.02, -0.02, -0.01]", 0.3, end_time, "deformable", drag);
  // The drag replaces the held bottom.
  const std::string held = "  - nodes: {body: block, group: zmin}\n    fix: [x, y, z]\n";
  s.erase(s.find(held), held.size());
  return s;
}

TEST(RodContactSolids, RodDraggedAlongABlockSlidesAtMu) {
  const double mu = 0.3, r0 = 0.002;
  std::vector<broadphase::Facet> top;
  double lowest = 1e9, ratio_lo = 1e9, ratio_hi = 0, fn_sum = 0, pull = 0;
  long samples = 0;
  const RunResult r =
      test::run_scene("rod_drag_block", drag_scene(0.012), {}, [&](const Simulation& s) {
        const Model& m = s.model();
        if (top.empty()) top = top_facets(m);
        lowest = std::min(lowest, lowest_over_face(m, top));
        const ContactPair& p = m.contacts[0];
        if (s.times().t < 0.004 || !(p.normal_force > 0)) return;
        const double ratio = p.tangential_force.norm() / p.normal_force;
        ratio_lo = std::min(ratio_lo, ratio);
        ratio_hi = std::max(ratio_hi, ratio);
        fn_sum += p.normal_force;
        pull += m.state.f_ext_old[m.bodies[0].first_node].x();
        ++samples;
      });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  ASSERT_GT(samples, 1000);
  const double weight = kRho * std::numbers::pi * r0 * r0 * 0.1 * kG;
  std::printf(
      "rod dragged on a block: |F_t| / F_n in [%.9g, %.9g] (mu %g), mean F_n %.6g N (weight "
      "%.6g N), held node's mean x reaction %.5g N (-mu weight %.5g N; the rod rings along its "
      "axis), lowest centreline over the face %.12g mm, friction %.4g J, max |energy error| "
      "%.3g, %ld steps\n",
      ratio_lo, ratio_hi, mu, fn_sum / samples, weight, pull / samples, -mu * weight, lowest * 1e3,
      r.energies.friction, r.energies.max_abs_error, r.steps);
  // Sliding from 4 ms (the ramp done at 2 ms): on the cone's edge, to the
  // solve's tolerance, 1e-6 (as RodSlidingOverABallAtMuTimesTheNormalForce;
  // measured 7e-16: every contact slides the same way).
  EXPECT_NEAR(ratio_lo / mu, 1.0, 1e-6);
  EXPECT_NEAR(ratio_hi / mu, 1.0, 1e-6);
  // The face carries the weight (the rod rests; the block's ringing averages out: 1%).
  EXPECT_NEAR(fn_sum / samples / weight, 1.0, 0.01);
  EXPECT_GT(lowest, r0 * (1 - 1e-6));  // as RodDroppedFlatOnABlockStaysARadiusAbove
  // Dissipated: mu times the weight times the face's travel under the
  // held rod (the table: 0.05 m/s x (1 ms of the ramp + 10 ms) = 0.55 mm).
  // The face carries the weight on average (to 2e-5, above); the rod's
  // axial ringing (+-0.37 mm/s against the 50 mm/s slip, 0.7%) moves the
  // slip where it meets the ringing normal force: 1% (measured 0.9988).
  const double travel = 0.05 * (0.001 + 0.010);
  EXPECT_NEAR(r.energies.friction / (mu * weight * travel), 1.0, 0.01);
  EXPECT_LT(r.energies.max_abs_error, 0.02);
}

// The section's lever arm on facets: the rod along y, lying on the block,
// thrown along x at v0 = 0.2 m/s with friction 0.5. Friction at the
// section's bottom (r below the centreline) slows it and spins it up until
// it rolls: v = v0 - P / m, omega r = P r^2 / I with I = m r^2 / 2 (a
// solid circular section about its axis), so it rolls from v = v0 / 3 x 2
// = 0.1333 m/s on, at t = v0 / (3 mu g) = 13.6 ms. Without the moment on
// the sections it would slide to rest.
TEST(RodContactSolids, RodThrownSidewaysOnABlockRollsAtTwoThirdsOfItsSpeed) {
  const double v0 = 0.2, mu = 0.5;
  const std::string scene =
      block_scene("y", "[0.01, -0.015, 0.0020000001]", "[0.2, 0, 0]", "[0.04, 0.12, 0.01]",
                  "[4, 12, 2]", "[0, -0.02, -0.01]", mu, 0.018, "deformable", "");
  Vec3 v = Vec3::Zero();
  double spin = 0;
  const RunResult r = test::run_scene("rod_roll_block", scene, {}, [&](const Simulation& s) {
    v = test::body_velocity(s, 0);
    const RodNodes& rn = s.model().rod_nodes;
    spin = 0;
    for (int k = 0; k < rn.size(); ++k) spin += rn.omega[k].y() / rn.size();
  });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  std::printf(
      "rod thrown sideways on a block: vx %.9g m/s at the end (2/3 v0 = %.9g), spin x r %.9g "
      "m/s, friction %.4g J, max |energy error| %.3g\n",
      v.x(), 2 * v0 / 3, spin * 0.002, r.energies.friction, r.energies.max_abs_error);
  // Rolling: the speed 2/3 v0, and the contact point at rest (v = omega r),
  // within 1e-5: what the rolling rod leaves is the block face's own
  // ringing under it (measured 1e-7 of v).
  EXPECT_NEAR(v.x() / (2 * v0 / 3), 1.0, 1e-5);
  EXPECT_NEAR(spin * 0.002 / v.x(), 1.0, 1e-5);
  // Friction dissipated what rolling left: 1/2 m v0^2 less 3/4 m (2 v0 / 3)^2
  // = m v0^2 / 6 (the rod's mass from its density), within 1%.
  const double m = kRho * std::numbers::pi * 0.002 * 0.002 * 0.1;
  EXPECT_NEAR(r.energies.friction / (m * v0 * v0 / 6), 1.0, 0.01);
  EXPECT_LT(r.energies.max_abs_error, 0.02);
}

// ------------------------------------------------- rod over a groove

// A fixed rigid hex8 block, 120 mm along y, with a groove along y in its
// top face (z = 0): 3.2 mm wide (x in [-1.6, 1.6] mm), 0.9 mm deep, between
// two 4 mm wide shoulders; under them 2.1 mm of block. In x-z the nodes are
// x = -5.6, -1.6, 1.6, 5.6 mm and z = -3, -0.9, 0 mm; along y 12 cells of
// 10 mm; the groove's column has the lower layer only. Gmsh 4.1 ASCII, one
// volume entity, type 5 (8-node hexahedra, bottom loop counter-clockwise
// seen from +z, then the top loop).
std::string groove_msh() {
  const double xs[4] = {-0.0056, -0.0016, 0.0016, 0.0056}, zs[3] = {-0.003, -0.0009, 0.0};
  constexpr int ny = 12;
  auto id = [&](int i, int j, int k) { return 1 + i + 4 * (j + (ny + 1) * k); };
  std::ostringstream o;
  o.precision(17);
  const int nodes = 4 * (ny + 1) * 3;
  o << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  o << "$Nodes\n1 " << nodes << " 1 " << nodes << "\n3 1 0 " << nodes << "\n";
  for (int n = 1; n <= nodes; ++n) o << n << "\n";
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i < 4; ++i) o << xs[i] << " " << -0.06 + 0.01 * j << " " << zs[k] << "\n";
  o << "$EndNodes\n";
  std::ostringstream cells;
  int count = 0;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < 3; ++i) {
        if (k == 1 && i == 1) continue;  // the groove
        cells << ++count;
        for (int kk : {k, k + 1})
          for (int c : {id(i, j, kk), id(i + 1, j, kk), id(i + 1, j + 1, kk), id(i, j + 1, kk)})
            cells << " " << c;
        cells << "\n";
      }
  o << "$Elements\n1 " << count << " 1 " << count << "\n3 1 5 " << count << "\n"
    << cells.str() << "$EndElements\n";
  return o.str();
}

// The rod (r = 2 mm, 0.1 m, 20 cells) along y over the groove's middle,
// 0.1 um above where its section rests on the two rims (x = +-1.6 mm, z =
// 0): centreline at z = sqrt(r^2 - 1.6^2) = 1.2 mm. Gravity, frictionless.
std::string groove_scene() {
  return R"(
end_time: 0.003
gravity: [0, 0, -9.81]
materials:
  steel: {model: elastic, young: 2.1e11, poisson: 0.3, density: 7800}
  hard: {model: rigid, density: 7800}
bodies:
  - name: rod
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.002}
    mesh: {generate: rod, length: 0.1, cells: 20, axis: y, origin: [0, -0.05, 0.0012001]}
  - name: block
    type: rigid
    material: hard
    motion: fixed
    element: hex8
    mesh: {file: rod_groove.msh}
contacts:
  - pair: [rod, block]
output: {frames: 0}
)";
}

// The distance of x from the nearest boundary facet of body 1 (x outside it).
double from_solid(const Model& m, const std::vector<broadphase::Facet>& facets, const Vec3& x) {
  const Body& b = m.bodies[1];
  double best = std::numeric_limits<double>::infinity();
  for (const auto& f : facets) {
    Vec3 c[4];
    for (int k = 0; k < 4; ++k) c[k] = m.state.x[b.first_node + f[k]];
    best = std::min(best, (x - closest_point(x, std::span<const Vec3>(c, 4)).point).norm());
  }
  return best;
}

// Every node over the groove is nearer the two rims (2 mm, edges) than the
// groove's floor (2.1 mm below the centreline, a facet it projects inside);
// the floor is within the search's reach (r + 0.2 of the smallest edge, 0.9
// mm: 2.18 mm). Chosen by an interior projection first, the floor would be
// every node's contact, 0.1 mm away: the rod would fall through the rims.
TEST(RodContactSolids, RodOverAGrooveRestsOnItsRims) {
  const double r0 = 0.002, z_rest = 0.0012;
  const auto dir = std::filesystem::temp_directory_path() / "impact_tests";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "rod_groove.msh") << groove_msh();
  std::vector<broadphase::Facet> facets;
  double closest = 1e9, z_lo = 1e9, z_hi = -1e9;
  const RunResult r = test::run_scene("rod_groove", groove_scene(), {}, [&](const Simulation& s) {
    const Model& m = s.model();
    if (facets.empty()) facets = body_boundary(m, m.bodies[1]).facets;
    const Body& rod = m.bodies[0];
    for (int i = rod.first_node; i < rod.first_node + rod.node_count; ++i)
      closest = std::min(closest, from_solid(m, facets, m.state.x[i]));
    if (s.times().t < 0.002) return;
    for (int i = rod.first_node; i < rod.first_node + rod.node_count; ++i) {
      z_lo = std::min(z_lo, m.state.x[i].z());
      z_hi = std::max(z_hi, m.state.x[i].z());
    }
  });
  ASSERT_EQ(r.status, "completed") << r.diagnostic;
  std::printf(
      "rod over a groove: closest centreline to the block %.12g mm (r %g); centreline z in "
      "[%.12g, %.12g] mm over the last 1 ms (on the rims %g); max |energy error| %.3g, %ld "
      "steps\n",
      closest * 1e3, r0 * 1e3, z_lo * 1e3, z_hi * 1e3, z_rest * 1e3, r.energies.max_abs_error,
      r.steps);
  // One contact per node, the nearer rim: held there exactly (fixed facets),
  // the node slides along that rim's circle over the step, under the other
  // rim's radius by at most its speed times a step (the landing's,
  // sqrt(2 g 0.1 um) = 1.4 mm/s, x 0.55 us: 0.8 nm, 4e-7 of r), which the
  // next step takes back: 1e-6 of r (measured 0.54 nm, at the landing).
  EXPECT_GT(closest, r0 * (1 - 1e-6));
  // At rest on the two rims, the nodes trading rims from step to step: each
  // step the held rim lets the node slide by about g dt^2 (3 pm) along its
  // circle, so the height stays within a few of those of 1.2 mm: 1e-8 of r,
  // 20 pm (measured 1.9 pm under).
  EXPECT_NEAR(z_lo, z_rest, 1e-8 * r0);
  EXPECT_NEAR(z_hi, z_rest, 1e-8 * r0);
  EXPECT_LT(r.energies.max_abs_error, 0.02);
}

// ------------------------------------------------------------ threads

// The parallel loops split their ranges above a grain: 64 (a solid pair's
// slave nodes), 256 (rod elements, a rod's segments on a ball), 512 (slices
// of the candidate query, the contacts), 1024 (facets, rod nodes); a colour
// of the solve runs in parallel from 256 contacts (solve_contacts.cpp). A
// smaller scene runs each loop as one chunk and cannot differ. A rod of
// 1190 cells (1 mm, r = 1 mm, 1191 nodes) lands on a steel block of 1200 x
// 2 x 1 hex8 (1 x 2 x 2 mm cells, 7204 boundary facets, 7206 nodes), 0.1 um
// above its top face, thrown at (0.2, 0.1, -0.5) m/s with friction 0.3
// (every contact sliding, the sections turning), for 299 steps. The rod's
// nodes sit 0.2 mm along and 0.5 mm across off the block's nodes.
std::string long_rod_block_scene() {
  return R"(
end_time: 1.0
materials:
  steel: {model: elastic, young: 2.1e11, poisson: 0.3, density: 7800}
bodies:
  - name: rod
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.001}
    mesh: {generate: rod, length: 1.19, cells: 1190, axis: x, origin: [-0.5948, 0.0005, 0.0010001]}
    initial_velocity: [0.2, 0.1, -0.5]
  - name: block
    type: deformable
    material: steel
    element: hex8
    mesh: {generate: box, size: [1.2, 0.004, 0.002], cells: [1200, 2, 1], origin: [-0.6, -0.002, -0.002]}
contacts:
  - pair: [rod, block]
    friction: 0.3
boundary_conditions:
  - nodes: {body: block, group: zmin}
    fix: [x, y, z]
output: {frames: 0}
)";
}

TEST(RodContactSolids, OneAndTwoThreadsBitwise) {
  const std::vector<std::string> sets = {"end_time=4.2e-5"};  // 299 steps
  long most_active = 0;
  std::size_t facets = 0;
  const auto sizes = [&](const Simulation& s) {
    const Model& m = s.model();
    if (facets == 0) facets = body_boundary(m, m.bodies[1]).facets.size();
    most_active = std::max<long>(most_active, m.contacts[0].active);
  };
  const test::Snapshot a =
      test::run_threads("rod_long_block_1", long_rod_block_scene(), sets, 1, sizes);
  const test::Snapshot b = test::run_threads("rod_long_block_2", long_rod_block_scene(), sets, 2);
  test::expect_bitwise(a, b);
  std::printf(
      "long rod on a block, 1 and 2 threads: %zu block facets, up to %ld contacts, %ld steps, "
      "energy_error %.3g\n",
      facets, most_active, a.steps, a.error);
  // Above every grain (the comment above): the scene's premise.
  EXPECT_GT(facets, 1024u);
  EXPECT_GT(most_active, 1024);
  EXPECT_GT(a.steps, 200);
  // The balance as any contact run's: the issue's 2% (measured 0.5%, the
  // 1191 nodes landing at 0.5 m/s in one step and the block ringing).
  EXPECT_LT(std::abs(a.error), 0.02);
}

// A free rigid ball (R = 10 mm, steel, not held) thrown at (0.3, 0.2, -1)
// m/s onto the middle of a free rod of 1200 cells (1 mm, r = 1 mm), 1 um
// above it, friction 0.3, no gravity: the segments' closest points against
// the centre, the ball's lever arm (N = 1 / w on its centre) and the
// sections turning, 1201 nodes over the segment loop's grain (256).
std::string free_ball_scene() {
  return R"(
end_time: 1.0
materials:
  steel: {model: elastic, young: 2.1e11, poisson: 0.3, density: 7800}
  hard: {model: rigid, density: 7800}
bodies:
  - name: rod
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.001}
    mesh: {generate: rod, length: 1.2, cells: 1200, axis: x, origin: [-0.6, 0, 0]}
  - name: ball
    type: rigid
    material: hard
    shape: {sphere: {center: [0.00025, 0, 0.011001], radius: 0.01}}
    initial_velocity: [0.3, 0.2, -1.0]
contacts:
  - pair: [rod, ball]
    friction: 0.3
output: {frames: 0}
)";
}

// The momentum of every node (the rod's and the ball's centre) at t^n.
Vec3 momentum(const Simulation& s) {
  const Model& m = s.model();
  Vec3 p = Vec3::Zero();
  for (int i = 0; i < static_cast<int>(m.state.mass.size()); ++i)
    p += m.state.mass[i] * s.velocity_at_n(i);
  return p;
}

TEST(RodContactSolids, RodHitByAFreeBallOneAndTwoThreadsBitwise) {
  const std::vector<std::string> sets = {"end_time=6.0e-5"};  // 346 steps
  Vec3 p0 = Vec3::Zero(), p_end = Vec3::Zero();
  double worst_z = 0, worst = 0, fn_max = 0;
  const auto balance = [&](const Simulation& s) {
    const Vec3 p = momentum(s);
    if (s.times().step == 0) p0 = p;
    p_end = p;
    worst_z = std::max(worst_z, std::abs(p.z() - p0.z()));
    worst = std::max(worst, (p - p0).norm());
    fn_max = std::max(fn_max, s.model().contacts[0].normal_force);
  };
  const test::Snapshot a =
      test::run_threads("rod_free_ball_1", free_ball_scene(), sets, 1, balance);
  const test::Snapshot b = test::run_threads("rod_free_ball_2", free_ball_scene(), sets, 2);
  test::expect_bitwise(a, b);
  std::printf(
      "free ball on a rod, 1 and 2 threads: momentum z %.9g -> %.9g kg m/s, largest |p_z - "
      "p0_z| %.3g, |p - p0| %.3g kg m/s; peak contact %.4g N; %ld steps; energy_error %.3g\n",
      p0.z(), p_end.z(), worst_z, worst, fn_max, a.steps, a.error);
  ASSERT_GT(fn_max, 0.0);  // the premise: the ball hit the rod
  // No external force: the contact's impulse P on its slave node, -N_i P
  // on the segment's other node (N = -w_o / w_s) and on the ball's centre
  // (N = 1 / w_s) sum to P (w_s + w_o - 1) / w_s = 0, so rod + ball keep
  // their momentum along the normal (about -z) and across it to round-off:
  // one contact (one touch) a step, its impulse added to three velocities
  // and the momentum summed over 1202 nodes, each 1e-16 of |p0|, over 346
  // steps: a few 1e-14 of |p0| if it all added up; 1e-13 (measured 8e-16).
  EXPECT_LT(worst_z, 1e-13 * p0.norm());
  EXPECT_LT(worst, 1e-13 * p0.norm());
  EXPECT_LT(std::abs(a.error), 0.02);  // the issue's bound for contact runs (2%)
}

}  // namespace
}  // namespace impact
