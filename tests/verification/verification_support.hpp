// Running a scene (YAML text) in-process and sampling it at every step.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "scene/scene_loader.hpp"
#include "run/simulation.hpp"
#include "setup/build_model.hpp"

namespace impact::test {

inline std::string write_temp_scene(const std::string& name, const std::string& yaml) {
  const auto dir = std::filesystem::temp_directory_path() / "impact_tests";
  std::filesystem::create_directories(dir);
  const auto path = dir / (name + ".yaml");
  std::ofstream(path) << yaml;
  return path.string();
}

// Mass-averaged velocity of a body at t^n.
inline Vec3 body_velocity(const Simulation& s, int body) {
  const Model& m = s.model();
  const Body& b = m.bodies[body];
  Vec3 mv = Vec3::Zero();
  double mt = 0;
  for (int i = b.first_node; i < b.first_node + b.node_count; ++i) {
    mv += m.state.mass[i] * s.velocity_at_n(i);
    mt += m.state.mass[i];
  }
  return mv / mt;
}

inline Vec3 body_com(const Simulation& s, int body) {
  const Model& m = s.model();
  const Body& b = m.bodies[body];
  Vec3 mx = Vec3::Zero();
  double mt = 0;
  for (int i = b.first_node; i < b.first_node + b.node_count; ++i) {
    mx += m.state.mass[i] * m.state.x[i];
    mt += m.state.mass[i];
  }
  return mx / mt;
}

// Loads, builds and runs a scene without writing outputs; `each` sees every
// step at t^n. Returns the final result.
inline RunResult run_scene(const std::string& name, const std::string& yaml,
                           const std::vector<std::string>& sets,
                           const std::function<void(const Simulation&)>& each) {
  const SceneDef def = load_scene(write_temp_scene(name, yaml), sets);
  Simulation sim(build_model(def), RunOptions{"", true, false, 1});
  sim.on_step = each;
  return sim.run();
}

}  // namespace impact::test
