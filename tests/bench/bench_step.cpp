// Benchmark (prints figures, asserts nothing): time per element-cycle of the
// explicit step on an elastic hex8 block, ~10k and ~100k elements, 1 and 2
// threads, and the share of each stage of the step. Run:
//   ./build/release/tests/bench/bench_step [steps]
// Each configuration is warmed up for 5 steps, then timed over `steps`
// steps (default 100); figures are the best of 3 repetitions, and the ratio
// column compares with 1 thread measured in the same run.
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "run/simulation.hpp"
#include "setup/build_model.hpp"

namespace {

using namespace impact;

SceneDef block(int n, const std::string& model) {
  SceneDef s;
  s.file = "bench";
  s.end_time = 1.0;  // never reached: the driver counts steps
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

struct Figure {
  double us_per_element_cycle = 1e30;
  StepProfile profile;
};

Figure measure(int n, int threads, int steps, const std::string& model) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  Figure best;
  for (int rep = 0; rep < 3; ++rep) {
    Simulation sim(build_model(block(n, model)), RunOptions{"", true, false, threads});
    for (int k = 0; k < 5; ++k) sim.step();
    const StepProfile before = sim.result().profile;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) sim.step();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double us = wall * 1e6 / (double(sim.model().element_count()) * steps);
    if (us < best.us_per_element_cycle) {
      best.us_per_element_cycle = us;
      for (int s = 0; s < StepProfile::kStages; ++s)
        best.profile.seconds[s] = sim.result().profile.seconds[s] - before.seconds[s];
    }
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 100;
  std::printf("%-12s %9s %8s %14s %7s   stage shares (%%): forces loads predict detect solve energy output advance\n",
              "material", "elements", "threads", "us/elem-cycle", "ratio");
  for (const std::string model : {"elastic", "neo_hookean"}) {
    for (int n : {22, 46}) {
      double one = 0;
      for (int threads : {1, 2}) {
        const Figure f = measure(n, threads, steps, model);
        if (threads == 1) one = f.us_per_element_cycle;
        double total = 0;
        for (double s : f.profile.seconds) total += s;
        std::printf("%-12s %9d %8d %14.4f %7.2f  ", model.c_str(), n * n * n, threads,
                    f.us_per_element_cycle, one / f.us_per_element_cycle);
        for (double s : f.profile.seconds) std::printf(" %5.1f", 100 * s / total);
        std::printf("\n");
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
