// Benchmark (Google Benchmark; prints figures, asserts nothing): the cost of
// contact per step against the element loop, detection and solve apart, on
// the default demo's cylinder impact (analytic plane) and on a block sliding
// on a block with about 10k contact nodes (FCL candidates, two-pass,
// Gauss-Seidel), 1 and 2 threads; rod self-contact (the plectoneme demo);
// and the local law with anisotropic W alone (see local_law). Run:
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
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "contact/contact_laws.hpp"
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

// The local law with anisotropic W alone: the same 1000 contacts solved by
// bipotential_iteration (from r = 0, as a first sweep) and by
// bipotential_cases. Half are a rod section's W (two rod nodes of unit
// mass and radius, each turned by the tangential impulse at its lever arm:
// condition ~ 5), half a rigid ball's (contact_laws.hpp's lever arm,
// condition 3.5); mu 0.1 to 0.5; q at random, closing (q_n < 0) in 3 of 4.
// Column s_per_solve: the time of one local solve.
struct LocalCase {
  Vec3 q, n;
  Mat3 W;
  double mu;
};

const std::vector<LocalCase>& local_cases() {
  static const std::vector<LocalCase> cases = [] {
    std::mt19937 rng(11);
    std::normal_distribution<double> g;
    auto unit = [&] { return Vec3(g(rng), g(rng), g(rng)).normalized(); };
    std::vector<LocalCase> out;
    for (int k = 0; k < 1000; ++k) {
      LocalCase c;
      c.n = unit();
      if (k % 2 == 0) {
        const Vec3 axis = unit();
        const Mat3 inv_inertia = 4 * Mat3::Identity() - 2 * axis * axis.transpose();
        c.W = 2 * Mat3::Identity() - cross_matrix(-c.n) * inv_inertia * cross_matrix(-c.n) -
              cross_matrix(c.n) * inv_inertia * cross_matrix(c.n);
      } else {
        c.W = Mat3::Zero();
        add_rigid_body_flexibility(c.W, 1.0, -c.n, 1.0, Mat3::Identity() / 0.4);
      }
      c.mu = 0.1 * (1 + k % 5);
      c.q = Vec3(g(rng), g(rng), g(rng));
      if (k % 4 != 0 && c.q.dot(c.n) > 0) c.q -= 2 * c.q.dot(c.n) * c.n;
      out.push_back(c);
    }
    return out;
  }();
  return cases;
}

void local_law(benchmark::State& state, bool by_cases) {
  const std::vector<LocalCase>& cases = local_cases();
  for (auto _ : state)
    for (const LocalCase& c : cases) {
      Vec3 r = Vec3::Zero();
      if (by_cases) {
        if (!bipotential_cases(c.q, c.n, c.W, c.mu, r))
          r = bipotential_iteration(c.q, c.n, c.W, c.mu, Vec3::Zero()).r;
      } else {
        r = bipotential_iteration(c.q, c.n, c.W, c.mu, Vec3::Zero()).r;
      }
      benchmark::DoNotOptimize(r);
    }
  state.counters["s_per_solve"] = benchmark::Counter(
      static_cast<double>(cases.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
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
#ifdef IMPACT_SOURCE_DIR
  // Rod self-contact (demos/rods/plectoneme.yaml): the twisted arch has
  // touched itself at 1.13 s (86k steps); timed from 1.3 s, 2000 steps.
  benchmark::RegisterBenchmark("plectoneme", contact_steps,
                               std::string(IMPACT_SOURCE_DIR) + "/demos/rods/plectoneme.yaml",
                               100000)
      ->ArgName("threads")
      ->DenseRange(1, 1)
      ->Iterations(2000)
      ->UseRealTime()
      ->Unit(benchmark::kMicrosecond);
#endif
  benchmark::RegisterBenchmark("local-law/iteration", local_law, false)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("local-law/cases", local_law, true)->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
