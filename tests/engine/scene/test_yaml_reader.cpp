// --set overrides (scene/yaml_reader.cpp, apply_overrides).
#include "scene/scene_fixture.hpp"

namespace impact::scene_test {
namespace {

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

}  // namespace
}  // namespace impact::scene_test
