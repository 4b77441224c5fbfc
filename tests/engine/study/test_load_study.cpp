// Bad study files (SCENE.md "Studies", issue 13): each is refused by
// `impact study` before any run starts, with "STUDY:LINE: KEY: what", exit
// status 2, and nothing written (no out/ beside the study, no --out folder,
// no scene output). cli_main is called in process: a study that passed its
// checks would start runs (child processes of this binary), so only
// refusals go through cli_main here; the valid base is checked with
// load_study, which runs nothing.
//
// Each bad study is a variant of one valid study (kStudy) of the command-line
// tests' small scene (kBase); the expected line is looked up in the study
// text (line_with), so that each assertion says which line it means.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "cli/cli_fixture.hpp"
#include "study/load_study.hpp"

namespace impact {
namespace {

using namespace cli_test;

const std::string kStudy = R"(scene: scene.yaml
parallel: 1
set:
  time_step.allow_unstable: true
vary:
  time_step.cfl:
    - 0.5
    - 0.9
metrics:
  ke:
    column: kinetic
    measure: end
    reference: 1.0
charts:
  - x: time_step.cfl
    y: ke.error
    log_y: true
)";

// DIR/scene.yaml (kBase, output.dir DIR/scene_out) and DIR/study.yaml.
struct StudyFiles {
  TempDir dir;
  std::string study;
  explicit StudyFiles(const std::string& text) {
    std::ofstream(dir.path() / "scene.yaml")
        << replaced(kBase, "SCENE_OUT", (dir.path() / "scene_out").string());
    study = (dir.path() / "study.yaml").string();
    std::ofstream(study) << text;
  }
};

// `impact study` on `text` is refused at the line holding `needle` with
// KEY `key` and `message` in the text; exit 2; nothing written: the folder
// holds the two files it had (no out/<study name>, no scene_out, no --out).
void expect_refused(const std::string& text, const std::string& needle, const std::string& key,
                    const std::string& message) {
  StudyFiles f(text);
  const Outcome r = cli({"study", f.study, "--threads", "1"});
  const std::string located = f.study + ":" + std::to_string(line_with(text, needle)) + ": " + key + ":";
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(located), std::string::npos) << "expected '" << located << "' in:\n" << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << "expected '" << message << "' in:\n" << r.err;
  std::vector<std::string> entries = f.dir.entries();
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{"scene.yaml", "study.yaml"})) << "written for a bad study";
  // And with --out: the folder is not made either.
  const Outcome with_out =
      cli({"study", f.study, "--out", (f.dir.path() / "out_dir").string(), "--threads", "1"});
  EXPECT_EQ(with_out.code, 2) << with_out.err;
  EXPECT_FALSE(fs::exists(f.dir.path() / "out_dir")) << "--out made for a bad study";
}

// The base is valid: each variant below fails for its one change. Two
// runs, the metric and the chart axis as written.
TEST(StudyBadInput, BaseStudyIsValid) {
  StudyFiles f(kStudy);
  const StudyDef s = load_study(f.study);
  EXPECT_EQ(s.run_count(), 2u);
  ASSERT_EQ(s.metrics.size(), 1u);
  EXPECT_EQ(s.metrics[0].reference.value_or(0), 1.0);
  EXPECT_EQ(s.out, (f.dir.path() / "out" / "study").string());  // default: out/<study name> beside it
  EXPECT_EQ(s.overrides(1), (std::vector<std::string>{"time_step.allow_unstable=true",
                                                      "time_step.cfl=0.9"}));
}

TEST(StudyBadInput, UnknownTopLevelKey) {
  expect_refused(replaced(kStudy, "parallel: 1\n", "parallel: 1\ncolour: red\n"), "colour:",
                 "colour", "unknown key of a study");
}

// A path the scene does not have: refused at its first value, with the
// scene reader's own message and suggestion.
TEST(StudyBadInput, UnknownParameterPath) {
  const std::string text = replaced(replaced(kStudy, "  time_step.cfl:\n", "  time_step.cfll:\n"),
                                    "x: time_step.cfl", "x: time_step.cfll");
  expect_refused(text, "- 0.5", "vary.time_step.cfll.0",
                 "refuses time_step.cfll=0.5: unknown key (did you mean 'cfl'?)");
}

// Every combination is loaded: the second value is the bad one.
TEST(StudyBadInput, ValueTheSceneRefuses) {
  const std::string text = replaced(kStudy, "    - 0.9\n", "    - fast\n");
  expect_refused(text, "- fast", "vary.time_step.cfl.1", "expected a number, got 'fast'");
}

// Without allow_unstable a cfl above 1 is refused by the scene (README: it
// needs time_step.allow_unstable: true).
TEST(StudyBadInput, CflAboveOneWithoutAllowUnstable) {
  std::string text = replaced(kStudy, "set:\n  time_step.allow_unstable: true\n", "");
  text = replaced(text, "    - 0.9\n", "    - 1.5\n");
  expect_refused(text, "- 1.5", "vary.time_step.cfl.1", "must be <= 1, got 1.5");
}

TEST(StudyBadInput, UnknownSetPath) {
  const std::string text =
      replaced(kStudy, "time_step.allow_unstable: true", "time_step.allow_unstabel: true");
  expect_refused(text, "allow_unstabel", "set.time_step.allow_unstabel", "unknown key");
}

TEST(StudyBadInput, PathBothSetAndVaried) {
  std::string text = replaced(kStudy, "time_step.allow_unstable: true",
                              "time_step.allow_unstable: true\n  time_step.cfl: 0.3");
  text = replaced(text, "  time_step.cfl:\n", "  time_step.cfl:  # varied\n");
  expect_refused(text, "# varied", "vary.time_step.cfl", "also under set: (line 5)");
}

// kBase has no probes: bar.vz is not a column of its history.
TEST(StudyBadInput, MetricOnAColumnTheSceneDoesNotWrite) {
  const std::string text = replaced(kStudy, "column: kinetic", "column: bar.vz");
  expect_refused(text, "column: bar.vz", "metrics.ke.column",
                 "the scene writes no history column 'bar.vz'");
}

TEST(StudyBadInput, MetricColumnMisspelt) {
  const std::string text = replaced(kStudy, "column: kinetic", "column: kinetc");
  expect_refused(text, "column: kinetc", "metrics.ke.column", "(did you mean 'kinetic'?)");
}

TEST(StudyBadInput, UnknownMetricKey) {
  const std::string text = replaced(kStudy, "column: kinetic", "colum: kinetic");
  expect_refused(text, "colum:", "metrics.ke.colum", "unknown key of a metric (did you mean 'column'?)");
}

TEST(StudyBadInput, UnknownMeasure) {
  const std::string text = replaced(kStudy, "measure: end", "measure: average");
  expect_refused(text, "measure: average", "metrics.ke.measure", "unknown measure 'average'");
}

TEST(StudyBadInput, FirstCrossingWithoutValue) {
  const std::string text = replaced(kStudy, "measure: end", "measure: first_crossing");
  expect_refused(text, "  ke:", "metrics.ke.value", "missing required key of a metric");
}

// max_below (an addition) measures down from a level: it needs one, as
// first_crossing does.
TEST(StudyBadInput, MaxBelowWithoutValue) {
  const std::string text = replaced(kStudy, "measure: end", "measure: max_below");
  expect_refused(text, "  ke:", "metrics.ke.value", "missing required key of a metric");
}

TEST(StudyBadInput, EndDifferenceWithOneColumn) {
  const std::string text = replaced(kStudy, "measure: end", "measure: end_difference");
  expect_refused(text, "column: kinetic", "metrics.ke.column", "end_difference takes two columns");
}

TEST(StudyBadInput, ZeroReference) {
  const std::string text = replaced(kStudy, "reference: 1.0", "reference: 0");
  expect_refused(text, "reference: 0", "metrics.ke.reference", "must not be 0");
}

TEST(StudyBadInput, ChartAxisThatIsNothingTheStudyWrites) {
  const std::string text = replaced(kStudy, "y: ke.error", "y: ke.eror");
  expect_refused(text, "y: ke.eror", "charts.0.y",
                 "'ke.eror' is neither a varied parameter, a metric nor a study.csv column "
                 "(did you mean 'ke.error'?)");
}

TEST(StudyBadInput, ChartSeriesNotVaried) {
  const std::string text = replaced(kStudy, "    log_y: true\n", "    series: contacts.0.method\n");
  expect_refused(text, "series:", "charts.0.series", "'contacts.0.method' is not a varied parameter");
}

TEST(StudyBadInput, UnknownChartKey) {
  const std::string text = replaced(kStudy, "log_y: true", "log_z: true");
  expect_refused(text, "log_z", "charts.0.log_z", "unknown key of a chart (did you mean 'log_x'?)");
}

TEST(StudyBadInput, EmptyVaryList) {
  const std::string text = replaced(kStudy, "  time_step.cfl:\n    - 0.5\n    - 0.9\n", "  time_step.cfl: []\n");
  expect_refused(text, "time_step.cfl: []", "vary.time_step.cfl", "empty list");
}

TEST(StudyBadInput, NothingVaried) {
  const std::string text = replaced(kStudy, "  time_step.cfl:\n    - 0.5\n    - 0.9\n", "");
  expect_refused(text, "vary:", "vary", "empty: list at least one parameter");
}

// The second 0.5 (marked "again") is refused, naming the first's line.
TEST(StudyBadInput, ValueListedTwice) {
  const std::string text = replaced(kStudy, "    - 0.9\n", "    - 0.5  # again\n");
  expect_refused(text, "# again", "vary.time_step.cfl.1",
                 "value '0.5' listed twice (first at line " + std::to_string(line_with(text, "- 0.5")) +
                     ")");
}

TEST(StudyBadInput, ParallelMustBeAtLeastOne) {
  const std::string text = replaced(kStudy, "parallel: 1", "parallel: 0");
  expect_refused(text, "parallel: 0", "parallel", "must be >= 1, got 0");
}

TEST(StudyBadInput, SceneFileMissing) {
  const std::string text = replaced(kStudy, "scene: scene.yaml", "scene: nope.yaml");
  expect_refused(text, "scene: nope.yaml", "scene", "nope.yaml: cannot open scene file");
}

// Not a study file at all: the file, and the usage when none is given.
TEST(StudyBadInput, MissingStudyFileAndNoFile) {
  TempDir dir;
  const Outcome missing = cli({"study", (dir.path() / "nope.yaml").string()});
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("nope.yaml: cannot open study file"), std::string::npos) << missing.err;
  const Outcome none = cli({"study"});
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("study: no study file given"), std::string::npos) << none.err;
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace impact

namespace impact {
namespace {

using namespace cli_test;

// A ',' outside [ ] or { } stops yaml-cpp 0.7's parser: refused at its line
// (scene/yaml_reader.hpp check_one_document; YAML::LoadAll looped forever
// on it, as on a scene: tests/fuzz). A second document is refused too.
TEST(StudyBadInput, StrayCommaAndSecondDocument) {
  StudyFiles comma("scene: scene.yaml\n, vary: {}\n");
  const Outcome r = cli({"study", comma.study});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(comma.study + ":2: YAML syntax error"), std::string::npos) << r.err;
  StudyFiles two(kStudy + "---\nscene: scene.yaml\n");
  const Outcome r2 = cli({"study", two.study});
  EXPECT_EQ(r2.code, 2) << r2.err;
  // At the second document's first key, the line after "---".
  EXPECT_NE(r2.err.find(two.study + ":" + std::to_string(line_with(kStudy, "log_y") + 2) +
                        ": a study file holds one YAML document; a second one starts here"),
            std::string::npos)
      << r2.err;
}

}  // namespace
}  // namespace impact
