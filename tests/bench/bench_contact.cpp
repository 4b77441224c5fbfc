// Benchmark (Google Benchmark; prints figures, asserts nothing): the cost of
// contact per step against the element loop, detection and solve apart, on
// the default demo's cylinder impact (analytic plane) and on a block sliding
// on a block with about 10k contact nodes (FCL candidates, two-pass,
// Gauss-Seidel), 1 and 2 threads. Run:
//   ./build/release/tests/bench/bench_contact
//   ./build/release/tests/bench/bench_contact --benchmark_filter=block --benchmark_repetitions=3
//
// Each run first steps until contact is established (60 steps for the
// cylinder, which reaches the plane after about 15; 5 for the blocks, which
// start in contact), then times the next 50 steps, one iteration each: a
// fixed window (--benchmark_min_time does not apply), because the cost of
// contact changes as the impact goes on (the warm-started Gauss-Seidel
// needs fewer sweeps after the first steps), so a window sized by the
// machine's speed would measure another part of the impact on another
// machine. Time is wall-clock. Columns:
//   Time          wall time per step
//   contact_pct   detection + solve, in % of the step (the StepProfile's stages)
//   contacts      the most contacts active in one timed step
//   sweeps        the most Gauss-Seidel sweeps in one timed step
//   serial        (1 thread) the step's serial fraction: the share of its
//                 wall time outside parallel loops (model/parallel_region.hpp)
//   label         ms per step of the element loop, detection, solve and all stages
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>

#include "model/parallel_region.hpp"
#include "run/simulation.hpp"
#include "scene/scene_loader.hpp"
#include "setup/build_model.hpp"

namespace {

using namespace impact;

constexpr int kTimedSteps = 50;

const char* kBlocks = R"(
end_time: 1.0
gravity: [0, 0, -9.81]
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.33}
bodies:
  - name: base
    type: deformable
    material: al
    mesh: {generate: box, size: [0.12, 0.12, 0.004], cells: [120, 120, 2], origin: [-0.01, -0.01, -0.004]}
    element: hex8
  - name: block
    type: deformable
    material: al
    mesh: {generate: box, size: [0.1, 0.1, 0.002], cells: [99, 99, 1], origin: [0, 0, 1.0e-7]}
    element: hex8
    initial_velocity: [1.0, 0, -0.5]
contacts:
  - {pair: [block, base], friction: 0.3}
boundary_conditions:
  - {nodes: {body: base, box: [[-1, -1, -1], [1, 1, -0.004]]}, fix: [x, y, z]}
output: {frames: 0}
)";

// The blocks' scene file, written once into the temporary directory.
std::string blocks_scene() {
  static const std::string path = [] {
    const auto dir = std::filesystem::temp_directory_path() / "impact_bench";
    std::filesystem::create_directories(dir);
    const auto file = dir / "blocks.yaml";
    std::ofstream out(file);
    out << kBlocks;
    out.close();
    if (!out) throw std::runtime_error("bench_contact: cannot write " + file.string());
    return file.string();
  }();
  return path;
}

// Google Benchmark calls a benchmark several times while it sizes the
// iteration count: each scene is loaded and built once, then copied.
const Model& cached_model(const std::string& scene) {
  static std::map<std::string, Model> models;
  auto it = models.find(scene);
  if (it == models.end()) it = models.emplace(scene, build_model(load_scene(scene))).first;
  return it->second;
}

void contact_steps(benchmark::State& state, const std::string& scene, int warm) {
  const int threads = static_cast<int>(state.range(0));
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  Simulation sim(cached_model(scene), RunOptions{"", true, false, threads});
  for (int k = 0; k < warm; ++k) sim.step();
  const StepProfile before = sim.result().profile;
  int active = 0, sweeps = 0;
  ParallelRegion::enable(threads == 1);  // the serial fraction, one thread
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    if (!sim.step()) {
      state.SkipWithError("the run stopped (unstable or at end_time) within the timed steps");
      break;
    }
    active = std::max(active, sim.contact_stats().active);
    sweeps = std::max(sweeps, sim.contact_stats().sweeps);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double inside = ParallelRegion::seconds_inside();
  ParallelRegion::enable(false);
  if (state.error_occurred()) return;
  if (threads == 1) state.counters["serial"] = 1 - inside / wall;

  const auto& a = before.seconds;
  const auto& b = sim.result().profile.seconds;
  const double steps = static_cast<double>(state.iterations());
  auto ms = [&](int stage) { return (b[stage] - a[stage]) * 1e3 / steps; };
  double total = 0;
  for (int s = 0; s < StepProfile::kStages; ++s) total += ms(s);
  // Stages 0, 3 and 4 of StepProfile::kNames.
  const double elem = ms(0), detect = ms(3), solve = ms(4);
  state.counters["contact_pct"] = total > 0 ? 100 * (detect + solve) / total : 0.0;
  state.counters["contacts"] = active;
  state.counters["sweeps"] = sweeps;
  state.counters["elements"] = sim.model().element_count();
  char label[96];
  std::snprintf(label, sizeof label, "ms/step: elem %.3f detect %.3f solve %.3f step %.3f", elem,
                detect, solve, total);
  state.SetLabel(label);
}

}  // namespace

int main(int argc, char** argv) {
#ifdef IMPACT_SOURCE_DIR
  // The default demo: the cylinder reaches the plane after ~1 us (~15 steps).
  benchmark::RegisterBenchmark("cylinder", contact_steps,
                               std::string(IMPACT_SOURCE_DIR) + "/demos/cylinder_oblique.yaml", 60)
      ->ArgName("threads")
      ->DenseRange(1, 2)
      ->Iterations(kTimedSteps)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
#endif
  benchmark::RegisterBenchmark("block-on-block", contact_steps, blocks_scene(), 5)
      ->ArgName("threads")
      ->DenseRange(1, 2)
      ->Iterations(kTimedSteps)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
