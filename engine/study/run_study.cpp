#include "study/run_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "scene/scene_loader.hpp"
#include "study/measures.hpp"
#include "study/spawn_process.hpp"
#include "study/study_report.hpp"

namespace impact {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

std::optional<std::string> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return s.str();
}

// FNV-1a, 64 bits: enough to tell an edited file from the one a run used
// (not a defence against a crafted collision, which nobody gains from here).
std::string fnv1a_hex(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string file_line(const std::string& what, const std::string& path) {
  const auto bytes = slurp(path);
  return what + " " + fs::absolute(path).lexically_normal().string() + " fnv1a64 " +
         (bytes ? fnv1a_hex(*bytes) : std::string("unreadable")) + "\n";
}

std::string seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, s < 10 ? "%.2f s" : "%.0f s", s);
  return b;
}

// The varied values of run k, for the progress line: "time_step.cfl=0.3".
std::string varied_text(const StudyDef& s, std::size_t k) {
  std::string t;
  const auto index = s.combination(k);
  for (std::size_t i = 0; i < s.vary.size(); ++i)
    t += (t.empty() ? "" : ", ") + s.vary[i].path + "=" + s.vary[i].values[index[i]];
  return t;
}

// The child's message (its stderr), one line, for a failed run's row.
std::string log_text(const fs::path& log) {
  std::string t = slurp(log).value_or("");
  std::string out;
  for (char c : t) out += (c == '\n' || c == '\r') ? ' ' : c;
  while (!out.empty() && out.back() == ' ') out.pop_back();
  if (out.size() > 600) out = out.substr(0, 600) + "...";
  return out;
}

double number_or_nan(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : kNoValue;
}

// Fills `row` from runs/NNN/summary.json; false when there is none (or it
// cannot be read as the run's summary).
bool read_summary(const fs::path& folder, RunRow& row) {
  const auto text = slurp(folder / "summary.json");
  if (!text) return false;
  const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("status") || !j["status"].is_string())
    return false;
  row.has_summary = true;
  row.status = j["status"].get<std::string>();
  if (j.contains("diagnostic") && j["diagnostic"].is_string())
    row.diagnostic = j["diagnostic"].get<std::string>();
  row.steps = j.contains("steps") && j["steps"].is_number_integer() ? j["steps"].get<long>() : 0;
  row.wall_seconds = number_or_nan(j, "wall_seconds");
  row.us_per_element_cycle = number_or_nan(j, "us_per_element_cycle");
  row.energy_error = number_or_nan(j, "energy_error");
  row.max_abs_energy_error = number_or_nan(j, "max_abs_energy_error");
  return true;
}

// The metrics of a run from its own history.csv (NaN when it has none).
void read_metrics(const StudyDef& s, const fs::path& folder, RunRow& row) {
  row.metrics.assign(s.metrics.size(), kNoValue);
  if (s.metrics.empty() || !fs::exists(folder / "history.csv")) return;
  try {
    const History h = read_history((folder / "history.csv").string());
    for (std::size_t i = 0; i < s.metrics.size(); ++i) row.metrics[i] = measure(s.metrics[i], h);
  } catch (const std::exception& e) {
    row.diagnostic += (row.diagnostic.empty() ? "" : "; ") + std::string("metrics: ") + e.what();
  }
}

bool is_final(const std::string& status) { return status == "completed" || status == "unstable"; }

// A run an earlier study completed with the same scene: its row from its
// folder, no run.
bool complete_earlier(const StudyDef& s, std::size_t k, RunRow& row) {
  const fs::path folder(row.folder);
  const auto identity = slurp(folder / "study_run.txt");
  if (!identity || *identity != run_identity(s, k)) return false;
  if (!read_summary(folder, row) || !is_final(row.status)) {
    const std::string kept = row.folder;  // forget what the summary filled in
    row = RunRow{};
    row.index = k;
    row.folder = kept;
    return false;
  }
  read_metrics(s, folder, row);
  row.skipped = true;
  return true;
}

// The row of run k before anything is known of it.
RunRow new_row(std::size_t k, const fs::path& out) {
  RunRow row;
  row.index = k;
  row.folder = (out / "runs" / run_folder_name(k)).string();
  return row;
}

struct Running {
  std::size_t k;
  pid_t pid;
  Clock::time_point start;
};

}  // namespace

std::string run_folder_name(std::size_t k) {
  char b[24];
  std::snprintf(b, sizeof b, "%03zu", k + 1);
  return b;
}

std::string run_identity(const StudyDef& s, std::size_t k) {
  const std::vector<std::string> overrides = s.overrides(k);
  std::string id = file_line("scene", s.scene);
  try {
    const SceneDef d = load_scene(s.scene, overrides);
    for (const BodyDef& b : d.bodies)
      if (!b.mesh.file.empty()) id += file_line("mesh", b.mesh.file);
  } catch (const SceneError&) {
    id += "scene refused\n";  // checked before the study runs; never equal to a run's file
  }
  for (const std::string& o : overrides) id += "set " + o + "\n";
  return id;
}

StudyResult run_study(const StudyDef& s, const StudyOptions& options, std::ostream& progress) {
  StudyResult result;
  const std::size_t n = s.run_count();
  const fs::path out(s.out);
  std::error_code ec;
  fs::create_directories(out / "runs", ec);
  if (ec) {
    progress << "impact: study: cannot create the folder " << (out / "runs").string() << ": "
             << ec.message() << " (output folder " << s.out
             << ", given by --out or the study's out:)\n";
    result.exit_code = 4;
    return result;
  }
  const std::size_t at_once = std::min<std::size_t>(static_cast<std::size_t>(s.parallel), n);
  const int threads = std::max(1, options.threads / static_cast<int>(at_once));
  progress << "study " << s.file << ": " << n << " run" << (n == 1 ? "" : "s") << " of " << s.scene
           << " into " << s.out << "/runs, " << at_once << " at once, " << threads << " thread"
           << (threads == 1 ? "" : "s") << " each\n";

  std::vector<std::optional<RunRow>> rows(n);
  std::vector<std::size_t> to_run;
  std::size_t done = 0;
  for (std::size_t k = 0; k < n; ++k) {
    RunRow row = new_row(k, out);
    if (complete_earlier(s, k, row)) {
      ++done;
      progress << "run " << k + 1 << " of " << n << " (runs/" << run_folder_name(k) << ", "
               << varied_text(s, k) << "): skipped, " << row.status
               << " by an earlier study run with the same scene and overrides\n";
      rows[k] = std::move(row);
    } else {
      to_run.push_back(k);
    }
  }

  std::vector<Running> running;
  std::size_t next = 0;
  double busy_seconds = 0;  // the sum of the finished runs' wall times (this study run)
  std::size_t finished_here = 0;
  int signal = 0;
  auto finish = [&](const Running& r, const ProcessExit& exit) {
    const double wall = std::chrono::duration<double>(Clock::now() - r.start).count();
    RunRow row = new_row(r.k, out);
    const fs::path folder(row.folder);
    if (!read_summary(folder, row)) {
      row.status = "failed";
      row.diagnostic = "impact run " + exit.describe();
      const std::string log = log_text(folder / "impact.log");
      if (!log.empty()) row.diagnostic += ": " + log;
    }
    read_metrics(s, folder, row);
    if (is_final(row.status)) {
      std::ofstream id(folder / "study_run.txt", std::ios::binary);
      id << run_identity(s, r.k);
    }
    busy_seconds += wall;
    ++finished_here;
    ++done;
    const std::size_t left = n - done;
    progress << "run " << r.k + 1 << " of " << n << " (runs/" << run_folder_name(r.k) << ", "
             << varied_text(s, r.k) << "): " << row.status << " in " << seconds(wall);
    if (!row.diagnostic.empty() && row.status != "completed")
      progress << " (" << row.diagnostic << ")";
    if (left > 0 && signal == 0)
      progress << "; ETA " << seconds(busy_seconds / finished_here * left / at_once);
    progress << "\n";
    rows[r.k] = std::move(row);
  };

  while ((signal == 0 && next < to_run.size()) || !running.empty()) {
    if (signal == 0 && options.interrupt != nullptr && *options.interrupt != 0) {
      // Passed on once: the children lead their own process groups, so a
      // Ctrl-C at the terminal reached this process only.
      signal = *options.interrupt;
      for (const Running& r : running) ::kill(r.pid, signal);
      progress << "study interrupted (signal " << signal << "): " << running.size()
               << " running run(s) asked to stop, " << to_run.size() - next << " not started\n";
    }
    while (signal == 0 && running.size() < at_once && next < to_run.size()) {
      const std::size_t k = to_run[next++];
      const fs::path folder = out / "runs" / run_folder_name(k);
      fs::create_directories(folder, ec);
      // An earlier run's summary must not pass for this one's if this one
      // writes none (a scene it refuses writes nothing).
      fs::remove(folder / "summary.json", ec);
      fs::remove(folder / "study_run.txt", ec);
      std::vector<std::string> args{
          options.impact_binary,   "run",    s.scene, "--out", folder.string(), "--threads",
          std::to_string(threads), "--quiet"};
      for (const std::string& o : s.overrides(k)) {
        args.push_back("--set");
        args.push_back(o);
      }
      SpawnOptions so;
      so.output_file = (folder / "impact.log").string();
      so.own_process_group = true;
      std::string error;
      const Running r{k, spawn_process(args, so, error), Clock::now()};
      if (r.pid < 0) {
        ProcessExit e;
        e.error = error;
        finish(r, e);
      } else {
        running.push_back(r);
      }
    }
    bool any = false;
    for (std::size_t i = 0; i < running.size();) {
      ProcessExit exit;
      if (poll_process(running[i].pid, exit)) {
        finish(running[i], exit);
        running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
        any = true;
      } else {
        ++i;
      }
    }
    if (!any && !running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  for (auto& r : rows)
    if (r) result.rows.push_back(std::move(*r));
  std::size_t unstable = 0, failed = 0, skipped = 0;
  for (const RunRow& r : result.rows) {
    unstable += r.status == "unstable";
    failed += r.status != "unstable" && r.status != "completed";
    skipped += r.skipped;
  }
  std::string why;
  if (!write_study_report(s, result.rows, progress, why)) {
    progress << "impact: study: " << why << " (output folder " << s.out
             << ", given by --out or the study's out:)\n";
    result.exit_code = 4;
  }
  progress << "study " << (signal ? "interrupted" : "done") << ": " << result.rows.size() << " of "
           << n << " runs (" << skipped << " skipped as complete, " << unstable << " unstable, "
           << failed << " failed or interrupted); " << (out / "study.csv").string() << ", "
           << (out / "study.md").string() << "\n";
  if (signal != 0) result.exit_code = 128 + signal;
  return result;
}

}  // namespace impact
