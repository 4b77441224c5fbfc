// The outputs of SCENE.md: history.csv (energies and probes), VTK frames with
// their .pvd per body, summary.json, and the progress line on stderr.
#pragma once

#include <array>
#include <chrono>
#include <fstream>
#include <future>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "model/checkpoint_io.hpp"
#include "model/exact_sum.hpp"
#include "model/model.hpp"
#include "model/step_types.hpp"
#include "output/frame_writer.hpp"
#include "output/output_folder.hpp"

namespace impact {

// What a history row reads of the nodes for its probes, summed exactly
// (model/exact_sum.hpp), so that any split of the nodes gives the same
// bits: MPI ranks each sum the nodes they own, and one reduction adds the
// registers (ranks/mpi_coupling.cpp). Per probe:
// - first pass: a reaction probe's force (0-2) and moment (3-5); a
//   velocity, position or angular_velocity probe's mass (0) and its first
//   moments, of position (1-3) and of v^n (4-6); a bbox probe's box;
// - second pass, angular_velocity probes: the inertia about the centre of
//   mass (0-8, row by row) and the angular momentum about it (9-11).
struct ProbeNodeSums {
  static constexpr int kSlots = 12;
  std::vector<std::array<ExactSum, kSlots>> sums;
  std::vector<std::array<double, 6>> box;  // the least x, y, z and the least -x, -y, -z
};

// What the writer reads of a run at t^n (the run owns it; output/ sits
// below run/, so it takes the state, not the Simulation).
struct StepView {
  const Model& model_ref;
  const StepTimes& times_ref;
  const Energies& energies_ref;
  // The probes' node sums, both passes, where the nodes are not all in
  // model_ref (MPI rank 0: ranks/); null: summed from model_ref.
  const ProbeNodeSums* probe_sums = nullptr;
  const ProbeNodeSums* probe_moments = nullptr;
  const Model& model() const { return model_ref; }
  const StepTimes& times() const { return times_ref; }
  const Energies& energies() const { return energies_ref; }
  Vec3 velocity_at_n(int i) const { return impact::velocity_at_n(model_ref.state, times_ref, i); }
};

// One pass of ProbeNodeSums over the nodes `owned` marks (all if null):
// the first (`first` null), or the second about the centres of mass of
// `first`, the first pass's totals. `out` keeps its capacity.
void sum_probe_nodes(const StepView& v, const std::vector<char>* owned, const ProbeNodeSums* first,
                     ProbeNodeSums& out);

class OutputWriter {
 public:
  // Creates DIR and DIR/frames, takes the folder's lock (a second run into
  // it is refused) and removes what earlier runs wrote there
  // (output_folder.hpp). Called only once the scene is known to be valid.
  // Throws OutputError (nothing written) when the folder cannot be made or
  // is in use.
  OutputWriter(const Model& m, const std::string& dir, bool quiet);

  // What a checkpoint keeps of the writer (README "Restart"): the history
  // rows and frames due so far, the length of history.csv and each body's
  // .pvd entries.
  struct Counters {
    long rows = 0;
    int frames_written = 0;
    std::uint64_t history_bytes = 0;
    std::vector<std::vector<PvdEntry>> pvd;  // per body
    void save(ByteSink& out) const;
    static Counters load(ByteSource& in, std::size_t bodies);
  };
  // Waits for the frame being written (flush()), then the counters.
  Counters counters();
  // A run resumed from a checkpoint into DIR: takes the lock, keeps what the
  // interrupted run wrote up to the checkpoint and removes what it wrote
  // after (history.csv cut back to its length then, later frames,
  // summary.json, history.png). Throws OutputError, also when history.csv
  // is shorter than the checkpoint says (Simulation::resume checks first).
  OutputWriter(const Model& m, const std::string& dir, bool quiet, const Counters& resume);

  // Creates history.csv with its header (resumed: opens it to append).
  // Throws OutputError.
  void open_history(const Model& m);

  // At t^n: a history row and/or a frame when one is due (always at t = 0 and
  // at the end), and the progress line. Every write is checked: a row, a
  // frame or a .pvd that cannot be written throws OutputError.
  void write(const StepView& sim, bool final);
  // Whether write(sim, final) at time t writes a history row, a frame.
  std::pair<bool, bool> due(double t, bool final) const;
  // Whether frames remain to be written (write_last writes one).
  bool frames_left() const;
  // On MPI ranks (issue 17): each rank writes its piece of a frame,
  // frames/BODY_NNNNNN_RRRR.vtu (ranks/frame_pieces.hpp); this writer
  // then writes frames/BODY_NNNNNN.pvtu, which names them, in their place,
  // and lists it in the .pvd. `layout`: per body, a FrameData whose arrays
  // (names, components) the pieces have.
  void write_pieces(int ranks, std::vector<FrameData> layout);
  // After write(sim, false) at an interrupted run's last step: the row and
  // the frame at t^n that write() did not just write (a frame only while
  // the run has frames left to write).
  void write_last(const StepView& sim);
  // Waits until the frame being written on the frame thread is on disk
  // with its .pvd; throws the OutputError that writing it raised, if any.
  // Before a checkpoint, the summary and the end of a run.
  void flush();
  // Writes summary.json, after flush().
  void summary(const Model& m, const RunResult& r);
  void finish_progress();
  // Waits for the frame in flight; an error it raised is dropped (the run
  // is already ending with another one).
  ~OutputWriter();
  OutputWriter(const OutputWriter&) = delete;
  OutputWriter& operator=(const OutputWriter&) = delete;

  const std::string& dir() const { return dir_; }
  // The time the frame thread spent writing frames so far (after flush():
  // the frame in flight not counted before).
  double frame_thread_seconds() const { return frame_thread_seconds_; }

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
  std::uint64_t history_bytes_ = 0;       // what history.csv holds so far
  bool resumed_ = false;                  // opened by the resume constructor
  bool wrote_row_ = false, wrote_frame_ = false;  // by the last write()
  unsigned fields_ = 0;                  // output.fields, one bit each (write_outputs.cpp)
  int pieces_ = 0;                       // write_pieces: the ranks (0: one process)
  std::vector<FrameData> piece_layout_;  // write_pieces: per body
  std::string row_;  // the history row being written (keeps its capacity)
  ProbeNodeSums probe_sums_, probe_moments_;  // one process: its rows' probe sums
  std::chrono::steady_clock::time_point start_, last_progress_;
  bool progress_shown_ = false;
  // Frames: filled on the step's thread into frame_data_ (one per body,
  // kept between frames so that a frame allocates nothing), then written
  // with their .pvd by a thread of their own while the run goes on; the
  // next frame waits for it (pending_frame_, declared last: destroyed
  // first).
  std::vector<FrameData> frame_data_;
  double frame_thread_seconds_ = 0;
  std::future<void> pending_frame_;
};

// output.fields as the bits fill_body_frame takes.
unsigned frame_fields(const Model& m);
// The frame of body `body` at t^n (points, cells and the fields asked).
void fill_body_frame(const StepView& sim, int body, unsigned fields, FrameData& fd);
// A rank's piece of a frame on MPI ranks: BODY_NNNNNN_RRRR.vtu.
std::string piece_name(const std::string& body, const std::string& index, int rank);

// The history header columns of a model (SCENE.md "Outputs").
std::vector<std::string> history_columns(const Model& m);

// The text of summary.json for a run of `m` (SCENE.md "Outputs"): the keys in
// a fixed order, two-space indented, ending with a newline.
std::string summary_json(const Model& m, const RunResult& r);

}  // namespace impact
