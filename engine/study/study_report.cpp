#include "study/study_report.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string_view>

#include "plot_study_script.hpp"
#include "study/spawn_process.hpp"

namespace impact {
namespace {

namespace fs = std::filesystem;

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& t) {
  if (t.find_first_of(",\"\n\r") == std::string::npos) return t;
  std::string q = "\"";
  for (char c : t) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The last key of a dotted path that is not an item index:
// bodies.0.initial_velocity.2 -> initial_velocity.
std::string last_key(const std::string& path) {
  std::string rest = path;
  for (;;) {
    const auto dot = rest.rfind('.');
    const std::string part = dot == std::string::npos ? rest : rest.substr(dot + 1);
    const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
    if (!index || dot == std::string::npos) return part;
    rest = rest.substr(0, dot);
  }
}

// The unit of a scene value by its key (SCENE.md: SI throughout); "" where
// the key is not one of these (text, or a key this table does not know).
std::string parameter_unit(const std::string& path) {
  static const std::map<std::string, std::string> kUnits{
      {"cfl", "-"},          {"friction", "-"},        {"scale", "-"},
      {"coefficient", "-"},  {"poisson", "-"},         {"linear", "-"},
      {"quadratic", "-"},    {"cells", "-"},           {"radial", "-"},
      {"axial", "-"},        {"taylor_quinney", "-"},  {"frames", "-"},
      {"end_time", "s"},     {"fixed", "s"},           {"history_interval", "s"},
      {"checkpoint_interval", "s"},                    {"young", "Pa"},
      {"yield", "Pa"},       {"hardening", "Pa"},      {"A", "Pa"},
      {"B", "Pa"},           {"c10", "Pa"},            {"c01", "Pa"},
      {"bulk", "Pa"},        {"density", "kg/m3"},     {"initial_velocity", "m/s"},
      {"velocity", "m/s"},   {"c0", "m/s"},            {"radius", "m"},
      {"length", "m"},       {"size", "m"},            {"origin", "m"},
      {"translate", "m"},    {"thickness", "m"},       {"initial_angular_velocity", "rad/s"},
      {"angular_velocity", "rad/s"},                   {"melt_temperature", "K"},
      {"room_temperature", "K"},                       {"specific_heat", "J/(kg K)"},
      {"reference_strain_rate", "1/s"},                {"gravity", "m/s2"}};
  const auto it = kUnits.find(last_key(path));
  return it == kUnits.end() ? "" : it->second;
}

// The unit of a history column (SCENE.md "Outputs").
std::string column_unit(const std::string& c) {
  static const std::map<std::string, std::string> kPlain{
      {"time", "s"},         {"step", "-"},         {"dt", "s"},
      {"kinetic", "J"},      {"internal", "J"},     {"hourglass", "J"},
      {"contact_work", "J"}, {"friction_dissipation", "J"},
      {"external_work", "J"}, {"energy_error", "-"}};
  if (const auto it = kPlain.find(c); it != kPlain.end()) return it->second;
  const auto dot = c.rfind('.');
  if (dot == std::string::npos) return "";
  static const std::map<std::string, std::string> kSuffix{
      {"xmin", "m"},  {"xmax", "m"},  {"ymin", "m"},  {"ymax", "m"},     {"zmin", "m"},
      {"zmax", "m"},  {"vx", "m/s"},  {"vy", "m/s"},  {"vz", "m/s"},     {"wx", "rad/s"},
      {"wy", "rad/s"}, {"wz", "rad/s"}, {"cx", "m"},  {"cy", "m"},       {"cz", "m"},
      {"fn", "N"},    {"ft", "N"},    {"fx", "N"},    {"fy", "N"},       {"fz", "N"},
      {"mx", "N m"},  {"my", "N m"},  {"mz", "N m"},  {"kinetic", "J"},  {"internal", "J"},
      {"eroded", "-"}, {"eroded_energy", "J"}};
  const auto it = kSuffix.find(c.substr(dot + 1));
  return it == kSuffix.end() ? "" : it->second;
}

std::string short_number(double v) {
  if (std::isnan(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

bool write_file(const fs::path& p, const std::string& text, std::string& why) {
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    f.flush();
    if (!f) {
      why = "cannot write " + tmp.string();
      return false;
    }
  }
  std::error_code ec;
  fs::rename(tmp, p, ec);
  if (ec) {
    why = "cannot rename " + tmp.string() + " onto " + p.string() + ": " + ec.message();
    return false;
  }
  return true;
}

std::string charts_json(const StudyDef& s) {
  nlohmann::ordered_json j;
  j["csv"] = "study.csv";
  nlohmann::ordered_json varied = nlohmann::ordered_json::array();
  for (const ParameterDef& p : s.vary) varied.push_back(p.path);
  j["varied"] = std::move(varied);
  nlohmann::ordered_json charts = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < s.charts.size(); ++k) {
    const ChartDef& c = s.charts[k];
    nlohmann::ordered_json o;
    o["file"] = "chart_" + std::to_string(k + 1) + ".png";
    o["kind"] = c.kind;
    o["x"] = c.x;
    o["y"] = c.y;
    o["series"] = c.series;
    o["log_x"] = c.log_x;
    o["log_y"] = c.log_y;
    o["x_label"] = axis_label(s, c.x);
    o["y_label"] = axis_label(s, c.y);
    o["title"] = s.name + ": " + c.y + " against " + c.x +
                 (c.series.empty() ? "" : ", by " + c.series);
    charts.push_back(std::move(o));
  }
  j["charts"] = std::move(charts);
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

// Appends " TEXT |" (a cell of a Markdown row). Appending, not "a" + b:
// GCC 12 warns (-Wrestrict, a false positive, GCC bug 105651) on some
// inlined literal + std::string chains.
void cell(std::string& line, std::string_view text) {
  line += ' ';
  line += text;
  line += " |";
}

std::string study_md(const StudyDef& s, const std::vector<RunRow>& rows) {
  std::string md = "# Study " + s.name + "\n\n";
  md += "Scene `" + s.scene + "`, " + std::to_string(rows.size()) + " of " +
        std::to_string(s.run_count()) + " runs";
  if (!s.set.empty()) {
    md += "; every run with";
    for (const ParameterDef& p : s.set) md += " `" + p.path + "=" + p.values.front() + "`";
  }
  md += ". Values: `study.csv`; each run's outputs: `runs/NNN/`.\n\n";
  std::string head = "| run |", rule = "|---|";
  auto column = [&](std::string_view name) {
    cell(head, name);
    rule += "---|";
  };
  for (const ParameterDef& p : s.vary) column(p.path);
  for (const char* c : {"status", "steps", "wall (s)", "us/element-cycle", "energy error",
                        "max abs energy error"})
    column(c);
  for (const MetricDef& m : s.metrics) {
    column(m.name);
    if (m.reference) column(m.name + ".error");
  }
  column("diagnostic");
  md += head + "\n" + rule + "\n";
  for (const RunRow& r : rows) {
    std::string line = "|";
    cell(line, run_folder_name(r.index));
    const auto index = s.combination(r.index);
    for (std::size_t i = 0; i < s.vary.size(); ++i) cell(line, s.vary[i].values[index[i]]);
    cell(line, r.status);
    cell(line, std::to_string(r.steps));
    for (double v : {r.wall_seconds, r.us_per_element_cycle, r.energy_error, r.max_abs_energy_error})
      cell(line, short_number(v));
    for (std::size_t i = 0; i < s.metrics.size(); ++i) {
      cell(line, short_number(r.metrics[i]));
      if (const auto& ref = s.metrics[i].reference)
        cell(line, short_number(std::abs(r.metrics[i] - *ref) / std::abs(*ref)));
    }
    std::string diag = r.diagnostic;
    for (char& c : diag)
      if (c == '|' || c == '\n') c = ' ';
    cell(line, diag);
    md += line;
    md += '\n';
  }
  if (!s.charts.empty()) md += "\n## Charts\n";
  for (std::size_t k = 0; k < s.charts.size(); ++k) {
    const ChartDef& c = s.charts[k];
    const std::string n = std::to_string(k + 1);
    md += "\n![chart " + n + ": " + c.y + " against " + c.x + "](chart_" + n + ".png)\n\n";
    if (c.kind == "pareto") md += "Pareto chart: ";
    md += axis_label(s, c.y) + " against " + axis_label(s, c.x);
    if (!c.series.empty()) md += ", one series per " + c.series;
    if (c.kind == "pareto") md += ", the non-dominated front joined";
    md += "; runs that did not complete are crosses at the top of the axis.\n";
  }
  return md;
}

}  // namespace

std::string csv_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[32];
  const auto [end, ec] = std::to_chars(b, b + sizeof b, v);
  return ec == std::errc() ? std::string(b, end) : std::string("nan");
}

std::string axis_label(const StudyDef& s, const std::string& column) {
  auto with = [&column](const std::string& unit) {
    return unit.empty() ? column : column + " (" + unit + ")";
  };
  for (const ParameterDef& p : s.vary)
    if (p.path == column) return with(parameter_unit(p.path));
  static const std::map<std::string, std::string> kRun{
      {"run", "-"},          {"steps", "-"},           {"wall_seconds", "s"},
      {"us_per_element_cycle", "us"}, {"energy_error", "-"}, {"max_abs_energy_error", "-"}};
  if (const auto it = kRun.find(column); it != kRun.end()) return with(it->second);
  for (const MetricDef& m : s.metrics) {
    if (column == m.name + ".error") return with("-");
    if (column == m.name)
      return with(m.measure == Measure::first_crossing || m.measure == Measure::duration_nonzero
                      ? "s"
                      : column_unit(m.columns.front()));
  }
  return column;
}

std::string study_csv(const StudyDef& s, const std::vector<RunRow>& rows) {
  std::string t;
  // Appended field by field (see cell() on GCC 12's -Wrestrict).
  auto field = [&t](std::string_view text) {
    t += ',';
    t += text;
  };
  const std::vector<std::string> header = study_columns(s);
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (i) t += ',';
    t += csv_field(header[i]);
  }
  t += '\n';
  for (const RunRow& r : rows) {
    t += std::to_string(r.index + 1);
    const auto index = s.combination(r.index);
    for (std::size_t i = 0; i < s.vary.size(); ++i) field(csv_field(s.vary[i].values[index[i]]));
    field(csv_field(r.status));
    // A run without summary.json (failed): nothing measured, empty fields.
    const auto number = [&r](double v) { return r.has_summary ? csv_number(v) : std::string(); };
    field(r.has_summary ? std::to_string(r.steps) : std::string());
    for (double v : {r.wall_seconds, r.us_per_element_cycle, r.energy_error, r.max_abs_energy_error})
      field(number(v));
    for (std::size_t i = 0; i < s.metrics.size(); ++i) {
      const double v = r.metrics[i];
      field(number(v));
      if (const auto& ref = s.metrics[i].reference) field(number(std::abs(v - *ref) / std::abs(*ref)));
    }
    t += '\n';
  }
  return t;
}

bool write_study_report(const StudyDef& s, const std::vector<RunRow>& rows, std::ostream& progress,
                        std::string& why) {
  const fs::path out(s.out);
  if (!write_file(out / "study.csv", study_csv(s, rows), why)) return false;
  // Charts of an earlier version of the study that has more of them.
  std::error_code ec;
  for (std::size_t k = s.charts.size() + 1; fs::exists(out / ("chart_" + std::to_string(k) + ".png")); ++k)
    fs::remove(out / ("chart_" + std::to_string(k) + ".png"), ec);
  if (s.charts.empty()) fs::remove(out / "charts.json", ec);  // an earlier version's
  if (!s.charts.empty()) {
    if (!write_file(out / "charts.json", charts_json(s), why)) return false;
    // The script sees sys.argv == ["-c", OUT] (demos/plot_study.py).
    const ProcessExit e = run_process({kSystemPython, "-c", kPlotStudyScript, out.string()});
    if (!e.ok()) {
      why = std::string(kSystemPython) + " (the chart script, demos/plot_study.py) " + e.describe() +
            "; the charts " + (out / "chart_K.png").string() +
            " not all drawn (is python3-matplotlib installed?)";
      return false;
    }
    progress << "charts: ";
    for (std::size_t k = 0; k < s.charts.size(); ++k)
      progress << (k ? ", " : "") << (out / ("chart_" + std::to_string(k + 1) + ".png")).string();
    progress << "\n";
  }
  return write_file(out / "study.md", study_md(s, rows), why);
}

}  // namespace impact
