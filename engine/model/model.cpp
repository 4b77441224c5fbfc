// The model's small members (model.hpp).
#include "model/model.hpp"

#include "model/parallel_fill.hpp"

namespace impact {

void NodalState::resize(int n) {
  for (auto* a : {&x, &v, &v_old, &v_star, &f_int, &f_hg, &f_ext, &f_contact, &f_int_old, &f_hg_old,
                  &f_ext_old, &fc_normal, &fc_tangent, &fc_surface_velocity, &fc_normal_old,
                  &fc_tangent_old, &fc_surface_velocity_old})
    parallel_assign(*a, static_cast<std::size_t>(n), Vec3(Vec3::Zero()));
  mass.assign(n, 0.0);
  inv_mass.assign(n, 0.0);
}

int Model::element_count() const {
  int n = 0;
  for (const auto& b : batches) n += b.size();
  for (const auto& r : rods) n += r.size();
  return n;
}

double initial_kinetic_energy(const Model& m) {
  double e0 = 0;
  for (int i = 0; i < m.state.size(); ++i)
    if (m.rigid_of_node[i] < 0) e0 += 0.5 * m.state.mass[i] * m.state.v[i].squaredNorm();
  for (const RigidBody& rb : m.rigid)  // its own mass and inertia (account_energy.cpp)
    e0 += rb.kinetic_energy(rb.velocity, rb.omega);
  for (int r = 0; r < m.rod_nodes.size(); ++r)  // rods' spin (step/account_energy.cpp)
    e0 += 0.5 * m.rod_nodes.omega[r].dot(m.rod_nodes.L[r]);
  return e0;
}

int Model::body_index(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(bodies.size()); ++i)
    if (bodies[i].name == name) return i;
  return -1;
}

}  // namespace impact
