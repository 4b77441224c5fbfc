// The stages of one explicit step (DESIGN.md "The step"), each a free
// function in the file named after it. Simulation::step() calls them in
// order: compute_internal_forces (elements/), apply_loads,
// predict_velocities, detect_contacts and solve_contacts (contact/),
// advance_positions, account_energy (here), write_outputs (output/).
#pragma once

#include <functional>
#include <vector>

#include "contact/contact.hpp"
#include "elements/compute_internal_forces.hpp"
#include "model/model.hpp"
#include "model/step_types.hpp"
#include "step/energy_terms.hpp"

namespace impact {

// f_ext: gravity (and, later, tractions), and the velocities that
// motion: {table | rotation} prescribes over the step to come
// (prescribe_motion). Constraint reactions are added by predict_velocities,
// which knows the velocity the constraint must reach. Needs st.dt_next.
void apply_loads(Model& m, const StepTimes& st);

// The prescribed v^{n+1/2} of the nodes a motion holds and the velocity of
// a surface with a table (prescribe_motion.cpp).
void prescribe_motion(Model& m, const StepTimes& st);

// t^{n+1}: t^n + dt_{n+1/2}, or end_time when that is within rounding of it
// (the last step ends exactly on end_time). At end_time (the final step,
// Simulation::step's test, whose v^{n+1/2} serves only v^n) time runs on:
// a prescribed motion would otherwise stop dead for the final kinetic energy.
inline double next_time(const Model& m, const StepTimes& st) {
  const double remaining = m.def.end_time - st.t;
  if (remaining <= 1e-12 * m.def.end_time) return st.t + st.dt_next;
  return remaining <= st.dt_next * (1 + 1e-9) ? m.def.end_time : st.t + st.dt_next;
}

// v* = v^{n-1/2} + dt_n M^{-1} (f_ext + f_contact - f_int - f_hg), f_contact
// holding the penalty forces of the step; constrained components
// set to their prescribed value, the reaction that takes stored in f_ext.
// Keeps v^{n-1/2} in v_old.
void predict_velocities(Model& m, const StepTimes& st);

// Rod nodes (rod_rotations.cpp): L^{n+1/2} = L^{n-1/2} + dt_n (m_ext -
// m_int), omega^{n+1/2} = R^n J^-1 R^nT L, constraints and their reaction
// moments into m_ext (called by predict_velocities); q^{n+1} =
// exp(dt omega^{n+1/2}) q^n (called by advance_positions).
void predict_rod_rotations(Model& m, const StepTimes& st);
void advance_rod_rotations(Model& m, const StepTimes& st);

// x^{n+1} = x^n + dt_{n+1/2} v^{n+1/2}.
void advance_positions(Model& m, const StepTimes& st);

// The balance of SCENE.md at t^n (Belytschko, Liu & Moran 2000, Sec. 6.2.3):
// W^n = W^{n-1} + 1/2 (x^n - x^{n-1}) . (f^{n-1} + f^n) for internal,
// hourglass and external forces; kinetic energy from v^n (a free rigid
// body's: 1/2 M V^{n-1/2} . V^{n+1/2} + 1/2 omega^{n-1/2} . I omega^{n+1/2}).
// node_sums: each body's sums of node_energy_terms (energy_terms.hpp),
// summed across MPI ranks (ranks/mpi_coupling.cpp); null: summed here.
void account_energy(Model& m, const StepTimes& st, Energies& e,
                    const std::vector<EnergySums>* node_sums = nullptr);

// Who sums which nodes' energy terms: in one process, all; an MPI rank
// folds those it owns and `reduce` adds every rank's folds (ranks/).
struct EnergyParts {
  const std::vector<char>* owned = nullptr;      // per node: folded here (null: every node)
  const std::vector<int>* body_nodes = nullptr;  // per body: its nodes in the whole model
  std::function<void(std::vector<EnergyFolds>&)> reduce;  // null: one part
};

// Per body, the sum of node_energy_terms over its nodes, reproducibly
// (energy_terms.hpp): folded with bounds 2^exponents (per body and term,
// the state Energies::fold_exponents carries from step to step); where a
// term exceeded its bound, all are summed again with bounds from the
// step's largest terms. Collective when `parts.reduce` is.
void sum_node_energies(const Model& m, const StepTimes& st, const EnergyParts& parts,
                       std::vector<EnergyExponents>& exponents, std::vector<EnergySums>& sums);

}  // namespace impact
