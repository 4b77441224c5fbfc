// Running a scene (YAML text) in-process and sampling it at every step.
#pragma once

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/Geometry>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "run/simulation.hpp"
#include "scene/scene_loader.hpp"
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

// The bits a run ends with, to compare runs on different thread counts:
// positions, the rod sections' orientations, the energy error; and its step
// count.
struct Snapshot {
  std::vector<Vec3> x;
  std::vector<Eigen::Quaterniond> q;
  double error = 0;
  long steps = 0;
};

// run_scene on at most `threads` threads; `each` (if any) sees every step too.
inline Snapshot run_threads(const std::string& name, const std::string& yaml,
                            const std::vector<std::string>& sets, int threads,
                            const std::function<void(const Simulation&)>& each = {}) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  Snapshot out;
  const RunResult r = run_scene(name, yaml, sets, [&](const Simulation& s) {
    out.x = s.model().state.x;
    out.q = s.model().rod_nodes.q;
    if (each) each(s);
  });
  EXPECT_EQ(r.status, "completed") << r.diagnostic;
  out.error = r.energies.error;
  out.steps = r.steps;
  return out;
}

// The same bits: every position and orientation, and the energy error.
inline void expect_bitwise(const Snapshot& a, const Snapshot& b) {
  ASSERT_EQ(a.x.size(), b.x.size());
  ASSERT_EQ(a.q.size(), b.q.size());
  EXPECT_EQ(std::memcmp(a.x.data(), b.x.data(), a.x.size() * sizeof(Vec3)), 0);
  for (std::size_t r = 0; r < a.q.size(); ++r)
    EXPECT_EQ(std::memcmp(a.q[r].coeffs().data(), b.q[r].coeffs().data(), 4 * sizeof(double)), 0);
  EXPECT_EQ(a.error, b.error);
}

}  // namespace impact::test
