// Rod bodies (element: rod, issue 15): the RodBatch of a body and its rod
// nodes: reference frames, reference strains, lumped masses and inertias;
// their rotation constraints.
//
// Reference frames: d3 the node's tangent (generate_rod: the mean of the
// adjacent segments' directions), d1 from the first node by parallel
// transport (the smallest rotation taking one node's tangent to the next
// applied to d1), d2 = d3 x d1. Any frame field would do: the elements'
// reference strains (rod::reference_state of these frames) make the
// initial state stress-free. A straight rod along axis a has d3 = e_a,
// d1 = e_{a+1}, d2 = e_{a+2}.
#include <cmath>

#include "elements/rod.hpp"
#include "setup/setup_parts.hpp"

namespace impact {

void make_rod(Model& m, int body, const RodMesh& mesh, int material) {
  const BodyDef& bd = m.def.bodies[body];
  const MaterialDef& md = m.def.materials[material];
  Body& bo = m.bodies[body];
  RodBatch b;
  b.body = body;
  b.material = material;
  b.closed = mesh.closed;
  const rod::RodSection sec = bd.section.circle()
                                  ? rod::RodSection::circle(bd.section.radius)
                                  : rod::RodSection::rectangle(bd.section.width, bd.section.height);
  const rod::RodStiffness k = rod::RodStiffness::from(md.young, md.poisson, sec);
  b.area = sec.area, b.I1 = sec.I1, b.I2 = sec.I2, b.J = sec.J, b.shear_factor = sec.shear_factor;
  b.radius = bd.section.circle() ? bd.section.radius
                                 : 0.5 * std::hypot(bd.section.width, bd.section.height);
  b.EA = k.EA, b.GA1 = k.GA1, b.GA2 = k.GA2, b.EI1 = k.EI1, b.EI2 = k.EI2, b.GJ = k.GJ;
  b.density = md.density;
  RodNodes& rn = m.rod_nodes;
  b.first_rod_node = rn.size();
  b.node_count = bo.node_count;
  const int n = bo.node_count;
  // Frames by parallel transport.
  std::vector<Eigen::Quaterniond> q(n);
  const Vec3& t0 = mesh.tangent[0];
  int big = 0;
  for (int c = 1; c < 3; ++c)
    if (std::abs(t0[c]) > std::abs(t0[big])) big = c;
  const Vec3 e = Vec3::Unit((big + 1) % 3);
  Vec3 d1 = (e - e.dot(t0) * t0).normalized();
  for (int j = 0; j < n; ++j) {
    const Vec3& t = mesh.tangent[j];
    if (j > 0) {
      d1 = Eigen::Quaterniond::FromTwoVectors(mesh.tangent[j - 1], t) * d1;
      d1 = (d1 - d1.dot(t) * t).normalized();
    }
    Mat3 R;
    R.col(0) = d1;
    R.col(1) = t.cross(d1);
    R.col(2) = t;
    q[j] = Eigen::Quaterniond(R).normalized();
  }
  for (int j = 0; j < n; ++j) {
    rn.node.push_back(bo.first_node + j);
    rn.q.push_back(q[j]);
    rn.inertia.push_back(Vec3::Zero());
  }
  for (int j = 0; j < n; ++j) m.state.mass[bo.first_node + j] = 0;
  for (const auto& s : mesh.segments) {
    const int ia = bo.first_node + s[0], ib = bo.first_node + s[1];
    b.conn.push_back(ia);
    b.conn.push_back(ib);
    const rod::RodReference ref =
        rod::reference_state({m.info.X[ia], q[s[0]]}, {m.info.X[ib], q[s[1]]});
    b.L0.push_back(ref.L0);
    b.Gamma0.push_back(ref.Gamma0);
    b.kappa0.push_back(ref.kappa0);
    const rod::RodNodeMass nm = rod::lumped_node_mass(md.density, sec, ref.L0);
    for (int j : {s[0], s[1]}) {
      m.state.mass[bo.first_node + j] += nm.mass;
      rn.inertia[b.first_rod_node + j] += nm.inertia;
    }
  }
  for (int j = 0; j < n; ++j) {
    const int i = bo.first_node + j;
    m.state.inv_mass[i] = m.state.mass[i] > 0 ? 1 / m.state.mass[i] : 0.0;
  }
  const std::size_t total = rn.node.size();
  for (auto* a : {&rn.L, &rn.omega, &rn.omega_old, &rn.m_int, &rn.m_ext, &rn.m_int_old,
                  &rn.m_ext_old, &rn.m_contact, &rn.m_contact_old, &rn.prescribed})
    a->resize(total, Vec3::Zero());
  rn.constraint.resize(total, {0, 0, 0});
  const int ne = b.size();
  b.N.assign(ne, Vec3::Zero());
  b.M.assign(ne, Vec3::Zero());
  b.node_terms.assign(4 * static_cast<std::size_t>(ne), Vec3::Zero());
  b.dt_element.assign(ne, 0.0);
  m.rods.push_back(std::move(b));
}

int rod_node_of(const Model& m, int node) {
  const int body = m.info.body[node];
  const RodBatch* b = m.rod_of(body);
  return b ? b->first_rod_node + (node - m.bodies[body].first_node) : -1;
}

void finish_rod_rotations(Model& m) {
  RodNodes& rn = m.rod_nodes;
  for (int r = 0; r < rn.size(); ++r) {
    for (int k = 0; k < 3; ++k) {
      if (rn.constraint[r][k] == 1) rn.omega[r][k] = 0;
      if (rn.constraint[r][k] == 2) rn.omega[r][k] = rn.prescribed[r][k];
    }
    rn.omega_old[r] = rn.omega[r];
    rn.L[r] = rn.spatial_inertia(r) * rn.omega[r];
  }
}

}  // namespace impact
