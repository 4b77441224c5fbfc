// RankCoupling over MPI (issue 17; run/rank_coupling.hpp): what a rank's
// Simulation asks of the others, each a collective call on `comm`.
// - exchange_corners: the corner slots, point to point (halo_exchange.hpp).
// - reduce_check: one MPI_Allgather of each rank's smallest step and first
//   inverted element, reduced in rank order to the one-process choice.
// - sum_energies: each rank folds its owned nodes' energy terms
//   (step/energy_terms.hpp); one MPI_Allreduce adds the folds, exactly, and
//   combines the step's flags (a second one on a step whose terms outgrew
//   the folds' bounds).
// - gather_outputs: when a history row is due, the probes' exact node
//   sums over each rank's owned nodes (write_outputs.hpp ProbeNodeSums),
//   added by MPI_Allreduce (twice with an angular_velocity probe), and one
//   MPI_Gatherv of the contacts' forces against surfaces, which rank 0
//   sums per pair in the one-process contact order.
// - write_frame_pieces: no communication; each rank writes its pieces.
#pragma once

#include <mpi.h>

#include <memory>
#include <vector>

#include "ranks/halo_exchange.hpp"
#include "ranks/local_model.hpp"
#include "run/rank_coupling.hpp"

namespace impact {

class MpiCoupling final : public RankCoupling {
 public:
  // lm: this rank's share (its model may have been moved to the
  // Simulation); whole: rank 0's whole model, which it writes the outputs
  // from (null on the other ranks).
  MpiCoupling(MPI_Comm comm, LocalModel lm, std::unique_ptr<Model> whole);
  ~MpiCoupling() override;
  MpiCoupling(const MpiCoupling&) = delete;
  MpiCoupling& operator=(const MpiCoupling&) = delete;

  int rank() const override { return lm_.rank; }
  int ranks() const override { return lm_.ranks; }
  void exchange_corners(Model& m) override;
  void reduce_check(ElementCheck& c) override;
  void sum_energies(const Model& m, const StepTimes& st, std::vector<EnergyExponents>& exponents,
                    std::vector<EnergySums>& sums, RankStepFlags& flags) override;
  const Model* output_model() const override { return whole_.get(); }
  // Rank 0: the whole model the outputs are written from.
  void keep_output_model(std::unique_ptr<Model> whole) { whole_ = std::move(whole); }
  void gather_outputs(const StepView& local, const std::vector<ContactPoint>& contacts,
                      const std::vector<Vec3>& impulses, double dt_n,
                      const std::vector<PenaltyRecord>& penalty) override;
  const ProbeNodeSums* probe_sums() const override { return &probe_sums_; }
  const ProbeNodeSums* probe_moments() const override { return &probe_moments_; }
  void write_frame_pieces(const StepView& local, const std::string& dir) override;
  int global_node_id(int local) const override { return lm_.global_node[local]; }
  std::pair<int, int> body_node(int global) const override;
  double initial_energy() const override { return lm_.initial_energy; }
  bool all(bool ok) override;
  // Whether every rank's `value` is the same and not negative.
  bool agree(long value);
  int frames_written() const override { return frames_; }
  void set_frames_written(int frames) override { frames_ = frames; }
  void communication(long steps, double& seconds, double& bytes_per_step,
                     double& gather_seconds) override;
  [[noreturn]] void abort(int code) override;

 private:
  MPI_Comm comm_;
  LocalModel lm_;
  std::unique_ptr<Model> whole_;
  HaloBuffers halo_;
  // Adds every rank's `p` (its boxes too where `boxes`), on every rank.
  void reduce_probe_sums(ProbeNodeSums& p, bool boxes);

  std::vector<double> send_;
  ProbeNodeSums probe_sums_, probe_moments_;  // the last row's, all ranks'
  std::vector<std::int64_t> probe_words_;     // their reduction's buffer
  // sum_energies' reduction: its buffer, kept from step to step, and the
  // MPI type and operation that reduce it (made at the first step).
  std::vector<double> fold_buffer_;
  MPI_Datatype fold_type_ = MPI_DATATYPE_NULL;
  MPI_Op fold_op_ = MPI_OP_NULL;
  double comm_seconds_ = 0, bytes_sent_ = 0;  // the step's collectives
  double gather_seconds_ = 0;                 // gathering the outputs to rank 0
  int frames_ = 0;                            // frames written
};

}  // namespace impact
