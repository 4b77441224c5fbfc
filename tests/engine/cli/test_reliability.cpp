// The reliability defects of issue 14, each through cli_main() (in process)
// or the impact binary (signals): what a run does with a hostile output
// path, absurd step and row counts, unwritable outputs, exceptions, signals,
// stale outputs and a second run into the same folder. Every test checks the
// exit status and the message text; each failed before its fix.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "cli/cli_fixture.hpp"

namespace impact {
namespace {

using namespace cli_test;  // the fixture is this file's vocabulary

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
  const Outcome r = cli({"run", file, "--out", out.string(), "--quiet", "--threads", "1", "--plot"});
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
  const Outcome r = cli({"run", file, "--out", out.string(), "--quiet", "--threads", "1", "--plot"});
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
  BadRun b;
  const std::string scene =
      replaced(kBase, "history_interval: 1.0e-7", "history_interval: 1.0e-300");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "history_interval:"), "output.history_interval"));
  EXPECT_NE(b.r.err.find("gives 1e+294 history rows over end_time 1e-06 s, more than the limit "
                         "of 1e+08 rows"),
            std::string::npos)
      << b.r.err;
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
  BadRun b;
  const std::string scene = replaced(kBase, "  cfl: 0.9\n", "  fixed: 1.0e-300\n");
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, "fixed: 1.0e-300"), "time_step.fixed"));
  // 1e-6 / 1e-300, exactly as printed (6 significant digits).
  EXPECT_NE(b.r.err.find("about 1e+294 steps to end_time 1e-06 s (step 1e-300 s at the start)"),
            std::string::npos)
      << b.r.err;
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

}  // namespace
}  // namespace impact
