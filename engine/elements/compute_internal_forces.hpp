// The element pass, first stage of the step (DESIGN.md "The step"):
// dispatch once per element batch to its family's kernel (hex8 and quad4
// one-point with hourglass control in compute_internal_forces.cpp, tet4 and
// tri3 in simplex_kernels.cpp, hex8_full in hex8_full.cpp).
#pragma once

#include "model/model.hpp"
#include "model/step_types.hpp"

namespace impact {

// f_int (stress + bulk viscosity) and f_hg at x^n from v^{n-1/2}; element
// stable steps. Parallel over elements, deterministic gather per node.
ElementCheck compute_internal_forces(Model& m, double dt_prev);

}  // namespace impact
