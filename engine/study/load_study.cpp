// load_study(): the study file of SCENE.md "Studies", key by key, with the
// scene reader's helpers (scene/yaml_reader.hpp: types, unknown keys with a
// "did you mean", lines), then checked against the scene it sweeps.
//
// Where SCENE.md is silent: `vary` is required and lists at least one
// parameter, each with at least one value and no value twice; a path is in
// `set` or in `vary`, not both; metric names are plain (letters, digits,
// _ and -: no dot, which would make NAME.error ambiguous) and are not a
// study.csv column or a varied path; a reference is not 0 (the error
// divides by it); `out` and `scene` are relative to the study file's folder.
#include "study/load_study.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "output/write_outputs.hpp"
#include "scene/scene_loader.hpp"
#include "scene/yaml_reader.hpp"
#include "setup/build_model.hpp"

namespace impact {
namespace {

namespace fs = std::filesystem;
using yaml::Map;
using yaml::Names;
using yaml::Value;

const Names kRootKeys{"scene", "out", "parallel", "set", "vary", "metrics", "charts"};
const Names kMetricKeys{"column", "columns", "measure", "value", "reference"};
const Names kMeasures{"end",           "max",     "min", "max_abs", "first_crossing",
                      "duration_nonzero", "end_difference", "max_below"};
const Names kChartKeys{"kind", "x", "y", "series", "log_x", "log_y"};

std::string read_file(const std::string& path) {
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!in || fs::is_directory(path, ec)) throw SceneError(path + ": cannot open study file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(path + ": cannot read study file");
  return text.str();
}

// A value as `--set PATH=VALUE` takes it: a scalar as written (a quoted one
// stays quoted, so that the scene reads text, as it would from its own
// file), a list or a map in YAML flow style.
std::string override_text(const Value& v) {
  if (v.is_null()) v.fail("expected a value for the scene path, got nothing");
  YAML::Emitter e;
  if (v.is_scalar()) {
    if (v.node().Tag() != "!") return v.node().Scalar();
    e << YAML::DoubleQuoted << v.node().Scalar();
  } else {
    e << YAML::Flow << v.node();
  }
  return e.c_str();
}

// A dotted scene path as `--set` takes it: parts that are not empty, no
// '=' (it ends the key of KEY=VALUE) and no blanks.
void check_path(const Value& key_value, const std::string& path) {
  bool ok = !path.empty() && path.front() != '.' && path.back() != '.' &&
            path.find("..") == std::string::npos;
  for (char c : path)
    if (c == '=' || std::isspace(static_cast<unsigned char>(c))) ok = false;
  if (!ok)
    key_value.fail("expected a dotted scene path (e.g. time_step.cfl or contacts.0.friction), got '" +
                   path + "'");
}

ParameterDef read_set_entry(const Map::Entry& e) {
  check_path(e.value, e.key);
  ParameterDef p{e.key, {override_text(e.value)}, e.value.where(), {e.value.where()}};
  return p;
}

ParameterDef read_vary_entry(const Map::Entry& e) {
  check_path(e.value, e.key);
  ParameterDef p{e.key, {}, e.value.where(), {}};
  if (!e.value.is_list())
    e.value.fail("expected a list of values (e.g. [0.3, 0.6, 0.9]), got " + e.value.shown());
  for (const Value& item : e.value.items()) {
    const std::string text = override_text(item);
    const auto seen = std::find(p.values.begin(), p.values.end(), text);
    if (seen != p.values.end())
      item.fail("value '" + text + "' listed twice (first at line " +
                std::to_string(p.value_where[seen - p.values.begin()].line) + ")");
    p.values.push_back(text);
    p.value_where.push_back(item.where());
  }
  if (p.values.empty()) e.value.fail("empty list: give at least one value");
  return p;
}

bool is_metric_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

MetricDef read_metric(const Map::Entry& e, const StudyDef& s) {
  MetricDef m;
  m.name = e.key;
  m.where = e.value.where();
  if (!is_metric_name(m.name))
    e.value.fail("a metric name is letters, digits, _ and - (it becomes the study.csv column "
                 "NAME and NAME.error), got '" + m.name + "'");
  const auto& run_cols = study_run_columns();
  if (m.name == "run" || std::find(run_cols.begin(), run_cols.end(), m.name) != run_cols.end())
    e.value.fail("'" + m.name + "' is already a study.csv column: name the metric otherwise");
  for (const ParameterDef& p : s.vary)
    if (p.path == m.name) e.value.fail("'" + m.name + "' is a varied parameter's column");

  const Map map(e.value, kMetricKeys, "of a metric");
  const Value measure = map.get("measure");
  m.measure_name = measure.choice("measure", kMeasures);
  m.measure = static_cast<Measure>(
      std::find(kMeasures.begin(), kMeasures.end(), m.measure_name) - kMeasures.begin());
  if (m.measure == Measure::end_difference) {
    if (auto c = map.find("column"))
      c->fail("end_difference takes two columns: columns: [a, b] (their difference a - b at the end)");
    const Value cols = map.get("columns");
    if (!cols.is_list() || cols.node().size() != 2)
      cols.fail("expected a list of two history columns [a, b], got " + cols.shown());
    for (const Value& c : cols.items()) m.columns.push_back(c.text());
    m.columns_where = cols.where();
  } else {
    if (auto c = map.find("columns"))
      c->fail("measure " + m.measure_name + " takes one column: column: NAME (columns: [a, b] is "
              "for end_difference)");
    const Value col = map.get("column");
    m.columns.push_back(col.text());
    m.columns_where = col.where();
  }
  if (m.measure == Measure::first_crossing || m.measure == Measure::max_below) {
    m.value = map.get("value").number();
  } else if (auto v = map.find("value")) {
    v->fail("only first_crossing and max_below take a value (the level crossed, the level "
            "measured down from)");
  }
  if (auto r = map.find("reference")) {
    m.reference = r->number();
    if (*m.reference == 0)
      r->fail("must not be 0: the error is |value - reference| / |reference|");
  }
  return m;
}

// The numeric columns a chart may use: the varied parameters, the run
// columns (not status, which is text), the metrics and their errors.
std::vector<std::string> chart_axes(const StudyDef& s) {
  std::vector<std::string> axes;
  for (const std::string& c : study_columns(s))
    if (c != "status") axes.push_back(c);
  return axes;
}

std::string check_axis(const Value& v, const StudyDef& s) {
  const std::string name = v.text();
  const std::vector<std::string> axes = chart_axes(s);
  if (std::find(axes.begin(), axes.end(), name) != axes.end()) return name;
  if (name == "status") v.fail("status is text: an axis is a number (unstable runs are marked on every chart)");
  const Names known(axes.begin(), axes.end());
  const std::string hint = yaml::did_you_mean(name, known);
  v.fail("'" + name + "' is neither a varied parameter, a metric nor a study.csv column" +
         (hint.empty() ? " (expected one of: " + yaml::join(known) + ")" : hint));
}

ChartDef read_chart(const Value& v, const StudyDef& s) {
  const Map map(v, kChartKeys, "of a chart");
  ChartDef c;
  c.where = v.where();
  if (auto k = map.find("kind")) c.kind = k->choice("chart kind", {"line", "pareto"});
  const Value x = map.get("x"), y = map.get("y");
  c.x = check_axis(x, s);
  c.y = check_axis(y, s);
  c.x_where = x.where();
  c.y_where = y.where();
  if (auto series = map.find("series")) {
    c.series = series->text();
    c.series_where = series->where();
    Names varied;
    for (const ParameterDef& p : s.vary) varied.push_back(p.path);
    if (std::find(varied.begin(), varied.end(), c.series) == varied.end()) {
      const std::string hint = yaml::did_you_mean(c.series, varied);
      series->fail("'" + c.series + "' is not a varied parameter" +
                   (hint.empty() ? " (vary: " + yaml::join(varied) + ")" : hint));
    }
  }
  if (auto b = map.find("log_x")) c.log_x = b->boolean();
  if (auto b = map.find("log_y")) c.log_y = b->boolean();
  return c;
}

// A SceneError of run k's scene as an error of the study: at the `set:` or
// `vary:` value whose override it names ("--set PATH: ..."), else at the
// `scene:` key with the run's overrides.
SceneError study_error(const StudyDef& s, std::size_t k, const std::string& msg) {
  auto names = [&msg](const std::string& path) {
    const std::string prefix = "--set " + path;
    return msg.starts_with(prefix) &&
           (msg.size() == prefix.size() || msg[prefix.size()] == ':' || msg[prefix.size()] == ' ');
  };
  auto rest = [&msg](const std::string& path) {
    std::string r = msg.substr(6 + path.size());
    if (r.starts_with(":")) r.erase(0, 1);
    if (r.starts_with(" ")) r.erase(0, 1);
    return r;
  };
  for (const ParameterDef& p : s.set)
    if (names(p.path))
      return SceneError(p.where, "the scene " + s.scene + " refuses " + p.path + "=" +
                                     p.values.front() + ": " + rest(p.path));
  const std::vector<std::size_t> index = s.combination(k);
  for (std::size_t i = 0; i < s.vary.size(); ++i)
    if (names(s.vary[i].path))
      return SceneError(s.vary[i].value_where[index[i]],
                        "the scene " + s.scene + " refuses " + s.vary[i].path + "=" +
                            s.vary[i].values[index[i]] + ": " + rest(s.vary[i].path));
  std::string sets;
  for (const std::string& o : s.overrides(k)) sets += " --set " + o;
  return SceneError(s.scene_where, "run " + std::to_string(k + 1) + " (" + sets.substr(1) +
                                       "): " + msg);
}

}  // namespace

StudyDef read_study(const std::string& path, const std::string& out_override) {
  const std::string text = read_file(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
    yaml::check_one_document(path, text, "study");
  } catch (const YAML::Exception& e) {
    throw SceneError(SourceRef{path, e.mark.line + 1, ""}, "YAML syntax error: " + e.msg);
  }
  if (root.IsNull()) throw SceneError(path + ": the study is empty (it needs scene and vary)");
  const yaml::Source source(path, {});
  const Value root_value(source, root, "", std::max(root.Mark().line + 1, 1));
  if (!root.IsMap()) root_value.fail("expected a map of study keys (scene, vary, ...), got " + root_value.shown());

  try {
    const Map map(root_value, kRootKeys, "of a study");
    StudyDef s;
    s.file = path;
    const fs::path folder = fs::path(path).parent_path();
    s.name = fs::path(path).stem().string();
    const Value scene = map.get("scene");
    const fs::path scene_path(scene.text());
    s.scene = (scene_path.is_relative() ? folder / scene_path : scene_path).lexically_normal().string();
    s.scene_where = scene.where();
    if (auto out = map.find("out")) {
      const fs::path o(out->text());
      s.out = (o.is_relative() ? folder / o : o).lexically_normal().string();
    } else {
      s.out = (folder / "out" / s.name).lexically_normal().string();
    }
    if (!out_override.empty()) s.out = out_override;
    if (auto p = map.find("parallel")) s.parallel = p->integer(1);
    // The maps are named: a range-for over a temporary's entries() would
    // outlive the temporary.
    if (auto set = map.find("set")) {
      const Map set_map = Map::any(*set);
      for (const Map::Entry& e : set_map.entries()) s.set.push_back(read_set_entry(e));
    }
    const Value vary = map.get("vary");
    const Map vary_map = Map::any(vary);
    for (const Map::Entry& e : vary_map.entries()) {
      for (const ParameterDef& p : s.set)
        if (p.path == e.key)
          e.value.fail("also under set: (line " + std::to_string(p.where.line) +
                       "): a path is set for every run or varied, not both");
      s.vary.push_back(read_vary_entry(e));
    }
    if (s.vary.empty()) vary.fail("empty: list at least one parameter with its values");
    if (auto metrics = map.find("metrics")) {
      const Map metric_map = Map::any(*metrics);
      for (const Map::Entry& e : metric_map.entries()) s.metrics.push_back(read_metric(e, s));
    }
    if (auto charts = map.find("charts"))
      for (const Value& c : charts->items()) s.charts.push_back(read_chart(c, s));
    return s;
  } catch (const YAML::Exception& e) {
    // Not expected (the reader only walks the tree); still a bad input.
    throw SceneError(SourceRef{path, e.mark.line + 1, ""}, e.msg);
  }
}

void check_study(const StudyDef& s) {
  std::optional<SceneDef> first;
  for (std::size_t k = 0; k < s.run_count(); ++k) {
    try {
      SceneDef d = load_scene(s.scene, s.overrides(k));
      if (!first) first = std::move(d);
    } catch (const SceneError& e) {
      throw study_error(s, k, e.what());
    }
  }
  std::vector<std::string> columns;
  try {
    columns = history_columns(build_model(*first));
  } catch (const SceneError& e) {
    throw study_error(s, 0, e.what());
  } catch (const std::exception& e) {
    throw study_error(s, 0, std::string("cannot build the model: ") + e.what());
  }
  const Names known(columns.begin(), columns.end());
  for (const MetricDef& m : s.metrics)
    for (const std::string& c : m.columns)
      if (std::find(columns.begin(), columns.end(), c) == columns.end()) {
        const std::string hint = yaml::did_you_mean(c, known);
        throw SceneError(m.columns_where,
                         "the scene writes no history column '" + c + "'" +
                             (hint.empty() ? "" : hint) + " (history.csv of " + s.scene +
                             " has: " + yaml::join(known) + ")");
      }
}

StudyDef load_study(const std::string& path, const std::string& out_override) {
  StudyDef s = read_study(path, out_override);
  check_study(s);
  return s;
}

}  // namespace impact
