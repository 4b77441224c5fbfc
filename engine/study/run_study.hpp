// A study run: every combination of `vary` as one `impact run` child process
// (the same binary, posix_spawn, no shell), `parallel` at once, into
// OUT/runs/NNN/; then study.csv, the charts and study.md (study_report.hpp).
//
// Why child processes rather than runs in this process: a child is exactly
// `impact run SCENE --out OUT/runs/NNN --threads T --set ...`, so its outputs
// are bitwise those of that command; a run that fails in any way (unstable,
// a model that cannot be built, a crash, memory) ends its own process and
// becomes a row with its status; and K runs at once share no state (the
// engine keeps one process-wide record of the temporary file being written,
// for its signal handler).
#pragma once

#include <csignal>
#include <ostream>
#include <string>
#include <vector>

#include "study/study_def.hpp"

namespace impact {

struct StudyOptions {
  std::string impact_binary;  // the impact executable that runs each run
  int threads = 1;            // divided between the `parallel` runs (at least 1 each)
  // Set by a signal handler to SIGINT or SIGTERM: no run is started after
  // it, the running ones are passed the signal once (they end at their next
  // step with summary.json `interrupted`), the rows so far are written.
  const volatile std::sig_atomic_t* interrupt = nullptr;
};

// One row of study.csv.
struct RunRow {
  std::size_t index = 0;  // from 0; the folder is runs/NNN with NNN = index + 1
  std::string folder;     // OUT/runs/NNN
  // completed | unstable | interrupted | output_failed (summary.json), or
  // failed (no summary.json: the run refused its scene, crashed, ...)
  std::string status = "failed";
  std::string diagnostic;
  bool skipped = false;  // complete from an earlier study run
  bool has_summary = false;
  long steps = 0;
  double wall_seconds = 0, us_per_element_cycle = 0, energy_error = 0, max_abs_energy_error = 0;
  std::vector<double> metrics;  // per MetricDef, NaN where undefined
};

struct StudyResult {
  std::vector<RunRow> rows;  // in run order; only the runs that ended if interrupted
  int exit_code = 0;         // 0, 4 (an output cannot be written), 130 / 143 (interrupted)
};

// The folder name of run k (from 0): "001", "002", ...
std::string run_folder_name(std::size_t k);

// What identifies run k's scene: the scene file's path and the FNV-1a hash
// of its bytes and of its mesh files', and the overrides. Written to
// runs/NNN/study_run.txt after the run; a rerun skips a run whose file
// matches and whose summary.json says completed or unstable.
std::string run_identity(const StudyDef& s, std::size_t k);

// Runs the study (progress: one line per finished run on `progress`) and
// writes study.csv, the charts and study.md. The study must have been
// checked (load_study). Never throws for a run that fails.
StudyResult run_study(const StudyDef& s, const StudyOptions& options, std::ostream& progress);

}  // namespace impact
