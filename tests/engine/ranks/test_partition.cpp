// partition_model (ranks/partition.hpp): every element on one rank, the
// shares and the exchange counted as the definitions say (recounted here
// from element_rank alone), the same partition every time.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <vector>

#include "ranks/partition.hpp"
#include "setup/build_model.hpp"
#include "test_support.hpp"

namespace impact {
namespace {

Model box(std::array<int, 3> cells) {
  return build_model(test::block_scene(Dimension::three_d, Vec3(0.1, 0.1, 0.1), cells));
}

// The figures of a partition from its element_rank and the connectivity,
// by brute force: per node the set of ranks of its elements.
void expect_counts_match(const Model& m, const Partition& p) {
  std::vector<std::set<int>> holders(m.state.size());
  std::vector<std::vector<int>> corners(m.state.size(), std::vector<int>(p.ranks, 0));
  std::vector<long> elements(p.ranks, 0);
  int e_global = 0;
  for (const ElementBatch& b : m.batches)
    for (int e = 0; e < b.size(); ++e, ++e_global) {
      const int r = p.element_rank[e_global];
      ASSERT_GE(r, 0);
      ASSERT_LT(r, p.ranks);
      ++elements[r];
      for (int k = 0; k < b.npe; ++k) {
        holders[b.conn[b.npe * e + k]].insert(r);
        ++corners[b.conn[b.npe * e + k]][r];
      }
    }
  long shared = 0, received = 0;
  std::vector<long> nodes(p.ranks, 0), owned(p.ranks, 0), shared_r(p.ranks, 0), recv_r(p.ranks, 0);
  for (int i = 0; i < m.state.size(); ++i) {
    if (holders[i].size() > 1) ++shared;
    int total = 0;
    for (int c : corners[i]) total += c;
    for (int r : holders[i]) {
      ++nodes[r];
      if (r == *holders[i].begin()) ++owned[r];
      if (holders[i].size() > 1) {
        ++shared_r[r];
        recv_r[r] += total - corners[i][r];
        received += total - corners[i][r];
      }
    }
  }
  EXPECT_EQ(p.shared_nodes, shared);
  EXPECT_EQ(p.bytes_per_step, 48.0 * received);
  for (int r = 0; r < p.ranks; ++r) {
    EXPECT_EQ(p.share[r].elements, elements[r]) << "rank " << r;
    EXPECT_EQ(p.share[r].nodes, nodes[r]) << "rank " << r;
    EXPECT_EQ(p.share[r].owned_nodes, owned[r]) << "rank " << r;
    EXPECT_EQ(p.share[r].shared_nodes, shared_r[r]) << "rank " << r;
    EXPECT_EQ(p.share[r].corners_received, recv_r[r]) << "rank " << r;
  }
}

TEST(Partition, OneRankHoldsEverything) {
  const Model m = box({4, 4, 4});
  const Partition p = partition_model(m, 1);
  EXPECT_EQ(p.share[0].elements, 64);
  EXPECT_EQ(p.share[0].nodes, 125);
  EXPECT_EQ(p.shared_nodes, 0);
  EXPECT_EQ(p.bytes_per_step, 0.0);
  EXPECT_EQ(p.imbalance, 1.0);
}

// A 16 x 16 x 16 box in two: METIS balances within its default load
// imbalance tolerance (1.03, METIS manual 5.1, ufactor 30), and the cut is
// at best one plane of 17 x 17 = 289 nodes; a partition worse than twice
// that would not be a graph partition's (a random split shares nearly all).
TEST(Partition, TwoRanksSplitABoxNearAPlane) {
  const Model m = box({16, 16, 16});
  const Partition p = partition_model(m, 2);
  expect_counts_match(m, p);
  EXPECT_LE(p.imbalance, 1.03);
  EXPECT_GE(p.shared_nodes, 289);
  EXPECT_LE(p.shared_nodes, 2 * 289);
  // Deterministic: the same partition again.
  EXPECT_EQ(partition_model(m, 2).element_rank, p.element_rank);
}

TEST(Partition, FourRanksCountsAndBalance) {
  const Model m = box({12, 10, 8});
  const Partition p = partition_model(m, 4);
  expect_counts_match(m, p);
  EXPECT_LE(p.imbalance, 1.03);  // METIS's default tolerance, as above
  long sum = 0;
  for (const RankShare& s : p.share) sum += s.owned_nodes;
  EXPECT_EQ(sum, m.state.size());  // each node owned once
}

TEST(Partition, MoreRanksThanElementsIsRefused) {
  const Model m = box({2, 2, 1});
  EXPECT_THROW(partition_model(m, 5), std::invalid_argument);
  EXPECT_THROW(partition_model(m, 0), std::invalid_argument);
  EXPECT_NO_THROW(partition_model(m, 4));
}

}  // namespace
}  // namespace impact
