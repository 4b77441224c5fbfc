// local_model.hpp: one rank's share of a model.
#include "ranks/local_model.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "model/boundary.hpp"
#include "model/model_arrays.hpp"

namespace impact {
namespace {

// v[k] for the k in `keep` (increasing), each item `width` entries wide.
template <class T>
void keep_items(std::vector<T>& v, const std::vector<int>& keep, std::size_t width) {
  if (v.empty()) return;
  std::vector<T> out;
  out.reserve(keep.size() * width);
  for (int k : keep)
    for (std::size_t j = 0; j < width; ++j)
      out.push_back(v[static_cast<std::size_t>(k) * width + j]);
  v = std::move(out);
}

// Node ids of the whole model to local ones (the nodes not held dropped).
std::vector<int> to_local(const std::vector<int>& nodes, const std::vector<int>& local_of) {
  std::vector<int> out;
  for (int g : nodes)
    if (local_of[g] >= 0) out.push_back(local_of[g]);
  return out;
}

}  // namespace

std::string ranks_unsupported(const Model& m) {
  if (!m.rods.empty()) return "rods (element: rod)";
  for (const ElementBatch& b : m.batches)
    if (b.erodes()) return "erosion (a material with erosion)";
  return {};
}

LocalModel make_local_model(const Model& whole, const Partition& p, int rank) {
  if (const std::string why = ranks_unsupported(whole); !why.empty())
    throw std::invalid_argument("not yet divided between ranks: " + why);
  const int nn = whole.state.size();
  LocalModel lm;
  lm.rank = rank;
  lm.ranks = p.ranks;
  // Owners: the lowest rank whose element touches a node; nodes of no
  // divided element (a rigid body's, a free node's) are held by every rank
  // and owned by rank 0.
  std::vector<int> owner(nn, std::numeric_limits<int>::max());
  std::vector<char> held(nn, 0);
  {
    int global = 0;
    for (const ElementBatch& b : whole.batches)
      for (int e = 0; e < b.size(); ++e, ++global) {
        const int q = p.element_rank[global];
        for (int k = 0; k < b.npe; ++k) {
          const int g = b.conn[static_cast<std::size_t>(e) * b.npe + k];
          if (q < 0) {
            held[g] = 2;  // every rank
          } else {
            owner[g] = std::min(owner[g], q);
            if (q == rank && held[g] == 0) held[g] = 1;
          }
        }
      }
  }
  for (int g = 0; g < nn; ++g) {
    if (held[g] == 2 || owner[g] == std::numeric_limits<int>::max()) {
      held[g] = 1;
      owner[g] = 0;
    }
  }
  // Contact between meshed bodies, or of one with a ball, is detected and
  // solved on every rank alike (README, "Contact across ranks"): every rank
  // holds the surface nodes of the bodies it names (their corner slots
  // received from every rank, `everywhere`), and keeps the whole node range
  // of those bodies, so that their body-local ids (the contact search's)
  // are the whole model's. Their other nodes that no element of the rank
  // touches are placeholders: never updated with forces, read by nothing.
  std::vector<char> whole_body(whole.bodies.size(), 0), everywhere(nn, 0);
  for (const ContactPair& c : whole.contacts) {
    if (c.kind == ContactPair::Kind::bodies) whole_body[c.a] = whole_body[c.b] = 1;
    if (c.kind == ContactPair::Kind::ball) whole_body[c.a] = 1;
  }
  for (std::size_t b = 0; b < whole.bodies.size(); ++b) {
    const Body& body = whole.bodies[b];
    if (!whole_body[b] || body.batches.empty()) continue;
    for (int j : broadphase::surface_nodes(body_boundary(whole, body)))
      everywhere[body.first_node + j] = 1;
  }
  for (int g = 0; g < nn; ++g)
    if (everywhere[g]) held[g] = 1;
  std::vector<int> local_of(nn, -1);
  for (int g = 0; g < nn; ++g)
    if (held[g] || whole_body[whole.info.body[g]]) {
      local_of[g] = static_cast<int>(lm.global_node.size());
      lm.global_node.push_back(g);
      lm.owned.push_back(owner[g] == rank);
      lm.held.push_back(held[g] != 0);
    }
  const int nl = static_cast<int>(lm.global_node.size());

  Model& m = lm.model;
  m.def = whole.def;
  m.dimension = whole.dimension;
  m.materials = whole.materials;
  m.material_names = whole.material_names;
  m.gravity = whole.gravity;
  // Nodes: the whole arrays copied, then cut to the held ones.
  m.state = whole.state;
  for_each_nodal_array(m.state, [&](auto& a, const char*) { keep_items(a, lm.global_node, 1); });
  keep_items(m.state.mass, lm.global_node, 1);
  keep_items(m.state.inv_mass, lm.global_node, 1);
  m.info = whole.info;
  keep_items(m.info.X, lm.global_node, 1);
  keep_items(m.info.body, lm.global_node, 1);
  keep_items(m.info.constraint, lm.global_node, 1);
  keep_items(m.info.prescribed, lm.global_node, 1);
  m.rigid = whole.rigid;  // free rigid bodies: every rank moves them alike (their nodes: all ranks)
  m.rigid_of_node = whole.rigid_of_node;
  keep_items(m.rigid_of_node, lm.global_node, 1);
  m.bodies = whole.bodies;
  for (Body& b : m.bodies) {
    lm.body_first.push_back(b.first_node);
    lm.body_count.push_back(b.node_count);
    const auto lo = std::lower_bound(lm.global_node.begin(), lm.global_node.end(), b.first_node);
    const auto hi =
        std::lower_bound(lm.global_node.begin(), lm.global_node.end(), b.first_node + b.node_count);
    b.first_node = static_cast<int>(lo - lm.global_node.begin());
    b.node_count = static_cast<int>(hi - lo);
  }

  // Elements: per batch the rank's (and a rigid body's, every rank's), in order.
  std::vector<std::int32_t> slot_local(whole.corner_f_int.size(), -1);
  std::size_t corners = 0;
  {
    int global = 0;
    for (const ElementBatch& wb : whole.batches) {
      std::vector<int> keep;
      for (int e = 0; e < wb.size(); ++e, ++global) {
        const int q = p.element_rank[global];
        if (q < 0 || q == rank) keep.push_back(e);
      }
      ElementBatch b = wb;
      const auto n = static_cast<std::size_t>(wb.size());
      auto cut = [&](auto& a, const char*) {
        if (n > 0) keep_items(a, keep, a.size() / n);
      };
      for_each_batch_array(b, cut);
      for_each_batch_reference_array(b, cut);
      keep_items(b.conn, keep, static_cast<std::size_t>(b.npe));
      for (int& c : b.conn) c = local_of[c];
      b.corner_offset = corners;
      for (std::size_t el = 0; el < keep.size(); ++el)
        for (int k = 0; k < b.npe; ++k)
          slot_local[wb.corner_offset + static_cast<std::size_t>(keep[el]) * b.npe + k] =
              static_cast<std::int32_t>(corners + el * b.npe + k);
      corners += keep.size() * static_cast<std::size_t>(b.npe);
      lm.global_element.push_back(std::move(keep));
      m.batches.push_back(std::move(b));
    }
  }

  // The corner slots received, appended in rank order, and those sent: the
  // plan's (nodes the elements of both touch) and every slot at a node held
  // everywhere, in increasing global slot order.
  ExchangePlan plan = exchange_plan(whole, p, rank);
  {
    int global = 0;
    for (const ElementBatch& b : whole.batches)
      for (int e = 0; e < b.size(); ++e, ++global) {
        const int q = p.element_rank[global];
        if (q < 0) continue;
        for (int k = 0; k < b.npe; ++k) {
          const std::size_t at = static_cast<std::size_t>(e) * b.npe + k;
          if (!everywhere[b.conn[at]]) continue;
          const auto slot = static_cast<std::uint32_t>(b.corner_offset + at);
          if (q != rank) {
            plan.recv_slots[q].push_back(slot);
          } else {
            for (int to = 0; to < p.ranks; ++to)
              if (to != rank) plan.send_slots[to].push_back(slot);
          }
        }
      }
    for (auto* lists : {&plan.recv_slots, &plan.send_slots})
      for (auto& l : *lists) {
        std::sort(l.begin(), l.end());
        l.erase(std::unique(l.begin(), l.end()), l.end());
      }
  }
  for (int q = 0; q < p.ranks; ++q) {
    if (q == rank || (plan.recv_slots[q].empty() && plan.send_slots[q].empty())) continue;
    SlotLink nb;
    nb.rank = q;
    for (std::uint32_t s : plan.recv_slots[q]) {
      nb.recv.push_back(static_cast<std::uint32_t>(corners));
      slot_local[s] = static_cast<std::int32_t>(corners++);
    }
    for (std::uint32_t s : plan.send_slots[q]) {
      if (slot_local[s] < 0) throw std::logic_error("a slot sent that the rank does not compute");
      nb.send.push_back(static_cast<std::uint32_t>(slot_local[s]));
    }
    lm.neighbours.push_back(std::move(nb));
  }
  if (corners > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::invalid_argument("more than 2^31 - 1 element corners on one rank");
  m.corner_f_int.assign(corners, Vec3::Zero());
  m.corner_f_hg.assign(corners, Vec3::Zero());
  m.node_corner_start.assign(nl + 1, 0);
  for (int i = 0; i < nl; ++i) {
    const int g = lm.global_node[i];
    if (!lm.held[i]) {  // a placeholder: no forces
      m.node_corner_start[i + 1] = static_cast<int>(m.corner_of_node.size());
      continue;
    }
    for (int k = whole.node_corner_start[g]; k < whole.node_corner_start[g + 1]; ++k) {
      const std::int32_t s = slot_local[whole.corner_of_node[k]];
      if (s < 0) throw std::logic_error("a held node's corner neither computed nor received");
      m.corner_of_node.push_back(static_cast<std::uint32_t>(s));
    }
    m.node_corner_start[i + 1] = static_cast<int>(m.corner_of_node.size());
  }

  // Contacts: against a surface, the held candidates; against a ball, the
  // body's boundary nodes (every node of it in one process, of which only
  // the boundary can reach the ball); between bodies, as they are
  // (body-local ids). Motions: their local nodes.
  m.contacts = whole.contacts;
  // A penalty pair's springs, per node of body a in body-local ids: this
  // rank's nodes of the body (the whole range where the body keeps it).
  for (ContactPair& c : m.contacts) {
    if (!c.penalty || c.kind != ContactPair::Kind::surface) continue;
    const Body &wb = whole.bodies[c.a], &lb = m.bodies[c.a];
    const ContactPair::PenaltySprings all = c.springs_a;
    c.springs_a.density.resize(static_cast<std::size_t>(lb.node_count));
    c.springs_a.area.resize(static_cast<std::size_t>(lb.node_count));
    for (int j = 0; j < lb.node_count; ++j) {
      const auto g = static_cast<std::size_t>(lm.global_node[lb.first_node + j] - wb.first_node);
      c.springs_a.density[j] = all.density[g];
      c.springs_a.area[j] = all.area[g];
    }
  }
  std::vector<int> held_of(nn, -1);
  for (int i = 0; i < nl; ++i)
    if (lm.held[i]) held_of[lm.global_node[i]] = i;
  for (ContactPair& c : m.contacts) {
    if (c.kind == ContactPair::Kind::ball && c.candidates.empty())
      c.candidates = boundary_nodes(whole, whole.bodies[c.a], false);
    c.candidates = to_local(c.candidates, held_of);
  }
  m.motions = whole.motions;
  for (PrescribedMotion& pm : m.motions) pm.nodes = to_local(pm.nodes, local_of);

  // The probes (write_outputs.cpp sum_probe_nodes): a reaction probe's
  // group in local ids (the rank sums those it owns).
  m.probes = whole.probes;
  for (Probe& pr : m.probes) pr.nodes = to_local(pr.nodes, local_of);
  lm.initial_energy = initial_kinetic_energy(whole);
  return lm;
}

void keep_for_outputs(Model& whole) {
  // Positions stay (their count is the summary's node count); the node
  // arrays the step and the frames read go.
  auto drop = [](auto& a) { std::decay_t<decltype(a)>().swap(a); };
  NodalState& s = whole.state;
  for_each_nodal_array(s, [&](auto& a, const char*) {
    if (&a != &s.x) drop(a);
  });
  drop(s.mass);
  drop(s.inv_mass);
  drop(whole.info.X);
  drop(whole.info.constraint);
  drop(whole.info.prescribed);
  drop(whole.corner_f_int);
  drop(whole.corner_f_hg);
  drop(whole.corner_of_node);
  drop(whole.node_corner_start);
  // Batches keep their connectivity (the element count) and live flags
  // (whether they erode); their points' and reference arrays go.
  for (ElementBatch& b : whole.batches) {
    for_each_batch_array(b, [&](auto& a, const char*) {
      if (static_cast<const void*>(&a) != static_cast<const void*>(&b.alive)) drop(a);
    });
    for_each_batch_reference_array(b, [&](auto& a, const char*) { drop(a); });
  }
}

}  // namespace impact
