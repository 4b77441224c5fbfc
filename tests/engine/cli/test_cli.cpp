// Over 500 lines: every bad input the contract names, each a small test on
// one base scene (the usage, --help, check and a short run besides).
// cli_main(), the whole command line called in-process (SCENE.md "Command
// line", "Outputs", exit status): bad input of every kind the contract names
// returns 2 with "FILE:LINE: KEY: what" (or "--set KEY: what") on err and
// writes nothing; usage errors return 2 with the usage; --help lists every
// option; check describes demos/bar/bar.yaml and writes nothing; a short run
// of it writes history.csv, summary.json and the frames as SCENE.md says
// (summary.json's exact text: tests/engine/output/test_write_outputs.cpp).
//
// Bad scenes are variants of one small valid scene (kBase), written to a
// temporary directory; the expected line is looked up in the scene text
// (line_with) so that each assertion says which line it means.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_fixture.hpp"
#include "model/model.hpp"
#include "run/simulation.hpp"
#include "scene/scene_loader.hpp"
#include "setup/build_model.hpp"

namespace impact {
namespace {

namespace fs = std::filesystem;

using namespace cli_test;  // the fixture is this file's vocabulary

// The base scene itself runs: the bad variants below fail for the one
// change each makes, not for something else in kBase.
TEST(CliBadInput, BaseSceneIsValid) {
  TempDir dir;
  const std::string file = (dir.path() / "base.yaml").string();
  std::ofstream(file) << replaced(kBase, "SCENE_OUT", (dir.path() / "scene_out").string());
  const Outcome r = cli({"check", file});
  EXPECT_EQ(r.code, 0) << r.err;
}

// ------------------------------------------------------------ unknown keys

TEST(CliBadInput, UnknownTopLevelKey) {
  BadRun b;
  const std::string scene = replaced(kBase, "dimension: 3d\n", "dimension: 3d\ncolour: red\n");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "colour:"), "colour"));
  EXPECT_NE(b.r.err.find("unknown key"), std::string::npos) << b.r.err;
}

TEST(CliBadInput, UnknownNestedKeyInMaterial) {
  BadRun b;
  const std::string scene = replaced(kBase, "    poisson: 0.3\n", "    poisson: 0.3\n    colour: grey\n");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "colour:"), "materials.al.colour"));
  EXPECT_NE(b.r.err.find("unknown key"), std::string::npos) << b.r.err;
}

TEST(CliBadInput, UnknownNestedKeyInMesh) {
  BadRun b;
  const std::string scene = replaced(kBase, "      generate: box\n", "      generate: box\n      sise: 1\n");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "sise:"), "bodies.0.mesh.sise"));
  EXPECT_NE(b.r.err.find("unknown key"), std::string::npos) << b.r.err;
}

// An eos (README.md, contract additions): only on a plastic model, with
// its values checked, like any other key.
TEST(CliBadInput, EosOnAnElasticMaterial) {
  BadRun b;
  const std::string scene =
      replaced(kBase, "    poisson: 0.3\n",
               "    poisson: 0.3\n    eos: {model: mie_gruneisen, c0: 5350, s: 1.34, gamma0: 2.0}\n");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "eos:"), "materials.al.eos"));
  EXPECT_NE(b.r.err.find("model 'elastic' cannot take an eos"), std::string::npos) << b.r.err;
}

TEST(CliBadInput, EosBadValueAndUnknownKey) {
  const std::string plastic = replaced(
      kBase, "    model: elastic\n", "    model: j2_plasticity\n    yield: 300.0e6\n");
  const std::string eos = "    eos: {model: mie_gruneisen, c0: -5350, s: 1.34, gamma0: 2.0}\n";
  {
    BadRun b;
    const std::string scene = replaced(plastic, "    poisson: 0.3\n", "    poisson: 0.3\n" + eos);
    run_bad(b, scene);
    EXPECT_BAD_INPUT(b, located(b, line_with(scene, "eos:"), "materials.al.eos.c0"));
    EXPECT_NE(
        b.r.err.find("must be in (0, 100000] m/s (the fastest, diamond's, is 12 km/s), got -5350"),
        std::string::npos)
        << b.r.err;
  }
  {
    BadRun b;
    const std::string scene = replaced(plastic, "    poisson: 0.3\n",
                                       "    poisson: 0.3\n" + replaced(eos, "c0: -5350", "c: 5350"));
    run_bad(b, scene);
    EXPECT_BAD_INPUT(b, located(b, line_with(scene, "eos:"), "materials.al.eos.c"));
    EXPECT_NE(b.r.err.find("unknown key for eos (expected one of: model, c0, s, gamma0)"),
              std::string::npos)
        << b.r.err;
  }
}

// ---------------------------------------------------------- missing key

TEST(CliBadInput, MissingEndTime) {
  BadRun b;
  const std::string scene = replaced(kBase, "end_time: 1.0e-6\n", "");
  run_bad(b, scene);
  // Located where the key would go: the root map, which starts on line 1.
  EXPECT_BAD_INPUT(b, located(b, 1, "end_time"));
  EXPECT_NE(b.r.err.find("missing required key"), std::string::npos) << b.r.err;
}

// ------------------------------------------------------------- wrong type

TEST(CliBadInput, StringWhereNumberExpected) {
  BadRun b;
  const std::string scene = replaced(kBase, "density: 2700", "density: heavy");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "density: heavy"), "materials.al.density"));
  EXPECT_NE(b.r.err.find("expected a number"), std::string::npos) << b.r.err;
}

TEST(CliBadInput, StringWhereEndTimeExpected) {
  BadRun b;
  const std::string scene = replaced(kBase, "end_time: 1.0e-6", "end_time: soon");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "end_time: soon"), "end_time"));
  EXPECT_NE(b.r.err.find("expected a number"), std::string::npos) << b.r.err;
}

// ------------------------------------------------------------ out of range

TEST(CliBadInput, PoissonAboveHalf) {
  BadRun b;
  const std::string scene = replaced(kBase, "poisson: 0.3", "poisson: 0.6");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "poisson: 0.6"), "materials.al.poisson"));
  EXPECT_NE(b.r.err.find("0.6"), std::string::npos) << "the message shows the value: " << b.r.err;
}

TEST(CliBadInput, NegativeDensity) {
  BadRun b;
  const std::string scene = replaced(kBase, "density: 2700", "density: -2700");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "density: -2700"), "materials.al.density"));
  EXPECT_NE(b.r.err.find("-2700"), std::string::npos) << "the message shows the value: " << b.r.err;
}

TEST(CliBadInput, CflAboveOneWithoutAllowUnstable) {
  BadRun b;
  const std::string scene = replaced(kBase, "cfl: 0.9", "cfl: 1.2");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "cfl: 1.2"), "time_step.cfl"));
  EXPECT_NE(b.r.err.find("allow_unstable"), std::string::npos) << "names the way out: " << b.r.err;
}

TEST(CliBadInput, NegativeFrames) {
  BadRun b;
  const std::string scene = replaced(kBase, "frames: 2", "frames: -1");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "frames: -1"), "output.frames"));
}

// ----------------------------------------------------------- unknown names

TEST(CliBadInput, UnknownMaterialInBody) {
  BadRun b;
  const std::string scene = replaced(kBase, "material: al", "material: steel");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "material: steel"), "bodies.0.material"));
  EXPECT_NE(b.r.err.find("'steel'"), std::string::npos) << b.r.err;
}

TEST(CliBadInput, UnknownBodyInContactPair) {
  BadRun b;
  const std::string scene = replaced(kBase, "pair: [bar, wall]", "pair: [bar, floor]");
  run_bad(b, scene);
  // The second item of the pair: contacts.0.pair.1, on the pair's line.
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "pair: [bar, floor]"), "contacts.0.pair.1"));
  EXPECT_NE(b.r.err.find("'floor'"), std::string::npos) << b.r.err;
}

// ------------------------------------------------------------ syntax, file

TEST(CliBadInput, YamlSyntaxError) {
  BadRun b;
  // "a: b: c" is not YAML: a plain scalar cannot hold ": " (illegal map value).
  const std::string scene = replaced(kBase, "end_time: 1.0e-6", "end_time: 1.0e-6: 2.0e-6");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, b.file + ":" + std::to_string(line_with(scene, "end_time:")) + ":");
  EXPECT_NE(b.r.err.find("YAML syntax error"), std::string::npos) << b.r.err;
}

TEST(CliBadInput, MissingSceneFile) {
  TempDir dir;
  const std::string file = (dir.path() / "nowhere.yaml").string();
  const Outcome r = cli({"run", file, "--out", (dir.path() / "out").string(), "--quiet"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << "names the file: " << r.err;
  EXPECT_TRUE(dir.entries().empty()) << "nothing written";
}

// ------------------------------------------------------------------ --set

TEST(CliBadInput, SetPathNoSuchItem) {
  BadRun b;
  run_bad(b, kBase, {"--set", "bodies.5.name=x"});
  EXPECT_BAD_INPUT(b, "--set bodies.5.name:");
  EXPECT_NE(b.r.err.find("no such item"), std::string::npos) << b.r.err;
}

TEST(CliBadInput, SetPathUnknownKey) {
  BadRun b;
  run_bad(b, kBase, {"--set", "time_step.cfll=0.5"});
  EXPECT_BAD_INPUT(b, "--set time_step.cfll:");
  EXPECT_NE(b.r.err.find("unknown key"), std::string::npos) << b.r.err;
}

TEST(CliBadInput, SetPathThroughScalar) {
  BadRun b;
  run_bad(b, kBase, {"--set", "end_time.x=1"});
  EXPECT_BAD_INPUT(b, "--set end_time.x:");
}

TEST(CliBadInput, SetValueWrongType) {
  BadRun b;
  run_bad(b, kBase, {"--set", "end_time=abc"});
  EXPECT_BAD_INPUT(b, "--set end_time:");
  EXPECT_NE(b.r.err.find("expected a number"), std::string::npos) << b.r.err;
}

TEST(CliBadInput, SetValueOutOfRange) {
  BadRun b;
  run_bad(b, kBase, {"--set", "materials.al.poisson=0.6"});
  EXPECT_BAD_INPUT(b, "--set materials.al.poisson:");
}

// ------------------------------------------------------ the element families

// tet4 with an hourglass model: refused at the hourglass key (the element has
// no hourglass modes; an accepted model would be silently ignored).
TEST(CliBadInput, HourglassForTet4) {
  BadRun b;
  const std::string scene = replaced(kBase, "    element: hex8\n",
                                     "    element: tet4\n    hourglass: {model: viscous}\n");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "hourglass:"), "bodies.0.hourglass"));
  EXPECT_NE(b.r.err.find("no hourglass modes"), std::string::npos) << b.r.err;
}

// tri3 is 2D: refused in this 3d scene at the element key.
TEST(CliBadInput, Tri3InA3dScene) {
  BadRun b;
  const std::string scene = replaced(kBase, "    element: hex8\n", "    element: tri3\n");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "element: tri3"), "bodies.0.element"));
  EXPECT_NE(b.r.err.find("2D element"), std::string::npos) << b.r.err;
}

// A cylinder is generated as hex8 only (SCENE.md): tet4 refused at the
// element key.
TEST(CliBadInput, CylinderAsTet4) {
  BadRun b;
  const std::string scene =
      replaced(replaced(kBase, "    element: hex8\n", "    element: tet4\n"),
               "generate: box\n      size: [0.01, 0.01, 0.04]\n      cells: [1, 1, 4]",
               "generate: cylinder\n      radius: 0.01\n      length: 0.04\n      cells: {radial: 2, axial: 4}");
  run_bad(b, scene);
  EXPECT_EQ(b.r.code, 2) << b.r.err;
  EXPECT_NE(b.r.err.find(located(b, line_with(scene, "element: tet4"), "bodies.0.element")),
            std::string::npos)
      << b.r.err;
}

// --------------------------------------------- found when the model is built

TEST(CliBadInput, BoundaryBoxSelectsNoNodes) {
  BadRun b;
  const std::string scene =
      replaced(kBase, "box: [[-1, -1, 0.039], [1, 1, 1]]", "box: [[1, 1, 1], [2, 2, 2]]");
  run_bad(b, scene);
  // The node selection, located at its key's line ("  - nodes:").
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "- nodes:"), "boundary_conditions.0.nodes"));
  EXPECT_NE(b.r.err.find("selects no nodes"), std::string::npos) << b.r.err;
}

// A rigid ball meets deformable bodies and surfaces; against another rigid
// body (or itself) it has no contact search: said at the pair's line.
TEST(CliBadInput, RigidBallAgainstARigidBody) {
  const std::string scene = R"(end_time: 1.0e-5
time_step: {fixed: 1.0e-6}
materials:
  steel: {model: rigid, density: 7800}
bodies:
  - name: ball
    type: rigid
    material: steel
    shape: {sphere: {center: [0, 0, 0.02], radius: 0.01}}
  - name: block
    type: rigid
    material: steel
    mesh: {generate: box, size: [0.01, 0.01, 0.01], cells: [1, 1, 1]}
contacts:
  - {pair: [ball, block]}
output: {dir: SCENE_OUT}
)";
  BadRun b;
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "- {pair: [ball, block]}"), "contacts.0"));
  EXPECT_NE(b.r.err.find("contact between two rigid bodies"), std::string::npos) << b.r.err;
  BadRun self;
  run_bad(self, replaced(scene, "[ball, block]", "[ball, ball]"));
  EXPECT_BAD_INPUT(self, "a rigid ball has no self-contact");
}

TEST(CliBadInput, FixedStepAboveStableStep) {
  BadRun b;
  // kBase's elements are 10 mm cubes of aluminium (nu = 0.3, dilatational
  // speed about 5.9 km/s): a stable step of at most h / c = 1.7e-6 s, so
  // 1e-5 s is six times above it.
  const std::string scene = replaced(kBase, "  cfl: 0.9\n", "  fixed: 1.0e-5\n");
  run_bad(b, scene);
  // The line of the key named, "fixed: 1.0e-5" (not of "time_step:").
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "fixed: 1.0e-5"), "time_step.fixed"));
  EXPECT_NE(b.r.err.find("allow_unstable"), std::string::npos) << "names the way out: " << b.r.err;
}

// The same refusal for a step given on the command line: the value is the
// override's, so the message names "--set time_step.fixed", not a line.
TEST(CliBadInput, FixedStepAboveStableStepBySet) {
  BadRun b;
  const std::string scene = replaced(kBase, "  cfl: 0.9\n", "  allow_unstable: false\n");
  run_bad(b, scene, {"--set", "time_step.fixed=1.0e-5"});
  EXPECT_BAD_INPUT(b, "--set time_step.fixed:");
  EXPECT_NE(b.r.err.find("allow_unstable"), std::string::npos) << "names the way out: " << b.r.err;
}

// -------------------------------------------------------------- usage errors

void expect_usage_error(const std::vector<std::string>& args, const std::string& needle) {
  const Outcome r = cli(args);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("usage"), std::string::npos) << "usage shown: " << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "expected '" << needle << "' in:\n" << r.err;
}

TEST(CliUsage, NoCommand) { expect_usage_error({}, "no command"); }

TEST(CliUsage, UnknownCommand) { expect_usage_error({"fly", kBarScene}, "'fly'"); }

TEST(CliUsage, UnknownOption) {
  TempDir dir;
  expect_usage_error({"run", kBarScene, "--out", (dir.path() / "out").string(), "--bogus"},
                     "'--bogus'");
  EXPECT_TRUE(dir.entries().empty()) << "nothing written";
}

TEST(CliUsage, ThreadsZero) {
  TempDir dir;
  expect_usage_error({"run", kBarScene, "--out", (dir.path() / "out").string(), "--threads", "0"},
                     "--threads");
  EXPECT_TRUE(dir.entries().empty()) << "nothing written";
}

TEST(CliUsage, ThreadsNotANumber) {
  TempDir dir;
  expect_usage_error(
      {"run", kBarScene, "--out", (dir.path() / "out").string(), "--threads", "abc"}, "'abc'");
  EXPECT_TRUE(dir.entries().empty()) << "nothing written";
}

TEST(CliUsage, RunWithoutScene) { expect_usage_error({"run", "--quiet"}, "no scene"); }

// ------------------------------------------------------------------- --help

void expect_help(const std::vector<std::string>& args) {
  const Outcome r = cli(args);
  EXPECT_EQ(r.code, 0) << r.err;
  for (const char* opt : {"--out", "--threads", "--set", "--quiet"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt << " missing from:\n" << r.out;
}

TEST(CliHelp, TopLevelHelp) { expect_help({"--help"}); }

TEST(CliHelp, RunHelp) { expect_help({"run", "--help"}); }

// -------------------------------------------------------------------- check

// Runs `check` from an empty working directory (bar.yaml's output.dir is
// relative) and restores the working directory.
TEST(CliCheck, DescribesBarAndWritesNothing) {
  TempDir dir;
  const fs::path before = fs::current_path();
  fs::current_path(dir.path());
  const Outcome r = cli({"check", kBarScene});
  fs::current_path(before);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(dir.entries().empty()) << "check wrote into the working directory";

  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(elements\s+(\d+), nodes (\d+))"))) << r.out;
  EXPECT_EQ(std::stol(m[1]), 100) << "bar.yaml: cells [1, 1, 100]";
  EXPECT_EQ(std::stol(m[2]), 2 * 2 * 101) << "hex8 box 1 x 1 x 100: 2 x 2 x 101 nodes";

  // The stable step, against the engine's own, and against the element size:
  // with nu = 0 the dilatational speed is sqrt(E / rho); no hex8 step may
  // exceed its shortest edge h = 1 mm over it, and a sound one is not below
  // a third of that (a generous bound: a bar element's is near h / c).
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(stable step ([0-9.eE+-]+) s)"))) << r.out;
  const double dt_printed = std::stod(m[1]);
  const SceneDef def = load_scene(kBarScene);
  const Simulation sim(build_model(def));
  // Printed with 4 significant digits: relative 1e-3 covers the rounding.
  EXPECT_NEAR(dt_printed, sim.stable_step(), 1e-3 * sim.stable_step());
  const double h_over_c = 1e-3 / std::sqrt(70.0e9 / 2700.0);
  EXPECT_LE(sim.stable_step(), h_over_c * (1 + 1e-9)) << "rounding only";
  EXPECT_GE(sim.stable_step(), h_over_c / 3);

  ASSERT_TRUE(std::regex_search(
      r.out, m,
      std::regex(R"(steps\s+at least about (\d+) to end_time .* \(end_time / the first step: a )"
                 R"(lower bound, the step falls as elements distort\))")))
      << r.out;
  const long steps = std::stol(m[1]);
  const double dt_used = def.time_step.cfl * sim.stable_step();
  EXPECT_EQ(steps, static_cast<long>(std::ceil(def.end_time / dt_used)));
  EXPECT_GT(steps, 0);

  // The rest of what a user checks before a long run (issue 5): the
  // material's wave speed (sqrt(E / rho) = 5092 m/s with nu = 0, printed to
  // 4 digits), the body with its element type, the contact pair and its
  // method, the element that sets the step, memory and a wall-time estimate.
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(wave speed ([0-9.]+) m/s)"))) << r.out;
  EXPECT_NEAR(std::stod(m[1]), std::sqrt(70.0e9 / 2700.0), 1.0);
  EXPECT_NE(r.out.find("bar: deformable, 100 hex8, 404 nodes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bar~wall: bipotential, friction 0"), std::string::npos) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(stable step [0-9.eE+-]+ s \(element \d+ of body 'bar')")))
      << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(memory about [0-9.]+ MiB)"))) << r.out;
  ASSERT_TRUE(
      std::regex_search(r.out, m, std::regex(R"(wall time\s+at least about ([0-9.eE+-]+) s)")))
      << r.out;
  EXPECT_GT(std::stod(m[1]), 0.0);
}

// check --ranks N (issue 17, engine/ranks/): the bar's 100 hex8 in a row
// divide between two ranks at one cross-section, the 2 x 2 nodes of one
// plane shared, 50 elements each (METIS balances within its 1.03, and a
// path's best cut is one plane); its corners there: each rank receives the
// other's 4 corner forces at those nodes, 8 x 48 bytes a step. More ranks
// than elements: exit 2, named.
TEST(CliCheck, RanksPrintsThePartition) {
  const Outcome r = cli({"check", kBarScene, "--ranks", "2"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("ranks      2 (METIS"), std::string::npos) << r.out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(rank 0: (\d+) elements)"))) << r.out;
  const long e0 = std::stol(m[1]);
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(rank 1: (\d+) elements)"))) << r.out;
  EXPECT_EQ(e0 + std::stol(m[1]), 100);
  EXPECT_NEAR(e0, 50, 1.5);  // METIS's 3% of the mean, rounded to whole elements
  EXPECT_NE(r.out.find("shared nodes 4, faces cut 1,"), std::string::npos) << r.out;
  const Outcome bad = cli({"check", kBarScene, "--ranks", "101"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--ranks 101: 101 ranks for 100 elements"), std::string::npos) << bad.err;
}

// A material's hypoelastic update is named (engine/setup/materials.cpp).
TEST(CliCheck, NamesTheHypoelasticUpdate) {
  const Outcome r =
      cli({"check", kBarScene, "--set", "materials.aluminium.formulation=hypoelastic"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("aluminium: elastic (hypoelastic update), density 2700"), std::string::npos)
      << r.out;
}

// impact run started by an MPI launcher (here its variable alone): in a
// build without MPI refused before it reads the scene; in one with MPI,
// whose MPI then counts this process alone (a launcher of another MPI),
// refused too. Nothing written: each process would run the whole scene
// into the same outputs.
TEST(CliCheck, RunUnderAnMpiLauncherIsRefused) {
  TempDir dir;
  ::setenv("OMPI_COMM_WORLD_SIZE", "2", 1);
  const Outcome r = cli({"run", kBarScene, "--out", (dir.path() / "out").string(), "--quiet"});
  ::unsetenv("OMPI_COMM_WORLD_SIZE");
  EXPECT_EQ(r.code, 2);
#ifdef IMPACT_MPI
  EXPECT_NE(r.err.find("started as one of 2 MPI processes, but MPI counts 1"), std::string::npos)
      << r.err;
#else
  EXPECT_NE(r.err.find("started as one of 2 MPI processes, but this impact is built without MPI"),
            std::string::npos)
      << r.err;
#endif
  EXPECT_TRUE(dir.entries().empty());
}

// check on the shock demo names the eos and prints the EOS's own
// dilatational speed at rest, sqrt((rho0 c0^2 + 4/3 mu) / rho0) = 4690 m/s
// for its copper (mu = E / (2 (1 + nu)) = 43.3 GPa), not Hencky's 4586.
TEST(CliCheck, DescribesTheEosOfTheShockDemo) {
  const Outcome r =
      cli({"check", std::string(IMPACT_SOURCE_DIR) + "/demos/shock/plate_impact.yaml"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("copper: j2_plasticity with eos mie_gruneisen (c0 3940 m/s, s 1.49, "
                       "gamma0 2)"),
            std::string::npos)
      << r.out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(wave speed ([0-9.]+) m/s)"))) << r.out;
  const double mu = 117.0e9 / (2 * 1.35);
  EXPECT_NEAR(std::stod(m[1]), std::sqrt((8930.0 * 3940 * 3940 + 4.0 / 3.0 * mu) / 8930.0), 1.0);
}

// ---------------------------------------------------------------- a short run

TEST(CliRun, ShortBarRunWritesTheContractOutputs) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  const Outcome r = cli({"run", kBarScene, "--set", "end_time=5.0e-6", "--out", out.string(),
                         "--threads", "1", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;

  // history.csv: the SCENE.md base columns, then the probes of bar.yaml in
  // their order (velocity, bbox, normal_force).
  const std::string history = slurp(out / "history.csv");
  std::vector<std::string> lines = split(history, '\n');
  ASSERT_GE(lines.size(), 3u) << history;
  EXPECT_EQ(lines[0],
            "time,step,dt,kinetic,internal,hourglass,contact_work,friction_dissipation,"
            "external_work,energy_error,"
            "bar.vx,bar.vy,bar.vz,"
            "bar.xmin,bar.xmax,bar.ymin,bar.ymax,bar.zmin,bar.zmax,"
            "bar~wall.fn");
  const std::size_t columns = split(lines[0], ',').size();
  for (std::size_t k = 1; k < lines.size(); ++k)
    EXPECT_EQ(split(lines[k], ',').size(), columns) << "row " << k << ": " << lines[k];
  const double t_first = std::stod(split(lines[1], ',')[0]);
  const std::vector<std::string> last = split(lines.back(), ',');
  const double t_last = std::stod(last[0]);
  EXPECT_EQ(t_first, 0.0) << "the first row is at t = 0 exactly";
  // The engine clamps the last step onto end_time, and 5e-6 prints exactly
  // in %.9g: relative 1e-12 is only the slack of the clamp's comparison.
  EXPECT_NEAR(t_last, 5.0e-6, 1e-12 * 5.0e-6);
  // history_interval 2e-7 over 5e-6: a row at every multiple, 0 to 5e-6
  // (26), each at the first step at or past it.
  EXPECT_GE(lines.size() - 1, 26u);

  // summary.json: every key SCENE.md lists.
  const std::string summary = slurp(out / "summary.json");
  for (const char* key : {"title", "status", "steps", "final_time", "wall_seconds", "elements",
                          "nodes", "threads", "us_per_element_cycle", "energy_error",
                          "max_abs_energy_error", "dt_min", "dt_max", "profile"}) {
    // Appends rather than "a" + b: GCC 12 warns falsely (-Wrestrict, PR105651).
    std::string quoted = "\"";
    quoted.append(key).append("\":");
    EXPECT_NE(summary.find(quoted), std::string::npos) << key << " missing from:\n" << summary;
  }
  EXPECT_NE(summary.find("\"status\": \"completed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"elements\": 100,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"nodes\": 404,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"threads\": 1,"), std::string::npos) << summary;
  std::string steps_entry = "\"steps\": ";
  steps_entry.append(last[1]).append(",");
  EXPECT_NE(summary.find(steps_entry), std::string::npos)
      << "steps equals the step of the last history row (" << last[1] << "):\n" << summary;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(summary, m, std::regex(R"("final_time": ([0-9.eE+-]+))")));
  // Written as the shortest round-trip text of the clamped time.
  EXPECT_NEAR(std::stod(m[1]), 5.0e-6, 1e-12 * 5.0e-6);

  // Frames: the first frame of bar and its collection.
  EXPECT_TRUE(fs::is_regular_file(out / "frames" / "bar_000000.vtu"));
  EXPECT_GT(fs::file_size(out / "frames" / "bar_000000.vtu"), 0u);
  EXPECT_TRUE(fs::is_regular_file(out / "bar.pvd"));
  EXPECT_NE(slurp(out / "bar.pvd").find("frames/bar_000000.vtu"), std::string::npos);
}

}  // namespace
}  // namespace impact
