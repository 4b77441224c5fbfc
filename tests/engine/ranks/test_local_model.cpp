// One rank's share of a model (ranks/local_model.hpp), without MPI: every
// rank's model is built in one process from the same partition, runs the
// element pass on its own elements, receives the other slots from the
// one-process pass by its links, and must then hold the one-process forces
// bit for bit at every node it holds, its own slots and its element steps;
// its energy terms folded and added to the others' are the one-process sums.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <set>

#include "ranks/exchange_plan.hpp"
#include "ranks/local_model.hpp"
#include "ranks_test_support.hpp"
#include "output/write_outputs.hpp"
#include "step/stages.hpp"

namespace impact {
namespace {

bool same_bits(const Vec3& a, const Vec3& b) {
  for (int k = 0; k < 3; ++k)
    if (std::bit_cast<std::uint64_t>(a[k]) != std::bit_cast<std::uint64_t>(b[k])) return false;
  return true;
}

void check_ranks(const std::string& element, int ranks) {
  SCOPED_TRACE(element + " on " + std::to_string(ranks) + " ranks");
  Model whole = test::distorted_box({9, 7, 5}, element);
  const Partition p = partition_model(whole, ranks);
  std::vector<LocalModel> local;
  for (int r = 0; r < ranks; ++r) local.push_back(make_local_model(whole, p, r));
  // The one-process pass, then each rank's from the same state.
  const ElementCheck one = compute_internal_forces(whole, 1e-7);
  std::vector<int> owners(whole.state.size(), 0);
  double dt_min = std::numeric_limits<double>::infinity();
  long received = 0;
  for (int r = 0; r < ranks; ++r) {
    LocalModel& lm = local[r];
    const ExchangePlan plan = exchange_plan(whole, p, r);
    const std::vector<SlotLink> global_links = slot_links(plan);
    ASSERT_EQ(global_links.size(), lm.neighbours.size());
    ElementWorkspace ws;
    ws.before_gather = [&](Model& m) {
      for (std::size_t l = 0; l < lm.neighbours.size(); ++l) {
        ASSERT_EQ(global_links[l].recv.size(), lm.neighbours[l].recv.size());
        for (std::size_t k = 0; k < lm.neighbours[l].recv.size(); ++k) {
          m.corner_f_int[lm.neighbours[l].recv[k]] = whole.corner_f_int[global_links[l].recv[k]];
          m.corner_f_hg[lm.neighbours[l].recv[k]] = whole.corner_f_hg[global_links[l].recv[k]];
        }
        received += static_cast<long>(lm.neighbours[l].recv.size());
      }
    };
    const ElementCheck c = compute_internal_forces(lm.model, 1e-7, ws);
    dt_min = std::min(dt_min, c.dt_min);
    long wrong = 0;
    for (int i = 0; i < lm.model.state.size(); ++i) {
      const int g = lm.global_node[i];
      if (!same_bits(lm.model.state.f_int[i], whole.state.f_int[g]) ||
          !same_bits(lm.model.state.f_hg[i], whole.state.f_hg[g]))
        ++wrong;
      if (lm.owned[i]) ++owners[g];
    }
    EXPECT_EQ(wrong, 0) << "rank " << r << ": held nodes whose forces differ";
    // Its own elements' slots and steps are the one-process ones.
    long wrong_slots = 0;
    for (std::size_t bi = 0; bi < whole.batches.size(); ++bi) {
      const ElementBatch &wb = whole.batches[bi], &lb = lm.model.batches[bi];
      ASSERT_EQ(static_cast<std::size_t>(lb.size()), lm.global_element[bi].size());
      for (int e = 0; e < lb.size(); ++e) {
        const int ge = lm.global_element[bi][e];
        EXPECT_EQ(lb.dt_element[e], wb.dt_element[ge]);
        for (int k = 0; k < lb.npe; ++k)
          if (!same_bits(lm.model.corner_f_int[lb.corner_offset + e * lb.npe + k],
                         whole.corner_f_int[wb.corner_offset + ge * wb.npe + k]))
            ++wrong_slots;
      }
    }
    EXPECT_EQ(wrong_slots, 0) << "rank " << r;
  }
  EXPECT_EQ(dt_min, one.dt_min);  // min is exact: the ranks' minimum is the one-process step
  // Every node owned exactly once; something crossed between ranks.
  EXPECT_EQ(std::set<int>(owners.begin(), owners.end()), std::set<int>{1});
  EXPECT_GT(received, 0);
  // The energy sums (step/energy_terms.hpp): every rank folds the nodes it
  // owns; its folds added to the others' are the one-process sums, bit for
  // bit. A state where the kinetic, internal and hourglass terms are all
  // non-zero and of both signs.
  auto motion = [](int g) { return Vec3(std::sin(g), std::cos(3.0 * g), 1e-3 * (g % 17 - 8)); };
  StepTimes st;
  st.dt_prev = st.dt_n = 1e-7;
  for (int g = 0; g < whole.state.size(); ++g) whole.state.v_old[g] = motion(g);
  std::vector<EnergyExponents> bounds;
  std::vector<EnergySums> sums;
  sum_node_energies(whole, st, EnergyParts{}, bounds, sums);  // sets bounds for these terms
  sum_node_energies(whole, st, EnergyParts{}, bounds, sums);  // and sums within them
  std::vector<EnergyFolds> total(whole.bodies.size());
  int parts = 0;
  for (LocalModel& lm : local) {
    for (int i = 0; i < lm.model.state.size(); ++i)
      lm.model.state.v_old[i] = motion(lm.global_node[i]);
    std::vector<EnergyExponents> e = bounds;
    std::vector<EnergySums> unused;
    EnergyParts part{&lm.owned, &lm.body_count, [&](std::vector<EnergyFolds>& f) {
                       ++parts;
                       for (std::size_t b = 0; b < f.size(); ++b) total[b].add(f[b]);
                     }};
    sum_node_energies(lm.model, st, part, e, unused);
  }
  EXPECT_EQ(parts, ranks);  // each rank's folds once: within the bounds, no sum redone
  for (std::size_t b = 0; b < sums.size(); ++b) {
    EXPECT_NE(sums[b][0], 0.0);
    EXPECT_NE(sums[b][1], 0.0);
    for (std::size_t k = 0; k < sums[b].size(); ++k)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(total[b].values()[k]),
                std::bit_cast<std::uint64_t>(sums[b][k]))
          << "body " << b << " term " << k << ": " << total[b].values()[k] << " vs " << sums[b][k];
  }
}

TEST(LocalModel, Hex8RanksGatherTheOneProcessForces) { check_ranks("hex8", 2); }
TEST(LocalModel, Hex8OnFiveRanks) { check_ranks("hex8", 5); }
TEST(LocalModel, Tet4OnThreeRanks) { check_ranks("tet4", 3); }
TEST(LocalModel, Hex8FullOnThreeRanks) { check_ranks("hex8_full", 3); }

// Rank 0's whole model kept for the outputs: what they read stays (the
// counts, the history's columns), the step's arrays go.
TEST(LocalModel, KeptForOutputs) {
  Model m = test::distorted_box({4, 3, 2});
  const int nodes = m.state.size();
  const int elements = m.element_count();
  const std::vector<std::string> columns = history_columns(m);
  keep_for_outputs(m);
  EXPECT_EQ(m.state.size(), nodes);
  EXPECT_EQ(m.element_count(), elements);
  EXPECT_EQ(history_columns(m), columns);
  EXPECT_EQ(m.state.v.capacity(), 0u);
  EXPECT_EQ(m.state.f_int_old.capacity(), 0u);
  EXPECT_EQ(m.corner_f_int.capacity(), 0u);
  EXPECT_EQ(m.batches[0].stress.capacity(), 0u);
  EXPECT_EQ(m.batches[0].grad0.capacity(), 0u);
}

// What the first version does not divide is refused, by name.
TEST(LocalModel, RefusesWhatItCannotDivide) {
  Model m = test::distorted_box({4, 4, 4});
  EXPECT_EQ(ranks_unsupported(m), "");
  m.batches[0].alive.assign(static_cast<std::size_t>(m.batches[0].size()), 1);  // erodes
  EXPECT_NE(ranks_unsupported(m).find("erosion"), std::string::npos);
  const Partition p = partition_model(m, 2);
  EXPECT_THROW(make_local_model(m, p, 0), std::invalid_argument);
}

}  // namespace
}  // namespace impact
