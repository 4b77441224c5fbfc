// The reliability defects of issue 14, each through cli_main() (in process)
// or the impact binary (signals): what a run does with a hostile output
// path, absurd step and row counts, unwritable outputs, exceptions, signals,
// stale outputs and a second run into the same folder. Every test checks the
// exit status and the message text; each failed before its fix.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <functional>
#include <map>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_fixture.hpp"

namespace impact {
namespace {

using namespace cli_test;  // the fixture is this file's vocabulary

#ifndef IMPACT_BINARY
#error "IMPACT_BINARY must be defined (tests/engine/CMakeLists.txt)"
#endif

std::vector<std::string> split_lines(const std::string& s) { return split(s, '\n'); }

// The bad-input contract for `scene` (exit 2, nothing written), refused at
// the line holding `needle` and at `key`, with `message` in the text.
void expect_refused(const std::string& scene, const std::string& needle, const std::string& key,
                    const std::string& message) {
  BadRun b;
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, needle), key));
  EXPECT_NE(b.r.err.find(message), std::string::npos) << b.r.err;
}

// kBase written to DIR/scene.yaml with output.dir DIR/scene_out; returns the
// file's path.
std::string write_base(const TempDir& dir, const std::string& scene = kBase) {
  const std::string file = (dir.path() / "scene.yaml").string();
  std::ofstream(file) << replaced(scene, "SCENE_OUT", (dir.path() / "scene_out").string());
  return file;
}

// ------------------------------------------------- defect 1: --plot, no shell

// An output directory whose name is a shell command: the plot runs without a
// shell (posix_spawn, an argument vector), so the command is only a name.
// Before the fix popen ran "/usr/bin/python3 - 'DIR'" and the quote in DIR
// ended the argument: `touch PWNED` ran in the working directory.
TEST(CliPlot, OutputDirIsNeverACommand) {
  TempDir dir;
  const std::string file = write_base(dir);
  const fs::path out = dir.path() / "o'; touch PWNED; echo '";
  const fs::path before = fs::current_path();
  fs::current_path(dir.path());
  const Outcome r =
      cli({"run", file, "--out", out.string(), "--quiet", "--threads", "1", "--plot"});
  fs::current_path(before);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "PWNED")) << "the output path ran as a shell command";
  EXPECT_TRUE(fs::is_regular_file(out / "history.png")) << "the plot is drawn under that name";
}

// A plot that cannot be drawn (history.png is a directory, so matplotlib's
// savefig fails) is exit 4 with a message naming the file and the status of
// the script. Before the fix a failed plot also gave 4, but the message did
// not name the file.
TEST(CliPlot, FailedPlotIsExitFourWithAMessage) {
  TempDir dir;
  const std::string file = write_base(dir);
  const fs::path out = dir.path() / "out";
  fs::create_directories(out / "history.png");
  const Outcome r =
      cli({"run", file, "--out", out.string(), "--quiet", "--threads", "1", "--plot"});
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("impact: --plot: /usr/bin/python3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("exited with status 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find((out / "history.png").string() + " not written"), std::string::npos)
      << r.err;
}

// ------------------------------------------- defect 2: no run without an end

// history_interval 1e-300 over end_time 1e-6: 1e294 rows. Before the fix it
// was accepted and the run spun for ever in the row loop.
TEST(CliHang, HistoryIntervalGivingTooManyRows) {
  expect_refused(
      replaced(kBase, "history_interval: 1.0e-7", "history_interval: 1.0e-300"),
      "history_interval:", "output.history_interval",
      "gives 1e+294 history rows over end_time 1e-06 s, more than the limit of 1e+08 rows");
}

// The first step's count (what impact check prints) above time_step.max_steps
// (default 1e8) is refused at the key that sets the step. kBase's 10 mm
// aluminium cubes have a stable step between h / c / 3 and h / c (the
// bounds test_cli checks for the bar; c = sqrt(E (1 - nu) / (rho (1 + nu)
// (1 - 2 nu))) = 5907 m/s), so cfl 1e-300 gives from 1e-6 / (1e-300 h / c)
// steps to three times that; the count is printed to 6 digits, hence the
// 1e-5 slack on the lower bound. Before the fix the run was accepted and
// never finished.
TEST(CliHang, CflGivingTooManySteps) {
  BadRun b;
  const std::string scene = replaced(kBase, "cfl: 0.9", "cfl: 1.0e-300");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "cfl: 1.0e-300"), "time_step.cfl"));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      b.r.err, m,
      std::regex(R"(about ([0-9.e+]+) steps to end_time 1e-06 s \(step [0-9.e+-]+ s at the )"
                 R"(start\), more than time_step.max_steps = 1e\+08; raise time_step.max_steps)")))
      << b.r.err;
  const double c = std::sqrt(70.0e9 * 0.7 / (2700 * 1.3 * 0.4));
  const double fewest = 1e-6 / (1e-300 * 0.01 / c);
  EXPECT_GE(std::stod(m[1]), fewest * (1 - 1e-5));
  EXPECT_LE(std::stod(m[1]), 3 * fewest);
}

// The same for a fixed step (below the stable step, so allowed as a step).
TEST(CliHang, FixedStepGivingTooManySteps) {
  // 1e-6 / 1e-300, exactly as printed (6 significant digits).
  expect_refused(replaced(kBase, "  cfl: 0.9\n", "  fixed: 1.0e-300\n"), "fixed: 1.0e-300",
                 "time_step.fixed",
                 "about 1e+294 steps to end_time 1e-06 s (step 1e-300 s at the start)");
}

// time_step.max_steps sets the limit: fixed 1e-9 over 1e-6 is 1000 steps,
// refused under max_steps 999 and run under 1000.
TEST(CliHang, MaxStepsAllowsALongerRun) {
  const std::string fixed = replaced(kBase, "  cfl: 0.9\n", "  fixed: 1.0e-9\n  max_steps: 999\n");
  {
    BadRun b;
    run_bad(b, fixed);
    EXPECT_BAD_INPUT(b, "about 1000 steps to end_time 1e-06 s");
    EXPECT_NE(b.r.err.find("more than time_step.max_steps = 999"), std::string::npos) << b.r.err;
  }
  TempDir dir;
  const std::string file = write_base(dir, replaced(fixed, "max_steps: 999", "max_steps: 1000"));
  const Outcome r = cli({"run", file, "--out", (dir.path() / "out").string(), "--quiet"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(dir.path() / "out" / "summary.json").find("\"steps\": 1000,"), std::string::npos);
  BadRun half;
  run_bad(half, replaced(fixed, "max_steps: 999", "max_steps: 1.5"));
  EXPECT_BAD_INPUT(half, "time_step.max_steps: expected a whole number of steps >= 1, got 1.5");
}

// ------------------------------------- defects 4 and 5: outputs that fail

// Runs kBase into DIR/out after `prepare(DIR/out)`; returns the outcome.
Outcome run_into(const TempDir& dir, const std::function<void(const fs::path&)>& prepare) {
  const std::string file = write_base(dir);
  const fs::path out = dir.path() / "out";
  fs::create_directories(out / "frames");
  prepare(out);
  return cli({"run", file, "--out", out.string(), "--quiet", "--threads", "1"});
}

// The exit-4 contract: the message names the file and the reason, and the
// setting that chose the folder; summary.json, when it can still be
// written, says output_failed with the same diagnostic.
void expect_output_failure(const Outcome& r, const fs::path& out, const std::string& what,
                           bool summary) {
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("impact: cannot write the outputs: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << "expected '" << what << "' in:\n" << r.err;
  EXPECT_NE(r.err.find("(output folder " + out.string() + ", given by --out"), std::string::npos)
      << r.err;
  if (!summary) return;
  EXPECT_NE(r.err.find("summary.json says status output_failed"), std::string::npos) << r.err;
  const std::string s = slurp(out / "summary.json");
  EXPECT_NE(s.find("\"status\": \"output_failed\""), std::string::npos) << s;
  EXPECT_NE(s.find(what), std::string::npos) << s;
}

// history.csv on a full disk: before the fix the run said completed, exit 0.
TEST(CliOutputFails, HistoryOnAFullDisk) {
  TempDir dir;
  const fs::path out = dir.path() / "out";
  const Outcome r =
      run_into(dir, [](const fs::path& o) { fs::create_symlink("/dev/full", o / "history.csv"); });
  expect_output_failure(
      r, out, out.string() + "/history.csv: cannot write the header: No space left on device",
      true);
}

// A frame (its temporary name is where it is written) and a .pvd on a full
// disk; no .tmp is left. Before the fix: exit 4 but a bare message that did
// not say which setting chose the folder, and no summary.json.
TEST(CliOutputFails, FrameAndCollectionOnAFullDisk) {
  for (const std::string tmp : {"frames/bar_000000.vtu.tmp", "bar.pvd.tmp"}) {
    TempDir dir;
    const fs::path out = dir.path() / "out";
    const Outcome r =
        run_into(dir, [&](const fs::path& o) { fs::create_symlink("/dev/full", o / tmp); });
    expect_output_failure(r, out, "cannot write " + (out / tmp).string(), true);
    EXPECT_FALSE(fs::exists(fs::symlink_status(out / tmp))) << tmp << " left behind";
  }
}

// A later frame on a full disk. Frames are written on a thread of their own
// while the run goes on: the failure of frame 2 of 5 stops the run when the
// next frame is due (or at the end), exit 4, and frames 3 and 4 are never
// written; the .pvd lists frames 0 and 1 only (it is rewritten only after a
// frame is on disk).
TEST(CliOutputFails, LaterFrameOnAFullDiskStopsTheRun) {
  TempDir dir;
  const std::string file = write_base(
      dir, replaced(replaced(kBase, "  frames: 2\n", "  frames: 5\n"), "end_time: 1.0e-6",
                    "end_time: 2.0e-5"));
  const fs::path out = dir.path() / "out";
  fs::create_directories(out / "frames");
  const fs::path tmp = out / "frames" / "bar_000002.vtu.tmp";
  fs::create_symlink("/dev/full", tmp);
  const Outcome r = cli({"run", file, "--out", out.string(), "--quiet", "--threads", "1"});
  expect_output_failure(r, out, "cannot write " + tmp.string(), true);
  EXPECT_FALSE(fs::exists(fs::symlink_status(tmp))) << "the .tmp was left behind";
  for (const char* k : {"000000", "000001"})
    EXPECT_TRUE(fs::exists(out / "frames" / (std::string("bar_") + k + ".vtu"))) << k;
  for (const char* k : {"000002", "000003", "000004"})
    EXPECT_FALSE(fs::exists(out / "frames" / (std::string("bar_") + k + ".vtu"))) << k;
  const std::string pvd = slurp(out / "bar.pvd");
  EXPECT_NE(pvd.find("bar_000001.vtu"), std::string::npos) << pvd;
  EXPECT_EQ(pvd.find("bar_000002.vtu"), std::string::npos) << pvd;
}

// summary.json itself on a full disk: exit 4 (before the fix an uncaught
// error, exit 4 with a bare message), nothing claims the run completed.
TEST(CliOutputFails, SummaryOnAFullDisk) {
  TempDir dir;
  const fs::path out = dir.path() / "out";
  const Outcome r = run_into(
      dir, [](const fs::path& o) { fs::create_symlink("/dev/full", o / "summary.json.tmp"); });
  expect_output_failure(r, out, "cannot write " + (out / "summary.json.tmp").string(), false);
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

// An output.dir that cannot be made (a file is in the way): exit 4 naming
// the folder and the output.dir line, and nothing written. Before the fix the
// message was the library's "filesystem error: cannot create directories".
TEST(CliOutputFails, FolderCannotBeMade) {
  TempDir dir;
  std::ofstream(dir.path() / "blocker") << "a file, not a folder\n";
  const std::string scene = replaced(kBase, "  dir: SCENE_OUT\n",
                                     "  dir: " + (dir.path() / "blocker" / "out").string() + "\n");
  const std::string file = (dir.path() / "scene.yaml").string();
  std::ofstream(file) << scene;
  const Outcome r = cli({"run", file, "--quiet", "--threads", "1"});
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("cannot create the folder " +
                       (dir.path() / "blocker" / "out" / "frames").string() + ": Not a directory"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("given by output.dir at " + file + ":" +
                       std::to_string(line_with(scene, "  dir: "))),
            std::string::npos)
      << r.err;
  EXPECT_EQ(slurp(dir.path() / "blocker"), "a file, not a folder\n");
}

// --------------------------------------- defect 11: nothing ends in terminate

// kBase's aluminium as j2_plasticity with a Mie-Gruneisen eos.
std::string with_eos(const std::string& element) {
  std::string s =
      replaced(kBase, "    model: elastic\n", "    model: j2_plasticity\n    yield: 300.0e6\n");
  s = replaced(
      s, "    poisson: 0.3\n",
      "    poisson: 0.3\n    eos: {model: mie_gruneisen, c0: 5350, s: 1.34, gamma0: 2.0}\n");
  return replaced(s, "    element: hex8\n", "    element: " + element + "\n");
}

// An eos on an element whose kernel does not give it the energy increment
// is refused at the element key. Before the fix the run aborted (exit 134,
// "terminate called after throwing std::invalid_argument: J2Plasticity::
// update: with an eos, work has 0 entries"); in process, the whole test.
TEST(CliNoTerminate, EosOnTet4OrHex8FullRefusedAtLoad) {
  for (const std::string element : {"tet4", "hex8_full"})
    expect_refused(with_eos(element), "element: " + element, "bodies.0.element",
                   "element " + element +
                       " cannot run material 'al', which has an eos (implemented on hex8 and "
                       "quad4 only)");
  BadRun hex8;  // the control: the same scene on hex8 runs
  run_bad(hex8, with_eos("hex8"));
  EXPECT_EQ(hex8.r.code, 0) << hex8.r.err;
}

// The reproduction of the issue, through --set on the shock demo.
TEST(CliNoTerminate, EosOnTet4ByOverride) {
  TempDir dir;
  const Outcome r = cli({"run", std::string(IMPACT_SOURCE_DIR) + "/demos/shock/plate_impact.yaml",
                         "--set", "bodies.0.element=tet4", "--set", "bodies.0.hourglass.model=none",
                         "--set", "bodies.0.mesh.cells.2=50", "--set", "end_time=1e-6", "--out",
                         (dir.path() / "out").string(), "--quiet"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--set bodies.0.element: element tet4 cannot run material 'copper'"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(dir.entries().empty()) << "nothing written";
}

// A .vtu that declares 1e12 points: the reader's allocation fails. Before
// the fix std::bad_alloc ended in terminate (exit 134); now exit 2 at the
// mesh key, refused from the declared count before VTK allocates
// (setup/memory_estimate.hpp; test_input_checks has the figures). AddressSanitizer's allocator
// aborts on such a request instead of throwing, so the test runs only without it.
TEST(CliNoTerminate, MeshTooLargeForMemory) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer aborts on a 24 TB allocation instead of throwing";
#endif
  BadRun b;
  std::ofstream(b.dir.path() / "big.vtu") << R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">
  <UnstructuredGrid>
    <Piece NumberOfPoints="1000000000000" NumberOfCells="1">
      <Points>
        <DataArray type="Float64" NumberOfComponents="3" format="ascii">0 0 0</DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="ascii">0 0 0 0 0 0 0 0</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">8</DataArray>
        <DataArray type="UInt8" Name="types" format="ascii">12</DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
)";
  const std::string scene = replaced(kBase,
                                     "generate: box\n      size: [0.01, 0.01, 0.04]\n      cells: "
                                     "[1, 1, 4]\n      origin: [0, 0, 1.0e-7]",
                                     "file: big.vtu");
  run_bad(
      b,
      replaced(
          scene,
          "  - nodes:\n      body: bar\n      box: [[-1, -1, 0.039], [1, 1, 1]]\n    fix: [x, y]\n",
          ""));
  EXPECT_EQ(b.r.code, 2) << b.r.err;
  EXPECT_NE(b.r.err.find(located(b, line_with(scene, "    mesh:"), "bodies.0.mesh") + " " +
                         (b.dir.path() / "big.vtu").string() + ": the model needs about "),
            std::string::npos)
      << b.r.err;
  EXPECT_FALSE(fs::exists(b.dir.path() / "out"));
}

// ------------------------------------- defect 8: no accepted-but-ignored key

// acceleration was accepted and never written; now refused as not
// implemented, at its item.
TEST(CliIgnoredKeys, AccelerationFieldRefused) {
  expect_refused(
      replaced(kBase, "  frames: 2\n", "  frames: 2\n  fields: [velocity, acceleration]\n"),
      "acceleration", "output.fields.1",
      "field 'acceleration' is not implemented yet (implemented: displacement, velocity, stress, "
      "contact_force, plastic_strain, temperature, von_mises, pressure, body)");
}

// A quoted number is text in YAML: refused as a number (before the fix
// "5e-6" in quotes was read as 5e-6).
TEST(CliIgnoredKeys, QuotedNumberRefused) {
  expect_refused(replaced(kBase, "end_time: 1.0e-6", "end_time: \"1.0e-6\""),
                 "end_time:", "end_time",
                 "expected a number, got the quoted text '1.0e-6' (write it without quotes)");
  BadRun flag;
  run_bad(flag, replaced(kBase, "  cfl: 0.9\n", "  cfl: 0.9\n  allow_unstable: 'true'\n"));
  EXPECT_BAD_INPUT(flag,
                   "time_step.allow_unstable: expected true or false, got the quoted text "
                   "'true'");
}

// ------------------------------------------------ defect 7: SIGINT, SIGTERM

// kBase for 10 s of simulated time, the bar moving away from the wall (free
// flight): about 1.2e7 steps of 0.8 us, far more than the test waits for (it
// is interrupted), fewer than time_step.max_steps. At cfl 0.5: at kBase's 0.9
// this 1 x 1 x 4 hex8 bar in free flight grows unstable within 40 steps
// (on main's engine too; the elements are not this issue's).
std::string long_scene(const TempDir& dir) {
  std::string s = replaced(kBase, "end_time: 1.0e-6", "end_time: 10.0");
  s = replaced(s, "cfl: 0.9", "cfl: 0.5");
  s = replaced(s, "initial_velocity: [0, 0, -10.0]", "initial_velocity: [0, 0, 10.0]");
  return write_base(dir, replaced(s, "  history_interval: 1.0e-7\n", ""));
}

// Starts the impact binary on `args` (its stderr to DIR/stderr.txt).
pid_t spawn_impact(const TempDir& dir, const std::vector<std::string>& args) {
  std::vector<std::string> all{IMPACT_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string err = (dir.path() / "stderr.txt").string();
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, IMPACT_BINARY, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(rc, 0) << "cannot start " << IMPACT_BINARY;
  return pid;
}

// Waits (at most 60 s) until history.csv has its header and one row: the
// run is stepping, its handlers installed.
bool wait_until_running(const fs::path& out) {
  for (int i = 0; i < 6000; ++i) {
    if (split_lines(slurp(out / "history.csv")).size() >= 2) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

int exit_status(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
}

std::vector<std::string> tmp_files(const fs::path& out) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.path().extension() == ".tmp") found.push_back(e.path().string());
  return found;
}

// SIGTERM (143) and SIGINT (130): the run ends at its next step's outputs,
// a frame (bar_000001, after the first at t = 0) and a history row at that
// step, and summary.json with status interrupted at the same time and step.
// Before the fix the process died at once: exit by signal, no summary.json.
TEST(CliSignals, FirstSignalEndsTheRunWithItsOutputs) {
  for (const int signal : {SIGTERM, SIGINT}) {
    TempDir dir;
    const fs::path out = dir.path() / "out";
    const pid_t pid = spawn_impact(dir, {"run", long_scene(dir), "--out", out.string(), "--quiet"});
    ASSERT_TRUE(wait_until_running(out)) << slurp(dir.path() / "stderr.txt");
    ::kill(pid, signal);
    EXPECT_EQ(exit_status(pid), 128 + signal);
    const std::string err = slurp(dir.path() / "stderr.txt");
    const std::string name = signal == SIGINT ? "SIGINT" : "SIGTERM";
    EXPECT_NE(err.find("impact: interrupted by " + name + " at t = "), std::string::npos) << err;
    const std::string summary = slurp(out / "summary.json");
    EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
    EXPECT_NE(summary.find("\"diagnostic\": \"interrupted by " + name), std::string::npos)
        << summary;
    // The last history row is the step summary.json ends at.
    const std::vector<std::string> rows = split_lines(slurp(out / "history.csv"));
    const std::string last_step = split(rows.back(), ',')[1];
    EXPECT_NE(summary.find("\"steps\": " + last_step + ","), std::string::npos)
        << "last row at step " << last_step << ":\n"
        << summary;
    EXPECT_TRUE(fs::is_regular_file(out / "frames" / "bar_000001.vtu"))
        << "the frame of the interrupted step";
    EXPECT_NE(slurp(out / "bar.pvd").find("frames/bar_000001.vtu"), std::string::npos);
    EXPECT_EQ(tmp_files(out), std::vector<std::string>{});
  }
}

// A second signal ends the process at once. Both are sent while the process
// is stopped (SIGSTOP), so both are pending when it continues and their
// handlers run back to back: the second exits (128 + its signal) before the
// run reaches its next step, so no summary.json is written; an exit after
// the first alone would have written one. No .tmp is left.
TEST(CliSignals, SecondSignalExitsAtOnce) {
  TempDir dir;
  const fs::path out = dir.path() / "out";
  const pid_t pid = spawn_impact(dir, {"run", long_scene(dir), "--out", out.string(), "--quiet"});
  ASSERT_TRUE(wait_until_running(out)) << slurp(dir.path() / "stderr.txt");
  ::kill(pid, SIGSTOP);
  ::kill(pid, SIGINT);
  ::kill(pid, SIGTERM);
  ::kill(pid, SIGCONT);
  const int status = exit_status(pid);
  EXPECT_TRUE(status == 130 || status == 143) << status;
  EXPECT_FALSE(fs::exists(out / "summary.json")) << slurp(out / "summary.json");
  EXPECT_EQ(tmp_files(out), std::vector<std::string>{});
}

// --help lists every exit status (README "Outputs"); before the fix it
// stopped at 4 and did not name 1, 130 or 143.
TEST(CliHelpStatus, HelpListsEveryExitStatus) {
  const Outcome r = cli({"run", "--help"});
  EXPECT_EQ(r.code, 0) << r.err;
  for (const char* s :
       {"0 completed", "1 internal error", "2 bad input", "3 unstable run",
        "4 an output cannot be written", "130 / 143 interrupted by SIGINT / SIGTERM"})
    EXPECT_NE(r.out.find(s), std::string::npos) << "'" << s << "' missing from:\n" << r.out;
}

// ------------------------------------ defect 6: a run owns its output folder

// Before the fix a rerun left an earlier run's frames, other bodies' .pvd
// files, history.png and summary.json.tmp beside its own. Now it removes the
// regular files of the names impact writes, and nothing else: not a user's
// file, not a name outside the patterns, not a symbolic link.
TEST(CliOutputFolder, EarlierOutputsRemovedOthersKept) {
  TempDir dir;
  const fs::path out = dir.path() / "out";
  fs::create_directories(out / "frames" / "sub");
  for (const char* f : {"history.png", "old.pvd", "summary.json.tmp", "notes.txt",
                        "frames/old_000007.vtu", "frames/old_000007.vtu.tmp", "frames/keep.vtu",
                        "frames/x_12345.vtu", "frames/sub/bar_000001.vtu"})
    std::ofstream(out / f) << "old\n";
  fs::create_symlink(out / "notes.txt", out / "frames" / "link_000001.vtu");
  const Outcome r =
      cli({"run", write_base(dir), "--out", out.string(), "--quiet", "--threads", "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* gone : {"history.png", "old.pvd", "summary.json.tmp", "frames/old_000007.vtu",
                           "frames/old_000007.vtu.tmp"})
    EXPECT_FALSE(fs::exists(out / gone)) << gone << " of an earlier run kept";
  for (const char* kept :
       {"notes.txt", "frames/keep.vtu", "frames/x_12345.vtu", "frames/sub/bar_000001.vtu"})
    EXPECT_EQ(slurp(out / kept), "old\n") << kept << " is not impact's: must stay";
  EXPECT_TRUE(fs::is_symlink(out / "frames" / "link_000001.vtu")) << "links are left alone";
  // kBase: frames 2, so bar_000000 and bar_000001 of this run.
  EXPECT_TRUE(fs::is_regular_file(out / "frames" / "bar_000001.vtu"));
  EXPECT_FALSE(fs::exists(out / ".impact.lock")) << "the lock goes with the run";
}

// A second run into a folder that a run is writing is refused, exit 4, and
// leaves the first run's files alone. Before the fix both ran, interleaved.
TEST(CliOutputFolder, SecondRunIntoTheSameFolderRefused) {
  TempDir dir;
  const fs::path out = dir.path() / "out";
  const pid_t first = spawn_impact(dir, {"run", long_scene(dir), "--out", out.string(), "--quiet"});
  ASSERT_TRUE(wait_until_running(out)) << slurp(dir.path() / "stderr.txt");
  const Outcome r = cli({"run", write_base(dir), "--out", out.string(), "--quiet"});
  ::kill(first, SIGTERM);
  EXPECT_EQ(exit_status(first), 143);
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find(out.string() + " is in use by another impact run (pid " +
                       std::to_string(first) + ", lock " + (out / ".impact.lock").string() +
                       "): give another --out or output.dir"),
            std::string::npos)
      << r.err;
  // The first run's outputs are its own: its summary says interrupted.
  EXPECT_NE(slurp(out / "summary.json").find("\"status\": \"interrupted\""), std::string::npos);
}

// ------------------------------------------------------ defect 12, small items

// summary.json records the threads TBB really uses: --threads 1000 on this
// machine is min(1000, the cores TBB sees). Before the fix it said 1000.
TEST(CliSmall, SummaryRecordsTheThreadsUsed) {
  TempDir dir;
  const fs::path out = dir.path() / "out";
  const Outcome r = cli({"run", write_base(dir), "--out", out.string(), "--threads", "1000"});
  ASSERT_EQ(r.code, 0) << r.err;
  const int used = std::min(1000, tbb::info::default_concurrency());
  EXPECT_NE(slurp(out / "summary.json").find("\"threads\": " + std::to_string(used) + ","),
            std::string::npos)
      << slurp(out / "summary.json");
  EXPECT_NE(r.err.find("impact: --threads 1000: " + std::to_string(used) + " used"),
            std::string::npos)
      << r.err;
}

// check writes nothing, so --out is refused by name (before the fix: the
// generic "unknown option '--out'").
TEST(CliSmall, CheckRefusesOut) {
  TempDir dir;
  for (const auto& args :
       {std::vector<std::string>{"check", write_base(dir), "--out", (dir.path() / "o").string()},
        std::vector<std::string>{"check", write_base(dir),
                                 "--out=" + (dir.path() / "o").string()}}) {
    const Outcome r = cli(args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("impact: check writes nothing: --out is an option of run"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir.path() / "o"));
  }
}

// ------------------------------------------------ restart: --resume

// The outputs of a run folder but its wall times and the checkpoint.
std::map<std::string, std::string> run_outputs(const fs::path& out) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const std::string rel = fs::relative(e.path(), out).string();
    if (!e.is_regular_file() || rel == "checkpoint.bin" || rel == "summary.json") continue;
    files[rel] = slurp(e.path());
  }
  std::string summary;
  for (const std::string& line : split_lines(slurp(out / "summary.json")))
    for (const char* kept : {"\"status\"", "\"steps\"", "\"final_time\"", "\"energy_error\"",
                             "\"max_abs_energy_error\"", "\"dt_min\"", "\"dt_max\""})
      if (line.find(kept) != std::string::npos) summary += line + "\n";
  files["summary.json"] = summary;
  return files;
}

// kBase in free flight for 0.2 s (about 2.5e5 steps) with a checkpoint
// every 2 ms of simulated time.
std::string resumable_scene(const TempDir& dir) {
  std::string s = replaced(kBase, "end_time: 1.0e-6", "end_time: 0.2");
  s = replaced(s, "cfl: 0.9", "cfl: 0.5");
  s = replaced(s, "initial_velocity: [0, 0, -10.0]", "initial_velocity: [0, 0, 10.0]");
  s = replaced(s, "  history_interval: 1.0e-7\n", "");
  return write_base(dir, replaced(s, "  frames: 2\n", "  frames: 5\n  checkpoint_interval: 2.0e-3\n"));
}

// The binary killed by SIGTERM once its first checkpoint is on the disk,
// then `impact run SCENE --resume DIR` on another thread count: exit 0, and
// history.csv, frames, .pvd and summary.json (but wall times) bitwise those
// of the run left alone. Whenever the signal lands (even after the run
// ended), the continuation from the checkpoint must give the same files.
TEST(CliResume, KilledRunContinuesBitwise) {
  TempDir dir;
  const std::string scene = resumable_scene(dir);
  const fs::path whole = dir.path() / "whole", cut = dir.path() / "cut";
  ASSERT_EQ(cli({"run", scene, "--out", whole.string(), "--quiet", "--threads", "2"}).code, 0);
  const pid_t pid =
      spawn_impact(dir, {"run", scene, "--out", cut.string(), "--quiet", "--threads", "1"});
  for (int i = 0; i < 60000 && !fs::exists(cut / "checkpoint.bin"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ::kill(pid, SIGTERM);
  const int first = exit_status(pid);
  EXPECT_TRUE(first == 143 || first == 0) << first << slurp(dir.path() / "stderr.txt");
  const Outcome r = cli({"run", scene, "--resume", cut.string(), "--quiet", "--threads", "2"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(run_outputs(cut), run_outputs(whole));
}

// Another scene (an override), --out elsewhere, a folder without a
// checkpoint: exit 2, the reason named, the folder untouched.
TEST(CliResume, RefusedWithReason) {
  TempDir dir;
  const std::string scene = resumable_scene(dir);
  const fs::path out = dir.path() / "out";
  ASSERT_EQ(cli({"run", scene, "--out", out.string(), "--quiet", "--set", "end_time=0.01"}).code, 0);
  const std::string history = slurp(out / "history.csv");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases{
      {{"run", scene, "--resume", out.string()}, "of another scene"},
      {{"run", scene, "--resume", out.string(), "--set", "end_time=0.01", "--out",
        (dir.path() / "elsewhere").string()},
       "give no --out, or the same folder"},
      {{"run", scene, "--resume", dir.path().string()}, "no checkpoint there"}};
  for (const Case& c : cases) {
    const Outcome o = cli(c.args);
    EXPECT_EQ(o.code, 2) << o.err;
    EXPECT_NE(o.err.find(c.message), std::string::npos) << o.err;
    EXPECT_EQ(slurp(out / "history.csv"), history);
    EXPECT_FALSE(fs::exists(dir.path() / "elsewhere"));
  }
}

}  // namespace
}  // namespace impact
