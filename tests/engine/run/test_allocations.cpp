// The step allocates nothing once it is running: every buffer lives in the
// model or in the stage objects and keeps its capacity. Global operator new
// is replaced by a counter; a run's steps 11..20 (counted from the on_step
// call of step 10 to that of step 20, so whole steps, outputs included: a
// history row every step) must make zero heap allocations. Scenes: a node
// set against an analytic plane with friction, two deformable bodies with
// friction (FCL candidates, two passes, mortar), penalty contact, a rigid
// ball, and the element families (hex8_full, tet4, quad4 axisymmetric J2). Allocations made
// by TBB's scheduler do not go through operator new and are not seen.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>
#include <vector>

#include "run/simulation.hpp"
#include "scene/scene_loader.hpp"
#include "setup/build_model.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

// Under AddressSanitizer (the sanitizer pass of run_tests.sh) the counter is
// left out: ASan has its own operator new, and a library that allocates
// through it (FCL's new[]) would be freed through ours. The tests skip there;
// the release pass runs them.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kCounting = false;
#else
constexpr bool kCounting = true;
void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed))
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  if (g_counting.load(std::memory_order_relaxed))
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
#endif

namespace impact {
namespace {

namespace fs = std::filesystem;

// Heap allocations over steps 11..20 of `scene` (YAML text), outputs written
// to a temporary directory with a history row every step.
long allocations_in_steps(const std::string& name, const std::string& scene) {
  if (!kCounting) return 0;
  const fs::path dir = fs::temp_directory_path() / ("impact_alloc_" + name);
  fs::create_directories(dir);
  const fs::path file = dir / "scene.yaml";
  std::ofstream(file) << scene;
  SceneDef def = load_scene(file.string(), {"output.frames=0", "output.history_interval=1.0e-12"});
  Simulation sim(build_model(def), RunOptions{.out_dir = (dir / "out").string(), .quiet = true});
  long during = -1;
  int active_at_10 = 0, active_at_20 = 0;
  // Active contacts of every pair (the penalty pairs' too).
  auto active = [](const Simulation& s) {
    int n = 0;
    for (const ContactPair& p : s.model().contacts) n += p.active;
    return n;
  };
  sim.on_step = [&](const Simulation& s) {
    if (s.times().step == 10) {
      active_at_10 = active(s);
      g_allocations = 0;
      g_counting = true;
    } else if (s.times().step == 20) {
      g_counting = false;
      during = g_allocations.load();
      active_at_20 = active(s);
    }
  };
  const RunResult r = sim.run();
  g_counting = false;
  EXPECT_EQ(r.status, "completed") << r.diagnostic;
  EXPECT_GT(r.steps, 20) << "the scene must run past step 20";
  // The window must see contact (a contact scene whose contacts come later
  // would count nothing of the contact stages).
  EXPECT_GT(active_at_10, 0) << name;
  EXPECT_GT(active_at_20, 0) << name;
  std::error_code ec;
  fs::remove_all(dir, ec);
  return during;
}

const char* kBlockOnPlane = R"(
end_time: 4.0e-6
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.33}
bodies:
  - name: block
    type: deformable
    material: al
    mesh: {generate: box, size: [0.012, 0.012, 0.012], cells: [12, 12, 12], origin: [0, 0, 1.0e-8]}
    initial_velocity: [20.0, 5.0, -40.0]
    initial_angular_velocity: [300.0, 0, 100.0]
  - name: ground
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0.1, 0, 1]}}
contacts:
  - {pair: [block, ground], friction: 0.3}
output:
  probes:
    - {body: block, quantity: velocity}
    - {body: block, quantity: angular_velocity}
    - {body: block, quantity: bbox}
    - {body: block, quantity: energy}
    - {pair: [block, ground], quantity: normal_force}
)";

// Two blocks pressed together and sliding: the body-contact search, both
// passes, mortar weights and the coupled Gauss-Seidel solve.
const char* kBlockOnBlock = R"(
end_time: 4.0e-6
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.33}
bodies:
  - name: lower
    type: deformable
    material: al
    mesh: {generate: box, size: [0.01, 0.01, 0.004], cells: [10, 10, 4], origin: [0, 0, 0]}
  - name: upper
    type: deformable
    material: al
    mesh: {generate: box, size: [0.008, 0.008, 0.004], cells: [9, 9, 4], origin: [0.001, 0.001, 0.00400001]}
    initial_velocity: [2.0, 0, -5.0]
contacts:
  - {pair: [upper, lower], friction: 0.2}
boundary_conditions:
  - {nodes: {body: lower, group: zmin}, fix: [x, y, z]}
output:
  probes:
    - {pair: [upper, lower], quantity: tangential_force}
)";

TEST(Allocations, NoneInTheStepAgainstAnAnalyticSurface) {
  if (!kCounting) GTEST_SKIP() << "no allocation counter under AddressSanitizer";
  EXPECT_EQ(allocations_in_steps("plane", kBlockOnPlane), 0);
}

TEST(Allocations, NoneInTheStepBetweenTwoBodies) {
  if (!kCounting) GTEST_SKIP() << "no allocation counter under AddressSanitizer";
  EXPECT_EQ(allocations_in_steps("bodies", kBlockOnBlock), 0);
}

TEST(Allocations, NoneInTheStepWithPenaltyContact) {
  if (!kCounting) GTEST_SKIP() << "no allocation counter under AddressSanitizer";
  std::string s = kBlockOnBlock;
  s.replace(s.find("friction: 0.2}"), 14, "friction: 0.2, method: penalty}");
  EXPECT_EQ(allocations_in_steps("penalty", s), 0);
}

// A rigid ball on a slab: the ball pair kind (the slab's nodes on the
// sphere, the centre on the slab's facets), the lever arm in W.
TEST(Allocations, NoneInTheStepOfARigidBallOnASlab) {
  if (!kCounting) GTEST_SKIP() << "no allocation counter under AddressSanitizer";
  const char* ball = R"(
end_time: 1.0e-5
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.3}
  steel: {model: rigid, density: 7800}
bodies:
  - name: slab
    type: deformable
    material: al
    mesh: {generate: box, size: [0.02, 0.02, 0.005], cells: [10, 10, 3], origin: [0, 0, 0]}
  - name: ball
    type: rigid
    material: steel
    shape: {sphere: {center: [0.0103, 0.0097, 0.0100001], radius: 0.005}}
    initial_velocity: [1.0, 0.5, -20.0]
    initial_angular_velocity: [0, 300, 100]
contacts:
  - {pair: [ball, slab], friction: 0.3}
output:
  probes:
    - {body: ball, quantity: angular_velocity}
)";
  EXPECT_EQ(allocations_in_steps("ball", ball), 0);
}

TEST(Allocations, NoneInTheStepOfEachElementFamily) {
  if (!kCounting) GTEST_SKIP() << "no allocation counter under AddressSanitizer";
  for (const char* element : {"hex8_full", "tet4"}) {
    std::string s = kBlockOnPlane;
    s.replace(s.find("    initial_velocity"), 0, std::string("    element: ") + element + "\n");
    EXPECT_EQ(allocations_in_steps(element, s), 0) << element;
  }
  const std::string axi = R"(
dimension: axisymmetric
end_time: 4.0e-6
materials:
  cu: {model: j2_plasticity, density: 8930, young: 117.0e9, poisson: 0.35, yield: 400.0e6}
bodies:
  - name: bar
    type: deformable
    material: cu
    mesh: {generate: rectangle, size: [0.0032, 0.0324], cells: [8, 80], origin: [0, 1.0e-8]}
    initial_velocity: [0, -227.0]
  - name: wall
    type: surface
    shape: {plane: {point: [0, 0], normal: [0, 1]}}
contacts:
  - {pair: [bar, wall]}
output:
  probes:
    - {body: bar, quantity: bbox}
)";
  EXPECT_EQ(allocations_in_steps("axisymmetric", axi), 0);
}

}  // namespace
}  // namespace impact
