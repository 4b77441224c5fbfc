// One node's terms of the energy balance at t^n (account_energy.cpp), and
// how they are summed per body: each term into a folded sum
// (model/folded_sum.hpp) whose bound all parts agree on, so that the sum
// is the same bits for any thread count and any division of the nodes
// between MPI ranks (issue 17), each rank folding the nodes it owns and
// one reduction adding the folds (ranks/mpi_coupling.cpp). Every rank
// computes a term with this function, so a term is the same bits wherever
// it is computed.
#pragma once

#include <array>
#include <cstddef>
#include <tuple>
#include <vector>

#include "model/folded_sum.hpp"
#include "model/model.hpp"
#include "model/step_types.hpp"

namespace impact {

// kinetic, internal, hourglass, external, contact work, friction, surface work
using EnergySums = std::array<double, 7>;

// Work of the internal, hourglass and external forces by the trapezoidal
// rule on the last position increment (Belytschko, Liu & Moran 2000,
// Sec. 6.2.3), contact work relative to the surface, kinetic energy in the
// product form of the half steps (account_energy.cpp says why).
inline EnergySums node_energy_terms(const NodalState& s, const StepTimes& st, int i) {
  EnergySums t{};
  const double h = st.dt_prev;
  const Vec3 dx = h * s.v_old[i];
  t[1] = 0.5 * dx.dot(s.f_int_old[i] + s.f_int[i]);
  t[2] = 0.5 * dx.dot(s.f_hg_old[i] + s.f_hg[i]);
  t[3] = 0.5 * dx.dot(s.f_ext_old[i] + s.f_ext[i]);
  // Contact: the work taken out of the body, on the displacement
  // relative to the surface; the surface's own motion does external work.
  const Vec3 fn = s.fc_normal_old[i] + s.fc_normal[i];
  const Vec3 ft = s.fc_tangent_old[i] + s.fc_tangent[i];
  if (h == 0 && (s.fc_normal[i].squaredNorm() + s.fc_tangent[i].squaredNorm() > 0)) {
    // t = 0: no step behind to measure work on. An impulse P at t^0 is an
    // instantaneous impact (a body placed touching a surface while moving
    // into it): it takes -P . (u^- + u^+) / 2 with u^- the initial and u^+
    // the new velocity relative to the surface (DESIGN.md). A node merely
    // held (u^- = u^+ = 0) gives nothing.
    const Vec3 mean_u = 0.5 * (s.v_old[i] + s.v[i]) - s.fc_surface_velocity[i];
    t[4] = -(st.dt_n * s.fc_normal[i].dot(mean_u));
    t[5] = -(st.dt_n * s.fc_tangent[i].dot(mean_u));
    t[6] = st.dt_n * (s.fc_normal[i] + s.fc_tangent[i]).dot(s.fc_surface_velocity[i]);
  } else if (fn.squaredNorm() + ft.squaredNorm() > 0) {
    const Vec3 dw = 0.5 * h * (s.fc_surface_velocity_old[i] + s.fc_surface_velocity[i]);
    t[4] = -(0.5 * (dx - dw).dot(fn));
    t[5] = -(0.5 * (dx - dw).dot(ft));
    t[6] = 0.5 * dw.dot(fn + ft);
  }
  // Kinetic energy at t^n in the product form of the half steps,
  // 1/2 m v^{n-1/2} . v^{n+1/2}, as for the free rigid bodies: with the
  // trapezoidal work it is what central difference conserves, impulses
  // included; |v^n|^2 of the interpolated v^n would be m |dv|^2 / 8 high at
  // an impulse dv. At t = 0 the initial velocity after the impulses of t^0.
  if (h > 0) {
    t[0] = 0.5 * s.mass[i] * s.v_old[i].dot(s.v[i]);
  } else {
    const Vec3 vn = velocity_at_n(s, st, i);
    t[0] = 0.5 * s.mass[i] * vn.squaredNorm();
  }
  return t;
}

// The first step's bounds of `bodies` bodies: the smallest (the sums are
// redone at once with bounds from their terms).
inline std::vector<EnergyExponents> lowest_fold_exponents(std::size_t bodies) {
  EnergyExponents lowest;
  lowest.fill(FoldBound::kMinExponent);
  return std::vector<EnergyExponents>(bodies, lowest);
}

// A body's sums of its nodes' terms, folded (model/folded_sum.hpp): the
// same bits for any split of its nodes into parts.
using EnergyBounds = std::array<FoldBound, std::tuple_size_v<EnergySums>>;
struct EnergyFolds {
  std::array<FoldedSum, std::tuple_size_v<EnergySums>> f;

  // A zero term is skipped: folding it would add +0 to each fold, which
  // changes no sum (the folds are never -0: a fold's terms and sums are
  // +0 when they vanish). Most nodes have no external or contact terms.
  void add(const EnergySums& t, const EnergyBounds& b) {
    for (std::size_t k = 0; k < f.size(); ++k)
      if (t[k] != 0) f[k].add(t[k], b[k]);
  }
  void add(const EnergyFolds& o) {
    for (std::size_t k = 0; k < f.size(); ++k) f[k].add(o.f[k]);
  }
  EnergySums values() const {
    EnergySums v;
    for (std::size_t k = 0; k < f.size(); ++k) v[k] = f[k].value();
    return v;
  }
};

}  // namespace impact
