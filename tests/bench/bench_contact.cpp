// Benchmark (prints figures, asserts nothing): the cost of contact per step
// against the element loop, detection and solve apart, on the default demo's
// cylinder impact (analytic plane) and on a block sliding on a block with
// about 10k contact nodes (FCL candidates, two-pass, Gauss-Seidel), 1 and 2
// threads. Run:  ./build/release/tests/bench/bench_contact [steps]
// Each case first runs until contact is established, then times `steps`
// steps (default 50); per-step milliseconds from the run's StepProfile.
#include <tbb/global_control.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "scene/scene_loader.hpp"
#include "run/simulation.hpp"
#include "setup/build_model.hpp"

namespace {

using namespace impact;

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

void measure(const std::string& name, const std::string& scene, int warm, int steps) {
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    Simulation sim(build_model(load_scene(scene)), RunOptions{"", true, false, threads});
    for (int k = 0; k < warm; ++k) sim.step();
    const StepProfile before = sim.result().profile;
    int active = 0, sweeps = 0;
    for (int k = 0; k < steps; ++k) {
      sim.step();
      active = std::max(active, sim.contact_stats().active);
      sweeps = std::max(sweeps, sim.contact_stats().sweeps);
    }
    const auto& a = before.seconds;
    const auto& b = sim.result().profile.seconds;
    auto ms = [&](int stage) { return (b[stage] - a[stage]) * 1e3 / steps; };
    double total = 0;
    for (int s = 0; s < StepProfile::kStages; ++s) total += (b[s] - a[s]) * 1e3 / steps;
    std::printf("%-14s %7d %9d %3d   %8.3f %8.3f %8.3f %8.3f   %5.1f%%  %6d\n", name.c_str(),
                sim.model().element_count(), active, threads, ms(0), ms(3), ms(4), total,
                100 * (ms(3) + ms(4)) / total, sweeps);
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 50;
  const auto dir = std::filesystem::temp_directory_path() / "impact_bench";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "blocks.yaml") << kBlocks;
  std::printf("%-14s %7s %9s %3s   %8s %8s %8s %8s   %6s  %6s\n", "scene", "elems", "contacts",
              "thr", "elem ms", "detect", "solve", "step ms", "contact", "sweeps");
#ifdef IMPACT_SOURCE_DIR
  // The default demo: the cylinder reaches the plane after ~1 us (~15 steps).
  measure("cylinder", std::string(IMPACT_SOURCE_DIR) + "/demos/cylinder_oblique.yaml", 60, steps);
#endif
  measure("block-on-block", (dir / "blocks.yaml").string(), 5, steps);
  return 0;
}
