// What a study file says (SCENE.md "Studies"): the scene, the overrides of
// every run, the crossed parameters, the metrics read from each run's
// history.csv and the charts. Every item keeps where it was written, so that
// an error found later (a path the scene does not have, a chart axis that is
// nothing the study writes) names the study file's line and key.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scene/scene_def.hpp"

namespace impact {

// One `set:` entry or one `vary:` parameter: a dotted scene path and the
// values as override text ("0.3", "penalty", "[1, 0, 0]"), exactly as
// `--set PATH=VALUE` would take them.
struct ParameterDef {
  std::string path;
  std::vector<std::string> values;  // `set:` one value, `vary:` one or more
  SourceRef where;                  // the key's line in the study file
  std::vector<SourceRef> value_where;  // each value's line
};

// The measures of SCENE.md "Studies" (study/measures.hpp says what each one
// computes).
enum class Measure {
  end,
  max,
  min,
  max_abs,
  first_crossing,
  duration_nonzero,
  end_difference,
  max_below  // an addition to SCENE.md's seven (engine/study/README.md)
};

struct MetricDef {
  std::string name;
  Measure measure = Measure::end;
  std::string measure_name;          // as written ("duration_nonzero")
  std::vector<std::string> columns;  // one column, or two for end_difference
  double value = 0;                  // first_crossing: the level crossed; max_below: the level
  std::optional<double> reference;   // NAME.error = |value - reference| / |reference|
  SourceRef where;                   // the metric's key
  SourceRef columns_where;           // its `column` / `columns` key
};

struct ChartDef {
  std::string kind = "line";  // line | pareto
  std::string x, y, series;   // series: empty = one series
  bool log_x = false, log_y = false;
  SourceRef where, x_where, y_where, series_where;
};

struct StudyDef {
  std::string file;        // the study file, as given
  std::string name;        // its stem: the default out/<name>
  std::string scene;       // the scene file, resolved against the study's folder
  SourceRef scene_where;
  std::string out;         // the study's folder (resolved; --out replaces it)
  int parallel = 1;
  std::vector<ParameterDef> set;
  std::vector<ParameterDef> vary;  // crossed, the last varying fastest
  std::vector<MetricDef> metrics;
  std::vector<ChartDef> charts;

  // Runs in the crossed order (run k, from 0, of vary's combinations).
  std::size_t run_count() const;
  // The value index of each varied parameter in run k.
  std::vector<std::size_t> combination(std::size_t k) const;
  // The --set overrides of run k: `set:` first, then the varied values.
  std::vector<std::string> overrides(std::size_t k) const;
};

// The columns of study.csv after `run` and the varied paths (SCENE.md):
// status, steps, wall_seconds, us_per_element_cycle, energy_error,
// max_abs_energy_error.
const std::vector<std::string>& study_run_columns();

// The header of study.csv: run, each varied path, study_run_columns(), then
// per metric NAME and, where it has a reference, NAME.error.
std::vector<std::string> study_columns(const StudyDef& s);

}  // namespace impact
