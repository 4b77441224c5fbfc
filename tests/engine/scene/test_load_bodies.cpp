// mesh.file (scene/load_bodies.cpp): resolved against the scene's folder, and its errors.
#include "scene/scene_fixture.hpp"

namespace impact::scene_test {
namespace {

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

}  // namespace
}  // namespace impact::scene_test
