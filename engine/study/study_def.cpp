#include "study/study_def.hpp"

namespace impact {

std::size_t StudyDef::run_count() const {
  std::size_t n = 1;
  for (const ParameterDef& p : vary) n *= p.values.size();
  return n;
}

std::vector<std::size_t> StudyDef::combination(std::size_t k) const {
  // Mixed radix, the last parameter the fastest digit: the runs read as
  // nested loops in the order the parameters are written.
  std::vector<std::size_t> index(vary.size());
  for (std::size_t i = vary.size(); i-- > 0;) {
    index[i] = k % vary[i].values.size();
    k /= vary[i].values.size();
  }
  return index;
}

std::vector<std::string> StudyDef::overrides(std::size_t k) const {
  std::vector<std::string> out;
  for (const ParameterDef& p : set) out.push_back(p.path + "=" + p.values.front());
  const std::vector<std::size_t> index = combination(k);
  for (std::size_t i = 0; i < vary.size(); ++i)
    out.push_back(vary[i].path + "=" + vary[i].values[index[i]]);
  return out;
}

const std::vector<std::string>& study_run_columns() {
  static const std::vector<std::string> kColumns{
      "status", "steps", "wall_seconds", "us_per_element_cycle", "energy_error",
      "max_abs_energy_error"};
  return kColumns;
}

std::vector<std::string> study_columns(const StudyDef& s) {
  std::vector<std::string> cols{"run"};
  for (const ParameterDef& p : s.vary) cols.push_back(p.path);
  const auto& run = study_run_columns();
  cols.insert(cols.end(), run.begin(), run.end());
  for (const MetricDef& m : s.metrics) {
    cols.push_back(m.name);
    if (m.reference) cols.push_back(m.name + ".error");
  }
  return cols;
}

}  // namespace impact
