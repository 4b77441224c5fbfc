// partition.hpp: METIS on the element dual graph, and the figures of the
// division.
#include "ranks/partition.hpp"

#include <metis.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace impact {

double element_cost_us(ElementType type, int points) {
  switch (type) {
    case ElementType::hex8:
      return points == 8 ? 2.73 : 0.68;
    case ElementType::tet4:
      return 0.31;
    case ElementType::quad4:
      return 0.19;
    case ElementType::tri3:
      return 0.16;
  }
  return 0.68;
}

namespace {

// Two elements are neighbours in the dual graph when they share a face: as
// many nodes as a face of the smaller family has (hex8 4, tet4 3, the 2D
// families and the solids' edges 2, rods 1).
int face_nodes(ElementType type) {
  switch (type) {
    case ElementType::hex8:
      return 4;
    case ElementType::tet4:
      return 3;
    case ElementType::quad4:
    case ElementType::tri3:
      return 2;
  }
  return 1;
}

// The divisible elements in their global order, as node lists.
struct Elements {
  std::vector<std::int64_t> start{0};  // CSR into nodes
  std::vector<int> nodes;
  std::vector<int> face;     // face_nodes of each
  std::vector<double> cost;  // us per cycle
  std::vector<int> global;   // its global element id (rigid batches' elements skipped)
  int global_count = 0;
};

Elements collect(const Model& m) {
  Elements el;
  auto add = [&](const int* c, int npe, int face, double cost) {
    el.nodes.insert(el.nodes.end(), c, c + npe);
    el.start.push_back(static_cast<std::int64_t>(el.nodes.size()));
    el.face.push_back(face);
    el.cost.push_back(cost);
    el.global.push_back(el.global_count);
  };
  for (const ElementBatch& b : m.batches) {
    for (int e = 0; e < b.size(); ++e, ++el.global_count)
      if (!b.rigid)
        add(&b.conn[static_cast<std::size_t>(e) * b.npe], b.npe, face_nodes(b.type),
            element_cost_us(b.type, b.points));
  }
  for (const RodBatch& r : m.rods)
    for (int e = 0; e < r.size(); ++e, ++el.global_count)
      add(&r.conn[2 * e], 2, 1, kRodElementCostUs);
  return el;
}

}  // namespace

Partition partition_model(const Model& m, int ranks) {
  if (ranks < 1) throw std::invalid_argument("the number of ranks must be at least 1");
  const Elements el = collect(m);
  const int n = static_cast<int>(el.face.size());
  if (ranks > 1 && ranks > n)
    throw std::invalid_argument(std::to_string(ranks) + " ranks for " + std::to_string(n) +
                                " elements that can be divided: at most one rank per element");
  const int nn = m.state.size();
  // Node -> elements (CSR), elements in increasing order.
  std::vector<std::int64_t> ns(nn + 1, 0);
  for (int v : el.nodes) ++ns[v + 1];
  for (int i = 0; i < nn; ++i) ns[i + 1] += ns[i];
  std::vector<int> ne(el.nodes.size());
  {
    std::vector<std::int64_t> fill(ns.begin(), ns.end() - 1);
    for (int e = 0; e < n; ++e)
      for (std::int64_t k = el.start[e]; k < el.start[e + 1]; ++k) ne[fill[el.nodes[k]]++] = e;
  }

  Partition p;
  p.ranks = ranks;
  std::vector<int> part(n, 0);
  if (ranks > 1) {
    // The dual graph: per element, the elements with which it shares at
    // least a face's worth of nodes; two passes (count, fill), each in
    // parallel over elements, each element writing only its own rows.
    std::vector<idx_t> xadj(n + 1, 0);
    auto neighbours = [&](int e, std::vector<int>& seen, auto&& emit) {
      seen.clear();
      for (std::int64_t k = el.start[e]; k < el.start[e + 1]; ++k)
        for (std::int64_t j = ns[el.nodes[k]]; j < ns[el.nodes[k] + 1]; ++j)
          if (ne[j] != e) seen.push_back(ne[j]);
      std::sort(seen.begin(), seen.end());
      for (std::size_t a = 0; a < seen.size();) {
        std::size_t b = a;
        while (b < seen.size() && seen[b] == seen[a]) ++b;
        const int f = seen[a];
        if (static_cast<int>(b - a) >= std::min(el.face[e], el.face[f])) emit(f);
        a = b;
      }
    };
    tbb::parallel_for(tbb::blocked_range<int>(0, n, 4096), [&](const tbb::blocked_range<int>& r) {
      std::vector<int> seen;
      for (int e = r.begin(); e < r.end(); ++e) {
        idx_t d = 0;
        neighbours(e, seen, [&](int) { ++d; });
        xadj[e + 1] = d;
      }
    });
    for (int e = 0; e < n; ++e) xadj[e + 1] += xadj[e];
    std::vector<idx_t> adjncy(static_cast<std::size_t>(xadj[n]));
    tbb::parallel_for(tbb::blocked_range<int>(0, n, 4096), [&](const tbb::blocked_range<int>& r) {
      std::vector<int> seen;
      for (int e = r.begin(); e < r.end(); ++e) {
        idx_t at = xadj[e];
        neighbours(e, seen, [&](int f) { adjncy[static_cast<std::size_t>(at++)] = f; });
      }
    });
    // Integer weights: hundredths of a microsecond.
    std::vector<idx_t> vwgt(n);
    for (int e = 0; e < n; ++e) vwgt[e] = static_cast<idx_t>(std::lround(100 * el.cost[e]));
    idx_t nvtxs = n, ncon = 1, nparts = ranks, objval = 0;
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_SEED] = 1;  // the same partition every time
    options[METIS_OPTION_NUMBERING] = 0;
    std::vector<idx_t> out(n, 0);
    const int status =
        METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), vwgt.data(), nullptr,
                            nullptr, &nparts, nullptr, nullptr, options, &objval, out.data());
    if (status != METIS_OK)
      throw std::runtime_error("METIS_PartGraphKway failed (status " + std::to_string(status) +
                               ")");
    for (int e = 0; e < n; ++e) part[e] = static_cast<int>(out[e]);
    p.cut_faces = static_cast<long>(objval);
  }
  p.element_rank.assign(el.global_count, -1);
  for (int e = 0; e < n; ++e) p.element_rank[el.global[e]] = part[e];

  // Per node: the ranks that hold it and their corners there.
  p.share.assign(ranks, RankShare{});
  for (int e = 0; e < n; ++e) {
    ++p.share[part[e]].elements;
    p.share[part[e]].cost += el.cost[e];
  }
  std::vector<int> holders;
  std::vector<long> corners(ranks, 0);
  for (int i = 0; i < nn; ++i) {
    holders.clear();
    for (std::int64_t j = ns[i]; j < ns[i + 1]; ++j) {
      const int r = part[ne[j]];
      if (corners[r]++ == 0) holders.push_back(r);
    }
    std::sort(holders.begin(), holders.end());
    const long total = static_cast<long>(ns[i + 1] - ns[i]);
    for (int r : holders) {
      RankShare& s = p.share[r];
      ++s.nodes;
      if (r == holders.front()) ++s.owned_nodes;
      if (holders.size() > 1) {
        ++s.shared_nodes;
        s.corners_received += total - corners[r];
      }
    }
    if (holders.size() > 1) ++p.shared_nodes;
    for (int r : holders) corners[r] = 0;
  }
  double cost = 0, most = 0;
  long received = 0;
  for (const RankShare& s : p.share) {
    cost += s.cost;
    most = std::max(most, s.cost);
    received += s.corners_received;
  }
  p.imbalance = cost > 0 ? most / (cost / ranks) : 1;
  p.bytes_per_step = 48.0 * static_cast<double>(received);  // two Vec3 a corner
  return p;
}

std::string describe_partition(const Partition& p) {
  std::string s;
  char b[256];
  std::snprintf(b, sizeof b,
                "ranks      %d (METIS k-way on the element dual graph, weighted by each family's "
                "cost per cycle)\n",
                p.ranks);
  s += b;
  for (int r = 0; r < p.ranks; ++r) {
    const RankShare& q = p.share[r];
    std::snprintf(b, sizeof b,
                  "  rank %d: %ld elements (%.4g us a cycle), %ld nodes (%ld owned, %ld shared), "
                  "receives %ld corner forces a step\n",
                  r, q.elements, q.cost, q.nodes, q.owned_nodes, q.shared_nodes,
                  q.corners_received);
    s += b;
  }
  std::snprintf(b, sizeof b,
                "  shared nodes %ld, faces cut %ld, imbalance %.4g (the largest rank's cost over "
                "the mean), element forces exchanged %.4g MiB a step\n",
                p.shared_nodes, p.cut_faces, p.imbalance, p.bytes_per_step / 1048576.0);
  s += b;
  return s;
}

}  // namespace impact
