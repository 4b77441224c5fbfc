// The element pass, first stage of the step (DESIGN.md "The step"):
// dispatch once per element batch to its family's kernel (hex8 and quad4
// one-point with hourglass control in compute_internal_forces.cpp, tet4 and
// tri3 in simplex_kernels.cpp, hex8_full in hex8_full.cpp).
#pragma once

#include <functional>
#include <limits>
#include <vector>

#include "model/model.hpp"
#include "model/step_types.hpp"

namespace impact {

namespace kernel {
// What one chunk of elements found: its smallest stable step and the first
// inverted element, reduced serially in chunk order.
struct ChunkResult {
  double dt_min = std::numeric_limits<double>::infinity();
  int dt_element = -1;
  int inverted = -1;
  double inverted_volume = 0;
  int eroded = 0;  // elements of the chunk that eroded in this pass
};
}  // namespace kernel

// The element pass's buffers, kept from step to step (the step allocates
// nothing once running): one result per chunk of a batch.
struct ElementWorkspace {
  std::vector<kernel::ChunkResult> chunks;
  // A model that is one MPI rank's share (issue 17): called between the
  // element pass and the gather, to receive the other ranks' corner slots
  // at the nodes it holds (RankCoupling::exchange_corners). Empty: one
  // process.
  std::function<void(Model&)> before_gather;
};

// Which build of the one-point hex8 kernel runs (hex8_lanes.hpp): the
// fastest the processor has (automatic, the default), or one named, for
// the tests and benchmarks that compare them (avx2 falls back to portable
// where the processor lacks it). Set it before a run, not during one.
enum class Hex8Kernel { automatic, scalar, portable, avx2 };
void set_hex8_kernel(Hex8Kernel k);
// The build that runs under the current setting ("scalar", "portable", "avx2").
const char* hex8_kernel_name();

// f_int (stress + bulk viscosity) and f_hg at x^n from v^{n-1/2}; element
// stable steps. Parallel over elements, deterministic gather per node.
ElementCheck compute_internal_forces(Model& m, double dt_prev, ElementWorkspace& ws);
// The same with a workspace of its own (tests, one-off evaluations).
inline ElementCheck compute_internal_forces(Model& m, double dt_prev) {
  ElementWorkspace ws;
  return compute_internal_forces(m, dt_prev, ws);
}

}  // namespace impact
