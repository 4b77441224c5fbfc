// A small study of the 1D bar (demos/bar/bar.yaml, 100 hex8, cut to 20 us)
// through the impact binary, as a user runs it (issue 13's CI study): three
// runs at cfl 0.5, 0.9 and 1.5 (allow_unstable), two at once. study.csv has
// SCENE.md's columns and one row per run; each run column equals the run's
// summary.json and each metric the value computed here from the run's own
// history.csv; the cfl 1.5 run is a row with status unstable; a run is
// bitwise a single `impact run` with the same overrides and threads; the
// charts are PNG files with something drawn; study.md has the table and the
// charts; a rerun skips the complete runs and reruns only a changed one.
#include <gtest/gtest.h>

#include <csignal>
#include <thread>
#include <chrono>
#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "cli/cli_fixture.hpp"
#include "study/spawn_process.hpp"

#ifndef IMPACT_BINARY
#error "IMPACT_BINARY must be defined (tests/engine/CMakeLists.txt)"
#endif

namespace impact {
namespace {

using namespace cli_test;

const std::string kStudy = R"(scene: BAR
parallel: 2
set:
  time_step.allow_unstable: true
  end_time: 2.0e-5
  output.frames: 0
vary:
  time_step.cfl: [0.5, 0.9, 1.5]
metrics:
  rebound: {column: bar.vz, measure: end, reference: 10.0}
  peak: {column: bar~wall.fn, measure: max}
  low: {column: bar.vz, measure: min}
  speed: {column: bar.vz, measure: max_abs}
  contact: {column: bar~wall.fn, measure: duration_nonzero}
  half: {column: bar.vz, measure: first_crossing, value: -5.0}
  length: {columns: [bar.zmax, bar.zmin], measure: end_difference}
charts:
  - {x: time_step.cfl, y: max_abs_energy_error, log_y: true}
  - {kind: pareto, x: wall_seconds, y: rebound.error}
)";

using Table = std::vector<std::vector<std::string>>;

// A CSV without quoted fields (this study writes none) as rows of fields.
Table read_csv(const fs::path& p) {
  Table t;
  for (const std::string& line : split(slurp(p), '\n'))
    if (!line.empty()) t.push_back(split(line + ",", ','));  // "a,b," keeps an empty last field
  return t;
}

// The number after "key": in summary.json.
double summary_value(const std::string& json, const std::string& key) {
  std::smatch m;
  const std::regex re("\"" + key + "\": ([^,\\n]+)");
  if (!std::regex_search(json, m, re)) return std::nan("");
  return std::stod(m[1].str());
}

// The test's own reading of a history column (std::stod, not the study's
// reader), and the measures written out again from SCENE.md's words.
struct Column {
  std::vector<double> t, y;
};
Column history_column(const fs::path& csv, const std::string& name) {
  const Table h = read_csv(csv);
  std::size_t c = 0;
  while (c < h[0].size() && h[0][c] != name) ++c;
  EXPECT_LT(c, h[0].size()) << name;
  Column col;
  for (std::size_t r = 1; r < h.size(); ++r) {
    col.t.push_back(std::stod(h[r][0]));
    col.y.push_back(c < h[r].size() ? std::stod(h[r][c]) : std::nan(""));
  }
  return col;
}

// `impact ARGS...` with stdout and stderr to DIR/log.txt; the exit status
// and the log.
Outcome impact(const TempDir& dir, const std::vector<std::string>& args) {
  std::vector<std::string> all{IMPACT_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  SpawnOptions o;
  o.output_file = (dir.path() / "log.txt").string();
  const ProcessExit e = run_process(all, o);
  Outcome r;
  r.code = e.exited ? e.status : 1000 + e.signal;
  r.err = slurp(dir.path() / "log.txt");
  return r;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class BarStudy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    file_ = (dir_->path() / "bar_cfl.yaml").string();
    std::ofstream(file_) << replaced(kStudy, "BAR", std::string(IMPACT_SOURCE_DIR) + "/demos/bar/bar.yaml");
    const auto t0 = std::chrono::steady_clock::now();
    first_ = new Outcome(impact(*dir_, {"study", file_, "--threads", "2"}));
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  static void TearDownTestSuite() {
    delete first_;
    delete dir_;
  }
  static fs::path out() { return dir_->path() / "out" / "bar_cfl"; }  // the default out/<name>

  static TempDir* dir_;
  static std::string file_;
  static Outcome* first_;
  static double seconds_;
};
TempDir* BarStudy::dir_ = nullptr;
std::string BarStudy::file_;
Outcome* BarStudy::first_ = nullptr;
double BarStudy::seconds_ = 0;

// Exit 0 although one run is unstable (a row, not the end of the study);
// one progress line per run, each with its status. The wall time is
// printed, not asserted (STYLE.md: no pass/fail on a clock).
TEST_F(BarStudy, RunsAllThreeWithProgress) {
  std::printf("the study took %.2f s (3 runs of 20 us, charts)\n", seconds_);
  ASSERT_EQ(first_->code, 0) << first_->err;
  EXPECT_EQ(count(first_->err, " of 3 (runs/"), 3u) << first_->err;
  EXPECT_NE(first_->err.find("run 3 of 3 (runs/003, time_step.cfl=1.5): unstable in "), std::string::npos)
      << first_->err;
  EXPECT_NE(first_->err.find("; ETA "), std::string::npos) << first_->err;
  EXPECT_NE(first_->err.find("2 at once, 1 thread each"), std::string::npos) << first_->err;
}

TEST_F(BarStudy, CsvHasTheContractColumnsAndOneRowPerRun) {
  const Table t = read_csv(out() / "study.csv");
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0], (std::vector<std::string>{
                      "run", "time_step.cfl", "status", "steps", "wall_seconds",
                      "us_per_element_cycle", "energy_error", "max_abs_energy_error", "rebound",
                      "rebound.error", "peak", "low", "speed", "contact", "half", "length"}));
  const std::vector<std::string> cfl{"0.5", "0.9", "1.5"}, status{"completed", "completed", "unstable"};
  for (std::size_t r = 1; r < 4; ++r) {
    ASSERT_EQ(t[r].size(), t[0].size()) << r;
    EXPECT_EQ(t[r][0], std::to_string(r));
    EXPECT_EQ(t[r][1], cfl[r - 1]);
    EXPECT_EQ(t[r][2], status[r - 1]);
  }
}

// study.csv writes the shortest text of each double and summary.json a text
// that reads back to it: the values compare exactly.
TEST_F(BarStudy, RunColumnsAreTheRunsSummaries) {
  const Table t = read_csv(out() / "study.csv");
  ASSERT_EQ(t.size(), 4u);
  for (std::size_t r = 1; r < 4; ++r) {
    const std::string json = slurp(out() / "runs" / ("00" + std::to_string(r)) / "summary.json");
    EXPECT_NE(json.find("\"status\": \"" + t[r][2] + "\""), std::string::npos) << json;
    EXPECT_EQ(std::stod(t[r][3]), summary_value(json, "steps"));
    EXPECT_EQ(std::stod(t[r][4]), summary_value(json, "wall_seconds"));
    EXPECT_EQ(std::stod(t[r][5]), summary_value(json, "us_per_element_cycle"));
    EXPECT_EQ(std::stod(t[r][6]), summary_value(json, "energy_error"));
    EXPECT_EQ(std::stod(t[r][7]), summary_value(json, "max_abs_energy_error"));
    EXPECT_NE(json.find("\"threads\": 1"), std::string::npos) << "2 threads divided by parallel 2";
  }
}

// Each metric from the run's own history.csv, computed here again. The
// values the study writes are shortest round-trip texts of its doubles, so
// end, max, min, max_abs, the duration and the difference (one value, or
// one subtraction, of the same doubles) compare exactly; the crossing's
// interpolation, written here in another order, within 4 ulps
// (EXPECT_DOUBLE_EQ), and the relative error likewise.
TEST_F(BarStudy, MetricsAreComputedFromEachRunsHistory) {
  const Table t = read_csv(out() / "study.csv");
  ASSERT_EQ(t.size(), 4u);
  for (std::size_t r = 1; r < 4; ++r) {
    const fs::path h = out() / "runs" / ("00" + std::to_string(r)) / "history.csv";
    const Column vz = history_column(h, "bar.vz"), fn = history_column(h, "bar~wall.fn");
    const Column zmax = history_column(h, "bar.zmax"), zmin = history_column(h, "bar.zmin");
    ASSERT_GT(vz.y.size(), 2u);
    const double end = vz.y.back();
    EXPECT_EQ(std::stod(t[r][8]), end) << r;
    EXPECT_DOUBLE_EQ(std::stod(t[r][9]), std::abs(end - 10.0) / 10.0) << r;
    double peak = -INFINITY, low = INFINITY, speed = 0, first = NAN, last = NAN, half = NAN;
    for (std::size_t k = 0; k < vz.y.size(); ++k) {
      peak = std::max(peak, fn.y[k]);
      low = std::min(low, vz.y[k]);
      speed = std::max(speed, std::abs(vz.y[k]));
      if (fn.y[k] != 0) {
        if (std::isnan(first)) first = fn.t[k];
        last = fn.t[k];
      }
      // vz starts at -10 m/s and rises as the wall pushes the bar back:
      // the first row at or above -5 m/s and the one before it.
      if (std::isnan(half) && k > 0 && vz.y[k] >= -5.0 && vz.y[k - 1] < -5.0)
        half = vz.t[k] - (vz.y[k] + 5.0) / (vz.y[k] - vz.y[k - 1]) * (vz.t[k] - vz.t[k - 1]);
    }
    EXPECT_EQ(std::stod(t[r][10]), peak) << r;
    EXPECT_EQ(std::stod(t[r][11]), low) << r;
    EXPECT_EQ(std::stod(t[r][12]), speed) << r;
    EXPECT_EQ(std::stod(t[r][13]), last - first) << r;
    if (std::isnan(half))
      EXPECT_EQ(t[r][14], "nan") << r;  // never reached in this run
    else
      EXPECT_DOUBLE_EQ(std::stod(t[r][14]), half) << r;
    EXPECT_EQ(std::stod(t[r][15]), zmax.y.back() - zmin.y.back()) << r;
  }
  // The two stable runs reach -5 m/s at L / (2 c) = 9.82 us: the mean
  // velocity rises linearly from -10 m/s while the compression wave runs up
  // the bar (c = sqrt(E / rho) = 5092 m/s, nu = 0) and would reach 0 when it
  // arrives at the top, L / c later (measured 9.808 and 9.809 us). 0.1 us
  // (1%) is half the wave's transit of one 1 mm element (0.2 us), the
  // resolution at which the mesh lets it advance.
  const double c = std::sqrt(70e9 / 2700);
  EXPECT_NEAR(std::stod(t[1][14]), 0.1 / (2 * c), 0.1e-6);
  EXPECT_NEAR(std::stod(t[2][14]), 0.1 / (2 * c), 0.1e-6);
}

// cfl 1.5 grows unstable: status unstable, stopped early (the run stops
// when the energy error passes 10%), its diagnostic in study.md.
TEST_F(BarStudy, UnstableRunIsARow) {
  const Table t = read_csv(out() / "study.csv");
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[3][2], "unstable");
  EXPECT_LT(std::stod(t[3][3]), std::stod(t[2][3])) << "fewer steps than the cfl 0.9 run";
  EXPECT_GT(std::stod(t[3][7]), 0.1) << "the energy error bound that stops a run";
  // The stable ones conserve energy: the bar's measured 0.075% at cfl 0.9
  // (README "Measured"), here 20 us of it; 0.5% leaves room for neither
  // to hide a blow-up.
  EXPECT_LT(std::stod(t[1][7]), 5e-3);
  EXPECT_LT(std::stod(t[2][7]), 5e-3);
  const std::string md = slurp(out() / "study.md");
  EXPECT_NE(md.find("| 003 | 1.5 | unstable |"), std::string::npos) << md;
  EXPECT_NE(md.find("energy_error reached"), std::string::npos) << "the diagnostic in the table";
}

// The runs are `impact run` processes: run 2 is bitwise the single run with
// its overrides and the same thread count.
TEST_F(BarStudy, RunIsBitwiseASingleRun) {
  TempDir single;
  const Outcome r = impact(single, {"run", std::string(IMPACT_SOURCE_DIR) + "/demos/bar/bar.yaml",
                                    "--out", (single.path() / "out").string(), "--threads", "1",
                                    "--quiet", "--set", "time_step.allow_unstable=true", "--set",
                                    "end_time=2.0e-5", "--set", "output.frames=0", "--set",
                                    "time_step.cfl=0.9"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string a = slurp(single.path() / "out" / "history.csv");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == slurp(out() / "runs" / "002" / "history.csv")) << "history.csv differs";
}

// PNG signature, and more than a figure with only its axes and labels
// (9.3 KB at this size and dpi, measured; these charts are about 30 KB).
TEST_F(BarStudy, ChartsArePngWithContent) {
  for (const char* name : {"chart_1.png", "chart_2.png"}) {
    const std::string png = slurp(out() / name);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << name;
    EXPECT_GT(png.size(), 15000u) << name;
  }
  const std::string md = slurp(out() / "study.md");
  EXPECT_NE(md.find("![chart 1: max_abs_energy_error against time_step.cfl](chart_1.png)"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("](chart_2.png)"), std::string::npos) << md;
}

// Run last (gtest keeps the order of a file's tests): a rerun skips all
// three (their summary.json untouched: a rerun would write another
// wall_seconds) and writes the same study.csv; with cfl 0.9 changed to 0.8
// only run 2 runs again.
TEST_F(BarStudy, RerunSkipsCompleteRuns) {
  const std::string csv = slurp(out() / "study.csv");
  const std::string summary2 = slurp(out() / "runs" / "002" / "summary.json");
  const Outcome again = impact(*dir_, {"study", file_, "--threads", "2"});
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(count(again.err, "skipped, "), 3u) << again.err;
  EXPECT_EQ(slurp(out() / "study.csv"), csv);
  EXPECT_EQ(slurp(out() / "runs" / "002" / "summary.json"), summary2);

  const std::string edited = replaced(slurp(file_), "[0.5, 0.9, 1.5]", "[0.5, 0.8, 1.5]");
  std::ofstream(file_) << edited;
  const Outcome changed = impact(*dir_, {"study", file_, "--threads", "2"});
  ASSERT_EQ(changed.code, 0) << changed.err;
  EXPECT_EQ(count(changed.err, "skipped, "), 2u) << changed.err;
  EXPECT_NE(changed.err.find("run 2 of 3 (runs/002, time_step.cfl=0.8): completed in "),
            std::string::npos)
      << changed.err;
  EXPECT_NE(slurp(out() / "runs" / "002" / "summary.json"), summary2);
  EXPECT_EQ(read_csv(out() / "study.csv")[2][1], "0.8");
}

}  // namespace
}  // namespace impact

namespace impact {
namespace {

// A run that fails (a fixed step above the stable one: the scene loads, the
// model refuses it when the run builds it, exit 2) is a row with status
// failed and the child's message, not the end of the study: the other run
// completes and the study exits 0. No charts: no python here.
TEST(StudyRows, FailedRunIsARow) {
  TempDir dir;
  std::ofstream(dir.path() / "scene.yaml") << replaced(
      replaced(kBase, "SCENE_OUT", (dir.path() / "scene_out").string()), "cfl: 0.9", "fixed: 1.0e-9");
  const std::string file = (dir.path() / "fixed.yaml").string();
  std::ofstream(file) << "scene: scene.yaml\nvary:\n  time_step.fixed: [1.0e-9, 1.0e-3]\n"
                         "metrics:\n  ke: {column: kinetic, measure: end, reference: 1.0}\n";
  const Outcome r = impact(dir, {"study", file, "--threads", "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  const Table t = read_csv(dir.path() / "out" / "fixed" / "study.csv");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[1][2], "completed");
  // 1e-6 s of 1e-9 s steps: 1000, give or take the last step's rounding.
  EXPECT_NEAR(std::stod(t[1][3]), 1000, 1);
  EXPECT_EQ(t[2][2], "failed");
  // Nothing measured: the run columns and the metric are empty.
  EXPECT_EQ(t[2], (std::vector<std::string>{"2", "1.0e-3", "failed", "", "", "", "", "", "", ""}));
  EXPECT_NE(r.err.find("run 2 of 2 (runs/002, time_step.fixed=1.0e-3): failed in "), std::string::npos)
      << r.err;
  const std::string md = slurp(dir.path() / "out" / "fixed" / "study.md");
  EXPECT_NE(md.find("impact run exited with status 2: impact: --set time_step.fixed: fixed step 0.001"),
            std::string::npos)
      << md;
}

// SIGTERM to the study: the running run is passed the signal once and ends
// with its outputs (summary.json interrupted), the next one is not started,
// study.csv has the row so far, exit 143 (128 + 15). The bar at end_time
// 1 s would run for minutes.
TEST(StudyRows, InterruptStopsTheRunsAndWritesTheRows) {
  TempDir dir;
  const std::string file = (dir.path() / "long.yaml").string();
  std::ofstream(file) << "scene: " << IMPACT_SOURCE_DIR << "/demos/bar/bar.yaml\n"
                      << "set: {end_time: 1.0, output.frames: 0}\nvary:\n  time_step.cfl: [0.5, 0.6]\n";
  SpawnOptions o;
  o.output_file = (dir.path() / "log.txt").string();
  std::string error;
  const pid_t pid = spawn_process({IMPACT_BINARY, "study", file, "--threads", "1"}, o, error);
  ASSERT_GT(pid, 0) << error;
  const fs::path run1 = dir.path() / "out" / "long" / "runs" / "001";
  bool running = false;
  for (int i = 0; i < 6000 && !running; ++i) {
    running = split(slurp(run1 / "history.csv"), '\n').size() >= 3;
    if (!running) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(running) << "the first run never wrote two history rows";
  ::kill(pid, SIGTERM);
  // At most 60 s (the run ends at its next step, the study then at once):
  // a study that does not stop is killed and the test fails.
  ProcessExit e;
  bool ended = false;
  for (int i = 0; i < 6000 && !ended; ++i) {
    ended = poll_process(pid, e);
    if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!ended) {
    ::kill(pid, SIGKILL);
    e = wait_process(pid);
  }
  ASSERT_TRUE(ended) << "the study did not stop within 60 s of SIGTERM";
  EXPECT_TRUE(e.exited);
  EXPECT_EQ(e.status, 143) << slurp(dir.path() / "log.txt");
  EXPECT_NE(slurp(run1 / "summary.json").find("\"status\": \"interrupted\""), std::string::npos);
  EXPECT_FALSE(fs::exists(run1.parent_path() / "002")) << "a run started after the signal";
  const Table t = read_csv(dir.path() / "out" / "long" / "study.csv");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[1][2], "interrupted");
  EXPECT_NE(slurp(dir.path() / "log.txt").find("study interrupted (signal 15)"), std::string::npos);
}

}  // namespace
}  // namespace impact
