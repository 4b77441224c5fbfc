// 1D elastic bar on a rigid wall (REFERENCES.md "1D elastic bar"): contact
// lasts 2L/c, the contact stress is rho c v, the bar leaves at v.
// Aluminium, nu = 0 (so the bar speed is the dilatational one),
// L = 0.1 m, v = 10 m/s: c = 5091.8 m/s, 2L/c = 39.28 us, rho c v = 137.5 MPa.
// Default settings (cfl 0.9, bulk viscosity 0.06 / 1.5), 200 elements: the
// solution rings behind the front (Gibbs) and the viscosity takes a little
// energy at the front; measured with 100 elements the rebound is 2.0% low,
// with 200 1.4% low, so the CI mesh is 200 elements.
#include <cmath>
#include <string>

#include "verification_support.hpp"

namespace impact {
namespace {

const char* kBar3d = R"(
dimension: 3d
end_time: 60.0e-6
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.0}
bodies:
  - name: bar
    type: deformable
    material: al
    mesh: {generate: box, size: [0.01, 0.01, 0.1], cells: [1, 1, 200], origin: [0, 0, 1.0e-7]}
    element: hex8
    initial_velocity: [0, 0, -10.0]
  - name: wall
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
contacts:
  - {pair: [bar, wall], friction: 0.0}
output: {frames: 0}
)";

const char* kBar2d = R"(
dimension: plane_strain
thickness: 0.01
end_time: 60.0e-6
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.0}
bodies:
  - name: bar
    type: deformable
    material: al
    mesh: {generate: rectangle, size: [0.01, 0.1], cells: [1, 200], origin: [0, 1.0e-7]}
    element: quad4
    initial_velocity: [0, -10.0]
  - name: wall
    type: surface
    shape: {plane: {point: [0, 0], normal: [0, 1]}}
contacts:
  - {pair: [bar, wall], friction: 0.0}
output: {frames: 0}
)";

struct BarResult {
  double t_first = -1, t_last = -1;  // first and last step with contact force
  double mid_stress = 0;             // median contact stress over the middle of the contact
  double rebound = 0;
  double max_error = 0;
};

BarResult run_bar(const char* yaml, int axis, double area) {
  BarResult r;
  std::vector<double> mid;
  const RunResult res = test::run_scene("bar", yaml, {}, [&](const Simulation& s) {
    const double fn = s.model().contacts[0].normal_force;
    const double t = s.times().t;
    if (fn > 0) {
      if (r.t_first < 0) r.t_first = t;
      r.t_last = t;
    }
    if (t > 5e-6 && t < 35e-6) mid.push_back(fn / area);
    r.rebound = test::body_velocity(s, 0)[axis];
    r.max_error = std::max(r.max_error, std::abs(s.energies().error));
  });
  EXPECT_EQ(res.status, "completed") << res.diagnostic;
  std::sort(mid.begin(), mid.end());
  r.mid_stress = mid.empty() ? 0 : mid[mid.size() / 2];
  return r;
}

void check_bar(const BarResult& r) {
  const double c = std::sqrt(70e9 / 2700), v = 10;
  const double duration = r.t_last - r.t_first;
  std::printf("contact %.4g us (2L/c %.4g), stress %.4g MPa (rho c v %.4g), rebound %.4g m/s, "
              "max |energy error| %.3g\n",
              duration * 1e6, 2 * 0.1 / c * 1e6, r.mid_stress / 1e6, 2700 * c * v / 1e6, r.rebound,
              r.max_error);
  EXPECT_NEAR(duration, 2 * 0.1 / c, 0.02 * 2 * 0.1 / c);     // issue: within 2%
  EXPECT_NEAR(r.rebound, v, 0.02 * v);                       // issue: within 2%
  EXPECT_NEAR(r.mid_stress, 2700 * c * v, 0.05 * 2700 * c * v);  // issue: within 5%
  EXPECT_LT(r.max_error, 0.01);                              // issue: below 1%
}

TEST(BarImpact, Hex8) { check_bar(run_bar(kBar3d, 2, 1e-4)); }

TEST(BarImpact, Quad4PlaneStrain) { check_bar(run_bar(kBar2d, 1, 1e-4)); }

std::string with_element(const char* yaml, const std::string& from, const std::string& to) {
  std::string s = yaml;
  s.replace(s.find(from), from.size(), to);
  return s;
}

// The same bar with the constant-strain elements (the box split into 6 tets
// per cell, the rectangle into 2 triangles): with nu = 0 a uniaxial linear
// field is exact in them too, so the same 2% / 5% / 1% hold.
TEST(BarImpact, Tet4) {
  check_bar(run_bar(with_element(kBar3d, "element: hex8", "element: tet4").c_str(), 2, 1e-4));
}

TEST(BarImpact, Tri3PlaneStrain) {
  check_bar(run_bar(with_element(kBar2d, "element: quad4", "element: tri3").c_str(), 1, 1e-4));
}

// `elastic` with `formulation: hypoelastic` (engine/setup/materials.cpp:
// the Jaumann-rate update of the plasticity models with a yield stress no
// trial stress reaches): the same closed forms, and the Hencky run's
// figures within the strain v / c = 2e-3, the order at which the rate form
// and Hencky's logarithmic strain differ in their stress measures (measured:
// rebound 1.00019, contact stress 0.99903); the contact's duration within
// one step (8.9e-8 s here: it is counted in steps; measured 39.26 against
// 39.18 us, the hypoelastic one nearer 2L/c = 39.28).
TEST(BarImpact, Hex8HypoelasticMatchesHencky) {
  const BarResult hencky = run_bar(kBar3d, 2, 1e-4);
  const std::string hypo_yaml =
      with_element(kBar3d, "poisson: 0.0}", "poisson: 0.0, formulation: hypoelastic}");
  const BarResult hypo = run_bar(hypo_yaml.c_str(), 2, 1e-4);
  check_bar(hypo);
  const double strain = 10.0 / std::sqrt(70e9 / 2700);
  const double step = 0.9 * (0.1 / 200) / std::sqrt(70e9 / 2700);  // cfl 0.9 of L / c
  EXPECT_NEAR(hypo.rebound / hencky.rebound, 1.0, strain);
  EXPECT_NEAR(hypo.mid_stress / hencky.mid_stress, 1.0, strain);
  EXPECT_NEAR(hypo.t_last - hypo.t_first, hencky.t_last - hencky.t_first, step);
}

}  // namespace
}  // namespace impact
