// The outputs of SCENE.md: history.csv (energies and probes), VTK frames with
// their .pvd per body, summary.json, and the progress line on stderr.
#pragma once

#include <chrono>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "model/step_types.hpp"
#include "output/frame_writer.hpp"
#include "output/output_folder.hpp"

namespace impact {

// What the writer reads of a run at t^n (the run owns it; output/ sits
// below run/, so it takes the state, not the Simulation).
struct StepView {
  const Model& model_ref;
  const StepTimes& times_ref;
  const Energies& energies_ref;
  const Model& model() const { return model_ref; }
  const StepTimes& times() const { return times_ref; }
  const Energies& energies() const { return energies_ref; }
  Vec3 velocity_at_n(int i) const { return impact::velocity_at_n(model_ref.state, times_ref, i); }
};

class OutputWriter {
 public:
  // Creates DIR and DIR/frames, takes the folder's lock (a second run into
  // it is refused) and removes what earlier runs wrote there
  // (output_folder.hpp). Called only once the scene is known to be valid.
  // Throws OutputError (nothing written) when the folder cannot be made or
  // is in use.
  OutputWriter(const Model& m, const std::string& dir, bool quiet);
  // Creates history.csv with its header. Throws OutputError.
  void open_history(const Model& m);

  // At t^n: a history row and/or a frame when one is due (always at t = 0 and
  // at the end), and the progress line. Every write is checked: a row, a
  // frame or a .pvd that cannot be written throws OutputError.
  void write(const StepView& sim, bool final);
  void summary(const Model& m, const RunResult& r);
  void finish_progress();

  const std::string& dir() const { return dir_; }

 private:
  void history_row(const StepView& sim);
  void frame(const StepView& sim);
  void progress(const StepView& sim);

  std::string dir_;
  bool quiet_;
  std::unique_ptr<OutputFolderLock> lock_;
  std::ofstream history_;
  std::string history_path_;
  std::vector<PvdCollection> pvd_;  // per body (empty collections for surfaces)
  double end_time_, interval_;
  long rows_ = 0;
  int frames_total_, frames_written_ = 0;
  unsigned fields_ = 0;
  std::string row_;  // the history row being written (keeps its capacity)  // output.fields, one
                     // bit each (write_outputs.cpp)
  std::chrono::steady_clock::time_point start_, last_progress_;
  bool progress_shown_ = false;
};

// The history header columns of a model (SCENE.md "Outputs").
std::vector<std::string> history_columns(const Model& m);

// The text of summary.json for a run of `m` (SCENE.md "Outputs"): the keys in
// a fixed order, two-space indented, ending with a newline.
std::string summary_json(const Model& m, const RunResult& r);

}  // namespace impact
