// Checkpoint and resume (README "Restart"): a run interrupted and resumed,
// from the checkpoint its interruption wrote or from an earlier one (as
// after a run killed outright), on another thread count, writes history.csv,
// frames, .pvd files and summary.json bitwise those of an uninterrupted run
// (summary.json but for its wall times). Scenes: surface contact with
// friction and spin; two deformable bodies in contact (mortar integrals
// kept across steps) with plasticity; a free rigid ball on a plate; penalty
// body contact. A checkpoint of another scene, a damaged one and a missing
// one are refused.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run/simulation.hpp"
#include "scene/scene_loader.hpp"
#include "setup/build_model.hpp"

namespace impact {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

fs::path test_dir() {
  const fs::path d = fs::temp_directory_path() / "impact_checkpoint_tests";
  fs::create_directories(d);
  return d;
}

fs::path write_scene(const std::string& name, const std::string& text) {
  const fs::path p = test_dir() / (name + ".yaml");
  std::ofstream(p) << text;
  return p;
}

// Every output but the wall times: history.csv, the .pvd files, every
// frame, and summary.json without wall_seconds, us_per_element_cycle,
// threads and profile.
std::map<std::string, std::string> outputs(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel == "checkpoint.bin" || rel == "summary.json") continue;
    files[rel] = slurp(e.path());
  }
  auto j = nlohmann::json::parse(slurp(dir / "summary.json"));
  for (const char* k : {"wall_seconds", "us_per_element_cycle", "threads", "profile"}) j.erase(k);
  files["summary.json"] = j.dump(1);
  return files;
}

struct Interrupt {
  double at_fraction = 0;    // interrupt at the first step at or past this fraction of end_time
  double copy_fraction = 0;  // > 0: keep the checkpoint there, resume from it instead
};

// Runs the scene into `dir` on `threads` threads; with an interruption,
// stops there (status interrupted) and returns.
RunResult run_scene(const fs::path& scene, const fs::path& dir, int threads,
                    const Interrupt* stop = nullptr, const fs::path* resume = nullptr) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  RunOptions o;
  o.out_dir = dir.string();
  o.quiet = true;
  o.threads = threads;
  volatile std::sig_atomic_t signal = 0;
  o.interrupt = &signal;
  Simulation sim(build_model(load_scene(scene.string(), {})), o);
  if (resume) sim.resume(resume->string());
  bool copied = false;
  if (stop) {
    const double end = sim.model().def.end_time;
    sim.on_step = [&, end](const Simulation& s) {
      const double t = s.times().t;
      if (stop->copy_fraction > 0 && !copied && t >= stop->copy_fraction * end) {
        fs::copy_file(dir / "checkpoint.bin", dir.parent_path() / (dir.filename().string() + ".ck"),
                      fs::copy_options::overwrite_existing);
        copied = true;
      }
      if (t >= stop->at_fraction * end) signal = SIGINT;
    };
  }
  return sim.run();
}

// The uninterrupted run on 2 threads against: interrupted on 1 thread and
// resumed on 2 from the interruption's checkpoint; and interrupted on 2,
// resumed on 1 from the earlier checkpoint (what the interrupted run wrote
// after it is cut back or written again).
void expect_resume_bitwise(const std::string& name, const std::string& scene_text) {
  const fs::path scene = write_scene(name, scene_text);
  const fs::path whole = test_dir() / (name + "_whole");
  const fs::path a = test_dir() / (name + "_a"), b = test_dir() / (name + "_b");
  for (const fs::path& d : {whole, a, b}) fs::remove_all(d);
  const RunResult ref = run_scene(scene, whole, 2);
  ASSERT_EQ(ref.status, "completed") << ref.diagnostic;
  const auto expected = outputs(whole);

  const Interrupt at_half{0.5, 0};
  const RunResult ra = run_scene(scene, a, 1, &at_half);
  ASSERT_EQ(ra.status, "interrupted");
  ASSERT_TRUE(fs::exists(a / "checkpoint.bin"));
  const RunResult ra2 = run_scene(scene, a, 2, nullptr, &a);
  ASSERT_EQ(ra2.status, "completed") << ra2.diagnostic;
  EXPECT_EQ(ra2.steps, ref.steps);
  const auto got_a = outputs(a);
  EXPECT_EQ(got_a.size(), expected.size());
  for (const auto& [file, text] : expected) EXPECT_TRUE(got_a.at(file) == text) << name << ": " << file;

  // Interrupted at 0.8 with the checkpoint of 0.4 (interval end / 3: the one
  // of t = end / 3) put back, as if the run had died without a word.
  const Interrupt late{0.8, 0.4};
  const RunResult rb = run_scene(scene, b, 2, &late);
  ASSERT_EQ(rb.status, "interrupted");
  fs::copy_file(test_dir() / (name + "_b.ck"), b / "checkpoint.bin",
                fs::copy_options::overwrite_existing);
  const RunResult rb2 = run_scene(scene, b, 1, nullptr, &b);
  ASSERT_EQ(rb2.status, "completed") << rb2.diagnostic;
  const auto got_b = outputs(b);
  EXPECT_EQ(got_b.size(), expected.size());
  for (const auto& [file, text] : expected) EXPECT_TRUE(got_b.at(file) == text) << name << ": " << file;
}

constexpr const char* kOutput = R"(
output:
  frames: 7
  history_interval: 1.0e-6
  fields: [displacement, velocity, stress, contact_force]
)";
constexpr const char* kPlasticOutput = R"(
output:
  frames: 7
  history_interval: 1.0e-6
  fields: [displacement, velocity, stress, plastic_strain, contact_force]
)";

TEST(Checkpoint, SurfaceContactWithFrictionAndSpin) {
  expect_resume_bitwise("surface", std::string(R"(
end_time: 20.0e-6
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.33}
bodies:
  - name: block
    type: deformable
    material: al
    mesh: {generate: box, size: [0.012, 0.012, 0.012], cells: [8, 8, 8], origin: [0, 0, 1.0e-6]}
    element: hex8
    hourglass: {model: stiffness, coefficient: 0.05}
    initial_velocity: [20.0, 5.0, -40.0]
    initial_angular_velocity: [300.0, 0, 100.0]
  - name: ground
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0.1, 0, 1]}}
contacts:
  - {pair: [block, ground], friction: 0.3}
)") + kOutput + R"(
  checkpoint_interval: 6.6667e-6
  probes:
    - {body: block, quantity: angular_velocity}
    - {pair: [block, ground], quantity: normal_force}
)");
}

// motion: {table} (SCENE.md, second wave): the top pressed then dragged by
// a table, the ground sliding under it by another; the law follows from t
// and x^n, so the checkpoint needs nothing new, and the resumed run must be
// bitwise the uninterrupted one across the table's corners.
TEST(Checkpoint, TableMotionOnNodesAndSurface) {
  expect_resume_bitwise("table", std::string(R"(
end_time: 20.0e-6
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.33}
bodies:
  - name: block
    type: deformable
    material: al
    mesh: {generate: box, size: [0.012, 0.012, 0.012], cells: [6, 6, 6], origin: [0, 0, 1.0e-7]}
    element: hex8
  - name: ground
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
    motion: {table: [[0, 0, 0, 0], [7.0e-6, 3.0, 0, 0], [1.3e-5, -2.0, 1.0, 0]]}
contacts:
  - {pair: [block, ground], friction: 0.3}
boundary_conditions:
  - nodes: {body: block, box: [[-1, -1, 0.012], [1, 1, 1]]}
    motion: {table: [[0, 0, 0, -2.0], [5.0e-6, 0, 0, -2.0], [1.1e-5, 4.0, 0, 0], [1.6e-5, 0, 1.0, 0]]}
)") + kOutput + R"(
  checkpoint_interval: 6.6667e-6
  probes:
    - {body: block, quantity: position}
    - {pair: [block, ground], quantity: tangential_force}
)");
}

TEST(Checkpoint, TwoBodiesMortarAndPlasticity) {
  expect_resume_bitwise("bodies", std::string(R"(
end_time: 30.0e-6
materials:
  steel: {model: j2_plasticity, density: 7800, young: 200.0e9, poisson: 0.3, yield: 400.0e6, hardening: 1.0e9}
  al: {model: johnson_cook, density: 2700, young: 70.0e9, poisson: 0.33, A: 300.0e6, B: 400.0e6, n: 0.3, C: 0.01, m: 1.0, reference_strain_rate: 1.0, melt_temperature: 900, room_temperature: 293, specific_heat: 900, taylor_quinney: 0.9}
bodies:
  - name: base
    type: deformable
    material: al
    mesh: {generate: box, size: [0.01, 0.01, 0.004], cells: [6, 6, 3], origin: [-0.005, -0.005, -0.004]}
    element: hex8
  - name: punch
    type: deformable
    material: steel
    mesh: {generate: box, size: [0.006, 0.006, 0.004], cells: [5, 5, 3], origin: [-0.003, -0.003, 1.0e-6]}
    element: hex8
    initial_velocity: [0, 0, -20.0]
contacts:
  - {pair: [punch, base], friction: 0.2}
boundary_conditions:
  - {nodes: {body: base, group: zmin}, fix: [x, y, z]}
  - {nodes: {body: punch, group: zmax}, velocity: [0.5, 0, -20.0]}
)") + kPlasticOutput + R"(
  checkpoint_interval: 1.0e-5
  probes:
    - {pair: [punch, base], quantity: tangential_force}
    - {body: punch, quantity: energy}
)");
}

TEST(Checkpoint, FreeRigidBallOnPlate) {
  expect_resume_bitwise("ball", std::string(R"(
end_time: 30.0e-6
materials:
  al: {model: j2_plasticity, density: 2700, young: 70.0e9, poisson: 0.33, yield: 300.0e6, hardening: 500.0e6}
  steel: {model: rigid, density: 7800}
bodies:
  - name: plate
    type: deformable
    material: al
    mesh: {generate: box, size: [0.02, 0.02, 0.003], cells: [10, 10, 2], origin: [-0.01, -0.01, -0.003]}
    element: hex8
  - name: ball
    type: rigid
    material: steel
    shape: {sphere: {center: [0, 0, 0.0040001], radius: 0.004}}
    initial_velocity: [50.0, 0, -86.6]
    initial_angular_velocity: [0, -2000.0, 0]
contacts:
  - {pair: [ball, plate], friction: 0.2}
boundary_conditions:
  - {nodes: {body: plate, group: xmin}, fix: [x, y, z]}
  - {nodes: {body: plate, group: xmax}, fix: [x, y, z]}
)") + kPlasticOutput + R"(
  checkpoint_interval: 1.0e-5
  probes:
    - {body: ball, quantity: angular_velocity}
    - {pair: [ball, plate], quantity: normal_force}
)");
}

TEST(Checkpoint, PenaltyBodyContact) {
  expect_resume_bitwise("penalty", std::string(R"(
end_time: 30.0e-6
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.33}
bodies:
  - name: base
    type: deformable
    material: al
    mesh: {generate: box, size: [0.01, 0.01, 0.004], cells: [5, 5, 2], origin: [-0.005, -0.005, -0.004]}
    element: hex8
  - name: punch
    type: deformable
    material: al
    mesh: {generate: box, size: [0.006, 0.006, 0.004], cells: [4, 4, 2], origin: [-0.003, -0.003, 1.0e-6]}
    element: hex8
    initial_velocity: [0, 0, -50.0]
contacts:
  - {pair: [punch, base], friction: 0.1, method: penalty}
boundary_conditions:
  - {nodes: {body: base, group: zmin}, fix: [x, y, z]}
)") + kOutput + R"(
  checkpoint_interval: 1.0e-5
  probes:
    - {pair: [punch, base], quantity: normal_force}
)");
}

// Refusals: nothing written, the reason named.
class CheckpointRefused : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = write_scene("refused", R"(
end_time: 10.0e-6
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.33}
bodies:
  - name: block
    type: deformable
    material: al
    mesh: {generate: box, size: [0.01, 0.01, 0.01], cells: [3, 3, 3], origin: [0, 0, 1.0e-6]}
    element: hex8
    initial_velocity: [0, 0, -10.0]
  - name: ground
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
contacts:
  - {pair: [block, ground]}
output:
  frames: 3
  checkpoint_interval: 4.0e-6
)");
    dir_ = test_dir() / "refused_out";
    fs::remove_all(dir_);
    const Interrupt stop{0.6, 0};
    ASSERT_EQ(run_scene(scene_, dir_, 1, &stop).status, "interrupted");
    history_ = slurp(dir_ / "history.csv");
  }
  // Resuming `dir_` with the scene (and overrides) throws CheckpointError
  // whose message holds `fragment`; history.csv is untouched.
  void expect_refused(const std::vector<std::string>& overrides, const std::string& fragment) {
    RunOptions o;
    o.quiet = true;
    Simulation sim(build_model(load_scene(scene_.string(), overrides)), o);
    try {
      sim.resume(dir_.string());
      ADD_FAILURE() << "resumed";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
    EXPECT_EQ(slurp(dir_ / "history.csv"), history_);
  }
  fs::path scene_, dir_;
  std::string history_;
};

TEST_F(CheckpointRefused, AnotherSceneByOverride) {
  expect_refused({"bodies.0.initial_velocity.2=-11.0"}, "of another scene");
}

TEST_F(CheckpointRefused, AnotherMesh) {
  expect_refused({"bodies.0.mesh.cells.0=4"}, "of another scene");
}

TEST_F(CheckpointRefused, Truncated) {
  const fs::path ck = dir_ / "checkpoint.bin";
  fs::resize_file(ck, fs::file_size(ck) - 40);
  expect_refused({}, "truncated");
}

TEST_F(CheckpointRefused, AnotherBuild) {
  // The build id follows the magic (8 bytes), the format (4) and its length (8).
  const fs::path ck = dir_ / "checkpoint.bin";
  std::string bytes = slurp(ck);
  bytes[20] = bytes[20] == 'x' ? 'y' : 'x';
  std::ofstream(ck, std::ios::binary) << bytes;
  expect_refused({}, "resumed only by the build that wrote it");
}

TEST_F(CheckpointRefused, NotACheckpoint) {
  std::ofstream(dir_ / "checkpoint.bin", std::ios::binary) << "not a checkpoint at all";
  expect_refused({}, "not an impact checkpoint");
}

TEST_F(CheckpointRefused, Missing) {
  fs::remove(dir_ / "checkpoint.bin");
  expect_refused({}, "no checkpoint there");
}

TEST_F(CheckpointRefused, HistoryCutShort) {
  fs::resize_file(dir_ / "history.csv", 10);
  history_ = slurp(dir_ / "history.csv");
  expect_refused({}, "history.csv");
}


// Erosion (README "Failure and erosion"): the live elements, the damage and
// the eroded sink are in the checkpoint, and the resumed run rebuilds the
// contact surfaces of the eroded bodies before the mortar integrals are
// read. A rigid ball through a plate (ball candidates and facets) and a
// punch into an eroding block (the body contact search, mortar); the
// interruptions fall while elements erode.
TEST(Checkpoint, ErosionBallAndPunch) {
  expect_resume_bitwise("erosion_ball", std::string(R"(
end_time: 16.0e-6
materials:
  al: {model: j2_plasticity, density: 2700, young: 70.0e9, poisson: 0.33, yield: 300.0e6, hardening: 500.0e6,
       failure: {model: plastic_strain, value: 0.3}}
  steel: {model: rigid, density: 7800}
bodies:
  - name: plate
    type: deformable
    material: al
    mesh: {generate: box, size: [0.012, 0.012, 0.001], cells: [16, 16, 2], origin: [-0.006, -0.006, -0.001]}
    element: hex8
  - name: ball
    type: rigid
    material: steel
    shape: {sphere: {center: [0, 0, 0.0030001], radius: 0.003}}
    initial_velocity: [20.0, 0, -400.0]
contacts:
  - {pair: [ball, plate], friction: 0.2}
boundary_conditions:
  - {nodes: {body: plate, group: xmin}, fix: [x, y, z]}
  - {nodes: {body: plate, group: xmax}, fix: [x, y, z]}
)") + kPlasticOutput + R"(
  checkpoint_interval: 5.3334e-6
  probes:
    - {body: plate, quantity: eroded}
    - {body: ball, quantity: velocity}
)");
  expect_resume_bitwise("erosion_punch", std::string(R"(
end_time: 9.0e-6
materials:
  al: {model: johnson_cook, density: 2700, young: 70.0e9, poisson: 0.33, A: 300.0e6, B: 400.0e6, n: 0.3, C: 0.01, m: 1.0, reference_strain_rate: 1.0, melt_temperature: 900, room_temperature: 293, specific_heat: 900, taylor_quinney: 0.9,
       failure: {model: johnson_cook, d1: 0.02, d2: 0.1, d3: -1.5, d4: 0.01, d5: 0.5}, erosion: {min_time_step: 1.0e-9}}
  steel: {model: elastic, density: 7800, young: 200.0e9, poisson: 0.3}
bodies:
  - name: base
    type: deformable
    material: al
    mesh: {generate: box, size: [0.008, 0.008, 0.002], cells: [8, 8, 4], origin: [-0.004, -0.004, -0.002]}
    element: hex8
  - name: punch
    type: deformable
    material: steel
    mesh: {generate: box, size: [0.003, 0.003, 0.003], cells: [3, 3, 3], origin: [-0.0015, -0.0015, 1.0e-6]}
    element: hex8
    initial_velocity: [0, 0, -300.0]
contacts:
  - {pair: [punch, base], friction: 0.1}
boundary_conditions:
  - {nodes: {body: base, group: zmin}, fix: [x, y, z]}
)") + kPlasticOutput + R"(
  checkpoint_interval: 3.0e-6
  probes:
    - {body: base, quantity: eroded}
    - {pair: [punch, base], quantity: normal_force}
)");
}

// A driven helix (issue 15): the rod nodes' orientations, spins and
// moments carry over a checkpoint, with the reaction probes of both ends
// (the moments of m_ext_old) and the rod frames.
TEST(Checkpoint, DrivenRodHelix) {
  expect_resume_bitwise("rod_helix", R"(
end_time: 2.0e-3
materials:
  nylon: {model: elastic, density: 1150, young: 3.0e9, poisson: 0.4}
bodies:
  - name: coil
    type: deformable
    material: nylon
    element: rod
    section: {radius: 1.0e-3}
    mesh: {generate: rod, helix: {radius: 0.01, pitch: 0.01, turns: 2, axis: z}, cells: 48}
    initial_angular_velocity: [0, 0, 5.0]
boundary_conditions:
  - nodes: {body: coil, group: start}
    fix: [x, y, z, rx, ry, rz]
  - nodes: {body: coil, group: end}
    angular_velocity: [0, 0, 30.0]
output:
  frames: 7
  history_interval: 1.0e-4
  checkpoint_interval: 6.6667e-4
  probes:
    - {nodes: {body: coil, group: start}, quantity: reaction}
    - {nodes: {body: coil, group: end}, quantity: reaction}
    - {body: coil, quantity: energy}
)");
}

}  // namespace
}  // namespace impact
