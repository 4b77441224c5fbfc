// Penalty contact (method: penalty), the baseline the bi-potential solve
// (solve_contacts.cpp) is compared with (DESIGN.md "Contact": RADIOSS-like,
// k from element stiffness times a scale factor, regularised Coulomb): a
// node behind a surface (g < 0 at x^n) feels the spring force k (-g) n, k
// from its springs (model.hpp) for the contact normal n; friction is Coulomb
// regularised by the contact's own inertia:
// f_t = -min(mu f_n, m |u_t| / dt_n) u_t / |u_t| (a force that at most stops
// the sliding within the step), u_t from v^{n-1/2}, m = 1 / W the contact's
// effective mass. Against a body's facet the masters take -N_i f. A force
// like any other: predict_velocities adds it, account_energy counts its work
// (stored in the springs while they are compressed).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "contact/contact.hpp"
#include "model/parallel_region.hpp"
#include "contact/rigid_view.hpp"
#include "geometry/analytic_surface.hpp"

namespace impact {

namespace {

struct PenaltyForce {
  Vec3 normal, tangent;
};

PenaltyForce penalty_force(double k, double gap, const Vec3& n, const Vec3& u, double mass,
                           double mu, double dtn) {
  const double fn = -k * gap;
  const Vec3 ut = u - u.dot(n) * n;
  Vec3 ft = Vec3::Zero();
  const double speed = ut.norm();
  if (speed > 0 && mu > 0) ft = -std::min(mu * fn, mass * speed / dtn) / speed * ut;
  return {fn * n, ft};
}

}  // namespace

void apply_penalty_contacts(Model& m, const StepTimes& st,
                            const std::vector<ContactPoint>& body_contacts,
                            std::vector<PenaltyRecord>* surface_records) {
  auto& s = m.state;
  if (surface_records) surface_records->clear();
  for (auto& p : m.contacts) {
    p.normal_force = 0;
    p.tangential_force = Vec3::Zero();
    p.active = 0;
  }
  // The four per-node arrays cleared in parallel: serially they were most of
  // the step's serial time (perf, 97k elastic block, 1 thread).
  {
    const ParallelRegion timed;  // model/parallel_region.hpp
    tbb::parallel_for(
        tbb::blocked_range<int>(0, s.size(), 4096), [&](const tbb::blocked_range<int>& r) {
          for (auto* a : {&s.f_contact, &s.fc_normal, &s.fc_tangent, &s.fc_surface_velocity})
            std::fill(a->begin() + r.begin(), a->begin() + r.end(), Vec3::Zero());
        });
  }
  const double dtn = st.dt_n > 0 ? st.dt_n : st.dt_next;
  auto add = [&](ContactPair& pair, int node, const PenaltyForce& f) {
    s.f_contact[node] += f.normal + f.tangent;
    s.fc_normal[node] += f.normal;
    s.fc_tangent[node] += f.tangent;
    pair.normal_force += f.normal.norm();
    pair.tangential_force += f.tangent;
    pair.active += 1;
  };
  for (ContactPair& pair : m.contacts) {
    if (!pair.penalty || pair.kind != ContactPair::Kind::surface) continue;
    const Body& slave = m.bodies[pair.a];
    const Body& surf = m.bodies[pair.b];
    for (int j = 0; j < slave.node_count; ++j) {
      const int i = slave.first_node + j;
      const auto& c = m.info.constraint[i];
      if ((c[0] && c[1] && c[2]) || !(pair.springs_a.density[j] > 0)) continue;
      const SurfacePoint sp = surf.surface.project(s.x[i]);
      if (sp.gap >= 0) continue;
      const double k = pair.springs_a.stiffness(j, sp.normal);
      if (!(k > 0)) continue;
      const PenaltyForce f =
          penalty_force(k, sp.gap, sp.normal, s.v[i] - surf.surface_velocity(sp.closest),
                        s.mass[i], pair.mu, dtn);
      add(pair, i, f);
      if (surface_records)
        surface_records->push_back(
            {static_cast<int>(&pair - m.contacts.data()), i, f.normal.norm(), f.tangent});
      s.fc_surface_velocity[i] = surf.surface_velocity(sp.closest);
    }
  }
  for (const ContactPoint& cp : body_contacts) {
    ContactPair& pair = m.contacts[cp.pair];
    const int sb = m.info.body[cp.node];
    const auto& springs = sb == pair.a ? pair.springs_a : pair.springs_b;
    const double k = springs.stiffness(cp.node - m.bodies[sb].first_node, cp.normal);
    if (!(k > 0)) continue;
    Vec3 u = s.v[cp.node];
    double w = free_inv_mass(m, cp.node);
    for (int i = 0; i < cp.masters; ++i) {
      u -= cp.N[i] * s.v[cp.master_node[i]];
      w += cp.N[i] * cp.N[i] * free_inv_mass(m, cp.master_node[i]);
    }
    if (!(w > 0)) continue;
    const PenaltyForce f = penalty_force(k, cp.gap, cp.normal, u, 1.0 / w, pair.mu, dtn);
    add(pair, cp.node, f);
    for (int i = 0; i < cp.masters; ++i) {
      const int j = cp.master_node[i];
      s.f_contact[j] -= cp.N[i] * (f.normal + f.tangent);
      s.fc_normal[j] -= cp.N[i] * f.normal;
      s.fc_tangent[j] -= cp.N[i] * f.tangent;
    }
  }
}

}  // namespace impact
