// Visitors over a model's per-node and per-element arrays, so that code
// that writes, reads or divides them (checkpoints, model/checkpoint_io.cpp;
// the per-rank models, ranks/local_model.cpp) names every array once.
#pragma once

#include "model/model.hpp"

namespace impact {

// Every nodal array of NodalState, in one order for writing and reading.
template <class State, class F>
void for_each_nodal_array(State& s, F&& f) {
  f(s.x, "x");
  f(s.v, "v");
  f(s.v_old, "v_old");
  f(s.v_star, "v_star");
  f(s.f_int, "f_int");
  f(s.f_hg, "f_hg");
  f(s.f_ext, "f_ext");
  f(s.f_contact, "f_contact");
  f(s.fc_normal, "fc_normal");
  f(s.fc_tangent, "fc_tangent");
  f(s.fc_surface_velocity, "fc_surface_velocity");
  f(s.fc_normal_old, "fc_normal_old");
  f(s.fc_tangent_old, "fc_tangent_old");
  f(s.fc_surface_velocity_old, "fc_surface_velocity_old");
  f(s.f_int_old, "f_int_old");
  f(s.f_hg_old, "f_hg_old");
  f(s.f_ext_old, "f_ext_old");
}

// The changing arrays of an element batch (per point or per element).
template <class Batch, class F>
void for_each_batch_array(Batch& b, F&& f) {
  f(b.F, "F");
  f(b.stress, "stress");
  f(b.state, "material state");
  f(b.wave_speed, "wave_speed");
  f(b.hg_force, "hourglass forces");
  f(b.dt_element, "element steps");
  f(b.alive, "live elements");
  f(b.damage, "damage");
  f(b.damage_strain, "damage plastic strains");
}

// The arrays of an element batch fixed at setup, per element (or per
// point): with for_each_batch_array every per-element array of the batch.
template <class Batch, class F>
void for_each_batch_reference_array(Batch& b, F&& f) {
  f(b.grad0, "reference gradients");
  f(b.volume0, "reference volumes");
  f(b.radius0, "reference radii");
  f(b.mass_factor, "mass factors");
  f(b.point_ref, "point reference data");
}

}  // namespace impact
