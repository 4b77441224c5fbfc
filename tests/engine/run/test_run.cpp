// Whole runs through the command line: bitwise determinism across thread
// counts, an unstable run (cfl 1.2) stopped with a diagnostic, the initial
// overlap of two bodies, the reaction probes of a pulled bar.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/cli.hpp"
#include "study/measures.hpp"

namespace impact {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// An oblique, rotating, frictional impact: several element chunks (1,728
// hex8 > 128 per chunk) so that threads really split the work.
std::string scene_file() {
  const fs::path dir = fs::temp_directory_path() / "impact_run_tests";
  fs::create_directories(dir);
  const fs::path p = dir / "oblique.yaml";
  std::ofstream(p) << R"(
end_time: 20.0e-6
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.33}
bodies:
  - name: block
    type: deformable
    material: al
    mesh: {generate: box, size: [0.012, 0.012, 0.012], cells: [12, 12, 12], origin: [0, 0, 1.0e-6]}
    element: hex8
    initial_velocity: [20.0, 5.0, -40.0]
    initial_angular_velocity: [300.0, 0, 100.0]
  - name: ground
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0.1, 0, 1]}}
contacts:
  - {pair: [block, ground], friction: 0.3}
output:
  frames: 2
  history_interval: 1.0e-6
  probes:
    - {body: block, quantity: velocity}
    - {body: block, quantity: angular_velocity}
    - {pair: [block, ground], quantity: normal_force}
)";
  return p.string();
}

int run(const std::vector<std::string>& args, std::string* err_text = nullptr) {
  std::ostringstream out, err;
  const int code = cli_main(args, out, err);
  if (err_text) *err_text = err.str();
  return code;
}

// STYLE.md 5: results are bitwise the same for any thread count.
TEST(Run, HistoryIsBitwiseIdenticalForOneAndTwoThreads) {
  const std::string scene = scene_file();
  const fs::path base = fs::temp_directory_path() / "impact_run_tests";
  fs::remove_all(base / "t1");
  fs::remove_all(base / "t2");
  ASSERT_EQ(run({"run", scene, "--out", (base / "t1").string(), "--threads", "1", "--quiet"}), 0);
  ASSERT_EQ(run({"run", scene, "--out", (base / "t2").string(), "--threads", "2", "--quiet"}), 0);
  const std::string h1 = slurp(base / "t1" / "history.csv");
  const std::string h2 = slurp(base / "t2" / "history.csv");
  EXPECT_GT(h1.size(), 1000u);
  EXPECT_EQ(h1, h2);
  // The frames carry the state itself: byte-identical too.
  EXPECT_EQ(slurp(base / "t1" / "frames" / "block_000001.vtu"),
            slurp(base / "t2" / "frames" / "block_000001.vtu"));
}

// The same for the other 3D families on the same scene: tet4 (10,368 tets,
// 81 chunks) and hex8_full (8 points per element), threads splitting chunks.
TEST(Run, Tet4AndHex8FullAreBitwiseIdenticalForOneAndTwoThreads) {
  const std::string scene = scene_file();
  const fs::path base = fs::temp_directory_path() / "impact_run_tests";
  for (const std::string element : {"tet4", "hex8_full"}) {
    const fs::path d1 = base / (element + "_t1"), d2 = base / (element + "_t2");
    fs::remove_all(d1);
    fs::remove_all(d2);
    const std::vector<std::string> set{"--set", "bodies.0.element=" + element, "--set",
                                       "end_time=1.0e-5"};
    std::vector<std::string> a1{"run", scene, "--out", d1.string(), "--threads", "1", "--quiet"};
    std::vector<std::string> a2{"run", scene, "--out", d2.string(), "--threads", "2", "--quiet"};
    a1.insert(a1.end(), set.begin(), set.end());
    a2.insert(a2.end(), set.begin(), set.end());
    ASSERT_EQ(run(a1), 0) << element;
    ASSERT_EQ(run(a2), 0) << element;
    const std::string h1 = slurp(d1 / "history.csv"), h2 = slurp(d2 / "history.csv");
    EXPECT_GT(h1.size(), 500u) << element;
    EXPECT_EQ(h1, h2) << element;
    EXPECT_EQ(slurp(d1 / "frames" / "block_000001.vtu"), slurp(d2 / "frames" / "block_000001.vtu"))
        << element;
  }
}

// Results are bitwise the same for any thread count (STYLE.md 5) where the
// contact between bodies is parallel: the candidate queries in slices of
// slave nodes, the closest points per node, the coloured Gauss-Seidel
// sweeps, with a free rigid body in the solve. A block sliding on a
// deformable base (over 1,000 contacts, colours of more than 256), a
// rigid weight and a spinning rigid ball dropped on the same base.
TEST(RunContact, BodyContactIsBitwiseIdenticalForOneAndTwoThreads) {
  const fs::path dir = fs::temp_directory_path() / "impact_run_contact_tests";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path scene = dir / "blocks.yaml";
  std::ofstream(scene) << R"(
end_time: 4.0e-6
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.33}
  steel: {model: rigid, density: 7800}
bodies:
  - name: base
    type: deformable
    material: al
    mesh: {generate: box, size: [0.05, 0.05, 0.004], cells: [50, 50, 2], origin: [0, 0, -0.004]}
    element: hex8
  - name: block
    type: deformable
    material: al
    mesh: {generate: box, size: [0.035, 0.035, 0.002], cells: [37, 37, 1], origin: [0.002, 0.002, 1.0e-7]}
    element: hex8
    initial_velocity: [1.0, 0.5, -2.0]
  - name: weight
    type: rigid
    material: steel
    mesh: {generate: box, size: [0.008, 0.008, 0.004], cells: [4, 4, 2], origin: [0.04, 0.04, 1.0e-7]}
    initial_velocity: [0, -0.5, -3.0]
    initial_angular_velocity: [0, 0, 20.0]
  - name: ball
    type: rigid
    material: steel
    shape: {sphere: {center: [0.044, 0.01, 0.0030001], radius: 0.003}}
    initial_velocity: [1.0, 0, -3.0]
    initial_angular_velocity: [0, 100.0, 0]
contacts:
  - {pair: [block, base], friction: 0.3}
  - {pair: [weight, base], friction: 0.2}
  - {pair: [ball, base], friction: 0.2}
boundary_conditions:
  - {nodes: {body: base, box: [[-1, -1, -1], [1, 1, -0.004]]}, fix: [x, y, z]}
output:
  frames: 2
  history_interval: 2.0e-7
  probes:
    - {body: block, quantity: velocity}
    - {body: weight, quantity: angular_velocity}
    - {pair: [block, base], quantity: normal_force}
    - {pair: [weight, base], quantity: tangential_force}
    - {body: ball, quantity: angular_velocity}
    - {pair: [ball, base], quantity: tangential_force}
)";
  for (const char* threads : {"1", "2"}) {
    std::ostringstream out, err;
    ASSERT_EQ(cli_main({"run", scene.string(), "--out", (dir / threads).string(), "--threads", threads, "--quiet"},
                       out, err),
              0)
        << err.str();
  }
  const std::string h1 = slurp(dir / "1" / "history.csv"), h2 = slurp(dir / "2" / "history.csv");
  EXPECT_GT(h1.size(), 2000u);
  EXPECT_EQ(h1, h2);
  for (const char* frame :
       {"base_000001.vtu", "block_000001.vtu", "weight_000001.vtu", "ball_000001.vtu"})
    EXPECT_EQ(slurp(dir / "1" / "frames" / frame), slurp(dir / "2" / "frames" / frame)) << frame;
  // The contacts were there: both pairs pushed.
  EXPECT_NE(h1.find("block~base.fn"), std::string::npos);
}


// cfl 1.2 with allow_unstable: the run must stop with exit 3 and a
// diagnostic (stderr and summary.json), keep only finite frames, and not
// write the blown-up state.
TEST(Run, CflAboveOneIsDetectedAsUnstable) {
  const fs::path base = fs::temp_directory_path() / "impact_run_tests";
  const fs::path out = base / "unstable";
  fs::remove_all(out);
  std::string err;
  const int code = run({"run", scene_file(), "--out", out.string(), "--quiet", "--set",
                        "time_step.cfl=1.2", "--set", "time_step.allow_unstable=true", "--set",
                        "end_time=2.0e-4", "--set", "output.frames=200"},
                       &err);
  EXPECT_EQ(code, 3);
  EXPECT_NE(err.find("unstable"), std::string::npos) << err;
  EXPECT_NE(err.find("step"), std::string::npos) << err;
  const std::string summary = slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"unstable\""), std::string::npos);
  EXPECT_NE(summary.find("\"diagnostic\""), std::string::npos);
  // Every frame on disk is finite (VTK appended raw data: check the history
  // instead, which carries the same state): no nan/inf anywhere.
  const std::string hist = slurp(out / "history.csv");
  EXPECT_EQ(hist.find("nan"), std::string::npos);
  EXPECT_EQ(hist.find("inf"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "frames" / "block_000000.vtu"));
}


// Two meshed bodies overlapping at t = 0 (issue 14): refused at the
// contact with the nodes and the depth (exit 2, nothing written), run when
// the contact allows it; touching (a gap of 1 um) is not an overlap.
TEST(RunContact, OverlappingBodiesAreRefusedUnlessAllowed) {
  const fs::path dir = fs::temp_directory_path() / "impact_run_tests";
  fs::create_directories(dir);
  auto scene = [&](const std::string& z, bool allow) {
    const fs::path p = dir / "overlap.yaml";
    std::ofstream(p) << R"(
end_time: 2.0e-6
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.33}
bodies:
  - name: base
    type: deformable
    material: al
    mesh: {generate: box, size: [0.01, 0.01, 0.002], cells: [5, 5, 2], origin: [0, 0, -0.002]}
    element: hex8
  - name: punch
    type: deformable
    material: al
    mesh: {generate: box, size: [0.004, 0.004, 0.004], cells: [2, 2, 2], origin: [0.003, 0.003, )" +
                                z + R"(]}
    element: hex8
contacts:
  - {pair: [punch, base], friction: 0.1)" + (allow ? ", allow_initial_penetration: true" : "") +
                                R"(}
output:
  frames: 0
)";
    return p.string();
  };
  const fs::path out = dir / "overlap_out";
  fs::remove_all(out);
  std::string err;
  EXPECT_EQ(run({"run", scene("-5.0e-5", false), "--out", out.string(), "--quiet"}, &err), 2);
  // The finer surface's nodes (the first pass's slaves) are named first:
  // base's top nodes at x, y = 4 and 6 mm under the punch (its own 9
  // bottom nodes in base are the other direction's).
  EXPECT_NE(err.find("contacts.0: 4 nodes of body 'base' are inside 'punch' at t = 0, up to "
                     "5e-05 m deep"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run({"run", scene("-5.0e-5", true), "--out", out.string(), "--quiet"}, &err), 0) << err;
  EXPECT_EQ(run({"run", scene("1.0e-6", false), "--out", out.string(), "--quiet"}, &err), 0) << err;
}

}  // namespace
}  // namespace impact

namespace impact {
namespace {

// A steel bar (poisson 0: uniaxial, no lateral strain at the held ends)
// fixed at x = 0 and pulled at x = L by a velocity table, up and back to 0
// over 2T (T = 20 wave transits L / c, so the vibration left is ~1e-3 of
// the static state), then held: at rest the groups' reactions are -+ E A
// delta / L along x, within 1% (that vibration, and the hex8's exactness
// for a uniform strain leaves nothing else). No load across: fy, fz are
// round-off of the force (1e-9 of it); a solid has no moments, exactly 0.
TEST(Run, ReactionProbesOfAPulledBarBalanceItsTension) {
  const fs::path dir = fs::temp_directory_path() / "impact_run_tests";
  fs::create_directories(dir);
  const double E = 2.1e11, A = 1e-4, L = 0.1, v = 0.05, T = 4e-4;
  const fs::path p = dir / "pulled_bar.yaml";
  std::ofstream(p) << R"(
end_time: 1.0e-3
materials:
  steel: {model: elastic, density: 7800, young: 2.1e11, poisson: 0.0}
bodies:
  - name: bar
    type: deformable
    material: steel
    mesh: {generate: box, size: [0.1, 0.01, 0.01], cells: [10, 1, 1]}
    element: hex8
boundary_conditions:
  - {nodes: {body: bar, group: xmin}, fix: [x, y, z]}
  - nodes: {body: bar, group: xmax}
    motion: {table: [[0, 0, 0, 0], [4.0e-4, 0.05, 0, 0], [8.0e-4, 0, 0, 0]]}
output:
  frames: 0
  probes:
    - {nodes: {body: bar, group: xmin}, quantity: reaction}
    - {nodes: {body: bar, group: xmax}, quantity: reaction}
)";
  const fs::path out = dir / "pulled_bar";
  fs::remove_all(out);
  std::ostringstream o, e;
  ASSERT_EQ(cli_main({"run", p.string(), "--out", out.string(), "--quiet"}, o, e), 0) << e.str();
  const History h = read_history((out / "history.csv").string());
  const std::vector<double>& last = h.rows.back();
  auto at = [&](const std::string& c) {
    const int k = h.column(c);
    EXPECT_GE(k, 0) << c;
    return k >= 0 ? last[k] : 0.0;
  };
  const double F = E * A * (v * T) / L;  // delta = the table's area, v T
  std::printf("pulled bar: xmax fx %.6g N, xmin fx %.6g N; E A delta / L %.6g N\n",
              at("bar.xmax.fx"), at("bar.xmin.fx"), F);
  EXPECT_NEAR(at("bar.xmax.fx") / F, 1.0, 0.01);
  EXPECT_NEAR(at("bar.xmin.fx") / F, -1.0, 0.01);
  for (const char* g : {"xmin", "xmax"}) {
    for (const char* c : {"fy", "fz"})
      EXPECT_LT(std::abs(at(std::string("bar.") + g + "." + c)), 1e-9 * F) << g << c;
    for (const char* c : {"mx", "my", "mz"}) EXPECT_EQ(at(std::string("bar.") + g + "." + c), 0.0);
  }
}

}  // namespace
}  // namespace impact
