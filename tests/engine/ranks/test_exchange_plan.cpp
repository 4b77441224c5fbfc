// exchange_plans (ranks/exchange_plan.hpp): a rank that has its own
// elements' corner slots and receives the slots its plan lists gathers, at
// every node it holds, the one-process nodal forces bit for bit. The ranks
// are simulated in one process: each keeps only its own elements' slots
// (the rest NaN, so a slot the plan forgot shows), then copies in what the
// others send.
#include "ranks/exchange_plan.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "elements/compute_internal_forces.hpp"
#include "setup/build_model.hpp"
#include "test_support.hpp"

namespace impact {
namespace {

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// A box with its nodes moved and given random velocities, so that every
// corner slot holds a different, non-zero force (stress and hourglass).
Model distorted_box(std::array<int, 3> cells, const std::string& element) {
  SceneDef s = test::block_scene(Dimension::three_d, Vec3(0.1, 0.08, 0.06), cells);
  s.bodies[0].element = element;
  if (element != "hex8") s.bodies[0].hourglass.model = HourglassDef::Model::none;  // none to control
  Model m = build_model(s);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  const double h = 0.1 / cells[0];
  for (int i = 0; i < m.state.size(); ++i) {
    m.state.x[i] += 0.05 * h * Vec3(u(rng), u(rng), u(rng));
    m.state.v[i] = Vec3(u(rng), u(rng), u(rng));
  }
  compute_internal_forces(m, 1e-7);
  return m;
}

void expect_plans_reproduce_the_gather(const Model& m, int ranks) {
  const Partition p = partition_model(m, ranks);
  const std::vector<ExchangePlan> plans = exchange_plans(m, p);
  ASSERT_EQ(static_cast<int>(plans.size()), ranks);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  long received = 0;
  for (const ExchangePlan& plan : plans) {
    const int r = plan.rank;
    // Rank r's slots: its own elements' (and a rigid body's), NaN elsewhere.
    std::vector<Vec3> fi(m.corner_f_int.size(), Vec3::Constant(nan));
    std::vector<Vec3> fh = fi;
    int global = 0;
    for (const ElementBatch& b : m.batches)
      for (int e = 0; e < b.size(); ++e, ++global) {
        const int q = p.element_rank[global];
        if (q != r && q >= 0) continue;
        for (int k = 0; k < b.npe; ++k) {
          const std::size_t s = b.corner_offset + static_cast<std::size_t>(e) * b.npe + k;
          fi[s] = m.corner_f_int[s];
          fh[s] = m.corner_f_hg[s];
        }
      }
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
    // The one-process gather (elements/compute_internal_forces.cpp), at
    // the nodes r holds.
    for (int i : plan.held_nodes) {
      Vec3 gi = Vec3::Zero(), gh = Vec3::Zero();
      for (int k = m.node_corner_start[i]; k < m.node_corner_start[i + 1]; ++k) {
        gi += fi[m.corner_of_node[k]];
        gh += fh[m.corner_of_node[k]];
      }
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(bits(gi[c]), bits(m.state.f_int[i][c])) << "rank " << r << " node " << i;
        ASSERT_EQ(bits(gh[c]), bits(m.state.f_hg[i][c])) << "rank " << r << " node " << i;
      }
    }
  }
  // As much is received as the partition counts (partition.hpp).
  EXPECT_EQ(48.0 * static_cast<double>(received), p.bytes_per_step);
  EXPECT_GT(received, 0);
}

TEST(ExchangePlan, TwoRanksGatherTheOneProcessForcesBitwise) {
  expect_plans_reproduce_the_gather(distorted_box({12, 10, 8}, "hex8"), 2);
}

TEST(ExchangePlan, FiveRanksGatherTheOneProcessForcesBitwise) {
  expect_plans_reproduce_the_gather(distorted_box({12, 10, 8}, "hex8"), 5);
}

TEST(ExchangePlan, TetsAndFullyIntegratedHexes) {
  expect_plans_reproduce_the_gather(distorted_box({6, 5, 4}, "tet4"), 3);
  expect_plans_reproduce_the_gather(distorted_box({6, 5, 4}, "hex8_full"), 3);
}

}  // namespace
}  // namespace impact
