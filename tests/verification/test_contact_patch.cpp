// The contact patch test (Taylor & Papadopoulos 1991): two blocks with
// non-matching meshes (6 x 6 x 3 hex8 under 5 x 5 x 2; in 2D 6 x 3 quad4
// under 5 x 2, plane strain and axisymmetric) pressed together must pass a
// uniform pressure across the interface. Poisson's ratio 0 makes the exact
// state uniaxial (uniform sigma_zz, no lateral motion), so the bottom is
// fixed and the top pressed down at v = 0.01 m/s with every component
// prescribed. At t the exact pressure is
//   p = E delta / H,  delta = v t, H = 10 mm (both blocks in series),
// and with penalty springs of k_A = scale M / L per unit area (L the
// slave's element depth, setup/penalty_springs.cpp) in series:
//   p = delta / (H / E + 1 / k_A).
// The pressure is read per interface node from its contact force over its
// tributary area int N_i dA, on both sides (the slave's nodes and the
// master's).
//
// Node-to-surface contact fails this test (one-pass node-to-segment does
// unless the nodes match): measured at 6x6 under 5x5, slave side 173..212
// MPa, master side 193..222 MPa for an exact 200 (bi-potential); penalty
// 152..180 and 165..193 for 171.4. The mortar weights of mortar.hpp pass it:
// measured 200.30..200.31 MPa on both sides (bi-potential, 3D), 171.62
// (penalty); the 0.15% above the exact value is the dynamic part of the
// loading (rho c v = 0.4 MPa). Plane strain: the same figures.
//
// Axisymmetric, every node off the axis is within 0.7% (bi-potential) and
// 1.6% (penalty, the master's node next to the axis); the node on the axis
// is not: measured +6.6% on the slave
// side and -5.5% on the master's (penalty +5.0% / -6.5%). Why: the
// one-point axisymmetric quad4 hands each node of a uniformly stressed face
// half the ring of each cell at its centre radius, pi r_c h, which near the
// axis is far from the node's int N_i 2 pi r dr (1.5 times it on the axis),
// and differently on the two meshes; the mortar weights move loads with the
// exact measure r dr (mortar.hpp), so no weights that sum to one can map the
// one mesh's shares onto the other's there. That test holds the axis node
// to a regression band of 10% and every other node to 1% (bi-potential) and
// 2% (penalty) around the measured figures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "verification_support.hpp"

namespace impact {
namespace {

const char* kPatch = R"(
end_time: 1.0e-3
materials:
  steel: {model: elastic, density: 7800, young: 200.0e9, poisson: 0.0}
bodies:
  - name: lower
    type: deformable
    material: steel
    mesh: {generate: box, size: [0.01, 0.01, 0.005], cells: [6, 6, 3], origin: [0, 0, 0]}
    element: hex8
  - name: upper
    type: deformable
    material: steel
    mesh: {generate: box, size: [0.01, 0.01, 0.005], cells: [5, 5, 2], origin: [0, 0, 0.005]}
    element: hex8
contacts:
  - {pair: [upper, lower], friction: 0.0}
boundary_conditions:
  - {nodes: {body: lower, box: [[-1, -1, -1], [1, 1, 1.0e-9]]}, fix: [x, y, z]}
  - {nodes: {body: upper, box: [[-1, -1, 0.00999], [1, 1, 1]]}, velocity: [0, 0, -0.01]}
output: {frames: 0}
)";

// The same in 2D (x across, y up; the axisymmetric axis is x = 0).
const char* kPatch2d = R"(
dimension: plane_strain
end_time: 1.0e-3
materials:
  steel: {model: elastic, density: 7800, young: 200.0e9, poisson: 0.0}
bodies:
  - name: lower
    type: deformable
    material: steel
    mesh: {generate: rectangle, size: [0.01, 0.005], cells: [6, 3], origin: [0, 0]}
    element: quad4
  - name: upper
    type: deformable
    material: steel
    mesh: {generate: rectangle, size: [0.01, 0.005], cells: [5, 2], origin: [0, 0.005]}
    element: quad4
contacts:
  - {pair: [upper, lower], friction: 0.0}
boundary_conditions:
  - {nodes: {body: lower, box: [[-1, -1], [1, 1.0e-9]]}, fix: [x, y]}
  - {nodes: {body: upper, box: [[-1, 0.00999], [1, 1]]}, velocity: [0, -0.01]}
output: {frames: 0}
)";

enum class Kind { solid, plane_strain, axisymmetric };

struct Patch {
  double lo = 1e300, hi = -1e300;  // nodal pressures on one side (Pa)
  double mean = 0;                 // total contact force over the face's area
  double axis = 0;                 // axisymmetric: the node on the axis (not in lo, hi)
  int nodes = 0;
};

// The tributary area of an interface node at coordinate r of a row of n
// cells of width h across [0, 0.01]: h / 2 from each cell (per unit depth
// in plane strain). Axisymmetric, what the one-point quad4 gives a node of
// a uniformly stressed face: pi r_c h from each cell (half its ring 2 pi
// r_c h at the cell's centre radius r_c), not int N_i 2 pi r dr.
double share(double r, int n, Kind kind) {
  const double h = 0.01 / n;
  double a = 0;
  if (r > 1e-9) a += kind == Kind::axisymmetric ? std::numbers::pi * h * (r - 0.5 * h) : 0.5 * h;
  if (r < 0.01 - 1e-9) a += kind == Kind::axisymmetric ? std::numbers::pi * h * (r + 0.5 * h) : 0.5 * h;
  return a;
}

// Nodal pressure -f.n / A_i of the interface nodes of body b (cells cx x cy
// of its face; cy unused in 2D), and the total force over the face's area.
Patch patch(const Simulation& s, int b, int cx, int cy, Kind kind, double sign) {
  const Model& m = s.model();
  const Body& body = m.bodies[b];
  const int up = kind == Kind::solid ? 2 : 1;
  const double face = kind == Kind::solid ? 1e-4 : kind == Kind::plane_strain ? 0.01 : std::numbers::pi * 1e-4;
  Patch p;
  for (int i = body.first_node; i < body.first_node + body.node_count; ++i) {
    const Vec3& X = m.info.X[i];
    if (std::abs(X[up] - 0.005) > 1e-9) continue;
    const double area = kind == Kind::solid ? share(X.x(), cx, kind) * share(X.y(), cy, kind) : share(X.x(), cx, kind);
    const double f = sign * m.state.f_contact[i][up];
    p.mean += f / face;
    ++p.nodes;
    if (kind == Kind::axisymmetric && X.x() < 1e-9) {
      p.axis = f / area;  // apart: see the file comment
      continue;
    }
    p.lo = std::min(p.lo, f / area);
    p.hi = std::max(p.hi, f / area);
  }
  return p;
}

struct Measured {
  double exact = 0;
  Patch lower, upper;
};

const char* name(Kind k) {
  return k == Kind::solid ? "3d" : k == Kind::plane_strain ? "plane strain" : "axisymmetric";
}

Measured run(Kind kind, const char* method, std::vector<std::string> sets, double spring_compliance) {
  Measured out;
  double t = 0, energy_error = 0;
  if (kind == Kind::axisymmetric) sets.emplace_back("dimension=axisymmetric");
  const bool solid = kind == Kind::solid;
  const RunResult r = test::run_scene("contact_patch", solid ? kPatch : kPatch2d, sets, [&](const Simulation& s) {
    energy_error = s.energies().max_abs_error;
    if (s.times().t < 0.999e-3) return;
    t = s.times().t;
    out.lower = patch(s, 0, 6, 6, kind, -1.0);
    out.upper = patch(s, 1, 5, 5, kind, 1.0);
  });
  EXPECT_EQ(r.status, "completed") << r.diagnostic;
  const double E = 200e9, H = 0.01, delta = 0.01 * t;
  out.exact = delta / (H / E + spring_compliance);
  std::printf("%s, %s: exact %.5g MPa; lower (%d nodes) mean %.5g, %.5g..%.5g; upper (%d nodes) mean "
              "%.5g, %.5g..%.5g MPa; max |energy error| %.3g\n",
              name(kind), method, out.exact * 1e-6, out.lower.nodes, out.lower.mean * 1e-6,
              out.lower.lo * 1e-6, out.lower.hi * 1e-6, out.upper.nodes, out.upper.mean * 1e-6,
              out.upper.lo * 1e-6, out.upper.hi * 1e-6, energy_error);
  if (kind == Kind::axisymmetric)
    std::printf("  on the axis: lower %.5g MPa (%+.2f%%), upper %.5g MPa (%+.2f%%)\n", out.lower.axis * 1e-6,
                100 * (out.lower.axis / out.exact - 1), out.upper.axis * 1e-6, 100 * (out.upper.axis / out.exact - 1));
  // The energy balance holds through the quasi-static loading (work of the
  // prescribed motion = strain energy): within the 1% of conservative runs.
  EXPECT_LT(energy_error, 0.01) << method;
  return out;
}

// The issue's patch test: every nodal pressure, on both sides, within
// `band` of the exact value (the dynamic part of the loading, rho c v =
// 0.4 MPa = 0.2% of the 200 MPa, is within 1%), and the total force within
// 1%.
void check_uniform(const Measured& m, Kind kind, const char* method, double band = 0.01) {
  for (const Patch* p : {&m.lower, &m.upper}) {
    if (kind == Kind::axisymmetric) {  // the file comment: measured within 6.6%
      EXPECT_NEAR(p->axis, m.exact, 0.10 * m.exact) << method;
    }
    EXPECT_NEAR(p->mean, m.exact, 0.01 * m.exact) << name(kind) << ", " << method;
    EXPECT_NEAR(p->lo, m.exact, band * m.exact) << name(kind) << ", " << method;
    EXPECT_NEAR(p->hi, m.exact, band * m.exact) << name(kind) << ", " << method;
  }
}

const std::vector<std::string> kPenalty{"contacts.0.method=penalty", "contacts.0.penalty.scale=1"};
// Scale 1: k_A = M / L with M = E (nu = 0) and L = 5 mm / 3, the lower
// block's element depth (its 1.67 mm facets are the finer: first-pass slaves).
constexpr double kPenaltyCompliance = (0.005 / 3) / 200e9;

TEST(ContactPatch, BipotentialUniformWithinOnePercent) {
  for (Kind k : {Kind::solid, Kind::plane_strain}) check_uniform(run(k, "bipotential", {}, 0.0), k, "bipotential");
}

TEST(ContactPatch, PenaltyUniformWithinOnePercent) {
  for (Kind k : {Kind::solid, Kind::plane_strain})
    check_uniform(run(k, "penalty", kPenalty, kPenaltyCompliance), k, "penalty");
}

// Not the issue's test; the bands of the file comment (off the axis:
// bi-potential 1%, penalty 2%, measured 0.7% and 1.6%).
TEST(ContactPatch, AxisymmetricUniformOffTheAxis) {
  const Kind k = Kind::axisymmetric;
  check_uniform(run(k, "bipotential", {}, 0.0), k, "bipotential", 0.01);
  check_uniform(run(k, "penalty", kPenalty, kPenaltyCompliance), k, "penalty", 0.02);
}

}  // namespace
}  // namespace impact
