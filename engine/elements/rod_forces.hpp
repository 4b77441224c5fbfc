// The rod pass of the element stage (issue 15): every RodBatch's element
// forces at x^n, q^n (rod.hpp's kernel), their stable steps, and the gather
// into f_int and RodNodes::m_int. Called by compute_internal_forces after
// the solid batches; a scene without rods does nothing here.
#pragma once

#include "model/model.hpp"
#include "model/step_types.hpp"
#include "elements/rod.hpp"

namespace impact {

// Adds the rods' internal forces to f_int (which the solid gather has just
// written) and writes m_int of every rod node; lowers out.dt_min to the
// rods' smallest element step (out.dt_batch = -2 - the rod batch then).
void rod_internal_forces(Model& m, ElementCheck& out);

// The kernel's section and stiffness of a batch (model.hpp keeps plain numbers).
rod::RodSection rod_section(const RodBatch& b);
rod::RodStiffness rod_stiffness(const RodBatch& b);

}  // namespace impact
