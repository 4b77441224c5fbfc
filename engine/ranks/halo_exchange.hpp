// The corner slots of an exchange plan (exchange_plan.hpp) sent between MPI
// ranks (issue 17): built when IMPACT_MPI is on (CMakeLists.txt).
//
// Each rank sends, to each other rank q, its own slots send_slots[q] (the
// internal and the hourglass force of each, six doubles) and receives
// recv_slots[q] from q into the same slot ids, so that its gather then
// sums every held node's slots in the one-process order. Point-to-point,
// non-blocking, one message each way per neighbour; ranks that share no
// node exchange nothing.
#pragma once

#include <mpi.h>

#include <vector>

#include "model/model.hpp"
#include "ranks/exchange_plan.hpp"

namespace impact {

// Reused between steps (no allocation once sized).
struct HaloBuffers {
  std::vector<std::vector<double>> send, recv;  // per rank
  std::vector<MPI_Request> requests;
};

// MPI errors abort (MPI's default handler on MPI_COMM_WORLD).
void exchange_corner_slots(MPI_Comm comm, const ExchangePlan& plan, std::vector<Vec3>& f_int,
                           std::vector<Vec3>& f_hg, HaloBuffers& buf);

}  // namespace impact
