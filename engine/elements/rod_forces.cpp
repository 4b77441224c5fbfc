// The rod pass (rod_forces.hpp). Per element in parallel: rod::element_forces
// and rod::element_stable_step into the batch's per-element arrays; then per
// node, the element before it (its b end) and the element after it (its a
// end), in that order: the same sums for any thread count.
#include "elements/rod_forces.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "model/parallel_region.hpp"

namespace impact {

rod::RodSection rod_section(const RodBatch& b) {
  rod::RodSection s;
  s.area = b.area;
  s.I1 = b.I1;
  s.I2 = b.I2;
  s.J = b.J;
  s.shear_factor = b.shear_factor;
  return s;
}

rod::RodStiffness rod_stiffness(const RodBatch& b) {
  rod::RodStiffness k;
  k.EA = b.EA;
  k.GA1 = b.GA1;
  k.GA2 = b.GA2;
  k.EI1 = b.EI1;
  k.EI2 = b.EI2;
  k.GJ = b.GJ;
  return k;
}

void rod_internal_forces(Model& m, ElementCheck& out) {
  RodNodes& rn = m.rod_nodes;
  for (RodBatch& b : m.rods) {
    const rod::RodSection sec = rod_section(b);
    const rod::RodStiffness k = rod_stiffness(b);
    const int ne = b.size();
    {
      const ParallelRegion timed;  // model/parallel_region.hpp
      tbb::parallel_for(tbb::blocked_range<int>(0, ne, 256), [&](const tbb::blocked_range<int>& r) {
        for (int e = r.begin(); e < r.end(); ++e) {
          const int ia = b.conn[2 * e], ib = b.conn[2 * e + 1];
          const int ra = b.first_rod_node + (ia - m.bodies[b.body].first_node);
          const int rb = b.first_rod_node + (ib - m.bodies[b.body].first_node);
          const rod::RodNode a{m.state.x[ia], rn.q[ra]}, bn{m.state.x[ib], rn.q[rb]};
          const rod::RodReference ref{b.L0[e], b.Gamma0[e], b.kappa0[e]};
          const rod::RodForces f =
              rod::element_forces(a, bn, ref, k, sec, b.density, b.dt_element[e]);
          b.N[e] = f.N;
          b.M[e] = f.M;
          b.node_terms[4 * e + 0] = f.f_a;
          b.node_terms[4 * e + 1] = f.m_a;
          b.node_terms[4 * e + 2] = f.f_b;
          b.node_terms[4 * e + 3] = f.m_b;
        }
      });
    }
    for (int e = 0; e < ne; ++e)
      if (b.dt_element[e] < out.dt_min) {
        out.dt_min = b.dt_element[e];
        out.dt_batch = -2 - static_cast<int>(&b - m.rods.data());  // rod batch (ElementCheck)
        out.dt_element = e;
      }
    const int nn = b.node_count;
    const int first = m.bodies[b.body].first_node;
    const ParallelRegion timed;
    tbb::parallel_for(tbb::blocked_range<int>(0, nn, 1024), [&](const tbb::blocked_range<int>& r) {
      for (int j = r.begin(); j < r.end(); ++j) {
        Vec3 f = Vec3::Zero(), mo = Vec3::Zero();
        const int before = j > 0 ? j - 1 : (b.closed ? ne - 1 : -1);
        const int after = j < ne ? j : -1;
        if (before >= 0) {
          f += b.node_terms[4 * before + 2];
          mo += b.node_terms[4 * before + 3];
        }
        if (after >= 0) {
          f += b.node_terms[4 * after + 0];
          mo += b.node_terms[4 * after + 1];
        }
        m.state.f_int[first + j] += f;
        rn.m_int[b.first_rod_node + j] = mo;
      }
    });
  }
}

}  // namespace impact
