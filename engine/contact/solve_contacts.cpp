// Frictional contact at the velocity level (DESIGN.md stage 5), the
// bi-potential law of De Saxce & Feng (1991):
//   r = proj_{K_mu}(r - rho (u + mu |u_t| n)),  u = q + W r,
//   q = u* + (g^n / dt) n  (so that u_n >= 0 gives g^{n+1} >= 0).
// This file is the Gauss-Seidel driver; the local laws (the radial return,
// the projection on the cone, the iteration, orthotropic friction, the
// rigid lever arms) are in contact_laws.hpp, the colours in
// contact_colouring.hpp, the rigid bodies' view in rigid_view.hpp.
// For a node against a rigid analytic surface with lumped mass m the local
// problem is isolated and W = I / m is isotropic: the fixed point is the
// radial return r_n = max(0, -m q_n), r_t = -m q_t scaled back onto
// |r_t| <= mu r_n (DESIGN.md "Contact"), solved exactly, with no iteration.
// A node touching several surfaces couples its contacts: they are swept
// Gauss-Seidel (each in turn against the velocity the others leave) until
// the impulses stop changing; each node is independent of every other.
//
// Energy: DESIGN.md writes the dissipation of an impulse as
// -P . (u^- + u^+) / 2. Taken with u^- = u* that counts m |u*|^2 / 2 every
// step for a node held at rest on a surface (u* is the velocity it would
// have had), which is not energy anyone lost; so the impulse is treated as
// the force P / dt_n and its work measured on the displacement, as for every
// other force (account_energy). For a single impact the two agree.
//
// Every per-step array lives in the caller's ContactWorkspace (contact.hpp):
// after the first steps the solve allocates nothing.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_scan.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>

#include "contact/contact.hpp"
#include "contact/contact_laws.hpp"
#include "model/parallel_region.hpp"

namespace impact {
namespace {

constexpr int kMaxSweeps = 50;
constexpr double kTolerance = 1e-12;  // relative change of the impulses
constexpr int kMaxCoupledSweeps = 200;
// Coupled sweeps stop when no impulse update changes a contact velocity by
// more than this fraction of the largest contact velocity |q|: 1e-6 of the
// approach speed is a gap error of 1e-6 v dt per step, far below anything
// the mesh resolves.
constexpr double kVelocityTolerance = 1e-6;
// A colour with fewer contacts than this is swept on one thread (below it
// the parallel_for costs more than it saves).
constexpr int kParallelColour = 256;

// A frictional contact of rods (with rods, or a rod against an analytic
// surface, a ball or a solid's facets; rod_radius is set for those): its
// tangential impulses turn the sections (solve_coupled_contacts, "Rod
// sections"), so it is solved with the coupled contacts.
bool turns_sections(const ContactPair& p) {
  return p.mu > 0 && (p.kind == ContactPair::Kind::rods || p.rod_radius > 0);
}

// A slave node and its masters: the most nodes one contact touches.
constexpr std::size_t kNodesPerContact = 1 + kMaxMasters;

// The largest f(k) for k in [0, n), in parallel (max is exact in any
// order), timed as a parallel region (model/parallel_region.hpp).
template <class F>
double parallel_max(std::size_t n, const F& f) {
  const ParallelRegion timed;
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, 2048), 0.0,
      [&](const tbb::blocked_range<std::size_t>& r, double acc) {
        for (std::size_t k = r.begin(); k < r.end(); ++k) acc = std::max(acc, f(k));
        return acc;
      },
      [](double a, double b) { return std::max(a, b); });
}

// f(k) for k in [0, n), in parallel (a range below the grain runs in line),
// timed as a parallel region. For loops whose iterations write only their
// own k's slots.
template <class F>
void parallel_contacts(std::size_t n, const F& f) {
  const ParallelRegion timed;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 512),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t k = r.begin(); k < r.end(); ++k) f(k);
                    });
}

// The exact local impulse of a contact with isotropic W = 1 / mass: the
// radial return (contact_laws.hpp), in the pair's friction (isotropic, or
// orthotropic in the scaled metric).
Vec3 local_impulse(const Vec3& q, const Vec3& n, double mass, const ContactPair& pair) {
  return pair.orthotropic
             ? radial_return_orthotropic(q, n, mass, pair.mu, pair.mu2, pair.friction_direction)
             : radial_return(q, n, mass, pair.mu);
}

// Contacts that share no node: the radial return of each, exactly, grouped
// by node (a node on several surfaces is swept until its impulses settle).
void solve_surface_contacts(Model& m, const StepTimes& st, const std::vector<ContactPoint>& cps,
                            ContactWorkspace& ws, ContactStats& stats) {
  auto& s = m.state;
  std::vector<Vec3>& r = ws.impulses;
  const double dt = st.dt_next;
  // The contacts by node, in contact order for one node (a stable sort,
  // written as a sort on (node, index), which allocates no buffer).
  std::vector<int>& order = ws.order;
  order.reserve(cps.capacity());  // see solve_contacts
  order.resize(cps.size());
  for (std::size_t k = 0; k < cps.size(); ++k) order[k] = static_cast<int>(k);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return cps[a].node < cps[b].node || (cps[a].node == cps[b].node && a < b);
  });
  for (std::size_t k0 = 0; k0 < order.size();) {
    std::size_t k1 = k0 + 1;
    const int node = cps[order[k0]].node;
    while (k1 < order.size() && cps[order[k1]].node == node) ++k1;
    const double mass = s.mass[node];
    const auto& c = m.info.constraint[node];
    Vec3 v = s.v_star[node];
    int sweeps = 0;
    double change = 0;
    do {
      change = 0;
      double size = 0;
      for (std::size_t k = k0; k < k1; ++k) {
        const ContactPoint& cp = cps[order[k]];
        Vec3& rk = r[order[k]];
        const Vec3 v_without = v - rk / mass;
        const Vec3 q = v_without - cp.surface_velocity + (cp.gap / dt) * cp.normal;
        Vec3 rn = local_impulse(q, cp.normal, mass, m.contacts[cp.pair]);
        for (int d = 0; d < 3; ++d)
          if (c[d]) rn[d] = 0;  // a constrained component takes no impulse
        change = std::max(change, (rn - rk).norm());
        size = std::max(size, rn.norm());
        rk = rn;
        v = v_without + rk / mass;
      }
      ++sweeps;
      if (k1 - k0 == 1 || change <= kTolerance * size) break;
    } while (sweeps < kMaxSweeps);
    if (k1 - k0 > 1 && sweeps == kMaxSweeps) stats.converged = false;
    stats.sweeps = std::max(stats.sweeps, sweeps);
    s.v[node] = v;
    k0 = k1;
  }
}

// Contacts that share nodes (body against body, or through a rigid body):
// Gauss-Seidel over the contacts in their fixed order, each solved exactly
// against the velocities the others leave. With W = (1/m_s + sum N_i^2 /
// m_i) I isotropic, the local fixed point of the bi-potential iteration is
// the radial return with mass 1 / W (DESIGN.md); a contact on a free rigid
// body or a rod section (W anisotropic) is solved by the law's cases
// (bipotential_cases), or by the iteration where they find no root.
void solve_coupled_contacts(Model& m, const StepTimes& st, const std::vector<ContactPoint>& cps,
                            ContactWorkspace& ws, ContactStats& stats) {
  auto& s = m.state;
  std::vector<Vec3>& r = ws.impulses;
  const double dt = st.dt_next;
  // Capacity for as many contacts as cps can hold (see solve_contacts): a
  // contact touches at most kNodesPerContact nodes and resources.
  const std::size_t capacity = cps.capacity();
  const std::size_t node_capacity =
      std::min(kNodesPerContact * capacity, static_cast<std::size_t>(s.size()));
  for (auto* v : {&ws.w, &ws.q_size}) v->reserve(capacity);
  for (auto* v : {&ws.anisotropic, &ws.local_ok}) v->reserve(capacity);
  ws.w_rigid.reserve(capacity);
  ws.slots.reserve(capacity);
  ws.nodes.reserve(kNodesPerContact * capacity);  // before the repeated nodes go
  ws.moved.reserve(node_capacity);
  ws.colouring.reserve(node_capacity + m.rigid.size(), capacity, kNodesPerContact * capacity);
  m.contact_memory.reserve(capacity);
  RigidView& rigid = ws.rigid;
  rigid.reset(m);
  std::vector<double>& W = ws.w;
  std::vector<Mat3>& W_rigid = ws.w_rigid;
  std::vector<char>& anisotropic = ws.anisotropic;
  W.resize(cps.size());
  W_rigid.resize(cps.size());
  anisotropic.assign(cps.size(), 0);
  auto deformable_inv_mass = [&](int node) {
    return m.rigid_of_node[node] >= 0 ? 0.0 : free_inv_mass(m, node);
  };
  // Per contact, each writing its own slots: in parallel.
  parallel_contacts(cps.size(), [&](std::size_t k) {
    const ContactPoint& cp = cps[k];
    double w = deformable_inv_mass(cp.node);
    for (int i = 0; i < cp.masters; ++i)
      w += cp.N[i] * cp.N[i] * deformable_inv_mass(cp.master_node[i]);
    W[k] = w;
    Mat3 Wk = w * Mat3::Identity();
    if (rigid.add_flexibility(cp, Wk)) {
      anisotropic[k] = 1;
      W_rigid[k] = Wk;
    }
  });
  // Rod sections. A rod contact's point is on the sections' surfaces, the
  // radius from the centreline along -n (the slave's side) or +n: with
  // friction the section's spin moves it (v + omega x rho) and a tangential
  // impulse dp turns the section (L += rho x dp, omega += I^-1 (rho x dp),
  // I = R J R^T, as RigidView does for a body). Without friction neither
  // matters (rho is along n: rho x n = 0, n . (omega x rho) = 0), so only
  // frictional rod pairs take this path. A section with a held rotation
  // takes no moment: its contact point moves with the centreline.
  const bool sections = std::any_of(cps.begin(), cps.end(), [&](const ContactPoint& cp) {
    return turns_sections(m.contacts[cp.pair]);
  });
  RodNodes& rn = m.rod_nodes;
  if (sections) {
    if (ws.rod_of_node.size() != static_cast<std::size_t>(s.size())) {
      ws.rod_of_node.assign(s.size(), -1);
      for (int r = 0; r < rn.size(); ++r) ws.rod_of_node[rn.node[r]] = r;
    }
    ws.section_inv_inertia.resize(rn.size());
    ws.section_free.resize(rn.size());
    for (int r = 0; r < rn.size(); ++r) {
      const auto& c = rn.constraint[r];
      ws.section_free[r] = !(c[0] | c[1] | c[2]);
      const Mat3 R = rn.q[r].toRotationMatrix();
      ws.section_inv_inertia[r] = R * rn.inertia[r].cwiseInverse().asDiagonal() * R.transpose();
    }
  }
  // The section of node `node` in contact k, its arm rho, when it turns.
  auto section = [&](const ContactPoint& cp, int i, int node, Vec3& rho) {
    const ContactPair& p = m.contacts[cp.pair];
    if (!sections || !turns_sections(p)) return -1;
    const int r = ws.rod_of_node[node];
    if (r < 0 || !ws.section_free[r]) return -1;
    // i < 0: the slave; masters before same_side are on its side.
    const bool slave_side = i < cp.same_side;
    rho = (slave_side ? -p.rod_radius : p.rod_radius_b) * cp.normal;
    return r;
  };
  if (sections) {
    parallel_contacts(cps.size(), [&](std::size_t k) {
      const ContactPoint& cp = cps[k];
      Mat3 Wk = anisotropic[k] ? W_rigid[k] : Mat3(W[k] * Mat3::Identity());
      bool any = false;
      for (int i = -1; i < cp.masters; ++i) {
        Vec3 rho;
        const int node = i < 0 ? cp.node : cp.master_node[i];
        const int r = section(cp, i, node, rho);
        if (r < 0) continue;
        const double c = i < 0 ? 1.0 : -cp.N[i];
        // No translation (C = 0: the node's mass is in W already).
        add_rigid_body_flexibility(Wk, 0.0, c * rho, 1.0, ws.section_inv_inertia[r]);
        any = true;
      }
      if (any) {
        anisotropic[k] = 1;
        W_rigid[k] = Wk;
      }
    });
  }
  auto active = [&](std::size_t k) { return anisotropic[k] || W[k] > 0; };
  // An impulse change d at contact k: +d on the slave, -N_i d on the masters.
  // The nodes in increasing order and each contact's slots in that list.
  // Marked in parallel, numbered by a parallel prefix sum over the nodes
  // (the same numbers as sorting the list, which took a fifth of the
  // block-on-block step's serial time: bench_contact, serial), the marks
  // cleared again on the marked nodes only.
  std::vector<int>& nodes = ws.nodes;
  auto& mark = ws.node_mark;
  auto& slot_of = ws.slot_of_node;
  if (mark.size() != static_cast<std::size_t>(s.size())) {
    mark.assign(s.size(), 0);
    slot_of.assign(s.size(), -1);
  }
  parallel_contacts(cps.size(), [&](std::size_t k) {
    std::atomic_ref<std::uint8_t>(mark[cps[k].node]).store(1, std::memory_order_relaxed);
    for (int i = 0; i < cps[k].masters; ++i)
      std::atomic_ref<std::uint8_t>(mark[cps[k].master_node[i]])
          .store(1, std::memory_order_relaxed);
  });
  nodes.resize(s.size());
  const int marked = [&] {
    const ParallelRegion timed;  // model/parallel_region.hpp
    return tbb::parallel_scan(
        tbb::blocked_range<int>(0, s.size(), 4096), 0,
        [&](const tbb::blocked_range<int>& r, int sum, bool final) {
          for (int i = r.begin(); i < r.end(); ++i) {
            if (!mark[i]) continue;
            if (final) {
              slot_of[i] = sum;
              nodes[sum] = i;
            }
            ++sum;
          }
          return sum;
        },
        std::plus<int>());
  }();
  nodes.resize(marked);
  auto& slots = ws.slots;
  slots.resize(cps.size());
  parallel_contacts(cps.size(), [&](std::size_t k) {
    slots[k][0] = slot_of[cps[k].node];
    for (int i = 0; i < cps[k].masters; ++i) slots[k][1 + i] = slot_of[cps[k].master_node[i]];
  });
  parallel_contacts(nodes.size(), [&](std::size_t j) { mark[nodes[j]] = 0; });
  // The sweep's net velocity change per node (deformable) and per rigid body.
  std::vector<Vec3>& moved = ws.moved;
  moved.assign(nodes.size(), Vec3::Zero());
  auto kick_one = [&](int node, int sl, const Vec3& towards, const Vec3& dp) {
    const int b = m.rigid_of_node[node];
    if (b >= 0) {
      rigid.kick(b, node, towards, dp);
      return;
    }
    const auto& c = m.info.constraint[node];
    const double w = s.inv_mass[node];
    for (int d = 0; d < 3; ++d)
      if (!c[d]) {
        s.v[node][d] += w * dp[d];
        moved[sl][d] += w * dp[d];
      }
  };
  auto turn_section = [&](const ContactPoint& cp, int i, int node, int sl, const Vec3& dp) {
    Vec3 rho;
    const int r = section(cp, i, node, rho);
    if (r < 0) return;
    const Vec3 dL = rho.cross(dp), dw = ws.section_inv_inertia[r] * dL;
    rn.L[r] += dL;
    rn.omega[r] += dw;
    moved[sl] += dw.cross(rho);
  };
  auto apply = [&](std::size_t k, const Vec3& d) {
    const ContactPoint& cp = cps[k];
    kick_one(cp.node, slots[k][0], -cp.normal, d);
    if (sections) turn_section(cp, -1, cp.node, slots[k][0], d);
    for (int i = 0; i < cp.masters; ++i) {
      kick_one(cp.master_node[i], slots[k][1 + i], master_towards(cp, i), -cp.N[i] * d);
      if (sections) turn_section(cp, i, cp.master_node[i], slots[k][1 + i], -cp.N[i] * d);
    }
  };
  auto point_velocity = [&](const ContactPoint& cp, int i, int node, const Vec3& to) {
    Vec3 v = rigid.velocity(node, to);
    Vec3 rho;
    if (sections)
      if (const int r = section(cp, i, node, rho); r >= 0) v += rn.omega[r].cross(rho);
    return v;
  };
  auto relative_velocity = [&](const ContactPoint& cp) {
    Vec3 u = point_velocity(cp, -1, cp.node, -cp.normal) - cp.surface_velocity;
    for (int i = 0; i < cp.masters; ++i)
      u -= cp.N[i] * point_velocity(cp, i, cp.master_node[i], master_towards(cp, i));
    return u;
  };
  // Warm start (DESIGN.md): each contact begins with the impulse its (pair,
  // slave node) had in the last step, scaled to this step's length, applied
  // to the velocities before the sweeps. A rigid ball's contacts against a
  // body's facets share their slave (the centre): they are told apart by
  // their first master node; rod contacts by their slave and B's node, a
  // rod's segment on a ball by its two nodes (a node can be the slave of
  // the segments on both sides of it).
  auto key = [&](const ContactPoint& cp) {
    const std::uint64_t pair = static_cast<std::uint64_t>(cp.pair) << 40;
    const ContactPair& p = m.contacts[cp.pair];
    const bool rod_ball = p.kind == ContactPair::Kind::ball && p.rod_radius > 0;
    if ((p.kind == ContactPair::Kind::rods && cp.same_side < cp.masters) ||
        (rod_ball && cp.same_side > 0)) {
      // A rod contact: its slave and the first node of B's segment (a
      // ball's: the slave's other node), within 2^39; beyond, the slave
      // alone, whose contacts then share a start.
      const Body &a = m.bodies[p.a], &b = m.bodies[rod_ball ? p.a : p.b];
      const std::uint64_t s = static_cast<std::uint64_t>(cp.node - a.first_node),
                          t = static_cast<std::uint64_t>(
                              cp.master_node[rod_ball ? 0 : cp.same_side] - b.first_node);
      const std::uint64_t both = s * static_cast<std::uint64_t>(b.node_count) + t;
      return pair | (std::uint64_t{1} << 39) | (both < (std::uint64_t{1} << 39) ? both : s);
    }
    if (m.contacts[cp.pair].kind == ContactPair::Kind::ball &&
        m.bodies[m.contacts[cp.pair].b].first_node == cp.node)
      return pair | (std::uint64_t{1} << 39) | static_cast<std::uint64_t>(cp.master_node[0]);
    return pair | static_cast<std::uint64_t>(cp.node);
  };
  const double scale = m.last_contact_dt > 0 ? st.dt_n / m.last_contact_dt : 0.0;
  if (scale > 0) {
    // Looked up in parallel; applied in contact order (the velocity sums'
    // order, as before).
    const auto& mem = m.contact_memory;
    auto& warm = ws.warm;
    warm.assign(cps.size(), 0);
    parallel_contacts(cps.size(), [&](std::size_t k) {
      if (!active(k)) return;
      const std::uint64_t kk = key(cps[k]);
      const auto it = std::lower_bound(
          mem.begin(), mem.end(), kk,
          [](const Model::ContactMemory& a, std::uint64_t b) { return a.key < b; });
      if (it == mem.end() || it->key != kk) return;
      r[k] = scale * it->impulse;
      warm[k] = 1;
    });
    for (std::size_t k = 0; k < cps.size(); ++k)
      if (warm[k]) apply(k, r[k]);
  }
  // Colours (contact_colouring.hpp): the resources of a contact are the
  // slots of its deformable nodes and its free rigid bodies (after them).
  const int rigid_base = static_cast<int>(nodes.size());
  ContactColouring& colouring = ws.colouring;
  colouring.begin(rigid_base + static_cast<int>(m.rigid.size()), static_cast<int>(cps.size()));
  for (std::size_t k = 0; k < cps.size(); ++k) {
    if (!active(k)) continue;
    int res[1 + kMaxMasters], nres = 0;
    auto resource = [&](int node, int sl) {
      const int b = m.rigid_of_node[node];
      const int id = b >= 0 ? rigid_base + b : sl;
      for (int i = 0; i < nres; ++i)
        if (res[i] == id) return;
      res[nres++] = id;
    };
    resource(cps[k].node, slots[k][0]);
    for (int i = 0; i < cps[k].masters; ++i) resource(cps[k].master_node[i], slots[k][1 + i]);
    colouring.add(static_cast<int>(k), std::span<const int>(res, static_cast<std::size_t>(nres)));
  }
  colouring.finish();
  std::vector<double>& q_size = ws.q_size;
  std::vector<char>& local_ok = ws.local_ok;
  q_size.assign(cps.size(), 0.0);
  local_ok.assign(cps.size(), 1);
  auto update_contact = [&](std::size_t k) {
    const ContactPoint& cp = cps[k];
    const Vec3 u = relative_velocity(cp);
    const Vec3 u_without = anisotropic[k] ? Vec3(u - W_rigid[k] * r[k]) : Vec3(u - W[k] * r[k]);
    const Vec3 q = u_without + (cp.gap / dt) * cp.normal;
    bool ok = true;
    Vec3 rn;
    if (anisotropic[k]) {
      // The law's cases first (exact, and 20x cheaper: bench_contact local-law),
      // the iteration where they find no root.
      const double mu = m.contacts[cp.pair].mu;
      if (!bipotential_cases(q, cp.normal, W_rigid[k], mu, rn)) {
        const BipotentialResult b = bipotential_iteration(q, cp.normal, W_rigid[k], mu, r[k]);
        rn = b.r;
        ok = b.converged;
      }
    } else {
      rn = local_impulse(q, cp.normal, 1.0 / W[k], m.contacts[cp.pair]);
    }
    if (!ok) local_ok[k] = 0;
    const Vec3 d = rn - r[k];
    if (d.squaredNorm() > 0) apply(k, d);
    q_size[k] = q.norm();
    r[k] = rn;
  };
  int sweeps = 0;
  double change = 0, size = 0;
  do {
    for (int c = 0; c < colouring.colours(); ++c) {
      const std::span<const int> members = colouring.colour(c);
      const int count = static_cast<int>(members.size());
      if (count < kParallelColour) {
        for (int j = 0; j < count; ++j) update_contact(members[j]);
      } else {
        {
          const ParallelRegion timed;  // model/parallel_region.hpp
          tbb::parallel_for(tbb::blocked_range<int>(0, count, 128),
                            [&](const tbb::blocked_range<int>& rg) {
                              for (int j = rg.begin(); j < rg.end(); ++j)
                                update_contact(members[j]);
                            });
        }
      }
    }
    // Maxima (exact in any order): in parallel.
    size = parallel_max(q_size.size(), [&](std::size_t k) { return q_size[k]; });
    // The sweep's net change of every node's velocity: two passes of a body
    // pair put two contacts on one physical constraint, whose impulses trade
    // between them while the velocities stay put; only the velocities count.
    change = parallel_max(moved.size(), [&](std::size_t j) {
      const double c = moved[j].norm();
      moved[j] = Vec3::Zero();
      return c;
    });
    for (double& dv : rigid.moved) {
      change = std::max(change, dv);
      dv = 0;
    }
    ++sweeps;
  } while (change > kVelocityTolerance * size && sweeps < kMaxCoupledSweeps);
  rigid.update_nodes();
  if (sections) {
    // Friction's moment on the sections at t^n (the impulse as the force
    // P / dt_n, as below), for the energy account; in contact order.
    const double dtn = st.dt_n > 0 ? st.dt_n : st.dt_next;
    for (std::size_t k = 0; k < cps.size(); ++k) {
      const ContactPoint& cp = cps[k];
      for (int i = -1; i < cp.masters; ++i) {
        Vec3 rho;
        const int node = i < 0 ? cp.node : cp.master_node[i];
        const int rr = section(cp, i, node, rho);
        if (rr >= 0) rn.m_contact[rr] += rho.cross((i < 0 ? 1.0 : -cp.N[i]) * r[k] / dtn);
      }
    }
  }
  stats.sweeps = std::max(stats.sweeps, sweeps);
  stats.residual = size > 0 ? change / size : 0;
  const bool local_converged =
      std::all_of(local_ok.begin(), local_ok.end(), [](char c) { return c != 0; });
  if (change > kVelocityTolerance * size || !local_converged) stats.converged = false;
  // Remember this step's impulses (contacts come sorted by pair, then node).
  auto& mem = m.contact_memory;
  mem.resize(cps.size());
  parallel_contacts(cps.size(), [&](std::size_t k) { mem[k] = {key(cps[k]), r[k]}; });
  // Contacts come sorted by pair, then slave node: mostly sorted already.
  auto by_key = [](const Model::ContactMemory& a, const Model::ContactMemory& b) {
    return a.key < b.key;
  };
  if (!std::is_sorted(mem.begin(), mem.end(), by_key)) std::sort(mem.begin(), mem.end(), by_key);
  m.last_contact_dt = st.dt_n;
}

}  // namespace

ContactStats solve_contacts(Model& m, const StepTimes& st, const std::vector<ContactPoint>& cps,
                            ContactWorkspace& ws) {
  auto& s = m.state;
  ContactStats stats;
  stats.active = static_cast<int>(cps.size());
  // Every buffer is reserved for cps.capacity() contacts: the caller's
  // vector keeps its capacity too, so they grow only when it does (a few
  // times in a run, as the contact set reaches new sizes).
  std::vector<Vec3>& r = ws.impulses;
  r.reserve(cps.capacity());
  r.assign(cps.size(), Vec3::Zero());
  std::fill(m.rod_nodes.m_contact.begin(), m.rod_nodes.m_contact.end(), Vec3::Zero());
  bool coupled = false;
  for (const ContactPoint& cp : cps)
    coupled = coupled || cp.masters > 0 || m.rigid_of_node[cp.node] >= 0 ||
              turns_sections(m.contacts[cp.pair]);
  if (coupled) {
    solve_coupled_contacts(m, st, cps, ws, stats);
  } else {
    solve_surface_contacts(m, st, cps, ws, stats);
    m.contact_memory.clear();
  }
  // Forces, in contact order (deterministic sums). The impulse acts as the
  // force F = P / dt_n at t^n; account_energy counts its work like every
  // other force's, by the trapezoidal rule on the displacement relative to
  // the surface: a node resting on a surface (no displacement) does no
  // contact work however large the impulses that hold it, and a node
  // arriving at v loses m v^2 / 2. Master nodes take -N_i F.
  const double dtn = st.dt_n > 0 ? st.dt_n : st.dt_next;
  // A free ball's node is its centre: the torque of its contact forces
  // about it (from the contact points R away) is kept apart for the energy
  // balance (account_energy), which sees the node's force only.
  for (RigidBody& rb : m.rigid) rb.contact_torque = Vec3::Zero();
  auto ball_torque = [&](int node, const Vec3& towards, const Vec3& F) {
    const int b = m.rigid_of_node[node];
    if (b < 0) return;
    const double R = m.bodies[m.rigid[b].body].ball_radius;
    if (R > 0) m.rigid[b].contact_torque += (R * towards).cross(F);
  };
  // A fixed or prescribed component takes no impulse: the force the contact
  // puts on it is held by its drive, a reaction (external work), so that
  // the contact work on a prescribed master (a moving rigid body) balances.
  auto reaction = [&](int j, const Vec3& F) {
    const auto& c = m.info.constraint[j];
    for (int d = 0; d < 3; ++d)
      if (c[d]) s.f_ext[j][d] -= F[d];
  };
  for (std::size_t k = 0; k < cps.size(); ++k) {
    const ContactPoint& cp = cps[k];
    ContactPair& pair = m.contacts[cp.pair];
    const Vec3 F = r[k] / dtn;
    const Vec3 n = cp.normal;
    const double fn = F.dot(n);
    const Vec3 ft = F - fn * n;
    const double w = slave_weight(cp);  // a rod contact's force (ContactPoint)
    pair.normal_force += fn / w;
    pair.tangential_force += ft / w;
    pair.active += 1;
    s.f_contact[cp.node] += F;
    s.fc_normal[cp.node] += fn * n;
    s.fc_tangent[cp.node] += ft;
    s.fc_surface_velocity[cp.node] = cp.surface_velocity;
    reaction(cp.node, F);
    ball_torque(cp.node, -n, F);
    for (int i = 0; i < cp.masters; ++i) {
      const int j = cp.master_node[i];
      ball_torque(j, n, -cp.N[i] * F);
      s.f_contact[j] -= cp.N[i] * F;
      s.fc_normal[j] -= cp.N[i] * fn * n;
      s.fc_tangent[j] -= cp.N[i] * ft;
      reaction(j, -cp.N[i] * F);
    }
  }
  return stats;
}

}  // namespace impact
