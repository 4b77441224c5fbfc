// `mpirun -np N impact run SCENE` (issue 17): the MPI session and one
// rank's Simulation of its share of the scene (IMPACT_MPI).
#pragma once

#include <memory>

#include "ranks/mpi_coupling.hpp"
#include "run/simulation.hpp"

namespace impact {

// MPI_Init at construction, MPI_Finalize at destruction (once a process).
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

// This rank's Simulation of `whole` divided between the session's ranks
// (METIS, ranks/partition.hpp): its coupling (which must outlive it) into
// `coupling`. Throws SceneError naming the scene for what the first
// version cannot divide (ranks_unsupported), the same on every rank.
std::unique_ptr<Simulation> rank_simulation(Model whole, RunOptions options,
                                            std::unique_ptr<MpiCoupling>& coupling);

}  // namespace impact
