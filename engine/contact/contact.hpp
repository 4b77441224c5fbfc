// The contact stages of the step (DESIGN.md "The step"): detect_contacts
// (node against analytic surface; body pairs in body_contact.hpp),
// apply_penalty_contacts (the penalty baseline) and solve_contacts (the
// velocity-level bi-potential solve).
#pragma once

#include <vector>

#include "model/model.hpp"
#include "model/step_types.hpp"

namespace impact {

// Node-against-analytic-surface contacts whose predicted gap
// g^n + dt_{n+1/2} u*_n falls below zero (body pairs: BodyContactSearch).
void detect_contacts(const Model& m, const StepTimes& st, std::vector<ContactPoint>& out);

// Penalty pairs: spring forces at x^n into f_contact (and the per-node
// contact arrays, reset here for the step), before predict_velocities;
// body_contacts: the penalty body pairs' contacts with g^n < 0
// (BodyContactSearch::detect_penalty).
void apply_penalty_contacts(Model& m, const StepTimes& st, const std::vector<ContactPoint>& body_contacts);

// Impulses P at the velocity level (bi-potential law) so that
// v^{n+1/2} = v* + M^{-1} P obeys g^{n+1} >= 0 and Coulomb's law; per pair
// force sums and the contact work / friction dissipation of the step.
ContactStats solve_contacts(Model& m, const StepTimes& st, const std::vector<ContactPoint>& cps);

}  // namespace impact
