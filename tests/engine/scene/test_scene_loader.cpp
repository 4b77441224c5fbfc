// load_scene(): valid scenes parse into the right values and defaults; every
// bad input throws SceneError whose message names the file, the 1-based line
// and the dotted key ("FILE:LINE: KEY: what", SCENE.md), or "--set KEY: what"
// for a value that came from an override. Scenes are written to a temporary
// directory; line numbers are looked up in the scene text (line_with) so that
// each assertion says which line it means.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scene/scene_loader.hpp"

namespace impact {
namespace {

namespace fs = std::filesystem;

// The SCENE.md example, with elastic materials (what the engine has now),
// plus a box, a moving surface and orthotropic friction to reach every key.
const std::string kFull = R"(
title: Taylor bar, elastic copper
dimension: 3d
end_time: 80.0e-6
time_step:
  cfl: 0.9
gravity: [0, 0, -9.81]
bulk_viscosity: {linear: 0.05, quadratic: 1.2}
materials:
  copper:
    model: elastic
    density: 8930
    young: 117.0e9
    poisson: 0.35
  rubber:
    model: neo_hookean
    density: 1100
    young: 5.0e6
    poisson: 0.45
bodies:
  - name: bar
    type: deformable
    material: copper
    mesh:
      generate: cylinder
      radius: 3.2e-3
      length: 32.4e-3
      axis: z
      cells: {radial: 8, axial: 60}
    element: hex8
    hourglass: {model: stiffness, coefficient: 0.05}
    translate: [0, 0, 1.0e-5]
    initial_velocity: [0, 0, -227.0]
    initial_angular_velocity: [0, 0, 10]
  - name: block
    type: deformable
    material: rubber
    mesh: {generate: box, size: [0.01, 0.02, 0.03], cells: [2, 4, 6], origin: [0.1, 0, 0]}
  - name: wall
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0, 0, 2]}}
    motion: fixed
  - name: piston
    type: surface
    shape:
      plane: {point: [0, 0, 0.05], normal: [0, 0, -1]}
    motion: {velocity: [0, 0, -1.5]}
contacts:
  - pair: [bar, wall]
    method: bipotential
    friction: 0.2
  - pair: [block, wall]
    friction: [0.1, 0.3]
    friction_direction: [3, 4, 0]
boundary_conditions:
  - nodes: {body: bar, box: [[-1, -1, 0.032], [1, 1, 1]]}
    fix: [x, y]
  - nodes: {body: block, group: top}
    velocity: [0, 0, -1.0]
output:
  dir: out/taylor
  frames: 40
  fields: [displacement, velocity, stress, plastic_strain, contact_force]
  history_interval: 1.0e-7
  probes:
    - {body: bar, quantity: bbox}
    - {body: bar, quantity: velocity}
    - {pair: [bar, wall], quantity: normal_force}
    - {pair: [wall, block], quantity: tangential_force}
)";

// An axisymmetric scene written with 2-component vectors.
const std::string kAxisymmetric = R"(
dimension: axisymmetric
end_time: 1.0e-3
gravity: [0, -9.81]
materials:
  rubber: {model: neo_hookean, density: 1100, young: 5.0e6, poisson: 0.45}
bodies:
  - name: ball
    type: deformable
    material: rubber
    mesh: {generate: disc, radius: 0.01, cells: {radial: 6}, half: true}
    translate: [0, 0.011]
    initial_velocity: [0, -5]
  - name: puck
    type: deformable
    material: rubber
    mesh: {generate: rectangle, size: [0.02, 0.005], cells: [8, 2], origin: [0, 0.03, 0]}
  - name: floor
    type: surface
    shape: {plane: {point: [0, 0], normal: [0, 3]}}
contacts:
  - pair: [ball, floor]
    friction: 0.3
boundary_conditions:
  - nodes: {body: ball, box: [[0, -1], [1.0e-9, 1]]}
    fix: [x]
output:
  probes:
    - {body: ball, quantity: position}
    - {pair: [ball, floor], quantity: normal_force}
)";

// The least a scene can say: everything else takes its default.
const std::string kMinimal = R"(
end_time: 1.0e-3
materials:
  steel: {model: elastic, density: 7800, young: 210.0e9, poisson: 0.3}
bodies:
  - name: cube
    type: deformable
    material: steel
    mesh: {generate: box, size: [1, 1, 1], cells: [2, 2, 2]}
)";

// `text` with `from` (which must occur exactly once) replaced by `to`.
std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the scene";
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' occurs twice";
  if (at == std::string::npos) return text;
  return text.substr(0, at) + to + text.substr(at + from.size());
}

// The 1-based line of the scene file (the text without its leading newline)
// on which `needle` first occurs.
int line_with(const std::string& text, const std::string& needle) {
  const std::string body = text.substr(text.starts_with('\n') ? 1 : 0);
  const std::size_t at = body.find(needle);
  EXPECT_NE(at, std::string::npos) << "'" << needle << "' not in the scene";
  return 1 + static_cast<int>(std::count(body.begin(), body.begin() + static_cast<long>(at), '\n'));
}

class SceneLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() / ("impact_test_scene_loader_" + std::to_string(::getpid()) +
                                        "_" + std::to_string(counter++));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // Writes `text` (its leading newline dropped, so that line 1 is the
  // first line after R"( ) and returns the file's path.
  std::string write(const std::string& text, const std::string& name = "scene.yaml") {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text.substr(text.starts_with('\n') ? 1 : 0);
    return path;
  }

  // The SceneError message of loading `text`; a failure if it loads.
  std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
    return error_of_file(write(text), overrides);
  }
  std::string error_of_file(const std::string& path,
                            const std::vector<std::string>& overrides = {}) {
    try {
      load_scene(path, overrides);
    } catch (const SceneError& e) {
      return e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a SceneError: " << e.what();
      return {};
    }
    ADD_FAILURE() << "loaded without an error";
    return {};
  }

  // "DIR/scene.yaml:LINE: " (the message prefix for a line of the file).
  std::string at(int line) const {
    return (dir_ / "scene.yaml").string() + ":" + std::to_string(line) + ": ";
  }

  fs::path dir_;
};

// Message checks: the exact "FILE:LINE: KEY: " prefix, then the gist.
#define EXPECT_ERROR(message, prefix, gist)                                                    \
  do {                                                                                         \
    const std::string m_ = (message);                                                          \
    EXPECT_TRUE(m_.starts_with(prefix)) << "message: " << m_ << "\nwant prefix: " << (prefix); \
    EXPECT_NE(m_.find(gist), std::string::npos) << "message: " << m_ << "\nwant: " << (gist);  \
  } while (0)

// ------------------------------------------------------------ valid scenes

TEST_F(SceneLoader, FullSceneParsesIntoTheRightValues) {
  const std::string path = write(kFull);
  const SceneDef s = load_scene(path);
  EXPECT_EQ(s.file, path);
  EXPECT_EQ(s.title, "Taylor bar, elastic copper");
  EXPECT_EQ(s.dimension, Dimension::three_d);
  EXPECT_DOUBLE_EQ(s.end_time, 80.0e-6);
  EXPECT_DOUBLE_EQ(s.time_step.cfl, 0.9);
  EXPECT_FALSE(s.time_step.fixed.has_value());
  EXPECT_FALSE(s.time_step.allow_unstable);
  EXPECT_EQ(s.gravity, Vec3(0, 0, -9.81));
  EXPECT_DOUBLE_EQ(s.bulk_viscosity.linear, 0.05);
  EXPECT_DOUBLE_EQ(s.bulk_viscosity.quadratic, 1.2);

  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].name, "copper");
  EXPECT_EQ(s.materials[0].model, "elastic");
  EXPECT_DOUBLE_EQ(s.materials[0].density, 8930);
  EXPECT_DOUBLE_EQ(s.materials[0].young, 117.0e9);
  EXPECT_DOUBLE_EQ(s.materials[0].poisson, 0.35);
  EXPECT_EQ(s.materials[1].model, "neo_hookean");
  EXPECT_EQ(s.materials[1].where.key, "materials.rubber");
  EXPECT_EQ(s.materials[1].where.line, line_with(kFull, "rubber:"));

  ASSERT_EQ(s.bodies.size(), 4u);
  const BodyDef& bar = s.bodies[0];
  EXPECT_EQ(bar.name, "bar");
  EXPECT_EQ(bar.type, "deformable");
  EXPECT_EQ(bar.material, "copper");
  EXPECT_EQ(bar.where.file, path);
  EXPECT_EQ(bar.where.line, 20);  // "  - name: bar"
  EXPECT_EQ(bar.where.key, "bodies.0");
  EXPECT_EQ(bar.mesh.generate, "cylinder");
  EXPECT_DOUBLE_EQ(bar.mesh.radius, 3.2e-3);
  EXPECT_DOUBLE_EQ(bar.mesh.length, 32.4e-3);
  EXPECT_EQ(bar.mesh.axis, 2);
  EXPECT_EQ(bar.mesh.radial, 8);
  EXPECT_EQ(bar.mesh.axial, 60);
  EXPECT_EQ(bar.mesh.where.line, line_with(kFull, "mesh:"));
  EXPECT_EQ(bar.mesh.where.key, "bodies.0.mesh");
  EXPECT_EQ(bar.element, "hex8");
  EXPECT_EQ(bar.hourglass.model, HourglassDef::Model::stiffness);
  EXPECT_DOUBLE_EQ(bar.hourglass.coefficient, 0.05);
  EXPECT_EQ(bar.translate, Vec3(0, 0, 1.0e-5));
  EXPECT_EQ(bar.initial_velocity, Vec3(0, 0, -227.0));
  EXPECT_EQ(bar.initial_angular_velocity, Vec3(0, 0, 10));

  const BodyDef& block = s.bodies[1];
  EXPECT_EQ(block.mesh.generate, "box");
  EXPECT_EQ(block.mesh.size, Vec3(0.01, 0.02, 0.03));
  EXPECT_EQ(block.mesh.cells, (std::array<int, 3>{2, 4, 6}));
  EXPECT_EQ(block.mesh.origin, Vec3(0.1, 0, 0));
  EXPECT_EQ(block.element, "hex8");  // the 3d default

  const BodyDef& wall = s.bodies[2];
  EXPECT_EQ(wall.type, "surface");
  EXPECT_EQ(wall.shape.kind, "plane");
  EXPECT_EQ(wall.shape.point, Vec3::Zero());
  EXPECT_EQ(wall.shape.normal, Vec3(0, 0, 1));  // [0, 0, 2] normalised
  EXPECT_EQ(wall.motion.kind, MotionDef::Kind::fixed);
  const BodyDef& piston = s.bodies[3];
  EXPECT_EQ(piston.shape.normal, Vec3(0, 0, -1));
  EXPECT_EQ(piston.shape.where.line, line_with(kFull, "plane: {point: [0, 0, 0.05]"));
  EXPECT_EQ(piston.motion.kind, MotionDef::Kind::velocity);
  EXPECT_EQ(piston.motion.velocity, Vec3(0, 0, -1.5));

  ASSERT_EQ(s.contacts.size(), 2u);
  EXPECT_EQ(s.contacts[0].a, "bar");
  EXPECT_EQ(s.contacts[0].b, "wall");
  EXPECT_EQ(s.contacts[0].method, "bipotential");
  EXPECT_FALSE(s.contacts[0].orthotropic);
  EXPECT_DOUBLE_EQ(s.contacts[0].mu1, 0.2);
  EXPECT_DOUBLE_EQ(s.contacts[0].mu2, 0.2);
  EXPECT_TRUE(s.contacts[1].orthotropic);
  EXPECT_DOUBLE_EQ(s.contacts[1].mu1, 0.1);
  EXPECT_DOUBLE_EQ(s.contacts[1].mu2, 0.3);
  // [3, 4, 0] / 5, exact in binary to the last bit or two.
  EXPECT_NEAR((s.contacts[1].friction_direction - Vec3(0.6, 0.8, 0)).norm(), 0, 1e-15);
  EXPECT_EQ(s.contacts[1].where.key, "contacts.1");

  ASSERT_EQ(s.boundary_conditions.size(), 2u);
  const BoundaryConditionDef& fixed = s.boundary_conditions[0];
  EXPECT_EQ(fixed.nodes.body, "bar");
  EXPECT_TRUE(fixed.nodes.has_box);
  EXPECT_EQ(fixed.nodes.box_min, Vec3(-1, -1, 0.032));
  EXPECT_EQ(fixed.nodes.box_max, Vec3(1, 1, 1));
  EXPECT_EQ(fixed.fix, (std::array<bool, 3>{true, true, false}));
  EXPECT_FALSE(fixed.has_velocity);
  EXPECT_EQ(fixed.nodes.where.key, "boundary_conditions.0.nodes");
  const BoundaryConditionDef& pushed = s.boundary_conditions[1];
  EXPECT_FALSE(pushed.nodes.has_box);
  EXPECT_EQ(pushed.nodes.group, "top");
  EXPECT_TRUE(pushed.has_velocity);
  EXPECT_EQ(pushed.velocity, Vec3(0, 0, -1.0));

  EXPECT_EQ(s.output.dir, "out/taylor");
  EXPECT_EQ(s.output.frames, 40);
  EXPECT_EQ(s.output.fields, (std::vector<std::string>{"displacement", "velocity", "stress",
                                                       "plastic_strain", "contact_force"}));
  EXPECT_DOUBLE_EQ(s.output.history_interval, 1.0e-7);
  ASSERT_EQ(s.output.probes.size(), 4u);
  EXPECT_EQ(s.output.probes[0].body, "bar");
  EXPECT_EQ(s.output.probes[0].quantity, "bbox");
  EXPECT_EQ(s.output.probes[1].quantity, "velocity");
  EXPECT_EQ(s.output.probes[2].pair_a, "bar");
  EXPECT_EQ(s.output.probes[2].pair_b, "wall");
  EXPECT_EQ(s.output.probes[2].quantity, "normal_force");
  // The pair as the user wrote it (it names the column "wall~block.ft").
  EXPECT_EQ(s.output.probes[3].pair_a, "wall");
  EXPECT_EQ(s.output.probes[3].pair_b, "block");
  EXPECT_EQ(s.output.probes[3].where.key, "output.probes.3");
  EXPECT_TRUE(s.overrides.empty());
}

TEST_F(SceneLoader, DefaultsWhereTheSceneIsSilent) {
  const SceneDef s = load_scene(write(kMinimal));
  EXPECT_EQ(s.title, "");
  EXPECT_EQ(s.dimension, Dimension::three_d);
  EXPECT_DOUBLE_EQ(s.time_step.cfl, 0.9);
  EXPECT_DOUBLE_EQ(s.bulk_viscosity.linear, 0.06);
  EXPECT_DOUBLE_EQ(s.bulk_viscosity.quadratic, 1.5);
  EXPECT_EQ(s.gravity, Vec3::Zero());
  const BodyDef& cube = s.bodies.at(0);
  EXPECT_EQ(cube.element, "hex8");
  EXPECT_EQ(cube.hourglass.model, HourglassDef::Model::viscous);
  EXPECT_DOUBLE_EQ(cube.hourglass.coefficient, 0.1);
  EXPECT_EQ(cube.mesh.origin, Vec3::Zero());
  EXPECT_EQ(s.output.dir, "out");
  EXPECT_EQ(s.output.frames, 20);
  EXPECT_EQ(s.output.fields, (std::vector<std::string>{"displacement", "velocity", "stress"}));
  EXPECT_DOUBLE_EQ(s.output.history_interval, 1.0e-3 / 200);
  EXPECT_TRUE(s.output.probes.empty());
  // Absent blocks still say where they would be.
  EXPECT_EQ(s.time_step.where.key, "time_step");
  EXPECT_EQ(cube.hourglass.where.key, "bodies.0.hourglass");
}

TEST_F(SceneLoader, AxisymmetricSceneTakesTwoComponentVectors) {
  const SceneDef s = load_scene(write(kAxisymmetric));
  EXPECT_EQ(s.dimension, Dimension::axisymmetric);
  EXPECT_EQ(s.gravity, Vec3(0, -9.81, 0));
  const BodyDef& ball = s.bodies.at(0);
  EXPECT_EQ(ball.element, "quad4");  // the 2D default
  EXPECT_EQ(ball.mesh.generate, "disc");
  EXPECT_DOUBLE_EQ(ball.mesh.radius, 0.01);
  EXPECT_EQ(ball.mesh.radial, 6);
  EXPECT_TRUE(ball.mesh.half);
  EXPECT_EQ(ball.translate, Vec3(0, 0.011, 0));
  EXPECT_EQ(ball.initial_velocity, Vec3(0, -5, 0));
  const BodyDef& puck = s.bodies.at(1);
  EXPECT_EQ(puck.mesh.size, Vec3(0.02, 0.005, 0));
  EXPECT_EQ(puck.mesh.cells, (std::array<int, 3>{8, 2, 1}));
  EXPECT_EQ(puck.mesh.origin, Vec3(0, 0.03, 0));
  EXPECT_EQ(s.bodies.at(2).shape.normal, Vec3(0, 1, 0));
  const BoundaryConditionDef& axis = s.boundary_conditions.at(0);
  EXPECT_EQ(axis.nodes.box_min, Vec3(0, -1, 0));
  EXPECT_EQ(axis.nodes.box_max, Vec3(1.0e-9, 1, 0));
  EXPECT_EQ(axis.fix, (std::array<bool, 3>{true, false, false}));
  EXPECT_EQ(s.output.probes.at(0).quantity, "position");
}

TEST_F(SceneLoader, PlaneStrainThicknessAndInPlaneRotation) {
  const std::string scene =
      replaced(replaced(kAxisymmetric, "dimension: axisymmetric",
                        "dimension: plane_strain\nthickness: 0.02"),
               "initial_velocity: [0, -5]", "initial_angular_velocity: [0, 0, 3]");
  const SceneDef s = load_scene(write(scene));
  EXPECT_EQ(s.dimension, Dimension::plane_strain);
  EXPECT_DOUBLE_EQ(s.thickness, 0.02);
  EXPECT_EQ(s.bodies.at(0).initial_angular_velocity, Vec3(0, 0, 3));

  const std::string tilted = replaced(scene, "[0, 0, 3]", "[1, 0, 3]");
  EXPECT_ERROR(error_of(tilted),
               at(line_with(tilted, "initial_angular")) + "bodies.0.initial_angular_velocity: ",
               "about z only");
  const std::string thick3d = replaced(kMinimal, "end_time", "thickness: 0.1\nend_time");
  EXPECT_ERROR(error_of(thick3d), at(1) + "thickness: ", "only for dimension: plane_strain");
}

// ------------------------------------------------------------- bad inputs

TEST_F(SceneLoader, UnknownKeyNamesItsLineAndSuggests) {
  const std::string typo = replaced(kFull, "    poisson: 0.35", "    poison: 0.35");
  EXPECT_ERROR(error_of(typo), at(line_with(typo, "poison:")) + "materials.copper.poison: ",
               "unknown key for model: elastic (did you mean 'poisson'?)");
  const std::string top = replaced(kFull, "gravity:", "gravty:");
  EXPECT_ERROR(error_of(top), at(6) + "gravty: ", "did you mean 'gravity'?");
  // Without a close name, the known keys are listed.
  const std::string far = replaced(kFull, "    motion: fixed", "    colour: red");
  EXPECT_ERROR(error_of(far), at(line_with(far, "colour")) + "bodies.2.colour: ",
               "unknown key for type: surface (expected one of: name, type, shape, motion)");
  const std::string twice = replaced(kMinimal, "end_time: 1.0e-3", "end_time: 1.0e-3\nend_time: 2");
  EXPECT_ERROR(error_of(twice), at(2) + "end_time: ", "duplicate key (first at line 1)");
}

TEST_F(SceneLoader, MissingRequiredKeysNameTheParentsLine) {
  const std::string no_end = replaced(kFull, "end_time: 80.0e-6\n", "");
  EXPECT_ERROR(error_of(no_end), at(1) + "end_time: ", "missing required key");
  const std::string no_material = replaced(kFull, "    material: copper\n", "");
  EXPECT_ERROR(error_of(no_material), at(20) + "bodies.0.material: ", "missing required key");
  const std::string no_radius = replaced(kFull, "      radius: 3.2e-3\n", "");
  EXPECT_ERROR(error_of(no_radius), at(line_with(no_radius, "mesh:")) + "bodies.0.mesh.radius: ",
               "missing required key for generate: cylinder");
}

TEST_F(SceneLoader, WrongTypesSayWhatWasExpected) {
  const std::string abc = replaced(kFull, "density: 8930", "density: abc");
  EXPECT_ERROR(error_of(abc), at(line_with(abc, "abc")) + "materials.copper.density: ",
               "expected a number, got 'abc'");
  const std::string half = replaced(kFull, "radial: 8,", "radial: 8.5,");
  EXPECT_ERROR(error_of(half), at(line_with(half, "radial: 8.5")) + "bodies.0.mesh.cells.radial: ",
               "expected a whole number, got '8.5'");
  const std::string maybe = replaced(kFull, "  cfl: 0.9", "  allow_unstable: maybe");
  EXPECT_ERROR(error_of(maybe),
               at(5) + "time_step.allow_unstable: ", "expected true or false, got 'maybe'");
  const std::string item = replaced(kFull, "[0, 0, -9.81]", "[0, zero, -9.81]");
  EXPECT_ERROR(error_of(item), at(6) + "gravity.1: ", "expected a number, got 'zero'");
  const std::string short3d = replaced(kFull, "[0, 0, -9.81]", "[0, -9.81]");
  EXPECT_ERROR(error_of(short3d),
               at(6) + "gravity: ", "expected [x, y, z] (3 numbers in a 3d scene)");
  const std::string map = replaced(kFull, "title: Taylor bar, elastic copper", "title: {a: 1}");
  EXPECT_ERROR(error_of(map), at(1) + "title: ", "got a map");
}

TEST_F(SceneLoader, OutOfRangeValuesAreRefused) {
  const std::string nu = replaced(kFull, "poisson: 0.35", "poisson: 0.6");
  EXPECT_ERROR(error_of(nu), at(line_with(nu, "0.6")) + "materials.copper.poisson: ",
               "must be in (-1, 0.5), got 0.6");
  const std::string cfl = replaced(kFull, "cfl: 0.9", "cfl: 1.2");
  EXPECT_ERROR(error_of(cfl), at(5) + "time_step.cfl: ", "must be <= 1, got 1.2");
  EXPECT_NE(error_of(cfl).find("allow_unstable: true"), std::string::npos);
  // ... and accepted when asked for.
  const SceneDef unstable =
      load_scene(write(replaced(cfl, "cfl: 1.2", "cfl: 1.2\n  allow_unstable: true")));
  EXPECT_DOUBLE_EQ(unstable.time_step.cfl, 1.2);
  EXPECT_TRUE(unstable.time_step.allow_unstable);
  const std::string frames = replaced(kFull, "frames: 40", "frames: -3");
  EXPECT_ERROR(error_of(frames),
               at(line_with(frames, "frames")) + "output.frames: ", "must be >= 0, got -3");
  const std::string end = replaced(kFull, "end_time: 80.0e-6", "end_time: 0");
  EXPECT_ERROR(error_of(end), at(3) + "end_time: ", "must be > 0, got 0");
  const std::string zero = replaced(kFull, "normal: [0, 0, 2]", "normal: [0, 0, 0]");
  EXPECT_ERROR(error_of(zero),
               at(line_with(zero, "normal: [0, 0, 0]")) + "bodies.2.shape.plane.normal: ",
               "must not be zero");
}

TEST_F(SceneLoader, NamesMustExistAndBeUnique) {
  const std::string steel = replaced(kFull, "material: copper", "material: steel");
  EXPECT_ERROR(error_of(steel), at(line_with(steel, "steel")) + "bodies.0.material: ",
               "unknown material 'steel' (defined: copper, rubber)");
  const std::string twice = replaced(kFull, "name: block", "name: bar");
  EXPECT_ERROR(
      error_of(twice),
      at(line_with(twice, "type: deformable\n    material: rubber") - 1) + "bodies.1.name: ",
      "duplicate body name 'bar' (already bodies.0)");
  const std::string ghost = replaced(kFull, "- pair: [bar, wall]", "- pair: [bar, ghost]");
  EXPECT_ERROR(error_of(ghost), at(line_with(ghost, "ghost")) + "contacts.0.pair.1: ",
               "unknown body 'ghost' (defined: bar, block, wall, piston)");
  const std::string probe = replaced(kFull, "{pair: [bar, wall], quantity: normal_force}",
                                     "{pair: [bar, piston], quantity: normal_force}");
  EXPECT_ERROR(error_of(probe), at(line_with(probe, "[bar, piston]")) + "output.probes.2.pair: ",
               "is not a contact pair (contacts: [bar, wall], [block, wall])");
}

TEST_F(SceneLoader, ElementMustMatchTheDimension) {
  const std::string quad = replaced(kFull, "element: hex8", "element: quad4");
  EXPECT_ERROR(error_of(quad), at(line_with(quad, "quad4")) + "bodies.0.element: ",
               "quad4 is a 2D element (this scene is 3d; use hex8, hex8_full or tet4)");
  const std::string hex = replaced(kAxisymmetric, "    initial_velocity: [0, -5]",
                                   "    initial_velocity: [0, -5]\n    element: hex8");
  EXPECT_ERROR(error_of(hex), at(line_with(hex, "hex8")) + "bodies.0.element: ",
               "hex8 needs a 3d scene (this one is axisymmetric; use quad4 or tri3)");
  const std::string box2d = replaced(kAxisymmetric, "generate: rectangle", "generate: box");
  EXPECT_ERROR(error_of(box2d), at(line_with(box2d, "generate: box")) + "bodies.1.mesh.generate: ",
               "box makes a 3d mesh");
  const std::string z =
      replaced(kAxisymmetric, "translate: [0, 0.011]", "translate: [0, 0.011, 1]");
  EXPECT_ERROR(error_of(z), at(line_with(z, "translate")) + "bodies.0.translate.2: ",
               "must be 0 in a axisymmetric scene");
  // x is the radius: a full disc about the axis reaches x < 0.
  const std::string full = replaced(kAxisymmetric, ", half: true", "");
  EXPECT_ERROR(error_of(full),
               at(line_with(full, "generate: disc")) + "bodies.0.mesh: ", "needs half: true");
}

TEST_F(SceneLoader, SphereGeneratorReadsRadiusCellsOrigin) {
  const std::string ball =
      replaced(kMinimal, "mesh: {generate: box, size: [1, 1, 1], cells: [2, 2, 2]}",
               "mesh: {generate: sphere, radius: 0.01, cells: {radial: 6}, origin: [0, 0, 0.02]}");
  const SceneDef s = load_scene(write(ball));
  const MeshDef& mesh = s.bodies.at(0).mesh;
  EXPECT_EQ(mesh.generate, "sphere");
  EXPECT_DOUBLE_EQ(mesh.radius, 0.01);
  EXPECT_EQ(mesh.radial, 6);
  EXPECT_EQ(mesh.origin, Vec3(0, 0, 0.02));
  EXPECT_FALSE(mesh.half);
  // The disc's half is not a key of the sphere; a sphere is 3d only.
  const std::string half = replaced(ball, "origin: [0, 0, 0.02]}", "half: true}");
  EXPECT_ERROR(error_of(half), at(line_with(half, "half")) + "bodies.0.mesh.half: ",
               "unknown key for generate: sphere");
  const std::string no_radial = replaced(ball, "{radial: 6}", "{axial: 6}");
  EXPECT_ERROR(error_of(no_radial),
               at(line_with(no_radial, "axial")) + "bodies.0.mesh.cells.axial: ", "unknown key");
  const std::string flat = replaced(kAxisymmetric, "generate: rectangle", "generate: sphere");
  EXPECT_ERROR(error_of(flat), at(line_with(flat, "generate: sphere")) + "bodies.1.mesh.generate: ",
               "sphere makes a 3d mesh");
}

TEST_F(SceneLoader, NotImplementedYetIsSaidPlainly) {
  // A rigid material has a density only, and only rigid bodies take it.
  const std::string rigid_model = replaced(kFull, "model: elastic", "model: rigid");
  EXPECT_ERROR(error_of(rigid_model), at(line_with(rigid_model, "young")) + "materials.copper.young: ",
               "not a key of model 'rigid'");
  // A rigid body's shape is a ball: a plane has no volume (nor mass).
  const std::string rigid = replaced(kFull, "type: surface\n    shape: {plane",
                                     "type: rigid\n    material: copper\n    shape: {plane");
  EXPECT_ERROR(error_of(rigid), at(line_with(rigid, "shape: {plane")) + "bodies.2.shape.plane: ",
               "unknown key for a rigid body (the one shape with a volume)");
  // Penalty contact is implemented (against analytic surfaces and between
  // two bodies): the loader reads the method.
  const std::string penalty = replaced(kFull, "method: bipotential", "method: penalty");
  EXPECT_EQ(load_scene(write(penalty)).contacts[0].method, "penalty");
  const std::string free = replaced(kFull, "motion: fixed", "motion: free");
  EXPECT_ERROR(error_of(free), at(line_with(free, "motion: free")) + "bodies.2.motion: ",
               "free is for rigid bodies (type: rigid)");
  const std::string rod = replaced(kFull, "element: hex8", "element: rod");
  EXPECT_ERROR(error_of(rod), at(line_with(rod, "element: rod")) + "bodies.0.element: ",
               "element 'rod' is not implemented yet");
}

// tet4, tri3 and hex8_full: the generators that make them, and no hourglass
// model (they have no hourglass modes; a model would be silently ignored).
TEST_F(SceneLoader, NewElementsCheckGeneratorAndHourglass) {
  // bodies.0 is a cylinder (hex8 only) with hourglass: {model: stiffness}.
  const std::string tet = replaced(kFull, "element: hex8", "element: tet4");
  EXPECT_ERROR(error_of(tet), at(line_with(tet, "element: tet4")) + "bodies.0.element: ",
               "generator 'cylinder' makes hex8 (or hex8_full) elements, not tet4; import a tet4 "
               "mesh with mesh.file");
  const std::string full = replaced(kFull, "element: hex8", "element: hex8_full");
  EXPECT_ERROR(error_of(full), at(line_with(full, "hourglass:")) + "bodies.0.hourglass: ",
               "hex8_full is fully integrated (2x2x2 points) and has no hourglass modes: remove "
               "hourglass (or give model: none)");
  const std::string none = replaced(full, "{model: stiffness, coefficient: 0.05}", "{model: none}");
  EXPECT_EQ(load_scene(write(none)).bodies[0].element, "hex8_full");
  const std::string tri = replaced(kFull, "element: hex8", "element: tri3");
  EXPECT_ERROR(error_of(tri), at(line_with(tri, "element: tri3")) + "bodies.0.element: ",
               "tri3 is a 2D element (this scene is 3d; use hex8, hex8_full or tet4)");
  // The box (bodies.1) makes tet4; with an hourglass model that is refused.
  const std::string box_tet = replaced(kFull, "cells: [2, 4, 6], origin: [0.1, 0, 0]}",
                                       "cells: [2, 4, 6], origin: [0.1, 0, 0]}\n    element: tet4");
  EXPECT_EQ(load_scene(write(box_tet)).bodies[1].element, "tet4");
  const std::string box_hg =
      replaced(box_tet, "    element: tet4", "    element: tet4\n    hourglass: {model: viscous}");
  EXPECT_ERROR(error_of(box_hg), at(line_with(box_hg, "{model: viscous}")) + "bodies.1.hourglass: ",
               "tet4 is a constant-strain element and has no hourglass modes");
}

// A rigid body: a mesh, a material (its density), a motion; the loader
// reads them and names the line of each mistake.
TEST_F(SceneLoader, RigidBodiesReadTheirMotionAndRefuseWhatTheyCannotTake) {
  const std::string rigid = replaced(kFull, "    type: deformable\n    material: rubber",
                                     "    type: rigid\n    material: rubber\n    motion: {velocity: [0, 1, 0]}");
  const SceneDef def = load_scene(write(replaced(rigid, "  - nodes: {body: block, group: top}\n    velocity: [0, 0, -1.0]\n", "")));
  ASSERT_EQ(def.bodies[1].type, "rigid");
  EXPECT_EQ(def.bodies[1].motion.kind, MotionDef::Kind::velocity);
  EXPECT_EQ(def.bodies[1].motion.velocity, Vec3(0, 1, 0));
  // Boundary conditions on it: its motion says how it moves.
  EXPECT_ERROR(error_of(rigid), at(line_with(rigid, "{body: block, group: top}")) + "boundary_conditions.1.nodes.body: ",
               "'block' is rigid: it moves as a whole");
  // A hourglass key is a deformable body's.
  const std::string hg = replaced(rigid, "motion: {velocity: [0, 1, 0]}", "hourglass: {model: none}");
  EXPECT_ERROR(error_of(hg), at(line_with(hg, "hourglass: {model: none}")) + "bodies.1.hourglass: ",
               "unknown key for type: rigid");
  // A moving rigid body takes no initial velocity.
  const std::string both = replaced(rigid, "motion: {velocity: [0, 1, 0]}",
                                    "motion: fixed\n    initial_velocity: [1, 0, 0]");
  EXPECT_ERROR(error_of(both), at(line_with(both, "motion: fixed")) + "bodies.1.motion: ",
               "a fixed or moving rigid body takes no initial_velocity");
  // A rigid material on a deformable body.
  const std::string mat = replaced(kFull, "    model: neo_hookean\n    density: 1100\n    young: 5.0e6\n    poisson: 0.45",
                                   "    model: rigid\n    density: 1100");
  EXPECT_ERROR(error_of(mat), at(line_with(mat, "material: rubber")) + "bodies.1.material: ",
               "material 'rubber' is rigid: it is for bodies of type: rigid");
  // 2D scenes have none yet.
  const std::string flat = replaced(kAxisymmetric, "name: ball\n    type: deformable", "name: ball\n    type: rigid");
  EXPECT_ERROR(error_of(flat), at(line_with(flat, "type: rigid")) + "bodies.0.type: ",
               "rigid bodies need a 3d scene");
}

// A rigid ball: type rigid with shape: {sphere}, no mesh.
TEST_F(SceneLoader, RigidBallTakesASphereAndNoMesh) {
  const std::string ball = R"(
end_time: 1.0e-3
time_step: {fixed: 1.0e-6}
materials:
  steel: {model: rigid, density: 7800}
bodies:
  - name: ball
    type: rigid
    material: steel
    shape: {sphere: {center: [0, 0, 0.02], radius: 0.01}}
    translate: [0, 0, 0.001]
    initial_velocity: [1, 0, -1]
    initial_angular_velocity: [0, 5, 0]
  - name: floor
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
contacts:
  - {pair: [ball, floor], friction: 0.1}
)";
  const SceneDef def = load_scene(write(ball));
  ASSERT_EQ(def.bodies[0].type, "rigid");
  EXPECT_EQ(def.bodies[0].shape.kind, "sphere");
  EXPECT_EQ(def.bodies[0].shape.center, Vec3(0, 0, 0.02));
  EXPECT_EQ(def.bodies[0].shape.radius, 0.01);
  EXPECT_EQ(def.bodies[0].translate, Vec3(0, 0, 0.001));
  EXPECT_EQ(def.bodies[0].initial_angular_velocity, Vec3(0, 5, 0));
  EXPECT_EQ(def.bodies[0].motion.kind, MotionDef::Kind::free);
  // A shape or a mesh, not both.
  const std::string both =
      replaced(ball, "    translate: [0, 0, 0.001]",
               "    mesh: {generate: sphere, radius: 0.01, cells: {radial: 2}}");
  EXPECT_ERROR(error_of(both), at(line_with(both, "mesh: {generate")) + "bodies.0.mesh: ",
               "unknown key for type: rigid with a shape");
  // Solid: no cavity.
  const std::string hollow = replaced(ball, "radius: 0.01}}", "radius: 0.01, inside: true}}");
  EXPECT_ERROR(error_of(hollow),
               at(line_with(hollow, "inside: true")) + "bodies.0.shape.sphere.inside: ",
               "a rigid ball is solid");
  // A radius is a length.
  const std::string flat = replaced(ball, "radius: 0.01}}", "radius: 0}}");
  EXPECT_ERROR(
      error_of(flat),
      at(line_with(flat, "radius: 0}}")) + "bodies.0.shape.sphere.radius: ", "must be > 0, got 0");
}

TEST_F(SceneLoader, BoundaryConditionNeedsExactlyOneOfFixAndVelocity) {
  const std::string both =
      replaced(kFull, "    fix: [x, y]", "    fix: [x, y]\n    velocity: [0, 0, 1]");
  EXPECT_ERROR(error_of(both),
               at(line_with(both, "velocity: [0, 0, 1]")) + "boundary_conditions.0.velocity: ",
               "give fix or velocity, not both");
  const std::string neither = replaced(kFull, "    fix: [x, y]\n", "");
  EXPECT_ERROR(
      error_of(neither),
      at(line_with(neither, "- nodes: {body: bar")) + "boundary_conditions.0: ", "give fix");
  const std::string w = replaced(kFull, "fix: [x, y]", "fix: [x, w]");
  EXPECT_ERROR(error_of(w), at(line_with(w, "[x, w]")) + "boundary_conditions.0.fix.1: ",
               "unknown component 'w'");
}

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
  check("radius: 0.5}", "radius: 0}", "bodies.1.shape.sphere.radius", "must be > 0, got 0");
  check("radius: 2\n", "radius: -2\n", "bodies.2.shape.sphere.radius", "must be > 0, got -2");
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
        "must be > 0, got -0.25");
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
        "must be > 0, got 0");
  check("curvature: 2.0", "curvature: -2.0", "bodies.5.shape.parabolic_cylinder.curvature",
        "must be > 0, got -2.0");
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
            "--set bodies.3.shape.cylinder.radius: must be > 0, got -1");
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

// ---------------------------------------------------------------- --set

TEST_F(SceneLoader, SetOverridesAScalar) {
  const SceneDef s = load_scene(write(kFull), {"time_step.cfl=0.5", "contacts.0.friction=0.3"});
  EXPECT_DOUBLE_EQ(s.time_step.cfl, 0.5);
  EXPECT_DOUBLE_EQ(s.contacts[0].mu1, 0.3);
  EXPECT_EQ(s.overrides,
            (std::vector<std::string>{"time_step.cfl=0.5", "contacts.0.friction=0.3"}));
}

TEST_F(SceneLoader, SetOverridesSequenceItems) {
  const SceneDef s = load_scene(write(kFull), {"bodies.0.mesh.cells.axial=120", "gravity.2=-1.5",
                                               "output.fields=[velocity]"});
  EXPECT_EQ(s.bodies[0].mesh.axial, 120);
  EXPECT_EQ(s.gravity, Vec3(0, 0, -1.5));
  EXPECT_EQ(s.output.fields, (std::vector<std::string>{"velocity"}));
}

TEST_F(SceneLoader, SetAddsANewKey) {
  const std::string cfl = replaced(kFull, "cfl: 0.9", "cfl: 1.2");
  const SceneDef s = load_scene(write(cfl), {"time_step.allow_unstable=true"});
  EXPECT_TRUE(s.time_step.allow_unstable);
  EXPECT_DOUBLE_EQ(s.time_step.cfl, 1.2);
  // A whole missing block is created on the way.
  const SceneDef m =
      load_scene(write(kMinimal), {"time_step.allow_unstable=true", "time_step.cfl=1.1"});
  EXPECT_TRUE(m.time_step.allow_unstable);
  EXPECT_DOUBLE_EQ(m.time_step.cfl, 1.1);
  EXPECT_EQ(m.time_step.where.set_key, "time_step.allow_unstable");
}

TEST_F(SceneLoader, SetWithABadPathNamesTheOverride) {
  const std::string path = write(kFull);
  EXPECT_EQ(error_of_file(path, {"bodies.7.name=x"}),
            "--set bodies.7.name: no such item (bodies has 4)");
  EXPECT_ERROR(error_of_file(path, {"end_time.value=1"}),
               "--set end_time.value: ", "end_time is a value ('80.0e-6'), not a map or a list");
  EXPECT_ERROR(error_of_file(path, {"bodies.bar.name=x"}),
               "--set bodies.bar.name: ", "bodies is a list; expected an item index, got 'bar'");
  EXPECT_ERROR(error_of_file(path, {"time_step.cfl"}),
               "--set time_step.cfl: ", "expected KEY=VALUE");
  EXPECT_ERROR(error_of_file(path, {"title=[unclosed"}),
               "--set title: ", "cannot read '[unclosed'");
  // A new key is fine until validation finds it is unknown.
  EXPECT_EQ(error_of_file(path, {"tme_step.cfl=0.5"}),
            "--set tme_step.cfl: tme_step: unknown key (did you mean 'time_step'?)");
}

TEST_F(SceneLoader, SetValueErrorsNameTheOverrideNotALine) {
  const std::string path = write(kFull);
  EXPECT_EQ(error_of_file(path, {"materials.copper.poisson=0.7"}),
            "--set materials.copper.poisson: must be in (-1, 0.5), got 0.7");
  EXPECT_EQ(error_of_file(path, {"contacts.0.friction=abc"}),
            "--set contacts.0.friction: expected a number, got 'abc'");
  // Under an override of a whole map, the key says which part is wrong.
  EXPECT_ERROR(
      error_of_file(path, {"bodies.1.mesh={generate: box, size: [1, 1], cells: [1, 1, 1]}"}),
      "--set bodies.1.mesh: bodies.1.mesh.size: ", "expected [x, y, z]");
  // A value the override did not touch keeps its line.
  EXPECT_ERROR(error_of_file(path, {"dimension=plane_strain", "gravity=[0, -9.81]"}),
               at(line_with(kFull, "element: hex8")) + "bodies.0.element: ",
               "hex8 needs a 3d scene (this one is plane_strain; use quad4 or tri3)");
  const SceneDef s =
      load_scene(path, {"bodies.1.mesh={generate: box, size: [1, 2, 3], cells: [1, 1, 1]}"});
  EXPECT_EQ(s.bodies[1].mesh.size, Vec3(1, 2, 3));
  EXPECT_EQ(s.bodies[1].mesh.where.set_key, "bodies.1.mesh");
  EXPECT_EQ(s.bodies[1].mesh.where.line, 0);
}

// ------------------------------------------------ plastic and rubber models

// kMinimal with its material `steel` replaced by `block` (the lines of a
// block-style "  steel:" entry).
std::string with_material(const std::string& block) {
  return replaced(
      kMinimal, "  steel: {model: elastic, density: 7800, young: 210.0e9, poisson: 0.3}\n", block);
}

const std::string kJ2 = R"(  steel:
    model: j2_plasticity
    density: 8930
    young: 117.0e9
    poisson: 0.35
    yield: 400.0e6
    hardening: 100.0e6
)";

const std::string kJohnsonCook = R"(  steel:
    model: johnson_cook
    density: 7830
    young: 200.0e9
    poisson: 0.29
    A: 792.0e6
    B: 510.0e6
    n: 0.26
    C: 0.014
    m: 1.03
    reference_strain_rate: 2.0
    melt_temperature: 1793
    room_temperature: 300
    specific_heat: 477
    taylor_quinney: 0.85
)";

const std::string kMooneyRivlin = R"(  steel:
    model: mooney_rivlin
    density: 1100
    c10: 0.3e6
    c01: 0.1e6
    bulk: 1.0e9
)";

const std::string kOgden = R"(  steel:
    model: ogden
    density: 1100
    mu: [0.63e6, 0.0012e6, -0.01e6]
    alpha: [1.3, 5.0, -2.0]
    bulk: 2.0e9
)";

// The eos of a plastic model (README.md, contract additions).
const std::string kEos = "    eos: {model: mie_gruneisen, c0: 3940, s: 1.49, gamma0: 2.0}\n";

// linear_elastic (an addition to SCENE.md, README.md): the keys and ranges
// of elastic, and its own name in every message.
const std::string kLinear = R"(  steel:
    model: linear_elastic
    density: 2800
    young: 48.0e9
    poisson: 0.2
)";

TEST_F(SceneLoader, LinearElasticReadsTheKeysOfElastic) {
  const MaterialDef m = load_scene(write(with_material(kLinear))).materials.at(0);
  EXPECT_EQ(m.model, "linear_elastic");
  EXPECT_DOUBLE_EQ(m.density, 2800);
  EXPECT_DOUBLE_EQ(m.young, 48.0e9);
  EXPECT_DOUBLE_EQ(m.poisson, 0.2);
  // Chosen by --set on an elastic scene, as the Hertz tests do.
  const SceneDef set = load_scene(write(kMinimal), {"materials.steel.model=linear_elastic"});
  EXPECT_EQ(set.materials.at(0).model, "linear_elastic");

  const std::string nu = with_material(replaced(kLinear, "poisson: 0.2", "poisson: 0.5"));
  EXPECT_ERROR(error_of(nu), at(line_with(nu, "poisson")) + "materials.steel.poisson: ",
               "must be in (-1, 0.5), got 0.5");
  const std::string rho = with_material(replaced(kLinear, "density: 2800", "density: 0"));
  EXPECT_ERROR(error_of(rho), at(line_with(rho, "density")) + "materials.steel.density: ",
               "must be > 0, got 0");
  const std::string young = with_material(replaced(kLinear, "young: 48.0e9", "young: -1"));
  EXPECT_ERROR(error_of(young), at(line_with(young, "young")) + "materials.steel.young: ",
               "must be > 0, got -1");
  const std::string no_young = with_material(replaced(kLinear, "    young: 48.0e9\n", ""));
  EXPECT_ERROR(error_of(no_young), at(line_with(no_young, "steel:")) + "materials.steel.young: ",
               "missing required key for model: linear_elastic");
  const std::string yield = with_material(kLinear + "    yield: 4.0e8\n");
  EXPECT_ERROR(error_of(yield), at(line_with(yield, "yield")) + "materials.steel.yield: ",
               "not a key of model 'linear_elastic' (it is a key of j2_plasticity; "
               "linear_elastic takes: density, young, poisson)");
  const std::string typo = with_material(replaced(kLinear, "poisson: 0.2", "poison: 0.2"));
  EXPECT_ERROR(error_of(typo), at(line_with(typo, "poison")) + "materials.steel.poison: ",
               "unknown key for model: linear_elastic (did you mean 'poisson'?)");
  const std::string eos = with_material(kLinear + kEos);
  EXPECT_ERROR(error_of(eos), at(line_with(eos, "eos:")) + "materials.steel.eos: ",
               "model 'linear_elastic' cannot take an eos");
  const std::string spelled = with_material(replaced(kLinear, "linear_elastic", "linear_elastc"));
  EXPECT_ERROR(error_of(spelled), at(line_with(spelled, "model:")) + "materials.steel.model: ",
               "unknown model 'linear_elastc' (did you mean 'linear_elastic'?)");
}

TEST_F(SceneLoader, J2PlasticityReadsItsKeys) {
  const SceneDef s = load_scene(write(with_material(kJ2)));
  ASSERT_EQ(s.materials.size(), 1u);
  const MaterialDef& m = s.materials[0];
  EXPECT_EQ(m.model, "j2_plasticity");
  EXPECT_DOUBLE_EQ(m.density, 8930);
  EXPECT_DOUBLE_EQ(m.young, 117.0e9);
  EXPECT_DOUBLE_EQ(m.poisson, 0.35);
  EXPECT_DOUBLE_EQ(m.yield, 400.0e6);
  EXPECT_DOUBLE_EQ(m.hardening, 100.0e6);
  // hardening defaults to 0 (perfectly plastic).
  const SceneDef p =
      load_scene(write(with_material(replaced(kJ2, "    hardening: 100.0e6\n", ""))));
  EXPECT_DOUBLE_EQ(p.materials[0].hardening, 0);
  EXPECT_DOUBLE_EQ(p.materials[0].yield, 400.0e6);
}

TEST_F(SceneLoader, J2PlasticityRefusesOutOfRangeValues) {
  const std::string yield0 = with_material(replaced(kJ2, "yield: 400.0e6", "yield: 0"));
  EXPECT_ERROR(error_of(yield0),
               at(line_with(yield0, "yield")) + "materials.steel.yield: ", "must be > 0, got 0");
  const std::string soft = with_material(replaced(kJ2, "hardening: 100.0e6", "hardening: -1"));
  EXPECT_ERROR(error_of(soft), at(line_with(soft, "hardening")) + "materials.steel.hardening: ",
               "must be >= 0, got -1");
  const std::string nu = with_material(replaced(kJ2, "poisson: 0.35", "poisson: 0.5"));
  EXPECT_ERROR(error_of(nu), at(line_with(nu, "poisson")) + "materials.steel.poisson: ",
               "must be in (-1, 0.5), got 0.5");
  const std::string no_yield = with_material(replaced(kJ2, "    yield: 400.0e6\n", ""));
  EXPECT_ERROR(error_of(no_yield), at(line_with(no_yield, "steel:")) + "materials.steel.yield: ",
               "missing required key for model: j2_plasticity");
}

TEST_F(SceneLoader, JohnsonCookReadsItsKeys) {
  const SceneDef s = load_scene(write(with_material(kJohnsonCook)));
  const MaterialDef& m = s.materials.at(0);
  EXPECT_EQ(m.model, "johnson_cook");
  EXPECT_DOUBLE_EQ(m.density, 7830);
  EXPECT_DOUBLE_EQ(m.young, 200.0e9);
  EXPECT_DOUBLE_EQ(m.poisson, 0.29);
  EXPECT_DOUBLE_EQ(m.A, 792.0e6);
  EXPECT_DOUBLE_EQ(m.B, 510.0e6);
  EXPECT_DOUBLE_EQ(m.n, 0.26);
  EXPECT_DOUBLE_EQ(m.C, 0.014);
  EXPECT_DOUBLE_EQ(m.m, 1.03);
  EXPECT_DOUBLE_EQ(m.reference_strain_rate, 2.0);
  EXPECT_DOUBLE_EQ(m.melt_temperature, 1793);
  EXPECT_DOUBLE_EQ(m.room_temperature, 300);
  EXPECT_DOUBLE_EQ(m.specific_heat, 477);
  EXPECT_DOUBLE_EQ(m.taylor_quinney, 0.85);
  // The defaults of reference_strain_rate, room_temperature and taylor_quinney.
  std::string bare = replaced(kJohnsonCook, "    reference_strain_rate: 2.0\n", "");
  bare = replaced(bare, "    room_temperature: 300\n", "");
  bare = replaced(bare, "    taylor_quinney: 0.85\n", "");
  const MaterialDef d = load_scene(write(with_material(bare))).materials.at(0);
  EXPECT_DOUBLE_EQ(d.reference_strain_rate, 1.0);
  EXPECT_DOUBLE_EQ(d.room_temperature, 293.15);
  EXPECT_DOUBLE_EQ(d.taylor_quinney, 0.9);
  EXPECT_DOUBLE_EQ(d.A, 792.0e6);
  // B = 0 and C = 0 are allowed (no hardening, no rate effect), and so are
  // taylor_quinney 0 and 1 and room_temperature 0.
  std::string edges = replaced(kJohnsonCook, "B: 510.0e6", "B: 0");
  edges = replaced(edges, "C: 0.014", "C: 0");
  edges = replaced(edges, "taylor_quinney: 0.85", "taylor_quinney: 1");
  edges = replaced(edges, "room_temperature: 300", "room_temperature: 0");
  const MaterialDef e = load_scene(write(with_material(edges))).materials.at(0);
  EXPECT_DOUBLE_EQ(e.B, 0);
  EXPECT_DOUBLE_EQ(e.C, 0);
  EXPECT_DOUBLE_EQ(e.taylor_quinney, 1);
  EXPECT_DOUBLE_EQ(e.room_temperature, 0);
}

TEST_F(SceneLoader, JohnsonCookRefusesOutOfRangeValues) {
  struct Case {
    std::string from, to, key, gist;
  };
  const std::vector<Case> cases{
      {"A: 792.0e6", "A: 0", "A", "must be > 0, got 0"},
      {"B: 510.0e6", "B: -1", "B", "must be >= 0, got -1"},
      {"n: 0.26", "n: 0", "n", "must be > 0, got 0"},
      {"C: 0.014", "C: -0.1", "C", "must be >= 0, got -0.1"},
      {"m: 1.03", "m: -1", "m", "must be > 0, got -1"},
      {"reference_strain_rate: 2.0", "reference_strain_rate: 0", "reference_strain_rate",
       "must be > 0, got 0"},
      {"room_temperature: 300", "room_temperature: -1", "room_temperature", "must be >= 0, got -1"},
      {"melt_temperature: 1793", "melt_temperature: 300", "melt_temperature",
       "must be above room_temperature (300), got 300"},
      {"specific_heat: 477", "specific_heat: 0", "specific_heat", "must be > 0, got 0"},
      {"taylor_quinney: 0.85", "taylor_quinney: 1.5", "taylor_quinney",
       "must be in [0, 1], got 1.5"},
      {"taylor_quinney: 0.85", "taylor_quinney: -0.1", "taylor_quinney",
       "must be in [0, 1], got -0.1"},
      {"young: 200.0e9", "young: -1", "young", "must be > 0, got -1"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.to);
    const std::string scene = with_material(replaced(kJohnsonCook, c.from, c.to));
    // (The indent keeps "n: 0" from matching "poisson: 0.29".)
    EXPECT_ERROR(error_of(scene),
                 at(line_with(scene, "    " + c.to)) + "materials.steel." + c.key + ": ", c.gist);
  }
  // Against the default room temperature, said to be the default.
  const std::string cold =
      with_material(replaced(replaced(kJohnsonCook, "    room_temperature: 300\n", ""),
                             "melt_temperature: 1793", "melt_temperature: 250"));
  EXPECT_ERROR(error_of(cold),
               at(line_with(cold, "melt_temperature")) + "materials.steel.melt_temperature: ",
               "must be above room_temperature (293.15, the default), got 250");
}

TEST_F(SceneLoader, EosReadsItsKeysOnBothPlasticModels) {
  const MaterialDef j2 = load_scene(write(with_material(kJ2 + kEos))).materials.at(0);
  ASSERT_TRUE(j2.eos.has_value());
  EXPECT_EQ(j2.eos->model, "mie_gruneisen");
  EXPECT_DOUBLE_EQ(j2.eos->c0, 3940);
  EXPECT_DOUBLE_EQ(j2.eos->s, 1.49);
  EXPECT_DOUBLE_EQ(j2.eos->gamma0, 2.0);
  EXPECT_EQ(j2.eos->where.key, "materials.steel.eos");
  const MaterialDef jc = load_scene(write(with_material(kJohnsonCook + kEos))).materials.at(0);
  ASSERT_TRUE(jc.eos.has_value());
  EXPECT_DOUBLE_EQ(jc.eos->c0, 3940);
  // Without the key, no eos; s = 0 and gamma0 = 0 are allowed.
  EXPECT_FALSE(load_scene(write(with_material(kJ2))).materials.at(0).eos.has_value());
  const std::string edges =
      with_material(kJ2 + replaced(replaced(kEos, "s: 1.49", "s: 0"), "gamma0: 2.0", "gamma0: 0"));
  const MaterialDef e = load_scene(write(edges)).materials.at(0);
  EXPECT_DOUBLE_EQ(e.eos->s, 0);
  EXPECT_DOUBLE_EQ(e.eos->gamma0, 0);
  // --set reaches into it.
  const MaterialDef over =
      load_scene(write(with_material(kJ2 + kEos)), {"materials.steel.eos.c0=4000"}).materials.at(0);
  EXPECT_DOUBLE_EQ(over.eos->c0, 4000);
}

TEST_F(SceneLoader, EosRefusesBadValuesUnknownKeysAndOtherModels) {
  struct Case {
    std::string from, to, key, gist;
  };
  const std::vector<Case> cases{
      {"c0: 3940", "c0: 0", "c0", "must be > 0, got 0"},
      {"c0: 3940", "c0: -3940", "c0", "must be > 0, got -3940"},
      {"s: 1.49", "s: -1", "s", "must be >= 0, got -1"},
      {"gamma0: 2.0", "gamma0: -2", "gamma0", "must be >= 0, got -2"},
      {"gamma0: 2.0", "gamma0: abc", "gamma0", "expected a number"},
      {"gamma0: 2.0", "gama0: 2.0", "gama0", "unknown key for eos (did you mean 'gamma0'?)"},
      {"model: mie_gruneisen", "model: gruneisen", "model", "unknown eos model 'gruneisen'"},
      {", gamma0: 2.0", "", "gamma0", "missing required key for eos"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.to);
    const std::string scene = with_material(kJ2 + replaced(kEos, c.from, c.to));
    EXPECT_ERROR(error_of(scene), at(line_with(scene, "eos:")) + "materials.steel.eos." + c.key + ": ",
                 c.gist);
  }
  // Not a map.
  const std::string scalar = with_material(kJ2 + "    eos: mie_gruneisen\n");
  EXPECT_ERROR(error_of(scalar), at(line_with(scalar, "eos:")) + "materials.steel.eos: ",
               "expected a map");
  // A model without a separate deviatoric part cannot take it.
  const std::string elastic =
      replaced(kMinimal, "  steel: {model: elastic, density: 7800, young: 210.0e9, poisson: 0.3}\n",
               "  steel:\n    model: elastic\n    density: 7800\n    young: 210.0e9\n"
               "    poisson: 0.3\n" + kEos);
  EXPECT_ERROR(error_of(elastic), at(line_with(elastic, "eos:")) + "materials.steel.eos: ",
               "model 'elastic' cannot take an eos");
  const std::string rubber = with_material(kMooneyRivlin + kEos);
  EXPECT_ERROR(error_of(rubber), at(line_with(rubber, "eos:")) + "materials.steel.eos: ",
               "j2_plasticity or johnson_cook");
}

TEST_F(SceneLoader, MooneyRivlinReadsItsKeysAndRanges) {
  const MaterialDef m = load_scene(write(with_material(kMooneyRivlin))).materials.at(0);
  EXPECT_EQ(m.model, "mooney_rivlin");
  EXPECT_DOUBLE_EQ(m.density, 1100);
  EXPECT_DOUBLE_EQ(m.c10, 0.3e6);
  EXPECT_DOUBLE_EQ(m.c01, 0.1e6);
  EXPECT_DOUBLE_EQ(m.bulk, 1.0e9);
  // One of the two may be 0 (c01 = 0 is neo-Hookean).
  const MaterialDef nh =
      load_scene(write(with_material(replaced(kMooneyRivlin, "c01: 0.1e6", "c01: 0"))))
          .materials.at(0);
  EXPECT_DOUBLE_EQ(nh.c01, 0);

  const std::string neg = with_material(replaced(kMooneyRivlin, "c10: 0.3e6", "c10: -1"));
  EXPECT_ERROR(error_of(neg),
               at(line_with(neg, "c10")) + "materials.steel.c10: ", "must be >= 0, got -1");
  const std::string neg01 = with_material(replaced(kMooneyRivlin, "c01: 0.1e6", "c01: -1"));
  EXPECT_ERROR(error_of(neg01),
               at(line_with(neg01, "c01")) + "materials.steel.c01: ", "must be >= 0, got -1");
  const std::string zero = with_material(
      replaced(replaced(kMooneyRivlin, "c10: 0.3e6", "c10: 0"), "c01: 0.1e6", "c01: 0"));
  EXPECT_ERROR(error_of(zero),
               at(line_with(zero, "c01")) + "materials.steel.c01: ", "c10 + c01 must be > 0");
  const std::string bulk = with_material(replaced(kMooneyRivlin, "bulk: 1.0e9", "bulk: 0"));
  EXPECT_ERROR(error_of(bulk),
               at(line_with(bulk, "bulk")) + "materials.steel.bulk: ", "must be > 0, got 0");
  const std::string no_c01 = with_material(replaced(kMooneyRivlin, "    c01: 0.1e6\n", ""));
  EXPECT_ERROR(error_of(no_c01), at(line_with(no_c01, "steel:")) + "materials.steel.c01: ",
               "missing required key for model: mooney_rivlin");
}

TEST_F(SceneLoader, OgdenReadsItsKeysAndRanges) {
  const MaterialDef m = load_scene(write(with_material(kOgden))).materials.at(0);
  EXPECT_EQ(m.model, "ogden");
  EXPECT_DOUBLE_EQ(m.density, 1100);
  EXPECT_EQ(m.mu, (std::vector<double>{0.63e6, 0.0012e6, -0.01e6}));
  EXPECT_EQ(m.alpha, (std::vector<double>{1.3, 5.0, -2.0}));
  EXPECT_DOUBLE_EQ(m.bulk, 2.0e9);
  const MaterialDef one =
      load_scene(
          write(with_material(replaced(replaced(kOgden, "[0.63e6, 0.0012e6, -0.01e6]", "[0.6e6]"),
                                       "[1.3, 5.0, -2.0]", "[2]"))))
          .materials.at(0);
  EXPECT_EQ(one.mu, (std::vector<double>{0.6e6}));
  EXPECT_EQ(one.alpha, (std::vector<double>{2}));

  const std::string mismatch = with_material(replaced(kOgden, "[1.3, 5.0, -2.0]", "[1.3, 5.0]"));
  EXPECT_ERROR(error_of(mismatch), at(line_with(mismatch, "alpha")) + "materials.steel.alpha: ",
               "expected a list of 3 numbers (as many as mu), got a list of 2");
  const std::string four =
      with_material(replaced(kOgden, "[0.63e6, 0.0012e6, -0.01e6]", "[1, 2, 3, 4]"));
  EXPECT_ERROR(error_of(four), at(line_with(four, "mu:")) + "materials.steel.mu: ",
               "expected a list of 1 to 3 numbers, got a list of 4");
  const std::string none = with_material(replaced(kOgden, "[0.63e6, 0.0012e6, -0.01e6]", "[]"));
  EXPECT_ERROR(error_of(none), at(line_with(none, "mu:")) + "materials.steel.mu: ",
               "expected a list of 1 to 3 numbers");
  const std::string alpha0 = with_material(replaced(kOgden, "[1.3, 5.0, -2.0]", "[1.3, 0, -2.0]"));
  EXPECT_ERROR(error_of(alpha0),
               at(line_with(alpha0, "alpha")) + "materials.steel.alpha.1: ", "must not be 0");
  const std::string unstable =
      with_material(replaced(kOgden, "[1.3, 5.0, -2.0]", "[1.3, 5.0, 2.0]"));
  EXPECT_ERROR(error_of(unstable), at(line_with(unstable, "mu:")) + "materials.steel.mu.2: ",
               "mu * alpha must be > 0 for each term");
  const std::string bulk = with_material(replaced(kOgden, "bulk: 2.0e9", "bulk: -2"));
  EXPECT_ERROR(error_of(bulk),
               at(line_with(bulk, "bulk")) + "materials.steel.bulk: ", "must be > 0, got -2");
  const std::string text = with_material(replaced(kOgden, "[1.3, 5.0, -2.0]", "[1.3, five, -2.0]"));
  EXPECT_ERROR(error_of(text), at(line_with(text, "alpha")) + "materials.steel.alpha.1: ",
               "expected a number, got 'five'");
}

TEST_F(SceneLoader, AKeyOfAnotherModelIsNamedAsSuch) {
  const std::string elastic_yield =
      replaced(kMinimal, "poisson: 0.3}", "poisson: 0.3, yield: 4.0e8}");
  EXPECT_ERROR(error_of(elastic_yield),
               at(line_with(elastic_yield, "yield")) + "materials.steel.yield: ",
               "not a key of model 'elastic' (it is a key of j2_plasticity; elastic takes: "
               "density, young, poisson)");
  const std::string ogden_young = with_material(replaced(kOgden, "bulk: 2.0e9", "young: 1.0e6"));
  EXPECT_ERROR(error_of(ogden_young),
               at(line_with(ogden_young, "young")) + "materials.steel.young: ",
               "not a key of model 'ogden' (it is a key of elastic, linear_elastic, neo_hookean, "
               "j2_plasticity, "
               "johnson_cook");
  const std::string j2_bulk = with_material(replaced(kJ2, "hardening: 100.0e6", "bulk: 1.0e9"));
  EXPECT_ERROR(error_of(j2_bulk), at(line_with(j2_bulk, "bulk")) + "materials.steel.bulk: ",
               "not a key of model 'j2_plasticity' (it is a key of mooney_rivlin, ogden");
  const std::string mr_A =
      with_material(replaced(kMooneyRivlin, "bulk: 1.0e9", "bulk: 1.0e9\n    A: 1"));
  EXPECT_ERROR(error_of(mr_A), at(line_with(mr_A, "A: 1")) + "materials.steel.A: ",
               "not a key of model 'mooney_rivlin' (it is a key of johnson_cook");
  // A key of no model is still an unknown key, with a suggestion.
  const std::string typo = with_material(replaced(kJ2, "yield: 400.0e6", "yeld: 400.0e6"));
  EXPECT_ERROR(error_of(typo), at(line_with(typo, "yeld")) + "materials.steel.yeld: ",
               "unknown key for model: j2_plasticity (did you mean 'yield'?)");
}

// ---------------------------------------------------------------- mesh.file

TEST_F(SceneLoader, MeshFileIsResolvedAgainstTheScenesFolder) {
  std::ofstream(dir_ / "bar.msh") << "dummy\n";
  const std::string scene =
      replaced(kMinimal, "mesh: {generate: box, size: [1, 1, 1], cells: [2, 2, 2]}",
               "mesh: {file: bar.msh, blocks: [steel, core]}");
  const SceneDef s = load_scene(write(scene));
  const MeshDef& mesh = s.bodies.at(0).mesh;
  EXPECT_EQ(mesh.file, (dir_ / "bar.msh").lexically_normal().string());
  EXPECT_TRUE(mesh.generate.empty());
  EXPECT_EQ(mesh.blocks, (std::vector<std::string>{"steel", "core"}));
  EXPECT_EQ(mesh.where.line, line_with(scene, "mesh:"));
  EXPECT_EQ(s.bodies[0].element, "hex8");

  // blocks is optional: every block is taken.
  const SceneDef all = load_scene(write(replaced(scene, ", blocks: [steel, core]", "")));
  EXPECT_TRUE(all.bodies[0].mesh.blocks.empty());

  // From a scene in a subfolder, with a path that goes up: lexically normal.
  fs::create_directories(dir_ / "sub");
  const std::string up = replaced(scene, "file: bar.msh", "file: ./../sub/../bar.msh");
  const SceneDef u = load_scene(write(up, "sub/scene.yaml"));
  EXPECT_EQ(u.bodies[0].mesh.file, (dir_ / "bar.msh").lexically_normal().string());

  // An absolute path is kept (normalised).
  const std::string absolute =
      replaced(scene, "file: bar.msh", "file: " + (dir_ / "sub" / ".." / "bar.msh").string());
  const SceneDef a = load_scene(write(absolute, "sub/other.yaml"));
  EXPECT_EQ(a.bodies[0].mesh.file, (dir_ / "bar.msh").lexically_normal().string());

  // Block-style, in a 2D scene, the same.
  const std::string planar =
      replaced(replaced(kMinimal, "end_time", "dimension: plane_strain\nend_time"),
               "mesh: {generate: box, size: [1, 1, 1], cells: [2, 2, 2]}",
               "mesh:\n      file: bar.msh\n      blocks:\n        - steel");
  const SceneDef p = load_scene(write(planar));
  EXPECT_EQ(p.bodies[0].mesh.file, (dir_ / "bar.msh").lexically_normal().string());
  EXPECT_EQ(p.bodies[0].mesh.blocks, (std::vector<std::string>{"steel"}));
  EXPECT_EQ(p.bodies[0].element, "quad4");
}

TEST_F(SceneLoader, MeshFileErrors) {
  std::ofstream(dir_ / "bar.msh") << "dummy\n";
  const std::string box = "mesh: {generate: box, size: [1, 1, 1], cells: [2, 2, 2]}";
  const auto with_mesh = [&](const std::string& mesh) { return replaced(kMinimal, box, mesh); };

  const std::string both = with_mesh("mesh: {generate: box, file: bar.msh}");
  EXPECT_ERROR(error_of(both), at(line_with(both, "mesh:")) + "bodies.0.mesh.file: ",
               "give either generate or file, not both");
  const std::string neither = with_mesh("mesh: {blocks: [steel]}");
  EXPECT_ERROR(error_of(neither), at(line_with(neither, "mesh:")) + "bodies.0.mesh: ",
               "give generate: box | cylinder | rectangle | disc, or file: PATH");

  const std::string missing = with_mesh("mesh: {file: nowhere.msh}");
  EXPECT_ERROR(error_of(missing), at(line_with(missing, "mesh:")) + "bodies.0.mesh.file: ",
               "no such file: " + (dir_ / "nowhere.msh").string() +
                   " (a relative path is from the scene file's folder)");
  fs::create_directories(dir_ / "folder.vtu");
  const std::string folder = with_mesh("mesh: {file: folder.vtu}");
  EXPECT_ERROR(error_of(folder), at(line_with(folder, "mesh:")) + "bodies.0.mesh.file: ",
               "is a directory, not a mesh file");
  std::ofstream(dir_ / "bar.stl") << "dummy\n";
  const std::string stl = with_mesh("mesh: {file: bar.stl}");
  EXPECT_ERROR(error_of(stl), at(line_with(stl, "mesh:")) + "bodies.0.mesh.file: ",
               "unknown mesh file type '.stl'");
  const std::string empty = with_mesh("mesh: {file: ''}");
  EXPECT_ERROR(error_of(empty),
               at(line_with(empty, "mesh:")) + "bodies.0.mesh.file: ", "must not be empty");

  // Generator keys do not go with file.
  const std::string cells = with_mesh("mesh: {file: bar.msh, cells: [2, 2, 2]}");
  EXPECT_ERROR(error_of(cells), at(line_with(cells, "mesh:")) + "bodies.0.mesh.cells: ",
               "a key of generate, not of file");
  const std::string radius = with_mesh("mesh:\n      file: bar.msh\n      radius: 0.1");
  EXPECT_ERROR(error_of(radius), at(line_with(radius, "radius")) + "bodies.0.mesh.radius: ",
               "a key of generate, not of file");
  const std::string other = with_mesh("mesh: {file: bar.msh, colour: red}");
  EXPECT_ERROR(error_of(other), at(line_with(other, "mesh:")) + "bodies.0.mesh.colour: ",
               "unknown key for a mesh file (expected one of: file, blocks)");
  // ... nor blocks with generate.
  const std::string gen_blocks =
      with_mesh("mesh: {generate: box, size: [1, 1, 1], cells: [2, 2, 2], blocks: [a]}");
  EXPECT_ERROR(error_of(gen_blocks), at(line_with(gen_blocks, "mesh:")) + "bodies.0.mesh.blocks: ",
               "blocks is for an imported mesh");

  // blocks: a non-empty list of distinct names.
  const std::string scalar = with_mesh("mesh: {file: bar.msh, blocks: steel}");
  EXPECT_ERROR(error_of(scalar), at(line_with(scalar, "mesh:")) + "bodies.0.mesh.blocks: ",
               "expected a list, got 'steel'");
  const std::string none = with_mesh("mesh: {file: bar.msh, blocks: []}");
  EXPECT_ERROR(error_of(none),
               at(line_with(none, "mesh:")) + "bodies.0.mesh.blocks: ", "list at least one block");
  const std::string twice = with_mesh("mesh: {file: bar.msh, blocks: [a, b, a]}");
  EXPECT_ERROR(error_of(twice), at(line_with(twice, "mesh:")) + "bodies.0.mesh.blocks.2: ",
               "block 'a' listed twice");
  const std::string nested = with_mesh("mesh: {file: bar.msh, blocks: [[a]]}");
  EXPECT_ERROR(error_of(nested), at(line_with(nested, "mesh:")) + "bodies.0.mesh.blocks.0: ",
               "expected a name or text, got a list of 1");

  // A --set that points a generated mesh at a file is "both".
  EXPECT_ERROR(error_of(kMinimal, {"bodies.0.mesh.file=bar.msh"}),
               "--set bodies.0.mesh.file: ", "give either generate or file, not both");
  // ... and one that replaces the mesh resolves against the scene's folder.
  const SceneDef s = load_scene(write(kMinimal), {"bodies.0.mesh={file: bar.msh}"});
  EXPECT_EQ(s.bodies[0].mesh.file, (dir_ / "bar.msh").lexically_normal().string());
}

// ------------------------------------------------------------- the file

TEST_F(SceneLoader, YamlSyntaxErrorNamesFileAndLine) {
  const std::string bad = replaced(kFull, "cells: [2, 4, 6],", "cells: [2, 4, 6,");
  const std::string message = error_of(bad);
  EXPECT_ERROR(message, at(line_with(bad, "cells: [2, 4, 6,")), "YAML syntax error");
  const std::string tab = replaced(kMinimal, "bodies:\n  - name", "bodies:\n\t- name");
  EXPECT_ERROR(error_of(tab), at(line_with(tab, "\t")), "YAML syntax error");
}

TEST_F(SceneLoader, MissingFileEmptyFileAndNotAMap) {
  const std::string missing = (dir_ / "nowhere.yaml").string();
  EXPECT_EQ(error_of_file(missing), missing + ": cannot open scene file");
  EXPECT_EQ(error_of_file(dir_.string()), dir_.string() + ": cannot open scene file");
  EXPECT_ERROR(error_of("# only a comment\n"), (dir_ / "scene.yaml").string() + ": ",
               "the scene is empty");
  EXPECT_ERROR(error_of("- end_time: 1\n"), at(1), "expected a map of scene keys");
}

TEST(SceneError, MessageFormat) {
  EXPECT_STREQ(
      SceneError(SourceRef{"a.yaml", 12, "bodies.0.material"}, "unknown material 'x'").what(),
      "a.yaml:12: bodies.0.material: unknown material 'x'");
  EXPECT_STREQ(SceneError(SourceRef{"a.yaml", 0, "end_time"}, "bad").what(),
               "a.yaml: end_time: bad");
  EXPECT_STREQ(SceneError(SourceRef{"a.yaml", 0, "x.y", "x"}, "bad").what(), "--set x: x.y: bad");
  EXPECT_STREQ(SceneError(SourceRef{"a.yaml", 0, "x", "x"}, "bad").what(), "--set x: bad");
}

}  // namespace
}  // namespace impact
