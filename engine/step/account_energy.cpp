// The energy balance of SCENE.md at t^n (DESIGN.md stage "account_energy").
//
// Work of the internal, hourglass and external forces by the trapezoidal
// rule on the last position increment (Belytschko, Liu & Moran 2000,
// Sec. 6.2.3):  W^n = W^{n-1} + 1/2 (x^n - x^{n-1}) . (f^{n-1} + f^n),
// x^n - x^{n-1} = dt_{n-1/2} v^{n-1/2}. Kinetic energy at t^n in the
// product form of the half steps, 1/2 m v^{n-1/2} . v^{n+1/2}, for nodes,
// free rigid bodies and rod sections alike: for a constant step, K^n -
// K^{n-1} = 1/2 v^{n-1/2} . M (v^{n+1/2} - v^{n-3/2}) is exactly the
// trapezoidal work of the forces at t^{n-1} and t^n over that increment,
// impulses included, so the balance measures only what the integration
// gets wrong (a varying step, a non-linear law, an instability). Before
// 2026-12-21 the nodes' kinetic energy was |v^n|^2 / 2 of the interpolated
// v^n (velocity_at_n): m |dv|^2 / 8 high at an impulse dv, which stopped a
// rod landing flat as unstable (19% in one step) and showed 3-15% spikes
// for penalty springs ringing at omega dt ~ 1.8 that were stable
// (test_penalty). An unstable run still shows as a growing energy_error.
//
// Per body, the nodes' terms go into folded sums (energy_terms.hpp,
// model/folded_sum.hpp): the same result for any thread count and any
// division between MPI ranks.
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "model/parallel_region.hpp"
#include "step/energy_terms.hpp"
#include "step/stages.hpp"

namespace impact {
namespace {

using Sums = EnergySums;

// The folds' bounds stand 2^4 above the last step's largest term: a term
// may grow 16-fold from one step to the next before the sums are redone,
// and a million nodes' sum is within 2^-40 of its largest term
// (model/folded_sum.hpp).
constexpr int kFoldMargin = 4;

// The folds of nodes [first, last) that `owned` marks (all if null), in
// parallel: the folds add exactly, so TBB's splits do not show.
EnergyFolds fold_nodes(const Model& m, const StepTimes& st, int first, int last,
                       const EnergyBounds& b, const std::vector<char>* owned) {
  const ParallelRegion timed;  // model/parallel_region.hpp
  return tbb::parallel_reduce(
      tbb::blocked_range<int>(first, last, 1024), EnergyFolds{},
      [&](const tbb::blocked_range<int>& r, EnergyFolds acc) {
        for (int i = r.begin(); i < r.end(); ++i)
          if (!owned || (*owned)[static_cast<std::size_t>(i)])
            acc.add(node_energy_terms(m.state, st, i), b);
        return acc;
      },
      [](EnergyFolds x, const EnergyFolds& y) {
        x.add(y);
        return x;
      });
}

// A rod's rotations (step/rod_rotations.cpp): the moments' work by the same
// trapezoid on the rotation increment dtheta = dt_{n-1/2} omega^{n-1/2}
// (the kernel's moments are spatial, delta R = hat(delta theta) R);
// rotational kinetic energy in the product form of the half steps,
// 1/2 omega^{n-1/2} . L^{n+1/2} (L^{n+1/2} = R^n J R^nT omega^{n+1/2}),
// which with that trapezoid is what the momentum update conserves for a
// constant inertia (as for a free rigid body); at t = 0 the initial spin's.
// In node order, serially: the same sums for any thread count.
void rod_sums(const Model& m, const StepTimes& st, const RodBatch& b, Sums& acc) {
  const RodNodes& rn = m.rod_nodes;
  const double h = st.dt_prev;
  for (int r = b.first_rod_node; r < b.first_rod_node + b.node_count; ++r) {
    const Vec3 dtheta = h * rn.omega_old[r];
    acc[1] += 0.5 * dtheta.dot(rn.m_int_old[r] + rn.m_int[r]);
    acc[3] += 0.5 * dtheta.dot(rn.m_ext_old[r] + rn.m_ext[r]);
    // Friction's moment on the section works on its rotation (as a ball's
    // contact torque): the work it does is taken from the dissipation.
    acc[5] -= 0.5 * dtheta.dot(rn.m_contact_old[r] + rn.m_contact[r]);
    acc[0] += h > 0 ? 0.5 * rn.omega_old[r].dot(rn.L[r])
                    : 0.5 * rn.omega_old[r].dot(rn.spatial_inertia(r) * rn.omega_old[r]);
  }
}

}  // namespace

void sum_node_energies(const Model& m, const StepTimes& st, const EnergyParts& parts,
                       std::vector<EnergyExponents>& exponents, std::vector<EnergySums>& sums) {
  const std::size_t nb = m.bodies.size();
  if (exponents.size() != nb) exponents = lowest_fold_exponents(nb);
  sums.resize(nb);  // each set below
  auto terms = [&](std::size_t b) {
    return parts.body_nodes ? (*parts.body_nodes)[b] : m.bodies[b].node_count;
  };
  thread_local std::vector<EnergyFolds> folds;  // keeps its capacity: the step allocates nothing
  folds.resize(nb);
  for (int pass = 0;; ++pass) {
    for (std::size_t b = 0; b < nb; ++b) {
      const Body& body = m.bodies[b];
      EnergyBounds bounds;
      for (std::size_t k = 0; k < bounds.size(); ++k)
        bounds[k] = FoldBound(exponents[b][k], terms(b));
      folds[b] = body.type == BodyType::surface
                     ? EnergyFolds{}
                     : fold_nodes(m, st, body.first_node, body.first_node + body.node_count,
                                  bounds, parts.owned);
    }
    if (parts.reduce) parts.reduce(folds);
    // A term beyond its bound: the folds of that sum are not exact; redo
    // every body with bounds from this step's largest terms (all parts
    // see the same reduced largest terms, so all redo). The next step's
    // bounds likewise, kFoldMargin above; they follow the terms down by
    // one binary order a step at most, so that a term that comes and goes
    // (a contact chattering) does not have the sums redone each time it
    // returns.
    // (The second pass folds the same terms: its largest are the first's,
    // and the bounds are set once a step.)
    if (pass > 0) break;
    bool redo = false;
    for (std::size_t b = 0; b < nb; ++b)
      for (std::size_t k = 0; k < exponents[b].size(); ++k) {
        const FoldedSum& f = folds[b].f[k];
        int& e = exponents[b][k];
        if (f.finite() && !f.within(FoldBound(e, terms(b)))) redo = true;
        e = std::max(FoldBound::exponent_for(f.max_abs(), kFoldMargin), e - 1);
      }
    if (!redo) break;
  }
  for (std::size_t b = 0; b < nb; ++b) sums[b] = folds[b].values();
}

void account_energy(Model& m, const StepTimes& st, Energies& e,
                    const std::vector<EnergySums>* node_sums) {
  auto& s = m.state;
  const int nb = static_cast<int>(m.bodies.size());
  e.body_kinetic.resize(nb);
  e.body_internal.resize(nb);
  double kinetic = 0;
  // Contact terms accumulate in the (persistent) totals of Energies.
  double contact_work = e.contact_work, friction = e.friction;
  double surface_work = e.external - e.external_nodal;
  // One process: the node sums here (an MPI rank has them from
  // RankCoupling::sum_energies). The buffer keeps its capacity.
  thread_local std::vector<EnergySums> own_sums;
  if (!node_sums) {
    sum_node_energies(m, st, EnergyParts{}, e.fold_exponents, own_sums);
    node_sums = &own_sums;
  }
  for (int b = 0; b < nb; ++b) {
    const Body& body = m.bodies[b];
    // A surface has no nodes (a rank's share of a body may have none).
    if (body.type == BodyType::surface) continue;
    Sums sm = (*node_sums)[static_cast<std::size_t>(b)];
    for (const RigidBody& rb : m.rigid) {
      if (rb.body != b) continue;
      // A free rigid body's kinetic energy from its own mass and inertia
      // (the nodes' lumped masses only approximate the inertia), at t^n in
      // the product form of the two half steps, 1/2 M V^{n-1/2} . V^{n+1/2}
      // + 1/2 omega^{n-1/2} . I omega^{n+1/2} (at t = 0: the initial
      // motion). With the trapezoidal work of the forces this is the
      // energy central difference conserves exactly: K^n - K^{n-1} =
      // 1/2 V^{n-1/2} . (P^{n-1} + P^n) is the work of the impulses P at
      // t^{n-1} and t^n over dx = dt V^{n-1/2}, for constant steps. The
      // interpolated v^n of velocity_at_n is off by M |dV|^2 / 8 at an
      // impulse dV: a whole body stopped at once (a rigid ball landing) would
      // show a quarter of its kinetic energy as a one-step balance error,
      // enough to trip the 10% stop, where a deformable body's nodes arrive a
      // few at a time.
      sm[0] = st.dt_prev > 0
                  ? rb.kinetic_energy_product(rb.velocity_old, rb.velocity, rb.omega_old, rb.omega)
                  : rb.kinetic_energy(rb.velocity_old, rb.omega_old);
      // A ball's contact torque (tangential forces R from its centre node)
      // works on its rotation, by the same trapezoid (at t = 0: the impulse
      // on the mean spin), as friction: the normal force has no arm.
      if (st.dt_prev == 0)
        sm[5] -= st.dt_n * rb.contact_torque.dot(0.5 * (rb.omega_old + rb.omega));
      else
        sm[5] -= 0.5 * st.dt_prev * rb.omega_old.dot(rb.contact_torque_old + rb.contact_torque);
    }
    for (const RodBatch& rb : m.rods)
      if (rb.body == b) rod_sums(m, st, rb, sm);
    kinetic += sm[0];
    e.internal += sm[1];
    e.hourglass += sm[2];
    e.external_nodal += sm[3];
    contact_work += sm[4];
    friction += sm[5];
    surface_work += sm[6];
    e.body_kinetic[b] = sm[0];
    e.body_internal[b] += sm[1] + sm[2];
  }
  e.kinetic = kinetic;
  e.contact_work = contact_work;
  e.friction = friction;
  e.external = e.external_nodal + surface_work;
  const double external = e.external;
  e.scale = std::max({e.scale, e.kinetic, e.internal, std::abs(external), e.initial});
  // `eroded`: the energy that left with eroded elements, taken out of
  // `internal` when they eroded (elements/erosion.hpp): a sink.
  const double balance = e.kinetic + e.internal + e.hourglass + e.contact_work + e.friction +
                         e.eroded - external - e.initial;
  e.error = e.scale > 0 ? balance / e.scale : 0.0;
  // The first kEnergyGraceSteps are skipped (model/step_types.hpp), but the
  // last step always counts, so that max_abs_error is never below the final
  // |error|: before, a run of fewer than 20 steps reported
  // max_abs_energy_error 0 beside an energy_error of 0.088. (Counting every
  // early step of a run with E_0 > 0 was tried: the transients of a first
  // impact then dominate: 0.065 on the contact patch test, whose error
  // after them stays below the 1% it asserts.)
  const bool final = st.t >= m.def.end_time * (1 - 1e-12);  // Simulation::step's test
  if (st.step >= kEnergyGraceSteps || final)
    e.max_abs_error = std::max(e.max_abs_error, std::abs(e.error));
  // The forces at x^n become the old ones of the next step. The impulses of
  // t = 0 were counted whole, by the impulse formula: they take no part in
  // the next trapezoid.
  if (st.dt_prev == 0) {
    for (auto* a : {&s.fc_normal, &s.fc_tangent}) std::fill(a->begin(), a->end(), Vec3::Zero());
    for (RigidBody& rb : m.rigid) rb.contact_torque = Vec3::Zero();
  }
  for (RigidBody& rb : m.rigid) std::swap(rb.contact_torque_old, rb.contact_torque);
  std::swap(m.rod_nodes.m_int_old, m.rod_nodes.m_int);
  std::swap(m.rod_nodes.m_ext_old, m.rod_nodes.m_ext);
  std::swap(m.rod_nodes.m_contact_old, m.rod_nodes.m_contact);
  std::swap(s.f_int_old, s.f_int);
  std::swap(s.f_hg_old, s.f_hg);
  std::swap(s.f_ext_old, s.f_ext);
  std::swap(s.fc_normal_old, s.fc_normal);
  std::swap(s.fc_tangent_old, s.fc_tangent);
  std::swap(s.fc_surface_velocity_old, s.fc_surface_velocity);
}

}  // namespace impact
