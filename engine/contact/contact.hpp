// The contact stages of the step (DESIGN.md "The step"): detect_contacts
// (node against analytic surface; body pairs in body_contact.hpp),
// apply_penalty_contacts (the penalty baseline) and solve_contacts (the
// velocity-level bi-potential solve; its local laws in contact_laws.hpp).
#pragma once

#include <array>
#include <utility>
#include <vector>

#include "contact/contact_colouring.hpp"
#include "contact/rigid_view.hpp"
#include "model/model.hpp"
#include "model/step_types.hpp"

namespace impact {

// The per-step buffers of detect_contacts and solve_contacts, owned by the
// caller from one step to the next so that they keep their capacity: once
// the contact set has reached its size the stages allocate nothing. Nothing
// in it carries over between steps as state (the warm start is
// Model::contact_memory); a fresh workspace gives the same results.
struct ContactWorkspace {
  // detect_contacts, a rigid ball against a body: its nodes in contact
  // (body-local), and the facet edges already taken this step.
  std::vector<char> ball_touched;
  std::vector<std::pair<int, int>> ball_edges;
  // detect_contacts, a body against an analytic surface: per candidate node
  // (ContactPair::candidates) its projection and whether it is active.
  // (surface_active also: per segment of a rod against a ball, whether it
  // is active, its contact in rod_ball_points.)
  std::vector<SurfacePoint> surface_points;
  std::vector<char> surface_active;
  std::vector<ContactPoint> rod_ball_points;
  // solve_contacts: the impulse of each contact.
  std::vector<Vec3> impulses;
  // Contacts against analytic surfaces only: the contacts by slave node.
  std::vector<int> order;
  // Coupled contacts: per contact its isotropic W (1/m_s + sum N_i^2 / m_i),
  // its whole W when a free rigid body makes it anisotropic, the largest
  // |q| of its last update and whether its local iteration converged.
  std::vector<double> w;
  std::vector<Mat3> w_rigid;
  std::vector<char> anisotropic, local_ok;
  std::vector<double> q_size;
  // The deformable nodes the coupled contacts touch (sorted), each
  // contact's slots in that list, and each slot's velocity change in a sweep.
  std::vector<int> nodes;
  std::vector<std::array<int, 1 + kMaxMasters>> slots;
  std::vector<Vec3> moved;
  // Per model node: marked while the coupled solve numbers its nodes (all 0
  // between solves), and its slot in `nodes`.
  std::vector<std::uint8_t> node_mark;
  std::vector<int> slot_of_node;
  // Per contact: its warm-start impulse was found.
  std::vector<char> warm;
  // Frictional rod contacts (solve_contacts.cpp, "Rod sections"): per model
  // node its rod node (-1: none; built once), per rod node the inverse
  // spatial inertia of its section and whether it may turn (no rotation of
  // it held).
  std::vector<int> rod_of_node;
  std::vector<Mat3> section_inv_inertia;
  std::vector<char> section_free;
  RigidView rigid;
  ContactColouring colouring;
};

// Node-against-analytic-surface contacts whose predicted gap
// g^n + dt_{n+1/2} u*_n falls below zero (body pairs: BodyContactSearch).
void detect_contacts(const Model& m, const StepTimes& st, std::vector<ContactPoint>& out,
                     ContactWorkspace& ws);

// One node's penalty force against an analytic surface, as its pair's sums
// take it (for MPI ranks, which re-sum a pair's nodes in node order:
// ranks/mpi_coupling.cpp).
struct PenaltyRecord {
  int pair, node;
  double fn;  // |normal force|
  Vec3 ft;    // tangential force
};

// Penalty pairs: spring forces at x^n into f_contact (and the per-node
// contact arrays, reset here for the step), before predict_velocities;
// body_contacts: the penalty body pairs' contacts with g^n < 0
// (BodyContactSearch::detect_penalty). surface_records, if given: cleared
// and given every node's force against an analytic surface.
void apply_penalty_contacts(Model& m, const StepTimes& st,
                            const std::vector<ContactPoint>& body_contacts,
                            std::vector<PenaltyRecord>* surface_records = nullptr);

// Impulses P at the velocity level (bi-potential law) so that
// v^{n+1/2} = v* + M^{-1} P obeys g^{n+1} >= 0 and Coulomb's law; per pair
// force sums and the contact work / friction dissipation of the step.
ContactStats solve_contacts(Model& m, const StepTimes& st, const std::vector<ContactPoint>& cps,
                            ContactWorkspace& ws);

}  // namespace impact
