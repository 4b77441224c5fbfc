// The corner slots of an exchange plan (exchange_plan.hpp) sent between MPI
// ranks (issue 17): built when IMPACT_MPI is on (CMakeLists.txt).
//
// Each rank sends, to each rank it links to, its own slots `send` (the
// internal and the hourglass force of each, six doubles) and receives that
// rank's into `recv`, so that its gather then sums every held node's slots
// in the one-process order (the whole model's slot ids, slot_links(plan),
// or a rank's model's, LocalModel::neighbours). Point-to-point,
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
  std::vector<std::vector<double>> send, recv;  // per link
  std::vector<MPI_Request> requests;
};

// MPI errors abort (MPI's default handler on MPI_COMM_WORLD).
void exchange_corner_slots(MPI_Comm comm, const std::vector<SlotLink>& links,
                           std::vector<Vec3>& f_int, std::vector<Vec3>& f_hg, HaloBuffers& buf);

}  // namespace impact
