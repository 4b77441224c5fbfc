// exchange_plan.hpp: the corner slots each rank receives.
#include "ranks/exchange_plan.hpp"

namespace impact {

double ExchangePlan::bytes_received() const {
  double slots = 0;
  for (const auto& r : recv_slots) slots += static_cast<double>(r.size());
  return 2.0 * sizeof(Vec3) * slots;
}

std::vector<ExchangePlan> exchange_plans(const Model& m, const Partition& p) {
  const int nn = m.state.size();
  const int ranks = p.ranks;
  std::vector<ExchangePlan> plans(ranks);
  for (int r = 0; r < ranks; ++r) {
    plans[r].rank = r;
    plans[r].holds.assign(nn, 0);
    plans[r].recv_slots.resize(ranks);
    plans[r].send_slots.resize(ranks);
  }
  // The nodes each rank holds: those of its elements, and a rigid body's
  // (element_rank -1), which every rank holds.
  int global = 0;
  auto hold = [&](int rank, const int* c, int npe) {
    for (int k = 0; k < npe; ++k) {
      if (rank >= 0) {
        plans[rank].holds[c[k]] = 1;
      } else {
        for (ExchangePlan& q : plans) q.holds[c[k]] = 1;
      }
    }
  };
  for (const ElementBatch& b : m.batches)
    for (int e = 0; e < b.size(); ++e, ++global)
      hold(p.element_rank[global], &b.conn[static_cast<std::size_t>(e) * b.npe], b.npe);
  for (const RodBatch& rb : m.rods)
    for (int e = 0; e < rb.size(); ++e, ++global) hold(p.element_rank[global], &rb.conn[2 * e], 2);
  for (ExchangePlan& q : plans)
    for (int i = 0; i < nn; ++i)
      if (q.holds[i]) q.held_nodes.push_back(i);
  // The slots to receive, in increasing slot order: a slot of rank q's
  // element at a node rank r holds. A rigid body's slots stay zero on every
  // rank (its elements compute nothing): nothing to send.
  // Per node the ranks that hold it (CSR), so that each slot visits only
  // those: one pass over the corners whatever the rank count.
  std::vector<int> start(nn + 1, 0), holder;
  for (int i = 0; i < nn; ++i) {
    for (int r = 0; r < ranks; ++r)
      if (plans[r].holds[i]) holder.push_back(r);
    start[i + 1] = static_cast<int>(holder.size());
  }
  global = 0;
  for (const ElementBatch& b : m.batches)
    for (int e = 0; e < b.size(); ++e, ++global) {
      const int q = p.element_rank[global];
      if (q < 0) continue;
      for (int k = 0; k < b.npe; ++k) {
        const std::size_t at = static_cast<std::size_t>(e) * b.npe + k;
        const auto slot = static_cast<std::uint32_t>(b.corner_offset + at);
        const int node = b.conn[at];
        for (int j = start[node]; j < start[node + 1]; ++j)
          if (holder[j] != q) plans[holder[j]].recv_slots[q].push_back(slot);
      }
    }
  for (int r = 0; r < ranks; ++r)
    for (int q = 0; q < ranks; ++q)
      if (q != r) plans[q].send_slots[r] = plans[r].recv_slots[q];
  return plans;
}

}  // namespace impact
