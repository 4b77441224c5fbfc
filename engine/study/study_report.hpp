// What a study writes beside its runs (SCENE.md "Studies"): OUT/study.csv,
// OUT/chart_K.png (drawn by demos/plot_study.py, carried in the binary, from
// OUT/study.csv and OUT/charts.json) and OUT/study.md (the table of the
// runs with their diagnostics, the charts embedded).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "study/run_study.hpp"
#include "study/study_def.hpp"

namespace impact {

// A double as the shortest text that reads back to it ("nan", "inf" and
// "-inf" for the others): study.csv's values are the runs' own.
std::string csv_number(double v);

// The text of study.csv: the header of study_columns(s), one line per row.
std::string study_csv(const StudyDef& s, const std::vector<RunRow>& rows);

// An axis label with its unit: "time_step.cfl (-)", "wall_seconds (s)",
// "rebound (m/s)" (a metric has the unit of its column, or s for
// first_crossing and duration_nonzero; NAME.error is relative).
std::string axis_label(const StudyDef& s, const std::string& column);

// Writes study.csv, charts.json and the charts, and study.md; false with
// `why` (naming the file) when one of them cannot be written or drawn.
bool write_study_report(const StudyDef& s, const std::vector<RunRow>& rows, std::ostream& progress,
                        std::string& why);

}  // namespace impact
