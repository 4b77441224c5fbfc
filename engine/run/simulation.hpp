// A run: a function from a model (a scene plus overrides) to its outputs,
// with no global state. Simulation::step() reads as the stage list of
// DESIGN.md and times each stage into a StepProfile.
#pragma once

#include <array>
#include <csignal>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "contact/body_contact.hpp"
#include "contact/rod_contact.hpp"
#include "elements/erosion.hpp"
#include "model/model.hpp"
#include "model/step_types.hpp"
#include "output/write_outputs.hpp"
#include "run/rank_coupling.hpp"
#include "step/stages.hpp"

namespace impact {

struct RunOptions {
  std::string out_dir;  // empty: the scene's output.dir
  bool quiet = false;
  bool write = true;  // false: compute only (tests, calibration)
  int threads = 0;    // informational; the caller sets TBB's limit
  // Set by a signal handler to the signal's number (SIGINT, SIGTERM): the
  // run ends at the next step's outputs, which are then all written (a
  // history row and a frame), with status "interrupted" and exit code
  // 128 + the signal. Null: never interrupted.
  const volatile std::sig_atomic_t* interrupt = nullptr;
  // The model is one MPI rank's share of a scene (issue 17): the other
  // ranks are reached through this (run/rank_coupling.hpp), which outlives
  // the Simulation. Only rank 0 writes outputs, from the coupling's output
  // model. Null: one process.
  RankCoupling* ranks = nullptr;
  // With `ranks`: the whole model, which the contact searches between
  // bodies are built from (their surfaces and body-local ids) and the
  // penalty springs' bound on the step is taken from (read only by the
  // constructor).
  const Model* contact_model = nullptr;
};

class Simulation {
 public:
  // Evaluates the forces at t = 0 and checks the time step settings; throws
  // SceneError (nothing written yet) when a fixed step is refused.
  explicit Simulation(Model model, RunOptions options = {});
  ~Simulation();

  // Continues from DIR's checkpoint (README "Restart"): the state, the
  // energies and the output counters of the step it was written after; the
  // run then writes into DIR. Call before run(). Throws CheckpointError
  // (nothing written) for a checkpoint of another model or another build,
  // or a damaged one.
  void resume(const std::string& dir);

  // The size of a checkpoint of this model (impact check).
  std::uint64_t checkpoint_bytes() const;

  // Runs to end_time, writing outputs; never throws for an unstable run.
  RunResult run();

  // One step; false when the run is finished or has to stop.
  bool step();

  const Model& model() const { return model_; }
  // Where run() writes (the --out directory, else the scene's output.dir).
  std::string output_dir() const {
    return options_.out_dir.empty() ? model_.def.output.dir : options_.out_dir;
  }
  Model& model() { return model_; }
  const Energies& energies() const { return energies_; }
  const RunResult& result() const { return result_; }
  const StepTimes& times() const { return times_; }
  // The stable step: the elements' (at the last force evaluation), lowered by
  // the stiffness of penalty contact springs.
  double stable_step() const;
  const ContactStats& contact_stats() const { return contact_stats_; }
  const ElementCheck& element_check() const { return check_; }
  // Called after each completed step (tests read the state at t^n here).
  std::function<void(const Simulation&)> on_step;
  // v^n of node i (the velocity at the time of the last completed step).
  Vec3 velocity_at_n(int i) const;

 private:
  double choose_step() const;
  void interrupted(int signal);  // status interrupted, exit code 128 + signal
  bool check_stability(std::string& why);
  // The first node (lowest id) whose position or velocity is not finite;
  // INT_MAX when none.
  int first_non_finite_node() const;
  // Throws SceneError when two meshed bodies of a contact pair overlap at
  // t = 0 (issue 14).
  void refuse_initial_overlaps();
  // After an element pass that eroded elements (elements/erosion.hpp): their
  // energy from `internal` to the `eroded` sink, the bodies' counts and
  // contact surfaces (refresh_surfaces).
  void erode();
  // A body's contact surfaces from its live elements: the candidates of its
  // surface and ball pairs, a ball's facets, the body contact search.
  void refresh_surfaces(int body);
  // The end of a step: x^{n+1}, the surfaces' offsets, t^{n+1}.
  void advance();
  // Writes DIR/checkpoint.bin (checkpoint.cpp) with the writer's counters
  // as they were after this step's regular outputs.
  void save_checkpoint(const OutputWriter::Counters& counters);
  void write_checkpoint(ByteSink& out, const OutputWriter::Counters& counters) const;
  // Every rank writes its checkpoint (rank 0 alone has a writer).
  bool checkpointing() const {
    return (writer_ || (options_.ranks && options_.write)) &&
           model_.def.output.checkpoint_interval > 0;
  }
  // DIR/checkpoint.bin, or on MPI ranks DIR/checkpoint_RRRR.bin.
  std::string checkpoint_file(const std::string& dir) const;
  // The writer's counters, or none on an MPI rank without a writer.
  OutputWriter::Counters writer_counters();

  Model model_;
  RunOptions options_;
  StepTimes times_;
  ElementCheck check_;
  ElementWorkspace element_workspace_;
  ErosionStep erosion_;  // erode()'s buffers
  Energies energies_;
  RunResult result_;
  std::vector<ContactPoint> contacts_;
  std::vector<ContactPoint> penalty_contacts_;  // penalty body pairs, g^n < 0
  std::vector<PenaltyRecord> penalty_records_;  // MPI ranks: penalty forces against surfaces
  BodyContactSearch body_search_;
  RodContactSearch rod_search_;
  ContactWorkspace contact_workspace_;  // the contact stages' buffers, kept across steps
  ContactStats contact_stats_;
  RankStepFlags flags_;                   // one rank's share: what all ranks agreed this step
  std::vector<EnergySums> energy_sums_;   // one rank's share: the bodies' sums over all ranks
  double dt_initial_ = 0;
  double penalty_k_over_m_ = 0;  // largest k_i / m_i of the penalty pairs' nodes
  bool forces_ready_ = false;
  bool finished_ = false;
  std::unique_ptr<OutputWriter> writer_;
  long checkpoints_ = 0;  // written so far: the next is due at (checkpoints_ + 1) x interval
  std::uint64_t fingerprint_ = 0;  // model_fingerprint(), once a checkpoint needs it
  std::unique_ptr<OutputWriter::Counters> resume_;  // set by resume(), used by run()
};

}  // namespace impact
