// exchange_plan (ranks/exchange_plan.hpp): a rank that has its own
// elements' corner slots and receives the slots its plan lists gathers, at
// every node it holds, the one-process nodal forces bit for bit. The ranks
// are simulated in one process: each keeps only its own elements' slots
// (the rest NaN, so a slot the plan forgot shows), then copies in what the
// others send.
#include <gtest/gtest.h>

#include "ranks/exchange_plan.hpp"
#include "ranks_test_support.hpp"

namespace impact {
namespace {

void expect_plans_reproduce_the_gather(const Model& m, int ranks) {
  const Partition p = partition_model(m, ranks);
  std::vector<ExchangePlan> plans;
  for (int r = 0; r < ranks; ++r) plans.push_back(exchange_plan(m, p, r));
  long received = 0;
  for (const ExchangePlan& plan : plans) {
    const int r = plan.rank;
    std::vector<Vec3> fi, fh;
    test::own_slots(m, p, r, fi, fh);
    // What the other ranks send: their own slots, which they computed from
    // the same nodes (so the one-process values).
    for (int q = 0; q < ranks; ++q) {
      ASSERT_EQ(plans[q].send_slots[r], plan.recv_slots[q]);
      for (std::uint32_t s : plan.recv_slots[q]) {
        fi[s] = m.corner_f_int[s];
        fh[s] = m.corner_f_hg[s];
      }
      received += static_cast<long>(plan.recv_slots[q].size());
    }
    EXPECT_EQ(test::gather_mismatches(m, fi, fh, plan.held_nodes), 0) << "rank " << r;
  }
  // As much is received as the partition counts (partition.hpp).
  EXPECT_EQ(48.0 * static_cast<double>(received), p.bytes_per_step);
  EXPECT_GT(received, 0);
}

TEST(ExchangePlan, TwoRanksGatherTheOneProcessForcesBitwise) {
  expect_plans_reproduce_the_gather(test::distorted_box({12, 10, 8}), 2);
}

TEST(ExchangePlan, FiveRanksGatherTheOneProcessForcesBitwise) {
  expect_plans_reproduce_the_gather(test::distorted_box({12, 10, 8}), 5);
}

TEST(ExchangePlan, TetsAndFullyIntegratedHexes) {
  expect_plans_reproduce_the_gather(test::distorted_box({6, 5, 4}, "tet4"), 3);
  expect_plans_reproduce_the_gather(test::distorted_box({6, 5, 4}, "hex8_full"), 3);
}

// Without the exchange a rank's gather is wrong wherever it shares a node:
// the test above can fail.
TEST(ExchangePlan, WithoutTheExchangeTheSharedNodesDiffer) {
  const Model m = test::distorted_box({12, 10, 8});
  const Partition p = partition_model(m, 2);
  const ExchangePlan plan = exchange_plan(m, p, 0);
  std::vector<Vec3> fi, fh;
  test::own_slots(m, p, 0, fi, fh);
  EXPECT_EQ(test::gather_mismatches(m, fi, fh, plan.held_nodes), 6 * p.share[0].shared_nodes);
}

}  // namespace
}  // namespace impact
