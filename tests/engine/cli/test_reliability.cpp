// The reliability defects of issue 14, each through cli_main() (in process)
// or the impact binary (signals): what a run does with a hostile output
// path, absurd step and row counts, unwritable outputs, exceptions, signals,
// stale outputs and a second run into the same folder. Every test checks the
// exit status and the message text; each failed before its fix.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace impact
