// The stages of one explicit step (DESIGN.md "The step"), each a free
// function in the file named after it. Simulation::step() calls them in order.
#pragma once

#include <array>
#include <vector>

#include "model.hpp"

namespace impact {

// Time levels of step n: t^n, dt_{n-1/2} (the step that led to x^n),
// dt_{n+1/2} (the next one) and dt_n = (dt_{n-1/2} + dt_{n+1/2}) / 2, the
// interval over which the forces at x^n change the velocity
// (Belytschko, Liu & Moran 2000, Box 6.1, variable step central difference).
struct StepTimes {
  long step = 0;
  double t = 0;
  double dt_prev = 0;  // dt_{n-1/2}; 0 at n = 0
  double dt_next = 0;  // dt_{n+1/2}
  double dt_n = 0;
};

// What the element pass found: the smallest element stable step (and where)
// and the first inverted element, if any.
struct ElementCheck {
  double dt_min = 0;
  int dt_batch = -1, dt_element = -1;
  int inverted_batch = -1, inverted_element = -1;
  double inverted_volume = 0;
};

// f_int (stress + bulk viscosity) and f_hg at x^n from v^{n-1/2}; element
// stable steps. Parallel over elements, deterministic gather per node.
ElementCheck compute_internal_forces(Model& m, double dt_prev);

// f_ext: gravity (and, later, tractions). Constraint reactions are added by
// predict_velocities, which knows the velocity the constraint must reach.
void apply_loads(Model& m);

// v* = v^{n-1/2} + dt_n M^{-1} (f_ext + f_contact - f_int - f_hg), f_contact
// holding the penalty forces of the step; constrained components
// set to their prescribed value, the reaction that takes stored in f_ext.
// Keeps v^{n-1/2} in v_old.
void predict_velocities(Model& m, const StepTimes& st);

// The most master nodes one contact holds (a mortar row, mortar.hpp).
inline constexpr int kMaxMasters = 16;

// One active contact: a slave node against an analytic surface (masters = 0)
// or against the master surface of a body: the nodes of the facet holding
// its closest point and their shape functions N_i there (node to surface),
// or its mortar weights kappa_i over the master nodes its support faces
// (mortar.hpp); the relative velocity is u = v_s - sum_i N_i v_i.
struct ContactPoint {
  int pair = 0;
  int node = 0;
  Vec3 normal = Vec3::UnitZ();  // master normal, pointing toward the slave
  double gap = 0;               // g^n
  Vec3 surface_velocity = Vec3::Zero();
  int masters = 0;
  std::array<int, kMaxMasters> master_node{};
  std::array<double, kMaxMasters> N{};
};

// Node-against-analytic-surface contacts whose predicted gap
// g^n + dt_{n+1/2} u*_n falls below zero (body pairs: BodyContactSearch).
void detect_contacts(const Model& m, const StepTimes& st, std::vector<ContactPoint>& out);

// Penalty pairs: spring forces at x^n into f_contact (and the per-node
// contact arrays, reset here for the step), before predict_velocities;
// body_contacts: the penalty body pairs' contacts with g^n < 0
// (BodyContactSearch::detect_penalty).
void apply_penalty_contacts(Model& m, const StepTimes& st, const std::vector<ContactPoint>& body_contacts);

struct ContactStats {
  int active = 0;
  int sweeps = 0;          // Gauss-Seidel sweeps of the coupled contacts
  double residual = 0;     // largest impulse change of the last sweep, relative
  bool converged = true;   // false: the sweep budget ran out (reported)
};
// Impulses P at the velocity level (bi-potential law) so that
// v^{n+1/2} = v* + M^{-1} P obeys g^{n+1} >= 0 and Coulomb's law; per pair
// force sums and the contact work / friction dissipation of the step.
ContactStats solve_contacts(Model& m, const StepTimes& st, const std::vector<ContactPoint>& cps);

// x^{n+1} = x^n + dt_{n+1/2} v^{n+1/2}.
void advance_positions(Model& m, const StepTimes& st);

// The first steps of a run that starts from rest have energies of
// round-off size, and the second-order error of the balance is a large
// fraction of them: neither the 10% stop nor max_abs_error looks at them.
inline constexpr long kEnergyGraceSteps = 20;

struct Energies {
  double kinetic = 0, internal = 0, hourglass = 0, contact_work = 0, friction = 0, external = 0;
  double external_nodal = 0;  // work of f_ext (gravity, reactions) on the nodes
  double initial = 0;   // E_0
  double scale = 0;     // max over the run of E_kin, E_int, |W_ext|, E_0
  double error = 0, max_abs_error = 0;  // max over the steps after kEnergyGraceSteps
  std::vector<double> body_kinetic, body_internal;
};

// The velocity at t^n (Belytschko, Liu & Moran 2000, Box 6.1):
// v^n = v^{n-1/2} + (dt_{n-1/2} / 2) a^n with a^n the whole acceleration,
// contact impulses (forces P / dt_n at t^n) included, i.e.
// v^n = v_old + (dt_prev / (2 dt_n)) (v^{n+1/2} - v_old). At t = 0 there is
// no half step behind: v^0 is the initial velocity after the impulses of t^0.
// The weight dt_prev / (2 dt_n) of that interpolation (0 at t = 0).
inline double half_step_weight(const StepTimes& st) {
  return st.dt_prev > 0 && st.dt_n > 0 ? 0.5 * st.dt_prev / st.dt_n : 0.0;
}
inline Vec3 velocity_at_n(const NodalState& s, const StepTimes& st, int i) {
  if (st.dt_prev == 0) return s.v_old[i] + (s.v[i] - s.v_star[i]);
  return s.v_old[i] + half_step_weight(st) * (s.v[i] - s.v_old[i]);
}

// The balance of SCENE.md at t^n (Belytschko, Liu & Moran 2000, Sec. 6.2.3):
// W^n = W^{n-1} + 1/2 (x^n - x^{n-1}) . (f^{n-1} + f^n) for internal,
// hourglass and external forces; kinetic energy from v^n (a free rigid
// body's: 1/2 M V^{n-1/2} . V^{n+1/2} + 1/2 omega^{n-1/2} . I omega^{n+1/2}).
void account_energy(Model& m, const StepTimes& st, Energies& e);

}  // namespace impact
