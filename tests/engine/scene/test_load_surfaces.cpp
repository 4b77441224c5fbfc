// Analytic surfaces and shapes (scene/load_surfaces.cpp): values, checks, 2D.
#include "scene/scene_fixture.hpp"

namespace impact::scene_test {
namespace {

// ------------------------------------------------------ analytic shapes

// Each shape of SCENE.md's `shape:` once (and inside: true), in a 3d scene.
const std::string kShapes = R"(
end_time: 1.0e-3
materials:
  rubber: {model: neo_hookean, density: 1100, young: 5.0e6, poisson: 0.45}
bodies:
  - name: block
    type: deformable
    material: rubber
    mesh: {generate: box, size: [0.1, 0.1, 0.1], cells: [1, 1, 1]}
  - name: ball
    type: surface
    shape: {sphere: {center: [1, 2, 3], radius: 0.5}}
  - name: cavity
    type: surface
    shape:
      sphere:
        center: [0, 0, 0]
        radius: 2
        inside: true
  - name: post
    type: surface
    shape: {cylinder: {point: [0, 0, 1], axis: [0, 0, 2], radius: 0.25}}
  - name: bore
    type: surface
    shape: {cylinder: {point: [0, 0, 0], axis: y, radius: 3, inside: true}}
  - name: trough
    type: surface
    shape:
      parabolic_cylinder:
        point: [0, -0.5, 0]
        axis: [2, 0, 0]
        normal: [0, 3, 0]
        curvature: 2.0
    motion: {velocity: [0.1, 0, 0]}
contacts:
  - pair: [block, trough]
    friction: 0.3
)";

// The same shapes as sections in a 2D scene; `dimension` is set by replacing DIM.
const std::string kShapes2d = R"(
dimension: DIM
end_time: 1.0e-3
materials:
  rubber: {model: neo_hookean, density: 1100, young: 5.0e6, poisson: 0.45}
bodies:
  - name: block
    type: deformable
    material: rubber
    mesh: {generate: rectangle, size: [0.1, 0.1], cells: [1, 1]}
  - name: post
    type: surface
    shape: {cylinder: {point: [0.5, 1], radius: 0.25}}
  - name: bore
    type: surface
    shape: {cylinder: {point: [0, 0], axis: [0, 0, -2], radius: 3, inside: true}}
  - name: trough
    type: surface
    shape: {parabolic_cylinder: {point: [0, -0.5], normal: [0, 1], curvature: 2}}
)";

TEST_F(SceneLoader, AnalyticShapesParse) {
  const SceneDef s = load_scene(write(kShapes));
  ASSERT_EQ(s.bodies.size(), 6u);
  const ShapeDef& ball = s.bodies[1].shape;
  EXPECT_EQ(ball.kind, "sphere");
  EXPECT_EQ(ball.center, Vec3(1, 2, 3));
  EXPECT_EQ(ball.radius, 0.5);
  EXPECT_FALSE(ball.inside);  // the default: the body is outside
  EXPECT_EQ(ball.where.key, "bodies.1.shape.sphere");
  EXPECT_EQ(ball.where.line, line_with(kShapes, "{sphere"));
  const ShapeDef& cavity = s.bodies[2].shape;
  EXPECT_EQ(cavity.radius, 2);
  EXPECT_TRUE(cavity.inside);
  EXPECT_EQ(cavity.where.line, line_with(kShapes, "      sphere:"));
  const ShapeDef& post = s.bodies[3].shape;
  EXPECT_EQ(post.kind, "cylinder");
  EXPECT_EQ(post.point, Vec3(0, 0, 1));
  EXPECT_EQ(post.axis, Vec3(0, 0, 1));  // [0, 0, 2] normalised
  EXPECT_EQ(post.radius, 0.25);
  EXPECT_FALSE(post.inside);
  const ShapeDef& bore = s.bodies[4].shape;
  EXPECT_EQ(bore.axis, Vec3(0, 1, 0));  // axis: y
  EXPECT_TRUE(bore.inside);
  const ShapeDef& trough = s.bodies[5].shape;
  EXPECT_EQ(trough.kind, "parabolic_cylinder");
  EXPECT_EQ(trough.point, Vec3(0, -0.5, 0));
  EXPECT_EQ(trough.axis, Vec3(1, 0, 0));
  EXPECT_EQ(trough.normal, Vec3(0, 1, 0));
  EXPECT_EQ(trough.curvature, 2.0);
  EXPECT_EQ(s.bodies[5].motion.kind, MotionDef::Kind::velocity);
  EXPECT_EQ(s.bodies[5].motion.velocity, Vec3(0.1, 0, 0));

  // A normal off perpendicular by rounding (1e-12 < 1e-9) is made exactly
  // perpendicular; a normal of a plane or a sphere's radius given by --set.
  const SceneDef r =
      load_scene(write(replaced(kShapes, "normal: [0, 3, 0]", "normal: [3.0e-12, 3, 0]")));
  EXPECT_EQ(r.bodies[5].shape.normal, Vec3(0, 1, 0));
  const SceneDef o = load_scene(write(kShapes), {"bodies.1.shape.sphere.radius=0.75"});
  EXPECT_EQ(o.bodies[1].shape.radius, 0.75);
}

TEST_F(SceneLoader, AnalyticShapeValuesAreChecked) {
  // The error is on the line of `needle` (default: the replacement).
  const auto check = [&](const std::string& from, const std::string& to, const std::string& key,
                         const std::string& gist, const std::string& needle = {}) {
    const std::string bad = replaced(kShapes, from, to);
    EXPECT_ERROR(error_of(bad), at(line_with(bad, needle.empty() ? to : needle)) + key + ": ",
                 gist);
  };
  // sphere
  check("radius: 0.5}", "radius: 0}", "bodies.1.shape.sphere.radius",
        "must be in [1e-09, 1e+06] m (from 1 nm to 1000 km), got 0");
  check("radius: 2\n", "radius: -2\n", "bodies.2.shape.sphere.radius",
        "must be in [1e-09, 1e+06] m (from 1 nm to 1000 km), got -2");
  check("center: [1, 2, 3]", "center: [1, 2]", "bodies.1.shape.sphere.center",
        "expected [x, y, z]");
  check("        inside: true\n", "        inside: maybe\n", "bodies.2.shape.sphere.inside",
        "maybe");
  check("{sphere: {center: [1, 2, 3], radius: 0.5}}",
        "{sphere: {center: [1, 2, 3], radius: 0.5, axis: z}}", "bodies.1.shape.sphere.axis",
        "unknown key for a sphere");
  check("{sphere: {center: [1, 2, 3], radius: 0.5}}", "{sphere: {radius: 0.5}}",
        "bodies.1.shape.sphere.center", "missing required key for a sphere");
  // cylinder
  check("axis: [0, 0, 2]", "axis: [0, 0, 0]", "bodies.3.shape.cylinder.axis",
        "must not be zero (it is a direction)");
  check("axis: y", "axis: w", "bodies.4.shape.cylinder.axis", "unknown axis 'w'");
  check("axis: [0, 0, 2]", "axis: [0, 2]", "bodies.3.shape.cylinder.axis",
        "expected x | y | z or [ax, ay, az]");
  check("radius: 0.25}", "radius: -0.25}", "bodies.3.shape.cylinder.radius",
        "must be in [1e-09, 1e+06] m (from 1 nm to 1000 km), got -0.25");
  check("axis: [0, 0, 2], radius", "radius", "bodies.3.shape.cylinder.axis",
        "missing required key for a cylinder", "{cylinder: {point: [0, 0, 1], radius");
  // parabolic cylinder
  check("normal: [0, 3, 0]", "normal: [1, 0, 1]", "bodies.5.shape.parabolic_cylinder.normal",
        "must be perpendicular to axis (normal . axis = 0.707107");
  check("normal: [0, 3, 0]", "normal: [1.0e-6, 1, 0]", "bodies.5.shape.parabolic_cylinder.normal",
        "must be perpendicular to axis (normal . axis = 1e-06");
  check("normal: [0, 3, 0]", "normal: [0, 0, 0]", "bodies.5.shape.parabolic_cylinder.normal",
        "must not be zero");
  check("curvature: 2.0", "curvature: 0", "bodies.5.shape.parabolic_cylinder.curvature",
        "must be in [1e-06, 1e+09] 1/m (a radius of curvature from 1 nm to 1000 km), got 0");
  check("curvature: 2.0", "curvature: -2.0", "bodies.5.shape.parabolic_cylinder.curvature",
        "must be in [1e-06, 1e+09] 1/m (a radius of curvature from 1 nm to 1000 km), got -2.0");
  check("curvature: 2.0", "curvature: 2.0\n        inside: true",
        "bodies.5.shape.parabolic_cylinder.inside", "unknown key for a parabolic_cylinder",
        "true\n    motion");
  check("axis: [2, 0, 0]", "axis: [2, 0, 0, 1]", "bodies.5.shape.parabolic_cylinder.axis",
        "expected x | y | z or [ax, ay, az]");
  // Missing curvature: at the shape's line (where the key would go).
  const std::string nocurv = replaced(kShapes, "        curvature: 2.0\n", "");
  EXPECT_ERROR(error_of(nocurv),
               at(line_with(nocurv, "parabolic_cylinder:")) +
                   "bodies.5.shape.parabolic_cylinder.curvature: ",
               "missing required key for a parabolic_cylinder");
  // An override names itself.
  EXPECT_EQ(error_of(kShapes, {"bodies.3.shape.cylinder.radius=-1"}),
            "--set bodies.3.shape.cylinder.radius: must be in [1e-09, 1e+06] m (from 1 nm to 1000 "
            "km), got -1");
  // Two shapes at once.
  const std::string two = replaced(kShapes, "{sphere: {center: [1, 2, 3], radius: 0.5}}",
                                   "{sphere: {center: [1, 2, 3], radius: 0.5}, plane: {}}");
  EXPECT_ERROR(error_of(two),
               at(line_with(two, "plane: {}")) + "bodies.1.shape: ", "give exactly one shape");
}

TEST_F(SceneLoader, AnalyticShapesInPlaneStrain) {
  const std::string scene = replaced(kShapes2d, "DIM", "plane_strain");
  const SceneDef s = load_scene(write(scene));
  EXPECT_EQ(s.bodies[1].shape.axis, Vec3(0, 0, 1));  // omitted in 2D: z
  EXPECT_EQ(s.bodies[1].shape.point, Vec3(0.5, 1, 0));
  EXPECT_EQ(s.bodies[2].shape.axis, Vec3(0, 0, -1));
  EXPECT_EQ(s.bodies[3].shape.axis, Vec3(0, 0, 1));
  EXPECT_EQ(s.bodies[3].shape.normal, Vec3(0, 1, 0));
  EXPECT_EQ(s.bodies[3].shape.curvature, 2);

  const auto check = [&](const std::string& from, const std::string& to, const std::string& key,
                         const std::string& gist) {
    const std::string bad = replaced(scene, from, to);
    EXPECT_ERROR(error_of(bad), at(line_with(bad, to)) + key + ": ", gist);
  };
  check("{cylinder: {point: [0.5, 1], radius: 0.25}}",
        "{cylinder: {point: [0.5, 1], axis: x, radius: 0.25}}", "bodies.1.shape.cylinder.axis",
        "in a plane_strain scene the axis is z");
  check("axis: [0, 0, -2]", "axis: [1, 0, 1]", "bodies.2.shape.cylinder.axis",
        "in a plane_strain scene the axis is z");
  check("{parabolic_cylinder: {point: [0, -0.5], normal",
        "{parabolic_cylinder: {point: [0, -0.5], axis: [0, 1, 0], normal",
        "bodies.3.shape.parabolic_cylinder.axis", "in a plane_strain scene the axis is z");
  check("point: [0.5, 1]", "point: [0.5, 1, 2]", "bodies.1.shape.cylinder.point.2",
        "must be 0 in a plane_strain scene");
  check("{cylinder: {point: [0.5, 1], radius: 0.25}}", "{sphere: {center: [0.5, 1], radius: 0.25}}",
        "bodies.1.shape.sphere", "a sphere is not available in a plane_strain scene");
}

TEST_F(SceneLoader, AnalyticShapesInAxisymmetricScenes) {
  // The 2D scene's shapes: a torus (a circle in x >= radius), a cylindrical
  // cavity about the axis (a spherical one), a paraboloid with its vertex on
  // the axis; and a sphere centred on the axis.
  const std::string scene = replaced(kShapes2d, "DIM", "axisymmetric");
  const std::string with_ball =
      replaced(scene, "{cylinder: {point: [0, 0], axis", "{cylinder: {point: [0, 0], axis") +
      "  - name: ball\n    type: surface\n    shape: {sphere: {center: [0, 2], radius: 0.5}}\n";
  const SceneDef s = load_scene(write(with_ball));
  EXPECT_EQ(s.bodies[4].shape.center, Vec3(0, 2, 0));
  EXPECT_EQ(s.bodies[1].shape.point, Vec3(0.5, 1, 0));
  // Rounding off the axis is forgiven (and removed), nothing more.
  const SceneDef r =
      load_scene(write(replaced(with_ball, "center: [0, 2]", "center: [1.0e-14, 2]")));
  EXPECT_EQ(r.bodies[4].shape.center, Vec3(0, 2, 0));

  const auto check = [&](const std::string& text, const std::string& from, const std::string& to,
                         const std::string& key, const std::string& gist) {
    const std::string bad = replaced(text, from, to);
    EXPECT_ERROR(error_of(bad), at(line_with(bad, to)) + key + ": ", gist);
  };
  check(with_ball, "center: [0, 2]", "center: [0.1, 2]", "bodies.4.shape.sphere.center",
        "in an axisymmetric scene a sphere is centred on the axis (x = 0), got x = 0.1");
  check(scene, "point: [0.5, 1]", "point: [0.1, 1]", "bodies.1.shape.cylinder.point",
        "got x = 0.1 with radius 0.25");
  check(scene, "point: [0.5, 1]", "point: [-1, 1]", "bodies.1.shape.cylinder.point",
        "got x = -1 with radius 0.25");
  check(scene, "{cylinder: {point: [0.5, 1], radius: 0.25}}",
        "{cylinder: {point: [0.5, 1], axis: [0, 1, 0], radius: 0.25}}",
        "bodies.1.shape.cylinder.axis", "in an axisymmetric scene the axis is z");
  check(scene, "point: [0, -0.5]", "point: [0.2, -0.5]", "bodies.3.shape.parabolic_cylinder.point",
        "has its vertex on the axis (x = 0), got x = 0.2");
  check(scene, "normal: [0, 1]", "normal: [1, 1]", "bodies.3.shape.parabolic_cylinder.normal",
        "normal is along the axis");
}

}  // namespace
}  // namespace impact::scene_test
