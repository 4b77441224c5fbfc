// The same elastic impact run axisymmetric (quad4, y the axis) and in 3D
// (hex8 O-grid cylinder): a cylindrical aluminium bar, R = 5 mm, L = 50 mm,
// nu = 0.3, at 10 m/s onto the rigid wall. Lateral inertia makes the wave
// dispersive, so there is no closed form; the two models of the one
// problem must agree on the bar's final velocity within 1% (issue 2).
#include <cmath>
#include <string>

#include "verification_support.hpp"
#include "setup/build_model.hpp"

namespace impact {
namespace {

const char* kAxi = R"(
dimension: axisymmetric
end_time: 40.0e-6
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.3}
bodies:
  - name: bar
    type: deformable
    material: al
    mesh: {generate: rectangle, size: [0.005, 0.05], cells: [4, 40], origin: [0, 1.0e-7]}
    element: quad4
    initial_velocity: [0, -10.0]
  - name: wall
    type: surface
    shape: {plane: {point: [0, 0], normal: [0, 1]}}
contacts:
  - {pair: [bar, wall]}
output: {frames: 0}
)";

const char* k3d = R"(
dimension: 3d
end_time: 40.0e-6
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.3}
bodies:
  - name: bar
    type: deformable
    material: al
    mesh: {generate: cylinder, radius: 0.005, length: 0.05, axis: y, cells: {radial: 4, axial: 40},
           origin: [0, 1.0e-7, 0]}
    element: hex8
    initial_velocity: [0, -10.0, 0]
  - name: wall
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0, 1, 0]}}
contacts:
  - {pair: [bar, wall]}
output: {frames: 0}
)";

double final_velocity(const char* name, const char* yaml, double* err) {
  double v = 0;
  const RunResult r = test::run_scene(name, yaml, {}, [&](const Simulation& s) {
    v = test::body_velocity(s, 0).y();
    *err = std::max(*err, std::abs(s.energies().error));
  });
  EXPECT_EQ(r.status, "completed") << r.diagnostic;
  return v;
}

TEST(AxisymmetricBar, AgreesWithThreeD) {
  double e_axi = 0, e_3d = 0;
  const double v_axi = final_velocity("axi_bar", kAxi, &e_axi);
  const double v_3d = final_velocity("3d_bar", k3d, &e_3d);
  std::printf("final velocity: axisymmetric %.5g m/s, 3D %.5g m/s; max |energy error| %.3g, %.3g\n",
              v_axi, v_3d, e_axi, e_3d);
  EXPECT_GT(v_axi, 5.0);  // it rebounded
  EXPECT_NEAR(v_axi, v_3d, 0.01 * std::abs(v_3d));
  EXPECT_LT(e_axi, 0.01);
  EXPECT_LT(e_3d, 0.01);
}

// The axisymmetric mass is that of the whole revolved body: rho pi R^2 L
// (SCENE.md: never per radian). Exact up to round-off.
TEST(AxisymmetricBar, MassIsTheWholeRevolvedBody) {
  const SceneDef def = load_scene(test::write_temp_scene("axi_mass", kAxi));
  const Model m = build_model(def);
  double mass = 0;
  for (double mi : m.state.mass) mass += mi;
  const double exact = 2700 * M_PI * 0.005 * 0.005 * 0.05;
  EXPECT_NEAR(mass, exact, 1e-12 * exact);
}

// tri3 axisymmetric (the rectangle cut into 2 triangles a cell, mass
// 2 pi int N_I r dA): the whole revolved mass exactly, and the same final
// velocity as the 3D bar within the same 1%.
std::string tri3_axi() {
  std::string s = kAxi;
  s.replace(s.find("element: quad4"), 14, "element: tri3");
  return s;
}

TEST(AxisymmetricBar, Tri3MassIsTheWholeRevolvedBody) {
  const SceneDef def = load_scene(test::write_temp_scene("axi_mass_tri3", tri3_axi()));
  const Model m = build_model(def);
  double mass = 0;
  for (double mi : m.state.mass) mass += mi;
  const double exact = 2700 * M_PI * 0.005 * 0.005 * 0.05;
  EXPECT_NEAR(mass, exact, 1e-12 * exact);
}

TEST(AxisymmetricBar, Tri3AgreesWithThreeD) {
  double e_tri = 0, e_3d = 0;
  const std::string yaml = tri3_axi();
  const double v_tri = final_velocity("axi_bar_tri3", yaml.c_str(), &e_tri);
  const double v_3d = final_velocity("3d_bar", k3d, &e_3d);
  std::printf("final velocity: axisymmetric tri3 %.5g m/s, 3D hex8 %.5g m/s; max |energy error| "
              "%.3g\n", v_tri, v_3d, e_tri);
  EXPECT_GT(v_tri, 5.0);
  EXPECT_NEAR(v_tri, v_3d, 0.01 * std::abs(v_3d));
  EXPECT_LT(e_tri, 0.01);
}

}  // namespace
}  // namespace impact
