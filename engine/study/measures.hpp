// A run's history.csv read back, and the measures of SCENE.md "Studies"
// that turn one or two of its columns into a study's metric.
#pragma once

#include <string>
#include <vector>

#include "study/study_def.hpp"

namespace impact {

// history.csv as numbers: the header's column names and one row of values
// per line, as the run wrote them (9 significant digits: a metric is the
// run's value to that precision, and any reader of the file gets the same).
struct History {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  // The column's index, or -1.
  int column(const std::string& name) const;
};

// Throws std::runtime_error naming FILE:LINE when the file cannot be read,
// has no header, or a row has another number of values than the header or a
// value that is not a number ("nan" and "inf" are numbers: a run that went
// unstable may write them).
History read_history(const std::string& path);

// The metric of a history; NaN where it is undefined (no rows, a level never
// crossed). With y the column, t the `time` column and rows k = 0..n-1:
//   end               y[n-1]
//   max, min          the largest, smallest y[k] (NaN if any y[k] is NaN)
//   max_abs           the largest |y[k]|
//   first_crossing    the first time y reaches `value`: t[0] if y[0] equals
//                     it, else the first k with y[k-1] and y[k] on the two
//                     sides of it (or y[k] on it), linear between the rows:
//                     t[k-1] + (value - y[k-1]) (t[k] - t[k-1]) / (y[k] - y[k-1])
//   duration_nonzero  t[last k with y[k] != 0] - t[first such k] (0 if none):
//                     a contact time, to within the history interval
//   end_difference    a[n-1] - b[n-1] for columns [a, b]
//   max_below         the largest value - y[k], with `value:` the level (NaN
//                     if any y[k] is NaN): how deep y went under the level,
//                     e.g. a bbox minimum under a wall, the penetration;
//                     negative if y stayed above it (an addition to
//                     SCENE.md's seven measures)
// Throws std::runtime_error when a column is not in the history.
double measure(const MetricDef& metric, const History& history);

}  // namespace impact
