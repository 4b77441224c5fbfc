// exchange_plan.hpp: the corner slots each rank receives.
#include "ranks/exchange_plan.hpp"

#include <algorithm>

namespace impact {

double ExchangePlan::bytes_received() const {
  double slots = 0;
  for (const auto& r : recv_slots) slots += static_cast<double>(r.size());
  return 2.0 * sizeof(Vec3) * slots;
}

std::vector<SlotLink> slot_links(const ExchangePlan& plan) {
  std::vector<SlotLink> links;
  for (int q = 0; q < static_cast<int>(plan.recv_slots.size()); ++q) {
    if (q == plan.rank || (plan.recv_slots[q].empty() && plan.send_slots[q].empty())) continue;
    links.push_back({q, plan.send_slots[q], plan.recv_slots[q]});
  }
  return links;
}

ExchangePlan exchange_plan(const Model& m, const Partition& p, int rank) {
  const int nn = m.state.size();
  const int ranks = p.ranks;
  // Per node the ranks whose elements touch it, sorted and unique (CSR,
  // counted per corner then compacted), and whether a rigid body's element
  // (element_rank -1, on every rank) does.
  std::vector<int> start(nn + 1, 0), holder;
  std::vector<char> everywhere(nn, 0);
  auto each_element = [&](auto&& f) {
    int global = 0;
    for (const ElementBatch& b : m.batches)
      for (int e = 0; e < b.size(); ++e, ++global)
        f(p.element_rank[global], &b.conn[static_cast<std::size_t>(e) * b.npe], b.npe,
          b.corner_offset + static_cast<std::size_t>(e) * b.npe, true);
    for (const RodBatch& rb : m.rods)
      for (int e = 0; e < rb.size(); ++e, ++global)
        f(p.element_rank[global], &rb.conn[2 * e], 2, std::size_t{0}, false);
  };
  each_element([&](int, const int* c, int npe, std::size_t, bool) {
    for (int k = 0; k < npe; ++k) ++start[c[k] + 1];
  });
  for (int i = 0; i < nn; ++i) start[i + 1] += start[i];
  holder.resize(start[nn]);
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    each_element([&](int q, const int* c, int npe, std::size_t, bool) {
      for (int k = 0; k < npe; ++k) {
        if (q < 0) everywhere[c[k]] = 1;
        holder[fill[c[k]]++] = q;
      }
    });
  }
  int at = 0;
  for (int i = 0; i < nn; ++i) {
    const auto first = holder.begin() + start[i], last = holder.begin() + start[i + 1];
    std::sort(first, last);
    const auto end = std::unique(first, last);
    start[i] = at;
    for (auto it = first; it != end; ++it)
      if (*it >= 0) holder[at++] = *it;
  }
  start[nn] = at;
  holder.resize(at);
  auto holds = [&](int node, int q) {
    return everywhere[node] ||
           std::binary_search(holder.begin() + start[node], holder.begin() + start[node + 1], q);
  };

  ExchangePlan plan;
  plan.rank = rank;
  plan.holds.assign(nn, 0);
  for (int i = 0; i < nn; ++i)
    if (holds(i, rank)) {
      plan.holds[i] = 1;
      plan.held_nodes.push_back(i);
    }
  // In increasing slot order: receive a slot of rank q's element at a node
  // this rank holds; send a slot of this rank's element at a node q holds.
  // A rigid body's slots stay zero on every rank (its elements compute
  // nothing): nothing to send.
  plan.recv_slots.resize(ranks);
  plan.send_slots.resize(ranks);
  each_element([&](int q, const int* c, int npe, std::size_t slot0, bool solid) {
    if (q < 0 || !solid) return;
    for (int k = 0; k < npe; ++k) {
      const auto slot = static_cast<std::uint32_t>(slot0 + k);
      if (q != rank) {
        if (plan.holds[c[k]]) plan.recv_slots[q].push_back(slot);
      } else {
        if (everywhere[c[k]]) {
          for (int to = 0; to < ranks; ++to)
            if (to != rank) plan.send_slots[to].push_back(slot);
        } else {
          for (int j = start[c[k]]; j < start[c[k] + 1]; ++j)
            if (holder[j] != rank) plan.send_slots[holder[j]].push_back(slot);
        }
      }
    }
  });
  return plan;
}

}  // namespace impact
