// rank_run.hpp: one rank's Simulation.
#include "ranks/rank_run.hpp"

#include <stdexcept>

#include "ranks/partition.hpp"

namespace impact {

MpiSession::MpiSession() {
  int provided = 0;
  // TBB's threads never call MPI: only the step's thread does.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

std::unique_ptr<Simulation> rank_simulation(Model whole, RunOptions options,
                                            std::unique_ptr<MpiCoupling>& coupling) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (const std::string why = ranks_unsupported(whole); !why.empty())
    throw SceneError(whole.def.file + ": this scene has " + why +
                     ", which impact does not yet divide between MPI " +
                     "ranks: run it as one process (impact run SCENE --threads T)");
  Partition p;
  try {
    p = partition_model(whole, size);
  } catch (const std::invalid_argument& e) {
    throw SceneError(whole.def.file + ": " + std::to_string(size) + " MPI ranks: " + e.what());
  }
  LocalModel lm = make_local_model(whole, p, rank);
  Model local = std::move(lm.model);
  coupling = std::make_unique<MpiCoupling>(MPI_COMM_WORLD, std::move(lm), nullptr);
  options.ranks = coupling.get();
  options.contact_model = &whole;
  if (rank != 0) options.quiet = true;
  auto sim = std::make_unique<Simulation>(std::move(local), options);
  // Rank 0 writes the outputs from what they read of the whole model (its
  // arrays freed); the others drop it.
  if (rank == 0) {
    keep_for_outputs(whole);
    coupling->keep_output_model(std::make_unique<Model>(std::move(whole)));
  }
  return sim;
}

}  // namespace impact
