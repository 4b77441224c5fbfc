// What a Simulation asks of the other MPI ranks when it runs one rank's
// share of a model (issue 17; ranks/mpi_coupling.* implements it, the run/
// layer knows no MPI). Each call is collective: every rank makes it at the
// same point of the same step, and every rank gets the same answer, so
// that all take the same decisions (the step, a stop, an output) and the
// run gives the one-process bits (ranks/README.md).
#pragma once

#include <climits>
#include <utility>
#include <vector>

#include "contact/contact.hpp"
#include "model/model.hpp"
#include "model/step_types.hpp"
#include "output/write_outputs.hpp"
#include "step/energy_terms.hpp"

namespace impact {

// What the ranks agree on once a step, with the energies (sum_energies):
// in, this rank's; out, all ranks'.
struct RankStepFlags {
  int bad_node = INT_MAX;     // the first node (global id) with a non-finite x or v
  bool bad_position = false;  // its position is the non-finite one (else its velocity)
  int signal = 0;             // a signal received (the largest number)
  int sweeps = 0;             // the contact solve's most sweeps
  bool unconverged = false;
  bool row_due = false, frame_due = false;  // rank 0's output schedule (OutputWriter::due)
  bool frames_left = false;                 // rank 0's: frames remain (an interrupted run's last)
};

class RankCoupling {
 public:
  virtual ~RankCoupling() = default;
  virtual int rank() const = 0;
  virtual int ranks() const = 0;
  // Between the element pass and the gather: the corner slots of the other
  // ranks' elements at the nodes this rank holds.
  virtual void exchange_corners(Model& m) = 0;
  // The element pass's check over all ranks: the smallest step and the
  // first inverted element, in the one-process order of batches and
  // elements (the element ids then are the batch's, not the rank's).
  virtual void reduce_check(ElementCheck& c) = 0;
  // Per body, the sum of node_energy_terms over its nodes as one process
  // sums them (step/stages.hpp sum_node_energies, with the bounds'
  // exponents), and the flags.
  virtual void sum_energies(const Model& m, const StepTimes& st,
                            std::vector<EnergyExponents>& exponents,
                            std::vector<EnergySums>& sums, RankStepFlags& flags) = 0;
  // Rank 0: the whole model, which the outputs are written from (history
  // rows, frames, the summary); null on the other ranks.
  virtual const Model* output_model() const = 0;
  // Collective, when a history row is due: the probes' node sums of all
  // ranks (probe_sums, probe_moments; write_outputs.hpp) from each rank's
  // model at t^n, and on rank 0's output model the pairs' force sums from
  // the contacts' impulses over dt_n and the penalty forces against
  // surfaces.
  virtual void gather_outputs(const StepView& local, const std::vector<ContactPoint>& contacts,
                              const std::vector<Vec3>& impulses, double dt_n,
                              const std::vector<PenaltyRecord>& penalty) = 0;
  virtual const ProbeNodeSums* probe_sums() const = 0;
  virtual const ProbeNodeSums* probe_moments() const = 0;
  // When a frame is due, on every rank: its pieces of the frame from its
  // model (ranks/frame_pieces.hpp) into DIR/frames. Throws OutputError.
  virtual void write_frame_pieces(const StepView& local, const std::string& dir) = 0;
  // A node of this rank's model: its id in the whole model.
  virtual int global_node_id(int local) const = 0;
  // A node of the whole model (global id): its body and index in the body.
  virtual std::pair<int, int> body_node(int global) const = 0;
  // At the end of a run (summary.json): the largest rank's seconds in the
  // step's communication (waiting included), the bytes all ranks sent a
  // step for it, and the largest rank's seconds gathering outputs to rank 0.
  virtual void communication(long steps, double& seconds, double& bytes_per_step,
                             double& gather_seconds) = 0;
  // The frames written so far (checkpoints: the pieces' numbering).
  virtual int frames_written() const = 0;
  virtual void set_frames_written(int frames) = 0;
  // Whether every rank's `ok` is true.
  virtual bool all(bool ok) = 0;
  // Ends every rank's process with `code` (rank 0 could not write an
  // output mid-run, while the others wait for it in a collective).
  [[noreturn]] virtual void abort(int code) = 0;
  // E_0 of the whole model, summed as one process sums it (Simulation).
  virtual double initial_energy() const = 0;
};

}  // namespace impact
