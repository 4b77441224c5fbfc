// The scene-loader tests' fixture (test_scene_loader.cpp and the tests of
// each section's reader): the SCENE.md example scenes, a temporary directory
// per test, and the message checks. Messages name the file, the 1-based line
// and the dotted key ("FILE:LINE: KEY: what", SCENE.md), or "--set KEY: what"
// for a value that came from an override; line numbers are looked up in the
// scene text (line_with) so that each assertion says which line it means.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scene/scene_loader.hpp"

namespace impact::scene_test {

namespace fs = std::filesystem;

// The SCENE.md example, with elastic materials (what the engine has now),
// plus a box, a moving surface and orthotropic friction to reach every key.
inline const std::string kFull = R"(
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
inline const std::string kAxisymmetric = R"(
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
inline const std::string kMinimal = R"(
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
inline std::string replaced(const std::string& text, const std::string& from,
                            const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the scene";
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' occurs twice";
  if (at == std::string::npos) return text;
  return text.substr(0, at) + to + text.substr(at + from.size());
}

// The 1-based line of the scene file (the text without its leading newline)
// on which `needle` first occurs.
inline int line_with(const std::string& text, const std::string& needle) {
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

}  // namespace impact::scene_test
