// Frictional contact at the velocity level (DESIGN.md stage 5), the
// bi-potential law of De Saxce & Feng (1991):
//   r = proj_{K_mu}(r - rho (u + mu |u_t| n)),  u = q + W r,
//   q = u* + (g^n / dt) n  (so that u_n >= 0 gives g^{n+1} >= 0).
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
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "contact/contact.hpp"
#include "geometry/analytic_surface.hpp"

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

// The radial-return projection for isotropic W = 1/m.
// Orthotropic friction (mu1 along t1, the friction direction projected on the
// tangent plane, mu2 along t2 = n x t1): the cone |(r_t1/mu1, r_t2/mu2)| <= r_n,
// the same radial return in the scaled metric T = diag(1, 1/mu1, 1/mu2)
// (DESIGN.md "Contact"): the trial tangential impulse is scaled back along
// itself until it meets the elliptic cone.
Vec3 local_impulse(const Vec3& q, const Vec3& n, double mass, const ContactPair& pair) {
  const double qn = q.dot(n);
  if (qn >= 0) return Vec3::Zero();
  const double rn = -mass * qn;
  Vec3 rt = -mass * (q - qn * n);
  if (!pair.orthotropic) {
    const double st = rt.norm();
    if (st > pair.mu * rn) rt *= (st > 0 ? pair.mu * rn / st : 0.0);
    return rn * n + rt;
  }
  Vec3 t1 = pair.friction_direction - pair.friction_direction.dot(n) * n;
  if (t1.squaredNorm() < 1e-24) t1 = n.unitOrthogonal();  // direction along n: any tangent
  t1.normalize();
  const Vec3 t2 = n.cross(t1);
  const double a = rt.dot(t1), b = rt.dot(t2);
  const double mu1 = pair.mu, mu2 = pair.mu2;
  // Scaled size of the trial (a zero coefficient holds nothing in its direction).
  const double sa = mu1 > 0 ? a / mu1 : (a != 0 ? INFINITY : 0.0);
  const double sb = mu2 > 0 ? b / mu2 : (b != 0 ? INFINITY : 0.0);
  const double scaled = std::sqrt(sa * sa + sb * sb);
  if (scaled > rn) {
    if (std::isinf(scaled)) {
      // One coefficient zero: slide freely along it, the other limited alone.
      const double ka = mu1 > 0 ? std::min(1.0, mu1 * rn / std::max(std::abs(a), 1e-300)) : 0.0;
      const double kb = mu2 > 0 ? std::min(1.0, mu2 * rn / std::max(std::abs(b), 1e-300)) : 0.0;
      rt = ka * a * t1 + kb * b * t2;
    } else {
      rt *= rn / scaled;
    }
  }
  return rn * n + rt;
}
}  // namespace

namespace {

double free_inv_mass(const Model& m, int node) {
  const auto& c = m.info.constraint[node];
  return (c[0] && c[1] && c[2]) ? 0.0 : m.state.inv_mass[node];
}

// Contacts that share no node: the radial return of each, exactly, grouped
// by node (a node on several surfaces is swept until its impulses settle).
void solve_surface_contacts(Model& m, const StepTimes& st, const std::vector<ContactPoint>& cps,
                            std::vector<Vec3>& r, ContactStats& stats) {
  auto& s = m.state;
  const double dt = st.dt_next;
  std::vector<int> order(cps.size());
  for (std::size_t k = 0; k < cps.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return cps[a].node < cps[b].node; });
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

// The projection onto the Coulomb cone K_mu (DESIGN.md "Contact"): of
// x = (x_n, x_t), s = |x_t|: 0 if mu s <= -x_n; x if s <= mu x_n; else
// r_n = (x_n + mu s) / (1 + mu^2), r_t = mu r_n x_t / s.
Vec3 project_on_cone(const Vec3& x, const Vec3& n, double mu) {
  const double xn = x.dot(n);
  const Vec3 xt = x - xn * n;
  const double st = xt.norm();
  if (mu * st <= -xn) return Vec3::Zero();
  if (st <= mu * xn) return x;
  if (xn <= 0 && mu == 0) return Vec3::Zero();
  const double rn = (xn + mu * st) / (1 + mu * mu);
  return rn * n + (st > 0 ? mu * rn / st : 0.0) * xt;
}

// A contact whose W is not isotropic (a rigid body's lever arm): the
// bi-potential iteration itself (De Saxce & Feng 1991),
//   r <- proj_K(r - rho (u + mu |u_t| n)),  u = q + W r,
// from the impulse r of the last sweep, to a change below 1e-13 of the
// impulse scale |q| / lambda_min. rho starts at 1 / lambda_max(W) (where
// the iteration contracts: DESIGN.md, it converges for 0 < rho < 2 / W and
// fastest near 1 / W) and is adapted as DESIGN.md says: shrunk by 2/3 while
// rho |du| > 0.9 |dr|, grown by 3/2 when rho |du| < 0.3 |dr| and the
// change fell (du = W dr, the velocity change an impulse change dr makes).
constexpr int kMaxLocalIterations = 2000;
Vec3 bipotential_local(const Vec3& q, const Vec3& n, const Mat3& W, double mu, Vec3 r,
                       bool& converged) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(W, Eigen::EigenvaluesOnly);
  const double lmax = eig.eigenvalues()(2), lmin = std::max(eig.eigenvalues()(0), 1e-300);
  double rho = 1.0 / lmax;
  const double scale = q.norm() / lmin;
  double last = INFINITY;
  for (int it = 0; it < kMaxLocalIterations; ++it) {
    const Vec3 u = q + W * r;
    const Vec3 ut = u - u.dot(n) * n;
    const Vec3 next = project_on_cone(r - rho * (u + mu * ut.norm() * n), n, mu);
    const Vec3 dr = next - r;
    const double change = dr.norm();
    r = next;
    if (change <= 1e-13 * scale) return r;
    const double du = (W * dr).norm();
    if (rho * du > 0.9 * change)
      rho *= 2.0 / 3.0;
    else if (rho * du < 0.3 * change && change < last)
      rho *= 1.5;
    last = change;
  }
  converged = false;
  return r;
}

// The contacts' view of the free rigid bodies during a solve: impulses at a
// node of one change its V and omega; its nodes' velocities follow. The
// contact point is the node, except on a rigid ball, whose node is its
// centre: there the point is R along `towards` from it (-n for the ball as
// the slave, +n as the master, n the contact normal).
struct RigidView {
  Model& m;
  std::vector<Mat3> inv_inertia;  // (R I0 R^T)^-1 at x^n
  std::vector<double> extent;     // largest |r0|: turns a change of omega into one of velocity
  std::vector<double> radius;     // a ball's radius, else 0
  std::vector<double> moved;      // a sweep's velocity change of each body (for convergence)
  explicit RigidView(Model& model) : m(model) {
    for (const RigidBody& rb : m.rigid) {
      inv_inertia.push_back(rb.inverse_inertia());
      radius.push_back(m.bodies[rb.body].ball_radius);
      double e = radius.back();
      for (const Vec3& r : rb.r0) e = std::max(e, r.norm());
      extent.push_back(e);
    }
    moved.assign(m.rigid.size(), 0.0);
  }
  Vec3 arm(int rb, int node, const Vec3& towards) const {
    const Vec3 r = m.state.x[node] - m.rigid[rb].centre;
    return radius[rb] > 0 ? Vec3(r + radius[rb] * towards) : r;
  }
  Vec3 velocity(int node, const Vec3& towards) const {
    const int b = m.rigid_of_node[node];
    if (b < 0) return m.state.v[node];
    const RigidBody& rb = m.rigid[b];
    return rb.velocity + rb.omega.cross(arm(b, node, towards));
  }
  void kick(int b, int node, const Vec3& towards, const Vec3& dp) {
    RigidBody& rb = m.rigid[b];
    const Vec3 dv = dp / rb.mass;
    const Vec3 dL = arm(b, node, towards).cross(dp);
    const Vec3 dw = inv_inertia[b] * dL;
    rb.velocity += dv;
    rb.momentum += dL;
    rb.omega += dw;
    moved[b] += dv.norm() + dw.norm() * extent[b];
  }
  // The rigid part of a contact's W = H M^-1 H^T: for each body touched with
  // weights c_i at arms r_i (C = sum c_i, R = sum c_i r_i):
  // C^2 / M 1 - [R]x I^-1 [R]x.
  bool add_flexibility(const ContactPoint& cp, Mat3& W) const {
    int bodies[1 + kMaxMasters];
    double C[1 + kMaxMasters];
    Vec3 R[1 + kMaxMasters];
    int nb = 0;
    auto add = [&](int node, double c, const Vec3& towards) {
      const int b = m.rigid_of_node[node];
      if (b < 0) return;
      int k = 0;
      while (k < nb && bodies[k] != b) ++k;
      if (k == nb) {
        bodies[nb] = b;
        C[nb] = 0;
        R[nb] = Vec3::Zero();
        ++nb;
      }
      C[k] += c;
      R[k] += c * arm(b, node, towards);
    };
    add(cp.node, 1.0, -cp.normal);
    for (int i = 0; i < cp.masters; ++i) add(cp.master_node[i], -cp.N[i], cp.normal);
    for (int k = 0; k < nb; ++k) {
      Mat3 X;
      X << 0, -R[k].z(), R[k].y(), R[k].z(), 0, -R[k].x(), -R[k].y(), R[k].x(), 0;
      W += (C[k] * C[k] / m.rigid[bodies[k]].mass) * Mat3::Identity() - X * inv_inertia[bodies[k]] * X;
    }
    return nb > 0;
  }
  // Every node of every free rigid body takes its body's velocity.
  void update_nodes() {
    for (std::size_t b = 0; b < m.rigid.size(); ++b) {
      const Body& body = m.bodies[m.rigid[b].body];
      for (int i = body.first_node; i < body.first_node + body.node_count; ++i)
        m.state.v[i] = velocity(i, Vec3::Zero());
    }
  }
};

// Contacts that share nodes (body against body, or through a rigid body):
// Gauss-Seidel over the contacts in their fixed order, each solved exactly
// against the velocities the others leave. With W = (1/m_s + sum N_i^2 /
// m_i) I isotropic, the local fixed point of the bi-potential iteration is
// the radial return with mass 1 / W, i.e. the iteration at its optimal
// rho = 1/W (DESIGN.md); a contact on a free rigid body (W anisotropic)
// runs the iteration (bipotential_local).
void solve_coupled_contacts(Model& m, const StepTimes& st, const std::vector<ContactPoint>& cps,
                            std::vector<Vec3>& r, ContactStats& stats) {
  auto& s = m.state;
  const double dt = st.dt_next;
  RigidView rigid(m);
  std::vector<double> W(cps.size());
  std::vector<Mat3> W_rigid(cps.size());
  std::vector<char> anisotropic(cps.size(), 0);
  auto deformable_inv_mass = [&](int node) {
    return m.rigid_of_node[node] >= 0 ? 0.0 : free_inv_mass(m, node);
  };
  for (std::size_t k = 0; k < cps.size(); ++k) {
    const ContactPoint& cp = cps[k];
    double w = deformable_inv_mass(cp.node);
    for (int i = 0; i < cp.masters; ++i) w += cp.N[i] * cp.N[i] * deformable_inv_mass(cp.master_node[i]);
    W[k] = w;
    Mat3 Wk = w * Mat3::Identity();
    if (rigid.add_flexibility(cp, Wk)) {
      anisotropic[k] = 1;
      W_rigid[k] = Wk;
    }
  }
  auto active = [&](std::size_t k) { return anisotropic[k] || W[k] > 0; };
  // An impulse change d at contact k: +d on the slave, -N_i d on the masters.
  std::vector<int> nodes;
  nodes.reserve(cps.size() * 5);  // most contacts: a slave and up to 4 masters
  for (const ContactPoint& cp : cps) {
    nodes.push_back(cp.node);
    for (int i = 0; i < cp.masters; ++i) nodes.push_back(cp.master_node[i]);
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  auto slot = [&](int node) {
    return static_cast<int>(std::lower_bound(nodes.begin(), nodes.end(), node) - nodes.begin());
  };
  std::vector<std::array<int, 1 + kMaxMasters>> slots(cps.size());
  for (std::size_t k = 0; k < cps.size(); ++k) {
    slots[k][0] = slot(cps[k].node);
    for (int i = 0; i < cps[k].masters; ++i) slots[k][1 + i] = slot(cps[k].master_node[i]);
  }
  // The sweep's net velocity change per node (deformable) and per rigid body.
  std::vector<Vec3> moved(nodes.size(), Vec3::Zero());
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
  auto apply = [&](std::size_t k, const Vec3& d) {
    const ContactPoint& cp = cps[k];
    kick_one(cp.node, slots[k][0], -cp.normal, d);
    for (int i = 0; i < cp.masters; ++i)
      kick_one(cp.master_node[i], slots[k][1 + i], cp.normal, -cp.N[i] * d);
  };
  auto relative_velocity = [&](const ContactPoint& cp) {
    Vec3 u = rigid.velocity(cp.node, -cp.normal) - cp.surface_velocity;
    for (int i = 0; i < cp.masters; ++i)
      u -= cp.N[i] * rigid.velocity(cp.master_node[i], cp.normal);
    return u;
  };
  // Warm start (DESIGN.md): each contact begins with the impulse its (pair,
  // slave node) had in the last step, scaled to this step's length, applied
  // to the velocities before the sweeps. A rigid ball's contacts against a
  // body's facets share their slave (the centre): they are told apart by
  // their first master node.
  auto key = [&](const ContactPoint& cp) {
    const std::uint64_t pair = static_cast<std::uint64_t>(cp.pair) << 40;
    if (m.contacts[cp.pair].kind == ContactPair::Kind::ball &&
        m.bodies[m.contacts[cp.pair].b].first_node == cp.node)
      return pair | (std::uint64_t{1} << 39) | static_cast<std::uint64_t>(cp.master_node[0]);
    return pair | static_cast<std::uint64_t>(cp.node);
  };
  const double scale = m.last_contact_dt > 0 ? st.dt_n / m.last_contact_dt : 0.0;
  if (scale > 0) {
    const auto& mem = m.contact_memory;
    for (std::size_t k = 0; k < cps.size(); ++k) {
      if (!active(k)) continue;
      const std::uint64_t kk = key(cps[k]);
      const auto it = std::lower_bound(mem.begin(), mem.end(), kk,
                                       [](const Model::ContactMemory& a, std::uint64_t b) { return a.key < b; });
      if (it == mem.end() || it->key != kk) continue;
      r[k] = scale * it->impulse;
      apply(k, r[k]);
    }
  }
  // Colours (DESIGN.md: "Gauss-Seidel sweeps ... coloured for TBB"): greedy
  // in contact order, no two contacts of a colour sharing a node or a rigid
  // body. A sweep runs the colours in turn and a colour's contacts in
  // parallel: they touch disjoint velocities, so the result is the same for
  // any thread count (and the order of the sweep is the colour order).
  const int rigid_base = static_cast<int>(nodes.size());
  std::vector<std::vector<int>> used(nodes.size() + m.rigid.size());
  std::vector<int> colour_of(cps.size(), 0);
  int colours = 0;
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
    auto taken = [&](int c) {
      for (int i = 0; i < nres; ++i)
        if (std::binary_search(used[res[i]].begin(), used[res[i]].end(), c)) return true;
      return false;
    };
    int c = 0;
    while (taken(c)) ++c;
    for (int i = 0; i < nres; ++i) used[res[i]].insert(std::upper_bound(used[res[i]].begin(), used[res[i]].end(), c), c);
    colour_of[k] = c;
    colours = std::max(colours, c + 1);
  }
  std::vector<int> colour_start(colours + 1, 0), by_colour;
  for (std::size_t k = 0; k < cps.size(); ++k)
    if (active(k)) ++colour_start[colour_of[k] + 1];
  for (int c = 0; c < colours; ++c) colour_start[c + 1] += colour_start[c];
  by_colour.resize(colour_start[colours]);
  {
    std::vector<int> fill(colour_start.begin(), colour_start.end() - 1);
    for (std::size_t k = 0; k < cps.size(); ++k)
      if (active(k)) by_colour[fill[colour_of[k]]++] = static_cast<int>(k);
  }
  std::vector<double> q_size(cps.size(), 0.0);
  std::vector<char> local_ok(cps.size(), 1);
  auto update_contact = [&](std::size_t k) {
    const ContactPoint& cp = cps[k];
    const Vec3 u = relative_velocity(cp);
    const Vec3 u_without = anisotropic[k] ? Vec3(u - W_rigid[k] * r[k]) : Vec3(u - W[k] * r[k]);
    const Vec3 q = u_without + (cp.gap / dt) * cp.normal;
    bool ok = true;
    const Vec3 rn = anisotropic[k]
                        ? bipotential_local(q, cp.normal, W_rigid[k], m.contacts[cp.pair].mu, r[k], ok)
                        : local_impulse(q, cp.normal, 1.0 / W[k], m.contacts[cp.pair]);
    if (!ok) local_ok[k] = 0;
    const Vec3 d = rn - r[k];
    if (d.squaredNorm() > 0) apply(k, d);
    q_size[k] = q.norm();
    r[k] = rn;
  };
  int sweeps = 0;
  double change = 0, size = 0;
  do {
    for (int c = 0; c < colours; ++c) {
      const int c0 = colour_start[c], c1 = colour_start[c + 1];
      if (c1 - c0 < 256) {
        for (int j = c0; j < c1; ++j) update_contact(by_colour[j]);
      } else {
        tbb::parallel_for(tbb::blocked_range<int>(c0, c1, 128), [&](const tbb::blocked_range<int>& rg) {
          for (int j = rg.begin(); j < rg.end(); ++j) update_contact(by_colour[j]);
        });
      }
    }
    size = 0;
    for (double qs : q_size) size = std::max(size, qs);
    // The sweep's net change of every node's velocity: two passes of a body
    // pair put two contacts on one physical constraint, whose impulses trade
    // between them while the velocities stay put; only the velocities count.
    change = 0;
    for (Vec3& dv : moved) {
      change = std::max(change, dv.norm());
      dv = Vec3::Zero();
    }
    for (double& dv : rigid.moved) {
      change = std::max(change, dv);
      dv = 0;
    }
    ++sweeps;
  } while (change > kVelocityTolerance * size && sweeps < kMaxCoupledSweeps);
  rigid.update_nodes();
  stats.sweeps = std::max(stats.sweeps, sweeps);
  stats.residual = size > 0 ? change / size : 0;
  const bool local_converged = std::all_of(local_ok.begin(), local_ok.end(), [](char c) { return c != 0; });
  if (change > kVelocityTolerance * size || !local_converged) stats.converged = false;
  // Remember this step's impulses (contacts come sorted by pair, then node).
  auto& mem = m.contact_memory;
  mem.clear();
  for (std::size_t k = 0; k < cps.size(); ++k) mem.push_back({key(cps[k]), r[k]});
  std::sort(mem.begin(), mem.end(), [](const Model::ContactMemory& a, const Model::ContactMemory& b) {
    return a.key < b.key;
  });
  m.last_contact_dt = st.dt_n;
}

}  // namespace

// Penalty contact (method: penalty), the baseline the bi-potential is
// compared with: a node behind a surface (g < 0 at x^n) feels the spring
// force k (-g) n, k from its springs (model.hpp) for the contact normal n;
// friction is Coulomb regularised by the contact's own inertia:
// f_t = -min(mu f_n, m |u_t| / dt_n) u_t / |u_t| (a force that at most stops
// the sliding within the step), u_t from v^{n-1/2}, m = 1 / W the contact's
// effective mass. Against a body's facet the masters take -N_i f. A force
// like any other: predict_velocities adds it, account_energy counts its work
// (stored in the springs while they are compressed).
namespace {

struct PenaltyForce {
  Vec3 normal, tangent;
};

PenaltyForce penalty_force(double k, double gap, const Vec3& n, const Vec3& u, double mass, double mu,
                           double dtn) {
  const double fn = -k * gap;
  const Vec3 ut = u - u.dot(n) * n;
  Vec3 ft = Vec3::Zero();
  const double speed = ut.norm();
  if (speed > 0 && mu > 0) ft = -std::min(mu * fn, mass * speed / dtn) / speed * ut;
  return {fn * n, ft};
}

}  // namespace

void apply_penalty_contacts(Model& m, const StepTimes& st, const std::vector<ContactPoint>& body_contacts) {
  auto& s = m.state;
  for (auto& p : m.contacts) {
    p.normal_force = 0;
    p.tangential_force = Vec3::Zero();
    p.active = 0;
  }
  for (auto* a : {&s.f_contact, &s.fc_normal, &s.fc_tangent, &s.fc_surface_velocity})
    std::fill(a->begin(), a->end(), Vec3::Zero());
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
      add(pair, i, penalty_force(k, sp.gap, sp.normal, s.v[i] - surf.velocity, s.mass[i], pair.mu, dtn));
      s.fc_surface_velocity[i] = surf.velocity;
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

ContactStats solve_contacts(Model& m, const StepTimes& st, const std::vector<ContactPoint>& cps) {
  auto& s = m.state;
  ContactStats stats;
  stats.active = static_cast<int>(cps.size());
  std::vector<Vec3> r(cps.size(), Vec3::Zero());
  bool coupled = false;
  for (const ContactPoint& cp : cps) coupled = coupled || cp.masters > 0 || m.rigid_of_node[cp.node] >= 0;
  if (coupled) {
    solve_coupled_contacts(m, st, cps, r, stats);
  } else {
    solve_surface_contacts(m, st, cps, r, stats);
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
    pair.normal_force += fn;
    pair.tangential_force += ft;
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
