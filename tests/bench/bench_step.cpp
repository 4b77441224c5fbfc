// Benchmark (Google Benchmark; prints figures, asserts nothing): the wall
// time per element-cycle of the explicit step on an elastic and a
// neo-Hookean hex8 block against a plane, ~10k (n = 22) and ~100k (n = 46)
// elements, 1 and 2 threads, and the share of each stage of the step. Run:
//   ./build/release/tests/bench/bench_step
//   ./build/release/tests/bench/bench_step --benchmark_repetitions=3
//       (best of 3, as the driver before Google Benchmark: the _min rows of Time and elem_cycle)
//   ./build/release/tests/bench/bench_step --benchmark_filter=elastic --benchmark_min_time=0.1
// (Google Benchmark 1.7: --benchmark_min_time is in seconds, without a unit.)
//
// Each run builds the block once (cached), warms it up for 5 steps, then one
// iteration is one step, as many as --benchmark_min_time asks for (default
// 0.5 s). Time is wall-clock (TBB workers do the work). Columns:
//   Time         wall time per step
//   elem_cycle   wall time per element-cycle (a rate, inverted: 613ns = 0.613 us)
//   speedup      1-thread time / this time, for the same material and size
//                (the 1-thread run just before; absent when it was filtered out)
//   serial       (1 thread) the step's serial fraction: the share of the
//                step's wall time outside parallel loops
//                (model/parallel_region.hpp; the target <= 2%)
//   label        the share of each stage of the step (StepProfile), in %
// and hex8_kernel/n/kernel: the one-point hex8 kernel's scalar, portable and
// AVX2 builds on the elastic 97k block, 1 thread, with vs_scalar (the
// scalar build's time / this one's):
//   ./build/release/tests/bench/bench_step --benchmark_filter=hex8_kernel
// and rod_element/apart|together: one rod element's forces and stable step
// (see rod_element):
//   ./build/release/tests/bench/bench_step --benchmark_filter=rod_element
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <utility>

#include "elements/compute_internal_forces.hpp"
#include "elements/element_kernel.hpp"
#include "elements/rod.hpp"
#include "model/parallel_region.hpp"
#include "run/simulation.hpp"
#include "setup/build_model.hpp"

namespace {

using namespace impact;

SceneDef block(int n, const std::string& model) {
  SceneDef s;
  s.file = "bench";
  s.end_time = 1.0;  // never reached: the benchmark counts steps
  MaterialDef m;
  m.name = "al";
  m.model = model;
  m.density = 2700;
  m.young = 70e9;
  m.poisson = 0.33;
  s.materials.push_back(m);
  BodyDef b;
  b.name = "block";
  b.type = "deformable";
  b.material = "al";
  b.mesh.generate = "box";
  b.mesh.size = Vec3(0.1, 0.1, 0.1);
  b.mesh.cells = {n, n, n};
  b.element = "hex8";
  b.initial_velocity = Vec3(0, 0, -50);
  s.bodies.push_back(b);
  BodyDef w;
  w.name = "wall";
  w.type = "surface";
  w.shape.kind = "plane";
  w.shape.point = Vec3(0, 0, -1e-6);
  w.shape.normal = Vec3::UnitZ();
  s.bodies.push_back(w);
  ContactDef c;
  c.a = "block";
  c.b = "wall";
  c.mu1 = c.mu2 = 0.2;
  s.contacts.push_back(c);
  s.output.frames = 0;
  return s;
}

// Google Benchmark calls a benchmark several times while it sizes the
// iteration count: the model is built once per (material, n) and copied.
const Model& cached_model(const std::string& material, int n) {
  static std::map<std::pair<std::string, int>, Model> models;
  auto it = models.find({material, n});
  if (it == models.end())
    it = models.emplace(std::pair{material, n}, build_model(block(n, material))).first;
  return it->second;
}

// The last 1-thread seconds per element-cycle, per (material, n): the run
// that Google Benchmark reports is the last of the calls that size the
// iteration count (and, with repetitions, the last repetition).
std::map<std::pair<std::string, int>, double>& one_thread_last() {
  static std::map<std::pair<std::string, int>, double> last;
  return last;
}

void step_block(benchmark::State& state, const std::string& material) {
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  Simulation sim(cached_model(material, n), RunOptions{"", true, false, threads});
  for (int k = 0; k < 5; ++k) sim.step();
  const StepProfile before = sim.result().profile;
  const double elements = sim.model().element_count();

  // One thread: the time inside parallel loops is timed (the step's serial
  // fraction, model/parallel_region.hpp).
  ParallelRegion::enable(threads == 1);
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    if (!sim.step()) {
      state.SkipWithError(
          "the run stopped (unstable or at end_time): use a shorter --benchmark_min_time");
      break;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double inside = ParallelRegion::seconds_inside();
  ParallelRegion::enable(false);
  if (state.error_occurred()) return;
  if (threads == 1) state.counters["serial"] = 1 - inside / wall;

  const double cycles = elements * static_cast<double>(state.iterations());
  state.counters["elem_cycle"] =
      benchmark::Counter(cycles, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["elements"] = elements;
  const double per_cycle = wall / cycles;
  auto& one = one_thread_last();
  const auto key = std::pair{material, n};
  if (threads == 1) one[key] = per_cycle;
  if (one.count(key)) state.counters["speedup"] = one[key] / per_cycle;

  double share[StepProfile::kStages], total = 0;
  for (int s = 0; s < StepProfile::kStages; ++s) {
    share[s] = sim.result().profile.seconds[s] - before.seconds[s];
    total += share[s];
  }
  // Short names of StepProfile::kNames, in its order.
  static_assert(StepProfile::kStages == 8, "one short name per stage of StepProfile::kNames");
  static const char* const kShort[StepProfile::kStages] = {
      "forces", "loads", "predict", "detect", "solve", "energy", "output", "advance"};
  std::string label;
  for (int s = 0; s < StepProfile::kStages; ++s) {
    char part[40];
    std::snprintf(part, sizeof part, "%s%s %.1f%%", s ? " " : "", kShort[s],
                  total > 0 ? 100 * share[s] / total : 0.0);
    label += part;
  }
  state.SetLabel(label);
}

// The one-point hex8 kernel's builds on the same block (elastic, 1 thread):
// scalar (one lane: the old kernel's operations, element by element),
// portable (four lanes, the build's SSE2) and avx2 (four lanes, AVX2, where
// the processor has it). Counters: elem_cycle, and vs_scalar = the scalar
// run's time per element-cycle / this one's (the scalar run just before).
void kernel_block(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto kernel = static_cast<Hex8Kernel>(state.range(1));
  if (kernel == Hex8Kernel::avx2 && !kernel::avx2_supported()) {
    state.SkipWithError("this processor has no AVX2");
    return;
  }
  set_hex8_kernel(kernel);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
  Simulation sim(cached_model("elastic", n), RunOptions{"", true, false, 1});
  for (int k = 0; k < 5; ++k) sim.step();
  const double elements = sim.model().element_count();
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state)
    if (!sim.step()) {
      state.SkipWithError("the run stopped: use a shorter --benchmark_min_time");
      break;
    }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  state.SetLabel(hex8_kernel_name());
  set_hex8_kernel(Hex8Kernel::automatic);
  if (state.error_occurred()) return;
  const double cycles = elements * static_cast<double>(state.iterations());
  state.counters["elem_cycle"] =
      benchmark::Counter(cycles, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  static double scalar = 0;
  if (kernel == Hex8Kernel::scalar) scalar = wall / cycles;
  if (scalar > 0) state.counters["vs_scalar"] = scalar / (wall / cycles);
}

// One rod element's forces and stable step (elements/rod.hpp), on 1000
// deformed states (a 1 cm element of a 1 mm steel circle, stretched and
// sheared by up to 5%, each node turned by up to 0.5 rad): `together`,
// the step pass's element_forces(.., dt), the kinematics once; `apart`,
// element_forces then element_stable_step(.., f), the kinematics twice
// (the step pass before 2026-12-21). Column s_per_element: one element.
void rod_element(benchmark::State& state, bool together) {
  struct Case {
    rod::RodNode a, b;
  };
  static const std::vector<Case> cases = [] {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    auto turn = [&](double size) {
      const Vec3 w(u(rng), u(rng), u(rng));
      return rod::quat_exp(size * w);
    };
    std::vector<Case> out;
    for (int k = 0; k < 1000; ++k) {
      Case c;
      c.a.q = turn(0.5);
      c.b.x = 0.01 * Vec3(0.05 * u(rng), 0.05 * u(rng), 1 + 0.05 * u(rng));
      c.b.q = turn(0.5);
      out.push_back(c);
    }
    return out;
  }();
  const rod::RodSection sec = rod::RodSection::circle(0.001);
  const rod::RodStiffness k = rod::RodStiffness::from(2.1e11, 0.3, sec);
  const rod::RodReference ref{0.01, Vec3::Zero(), Vec3::Zero()};
  for (auto _ : state)
    for (const Case& c : cases) {
      double dt = 0;
      rod::RodForces f;
      if (together) {
        f = rod::element_forces(c.a, c.b, ref, k, sec, 7800, dt);
      } else {
        f = rod::element_forces(c.a, c.b, ref, k);
        dt = rod::element_stable_step(c.a, c.b, ref, k, sec, 7800, f);
      }
      benchmark::DoNotOptimize(f);
      benchmark::DoNotOptimize(dt);
    }
  state.counters["s_per_element"] = benchmark::Counter(
      static_cast<double>(cases.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The best of the repetitions (--benchmark_repetitions), as the driver
// before Google Benchmark printed.
double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

}  // namespace

int main(int argc, char** argv) {
  for (const char* material : {"elastic", "neo_hookean"}) {
    benchmark::RegisterBenchmark(material, step_block, std::string(material))
        ->ArgNames({"n", "threads"})
        ->Args({22, 1})
        ->Args({22, 2})
        ->Args({46, 1})
        ->Args({46, 2})
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond)
        ->ComputeStatistics("min", minimum);
  }
  benchmark::RegisterBenchmark("hex8_kernel", kernel_block)
      ->ArgNames({"n", "kernel"})
      ->Args({46, static_cast<int>(Hex8Kernel::scalar)})
      ->Args({46, static_cast<int>(Hex8Kernel::portable)})
      ->Args({46, static_cast<int>(Hex8Kernel::avx2)})
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond)
      ->ComputeStatistics("min", minimum);
  benchmark::RegisterBenchmark("rod_element/apart", rod_element, false)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("rod_element/together", rod_element, true)
      ->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
