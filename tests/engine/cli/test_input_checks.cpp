// The input checks of issue 14 that the reliability tests do not cover
// (defects 3, 9, 10 and 12's leftovers), through cli_main() in process: a
// bad input is exit 2 with FILE:LINE: KEY and the accepted range or the
// reason, and nothing written. Each test failed before its fix (the comment
// above it says how).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "cli/cli_fixture.hpp"
#include "model/step_types.hpp"
#include "setup/memory_estimate.hpp"

#ifndef IMPACT_BINARY
#error "IMPACT_BINARY must be defined (tests/engine/CMakeLists.txt)"
#endif

namespace impact {
namespace {

using namespace cli_test;  // the fixture is this file's vocabulary

// kBase with a rigid ball (its own body, no contact) for the radius cases.
const std::string kWithBall = replaced(kBase, "  - name: wall\n",
                                       "  - name: ball\n"
                                       "    type: rigid\n"
                                       "    material: al\n"
                                       "    shape:\n"
                                       "      sphere:\n"
                                       "        center: [0.5, 0, 0.5]\n"
                                       "        radius: 0.01\n"
                                       "  - name: wall\n");

// The bad-input contract for `scene`: exit 2 at the line holding `needle`
// and at `key`, with `message` in the text, nothing written.
void expect_refused(const std::string& scene, const std::string& needle, const std::string& key,
                    const std::string& message) {
  BadRun b;
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, needle), key) + " " + message);
}

// ---------------------------------------- defect 9: physical ranges at load

// The cases of the issue. Before the fix the radii, the gravity and the
// hourglass coefficient were accepted and the run ended "unstable at step 0"
// (exit 3, files written); the density and young ended in "bad.yaml: no
// element gives a stable step", without line or key.
TEST(CliRanges, BallRadius) {
  expect_refused(replaced(kWithBall, "radius: 0.01", "radius: 1.0e-300"), "radius: 1.0e-300",
                 "bodies.1.shape.sphere.radius",
                 "must be in [1e-09, 1e+06] m (from 1 nm to 1000 km), got 1.0e-300");
  expect_refused(replaced(kWithBall, "radius: 0.01", "radius: 1.0e200"), "radius: 1.0e200",
                 "bodies.1.shape.sphere.radius",
                 "must be in [1e-09, 1e+06] m (from 1 nm to 1000 km), got 1.0e200");
}

// The magnitude is computed without overflow (a plain norm of 1e300 is inf).
TEST(CliRanges, Gravity) {
  expect_refused(replaced(kBase, "output:\n", "gravity: [0, 0, -1.0e300]\noutput:\n"),
                 "gravity:", "gravity",
                 "magnitude must be in [0, 1e+08] m/s^2 (up to 1e7 g), got 1e+300");
}

TEST(CliRanges, HourglassCoefficient) {
  expect_refused(
      replaced(kBase, "    element: hex8\n",
               "    element: hex8\n    hourglass: {model: viscous, coefficient: 1.0e10}\n"),
      "coefficient: 1.0e10", "bodies.0.hourglass.coefficient",
      "must be in [0, 1] (0.05 to 0.15 in practice; above 1 unstable), got 1.0e10");
}

TEST(CliRanges, DensityAndYoung) {
  expect_refused(replaced(kBase, "density: 2700", "density: 4.9e-324"),
                 "density:", "materials.al.density",
                 "must be in [0.001, 1e+08] kg/m^3 (from below any gas to 1e8), got 4.9e-324");
  expect_refused(
      replaced(kBase, "young: 70.0e9", "young: 1.0e308"), "young:", "materials.al.young",
      "must be in [1, 1e+13] Pa (from 1 Pa to ten times diamond's modulus), got 1.0e308");
}

// A velocity of 1e300 m/s (each component finite) and a yield stress above
// young. Before the fix: accepted (the velocity gave a non-finite energy at
// step 0, exit 3; the yield ran as an elastic bar).
TEST(CliRanges, VelocityAndYieldAboveYoung) {
  expect_refused(
      replaced(kBase, "initial_velocity: [0, 0, -10.0]", "initial_velocity: [0, 0, -1.0e300]"),
      "initial_velocity:", "bodies.0.initial_velocity",
      "magnitude must be in [0, 100000] m/s (up to 100 km/s, above meteoroid impacts), "
      "got 1e+300");
  const std::string j2 =
      replaced(kBase, "    model: elastic\n", "    model: j2_plasticity\n    yield: 1.0e11\n");
  expect_refused(j2, "yield:", "materials.al.yield",
                 "must be at most young (7e+10 Pa; a yield strain above 1 is not a solid's), got "
                 "1.0e11");
}

// The bounds themselves are accepted (closed ranges): the control that the
// check is a range and not a refusal of everything unusual.
TEST(CliRanges, BoundsAreAccepted) {
  BadRun b;
  std::string scene =
      replaced(kBase, "    element: hex8\n",
               "    element: hex8\n    hourglass: {model: viscous, coefficient: 1}\n");
  scene = replaced(scene, "output:\n", "gravity: [0, 0, -1.0e8]\noutput:\n");
  run_bad(b, scene, {"--set", "end_time=1e-7"});
  EXPECT_EQ(b.r.code, 0) << b.r.err;
}

// ---------------------------------- defect 3: bounded reads, memory estimates

// A character device as the scene: before the fix the loader read /dev/zero
// without end (memory grew until the allocation failed: "out of memory while
// building the model" after 2 GB under ulimit -v, without it the machine's
// 23 GB). Now refused before reading; the 1 s bound is a hang's test, the
// refusal takes milliseconds.
TEST(CliLimits, DevZeroAsTheScene) {
  const auto t0 = std::chrono::steady_clock::now();
  const Outcome r = cli({"check", "/dev/zero"});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err,
            "impact: /dev/zero: not a regular file (a character device); a scene is a YAML file\n");
  EXPECT_LT(seconds, 1.0);
}

// A scene file past the 16 MiB cap (a valid scene followed by 17 MiB of
// comments) is refused without being parsed; before the fix it was read
// whole and run.
TEST(CliLimits, SceneFileLargerThanTheCap) {
  BadRun b;
  std::string big = kBase;
  const std::string comment = "# " + std::string(97, 'x') + "\n";  // 100 bytes
  big.reserve(big.size() + 17 * (1 << 20) + 100);
  while (big.size() < 17u * (1 << 20)) big += comment;
  run_bad(b, big);
  EXPECT_BAD_INPUT(b, b.file + ": larger than 16 MiB, not a scene file");
}

// A mesh.file that is a device: before the fix /dev/zero (through a link
// named zero.msh) was opened and read as an empty file ("the file is
// empty"), and a FIFO would block. Now refused at the key, as not a file.
TEST(CliLimits, MeshFileThatIsADevice) {
  BadRun b;
  fs::create_symlink("/dev/zero", b.dir.path() / "zero.msh");
  const std::string scene = replaced(kBase,
                                     "generate: box\n      size: [0.01, 0.01, 0.04]\n      cells: "
                                     "[1, 1, 4]\n      origin: [0, 0, 1.0e-7]",
                                     "file: zero.msh");
  run_bad(b, replaced(scene,
                      "  - nodes:\n      body: bar\n      box: [[-1, -1, 0.039], [1, 1, 1]]\n    "
                      "fix: [x, y]\n",
                      ""));
  EXPECT_EQ(b.r.code, 2) << b.r.err;
  EXPECT_NE(b.r.err.find(located(b, line_with(scene, "file: zero.msh"), "bodies.0.mesh.file") +
                         " " + (b.dir.path() / "zero.msh").string() +
                         " is not a regular file (a device, a pipe or a socket), not a mesh file"),
            std::string::npos)
      << b.r.err;
  EXPECT_FALSE(fs::exists(b.dir.path() / "out"));
}

// kBase's bar as an N^3 box.
std::string box_of(int n) {
  const std::string c = std::to_string(n);
  return replaced(kBase, "cells: [1, 1, 4]", "cells: [" + c + ", " + c + ", " + c + "]");
}

// The issue's 440^3 box: refused at the mesh key from its cells, before
// any allocation (well under a second), with the estimate and this
// machine's memory. The estimate: 440^3 = 85 184 000 hex8 and 441^3 =
// 85 766 121 nodes at 802 and 540 bytes (memory_estimate.hpp) are 107 GiB,
// plus a ContactPoint per node for the bar-wall pair. Before the fix the
// box passed the size check and was generated (about 45 GB: the allocation
// failed, or the kernel killed the process).
TEST(CliMemory, BoxLargerThanMemoryRefusedAtLoad) {
  const double body = kNodeBytes * 85766121 + element_bytes(ElementType::hex8, 1, false) * 85184000;
  const double total = body + static_cast<double>(sizeof(ContactPoint)) * 85766121;
  if (machine_memory_bytes() >= total) GTEST_SKIP() << "this machine holds 440^3 hex8";
  BadRun b;
  const std::string scene = box_of(440);
  const auto t0 = std::chrono::steady_clock::now();
  run_bad(b, scene);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "    mesh:"), "bodies.0.mesh") +
                          " the model needs about " + memory_text(total) +
                          " (this body: 85184000 hex8 elements and 85766121 nodes, " +
                          memory_text(body) + "), more than this machine's memory (" +
                          memory_text(machine_memory_bytes()) + "); give fewer cells");
  EXPECT_EQ(memory_text(body), "107 GiB");
}

// 1200^3 (1.7e9 hex8, 2.5 TiB by the estimate): refused on any machine.
TEST(CliMemory, BoxOfTerabytesRefusedAnywhere) {
  const double nodes = 1201.0 * 1201 * 1201, elements = 1200.0 * 1200 * 1200;
  const double total =
      kNodeBytes * nodes + element_bytes(ElementType::hex8, 1, false) * elements +
      static_cast<double>(sizeof(ContactPoint)) * nodes;
  BadRun b;
  run_bad(b, box_of(1200));
  EXPECT_BAD_INPUT(b, "bodies.0.mesh: the model needs about " + memory_text(total) +
                          " (this body: 1728000000 hex8 elements and 1732323601 nodes");
  EXPECT_TRUE(memory_text(total).ends_with(" TiB")) << memory_text(total);
}

// A legacy .vtk whose POINTS line declares 2e9 points (48 GB of doubles)
// in a 200-byte file: refused from the declared count before VTK reads it.
// Before the fix VTK allocated for it (exit 2 only through the catch of
// std::bad_alloc, or a process the kernel killed where 48 GB could be
// reserved).
TEST(CliMemory, VtkDeclaringTooManyPoints) {
  BadRun b;
  std::ofstream(b.dir.path() / "big.vtk") << "# vtk DataFile Version 3.0\nbig\nASCII\n"
                                             "DATASET UNSTRUCTURED_GRID\n"
                                             "POINTS 2000000000 double\n0 0 0\n";
  const std::string scene = replaced(kBase,
                                     "generate: box\n      size: [0.01, 0.01, 0.04]\n      cells: "
                                     "[1, 1, 4]\n      origin: [0, 0, 1.0e-7]",
                                     "file: big.vtk");
  run_bad(b, replaced(scene,
                      "  - nodes:\n      body: bar\n      box: [[-1, -1, 0.039], [1, 1, 1]]\n    "
                      "fix: [x, y]\n",
                      ""));
  EXPECT_EQ(b.r.code, 2) << b.r.err;
  EXPECT_NE(b.r.err.find(located(b, line_with(scene, "    mesh:"), "bodies.0.mesh") + " " +
                         (b.dir.path() / "big.vtk").string() + ": the model needs about "),
            std::string::npos)
      << b.r.err;
  EXPECT_FALSE(fs::exists(b.dir.path() / "out"));
  EXPECT_NE(b.r.err.find("and 2000000000 nodes"), std::string::npos) << b.r.err;
}

// `scene` (SCENE_OUT -> DIR/scene_out) as DIR/base.yaml.
std::string write_scene(const TempDir& dir, const std::string& scene) {
  const std::string file = (dir.path() / "base.yaml").string();
  std::ofstream(file) << replaced(scene, "SCENE_OUT", (dir.path() / "scene_out").string());
  return file;
}

// The peak resident size of the impact binary on `scene`, in bytes.
double peak_bytes(const TempDir& dir, const std::string& scene) {
  const std::string file = (dir.path() / "peak.yaml").string();
  std::ofstream(file) << replaced(scene, "SCENE_OUT", (dir.path() / "peak_out").string());
  const pid_t pid = fork();
  if (pid == 0) {
    execl(IMPACT_BINARY, IMPACT_BINARY, "run", file.c_str(), "--quiet", "--threads", "1", "--set",
          "end_time=1e-9", "--set", "output.frames=0", static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage use{};
  EXPECT_EQ(wait4(pid, &status, 0, &use), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
  return use.ru_maxrss * 1024.0;  // ru_maxrss is in KiB on Linux
}

// The estimate that build_model() refuses by, against the peak of a real
// run: a 64^3 box (274 625 nodes, 262 144 hex8) less the peak of the
// 1 x 1 x 4 bar (the binary, its libraries, TBB). No contact pair: the
// estimate counts a pair's reserved contacts, which only become resident
// as nodes touch. Within 15%: the constants were measured on such boxes
// (memory_estimate.hpp, within 5% there); the allocator's rounding and the
// thread stacks vary from machine to machine.
TEST(CliMemory, EstimateAgreesWithThePeakOfARun) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine change the peak";
#endif
  TempDir dir;
  const std::string no_contact =
      replaced(kBase, "contacts:\n  - pair: [bar, wall]\n    friction: 0.0\n", "");
  const double base = peak_bytes(dir, no_contact);
  const double peak =
      peak_bytes(dir, replaced(no_contact, "cells: [1, 1, 4]", "cells: [64, 64, 64]")) - base;
  const double estimate = kNodeBytes * 274625 + element_bytes(ElementType::hex8, 1, false) * 262144;
  EXPECT_NEAR(peak / estimate, 1.0, 0.15) << "peak " << peak << " B, estimate " << estimate << " B";
}

// ------------------------------------ defect 10: initial penetration, energy

// A plate with a rigid ball placed into it (a 5 mm overlap): the plate's
// 10 x 10 x 2 box has its top at z = 0 and a node every 10 mm, so the ball
// of radius 10 mm centred 5 mm above the top holds exactly one node, (0, 0,
// 0), 5 mm deep, node 5 + 11 x 5 + 121 x 2 = 302. The node (0, 0, -0.005)
// lies on the sphere (|x - c| = R, within the 1e-8 m tolerance). Before
// the fix the run completed (contact work -1788 J against 20 J of kinetic
// energy in the issue's version of it).
const std::string kBallInPlate = R"(end_time: 1.0e-5
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.3}
  steel: {model: rigid, density: 7800}
bodies:
  - name: plate
    type: deformable
    material: al
    mesh: {generate: box, size: [0.1, 0.1, 0.01], cells: [10, 10, 2], origin: [-0.05, -0.05, -0.01]}
  - name: ball
    type: rigid
    material: steel
    shape: {sphere: {center: [0, 0, 0.005], radius: 0.01}}
    initial_velocity: [0, 0, -10]
contacts:
  - pair: [plate, ball]
boundary_conditions:
  - nodes: {body: plate, box: [[-1, -1, -1], [1, 1, -0.0099]]}
    fix: [x, y, z]
output:
  dir: SCENE_OUT
  frames: 2
)";

TEST(CliPenetration, RigidBallInsideAPlate) {
  expect_refused(kBallInPlate, "  - pair: [plate, ball]", "contacts.0",
                 "1 node of body 'plate' is inside 'ball' at t = 0, up to 0.005 m deep (node 302 "
                 "at (0, 0, 0)); the tolerance is 1e-08 m (1e-6 of the size): place the bodies "
                 "apart, or give the contact allow_initial_penetration: true to run it so");
}

// kBase's bar 1 mm below the wall's plane: its 4 bottom nodes (the 1 x 1
// cross-section's corners) at z = -1 mm; the tolerance is 1e-6 of the
// bar's diagonal, sqrt(0.01^2 + 0.01^2 + 0.04^2) = 0.04243 m.
TEST(CliPenetration, BarBelowAPlane) {
  expect_refused(replaced(kBase, "origin: [0, 0, 1.0e-7]", "origin: [0, 0, -1.0e-3]"),
                 "  - pair: [bar, wall]", "contacts.0",
                 "4 nodes of body 'bar' are inside 'wall' at t = 0, up to 0.001 m deep (node 0 at "
                 "(0, 0, -0.001)); the tolerance is 4.243e-08 m");
}

// A body placed touching (gap 0, kBase's origin at z = 0) is no
// penetration: the control.
TEST(CliPenetration, TouchingIsNotPenetrating) {
  BadRun b;
  run_bad(b, replaced(kBase, "origin: [0, 0, 1.0e-7]", "origin: [0, 0, 0]"));
  EXPECT_EQ(b.r.code, 0) << b.r.err;
}

double json_number(const std::string& json, const std::string& key) {
  std::smatch m;
  const std::regex re("\"" + key + "\": ([-+0-9.eE]+)");
  if (!std::regex_search(json, m, re)) {
    ADD_FAILURE() << key << " not in " << json;
    return NAN;
  }
  return std::stod(m[1]);
}

// allow_initial_penetration: true runs it, and the energy check sees it:
// max_abs_energy_error is at least the final |energy_error| (a maximum over
// the run that holds the last step). The run may end unstable (exit 3:
// the balance passes 10% as the node is pushed out) or complete; either
// way its summary is written.
TEST(CliPenetration, AllowedAndSeenByTheEnergyCheck) {
  BadRun b;
  run_bad(b, replaced(kBallInPlate, "  - pair: [plate, ball]\n",
                      "  - pair: [plate, ball]\n    allow_initial_penetration: true\n"));
  EXPECT_TRUE(b.r.code == 0 || b.r.code == 3) << b.r.err;
  const std::string summary = slurp(b.dir.path() / "out" / "summary.json");
  const double error = json_number(summary, "energy_error");
  const double max = json_number(summary, "max_abs_energy_error");
  EXPECT_GT(std::abs(error), 0.0) << summary;
  EXPECT_GE(max, std::abs(error)) << summary;
}

// kBase runs 1 step (end_time 1 us, a stable step of about 1.5 us) and
// meets the wall in it: history.csv's energy_error is 0.0219 at step 1.
// max_abs_energy_error is the largest |energy_error| of the history rows
// (the run writes a row at every step here), to the 9 significant digits
// the row prints (a relative 5e-9 at most; 1e-8 allowed). Before the fix it was 0: the first 20
// steps were never counted.
TEST(CliEnergy, MaxAbsEnergyErrorCountsTheFirstSteps) {
  BadRun b;
  run_bad(b, kBase);
  ASSERT_EQ(b.r.code, 0) << b.r.err;
  const std::string summary = slurp(b.dir.path() / "out" / "summary.json");
  double largest = 0;
  const std::vector<std::string> rows = split(slurp(b.dir.path() / "out" / "history.csv"), '\n');
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (!rows[k].empty()) largest = std::max(largest, std::abs(std::stod(split(rows[k], ',')[9])));
  EXPECT_GT(largest, 0.01) << "the bar meets the wall in its step";
  EXPECT_NEAR(json_number(summary, "max_abs_energy_error"), largest, 1e-8 * largest);
}

// ------------------------------------------------ defect 12: small things

// kBase has 1 step (end_time 1 us, a stable step of about 1.5 us): its two
// outputs, t = 0 and the end, can hold 2 frames, not the 5 asked for. The
// run says so before it starts, with the count that it then writes
// (frames/bar_NNNNNN.vtu), and check says it too. Before the fix 2 frames
// were written without a word.
TEST(CliSmall, FewerFramesThanRequestedAreAnnounced) {
  TempDir dir;
  const std::string scene = replaced(kBase, "frames: 2", "frames: 5");
  const std::string file = (dir.path() / "scene.yaml").string();
  std::ofstream(file) << replaced(scene, "SCENE_OUT", (dir.path() / "scene_out").string());
  const std::string notice =
      "output.frames asks for 5 frames, but a step writes at most one and the run has about 1 "
      "steps: about 2 frames will be written (fewer than requested)";
  const Outcome r = cli({"run", file, "--out", (dir.path() / "out").string(), "--threads", "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("impact: notice: " + notice + "\n"), std::string::npos) << r.err;
  int frames = 0;
  for (const auto& e : fs::directory_iterator(dir.path() / "out" / "frames"))
    frames += e.path().filename().string().starts_with("bar_");
  EXPECT_EQ(frames, 2);
  const Outcome c = cli({"check", file, "--threads", "1"});
  EXPECT_NE(c.out.find("frames     " + notice + "\n"), std::string::npos) << c.out;
  // The control: 2 frames asked, 2 written, no notice.
  const Outcome quiet = cli({"check", write_scene(dir, kBase), "--threads", "1"});
  EXPECT_EQ(quiet.out.find("frames     "), std::string::npos) << quiet.out;
}

}  // namespace
}  // namespace impact
