// The types the stages of a step share (DESIGN.md "The step"): the time
// levels of step n, what the element pass found, one active contact, the
// contact solve's statistics, the energy account, and what a run reports.
// Plain data below every stage (elements, contact, output, step, run).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "model/model.hpp"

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
  // Where dt_min is: a solid batch (>= 0) and its element; a rod batch r
  // as -2 - r and its element; -1: none.
  int dt_batch = -1, dt_element = -1;
  int inverted_batch = -1, inverted_element = -1;
  double inverted_volume = 0;
  int eroded = 0;  // elements that eroded in this pass (alive == 2, elements/erosion.hpp)
};

// The most master nodes one contact holds (a mortar row, mortar.hpp).
inline constexpr int kMaxMasters = 16;

// One active contact: a slave node against an analytic surface (masters = 0)
// or against the master surface of a body: the nodes of the facet holding
// its closest point and their shape functions N_i there (node to surface),
// or its mortar weights kappa_i over the master nodes its support faces
// (mortar.hpp); the relative velocity is u = v_s - sum_i N_i v_i.
// Two rod segments (contact/rod_contact.hpp): the point s of segment A
// (weights 1 - s, s on its nodes) against t of segment B. The slave is A's
// node of larger weight w; the constraint is written per unit of it (u / w,
// g / w): A's other node is a master of weight -w_other / w on the slave's
// side (same_side), B's nodes masters of (1 - t) / w and t / w. The impulse
// the solve finds is w times the contact's, so the forces are those of the
// contact exactly; slave_weight gives w back for the pair's force sums.
struct ContactPoint {
  int pair = 0;
  int node = 0;
  Vec3 normal = Vec3::UnitZ();  // master normal, pointing toward the slave
  double gap = 0;               // g^n
  Vec3 surface_velocity = Vec3::Zero();
  int masters = 0;
  // Rod contacts: the first same_side masters (0 or 1) are on the slave's
  // side of the contact (their section's surface point is -normal from
  // them, as the slave's). In the padding after `masters`: no larger.
  int same_side = 0;
  std::array<int, kMaxMasters> master_node{};
  std::array<double, kMaxMasters> N{};
};

// The way from master i of a contact to its contact point: +normal, or
// -normal for a master on the slave's side (a rod segment's other node).
inline Vec3 master_towards(const ContactPoint& cp, int i) {
  return i < cp.same_side ? Vec3(-cp.normal) : cp.normal;
}

// The slave's weight w of a rod contact (ContactPoint), from its same-side
// master's N = -(1 - w) / w; 1 for every other contact.
inline double slave_weight(const ContactPoint& cp) {
  return cp.same_side > 0 ? 1.0 / (1.0 - cp.N[0]) : 1.0;
}

// What one contact solve did (solve_contacts).
struct ContactStats {
  int active = 0;
  int sweeps = 0;         // Gauss-Seidel sweeps of the coupled contacts
  double residual = 0;    // largest impulse change of the last sweep, relative
  bool converged = true;  // false: the sweep budget ran out (reported)
};

// The first steps of a run that starts from rest have energies of
// round-off size, and the second-order error of the balance is a large
// fraction of them: neither the 10% stop nor max_abs_error looks at them
// (max_abs_error does at the last step, step/account_energy.cpp).
inline constexpr long kEnergyGraceSteps = 20;

// Per body, one exponent per term of the balance (step/energy_terms.hpp).
using EnergyExponents = std::array<int, 7>;

struct Energies {
  double kinetic = 0, internal = 0, hourglass = 0, contact_work = 0, friction = 0, external = 0;
  double external_nodal = 0;            // work of f_ext (gravity, reactions) on the nodes
  double initial = 0;                   // E_0
  double scale = 0;                     // max over the run of E_kin, E_int, |W_ext|, E_0
  double error = 0, max_abs_error = 0;  // max after kEnergyGraceSteps and at the end
  std::vector<double> body_kinetic, body_internal;
  // The energy that left with eroded elements (a sink of the balance; README
  // "Failure and erosion"), in all and per body; taken out of `internal`.
  double eroded = 0;
  std::vector<double> body_eroded;
  // Per body and term of the balance, the exponent e of the bound 2^e its
  // node sum is folded with (step/energy_terms.hpp): state, carried from
  // step to step and in checkpoints, since the sums' low bits depend on it.
  std::vector<EnergyExponents> fold_exponents;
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

// Where a run's time went, per stage of DESIGN.md (Simulation::step()).
struct StepProfile {
  static constexpr int kStages = 8;
  static constexpr std::array<const char*, kStages> kNames{
      "compute_internal_forces", "apply_loads",    "predict_velocities", "detect_contacts",
      "solve_contacts",          "account_energy", "write_outputs",      "advance_positions"};
  std::array<double, kStages> seconds{};
  // Frames are written on a thread of their own, overlapping the steps:
  // its busy time (write_outputs above holds only what the step's thread
  // spent, filling a frame and waiting for the one before).
  double frame_thread_seconds = 0;
};

// What a run reports (summary.json, the CLI's exit status).
struct RunResult {
  std::string status = "completed";  // completed | unstable | interrupted | output_failed
  std::string diagnostic;
  long steps = 0;
  double final_time = 0;
  double wall_seconds = 0;
  double dt_min = 0, dt_max = 0;
  Energies energies;
  StepProfile profile;
  int exit_code = 0;
  int threads = 1;
  int ranks = 1;  // MPI ranks (issue 17): summary.json's `ranks` when more than 1
  // On ranks (RankCoupling::communication): the step's communication
  // seconds and bytes a step, the outputs' gathering seconds.
  double communication_seconds = 0, bytes_per_step = 0, output_gather_seconds = 0;
  long contact_unconverged_steps = 0;  // steps whose contact sweeps ran out of budget
  int contact_max_sweeps = 0;
  bool summary_written = false;  // summary.json was written (not when its folder could not be made)
};

}  // namespace impact
