// exchange_corner_slots (ranks/halo_exchange.hpp) across real MPI ranks,
// run by ctest under mpiexec -n 2 and -n 3 (tests/engine/CMakeLists.txt).
// Every rank builds the same distorted box and computes all its element
// forces once (the one-process reference); it then keeps only its own
// elements' slots (the rest NaN), exchanges by its plan, and gathers: at
// every node it holds, f_int and f_hg must be the reference bits.
#include <gtest/gtest.h>
#include <mpi.h>

#include "ranks/exchange_plan.hpp"
#include "ranks/halo_exchange.hpp"
#include "ranks_test_support.hpp"

namespace impact {
namespace {

TEST(HaloExchangeMpi, GatherIsTheOneProcessSumBitwise) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  ASSERT_GE(size, 2) << "run under mpiexec -n 2 or more";
  const Model m = test::distorted_box({12, 10, 8});
  const Partition p = partition_model(m, size);
  const ExchangePlan plan = exchange_plan(m, p, rank);
  std::vector<Vec3> fi, fh;
  test::own_slots(m, p, rank, fi, fh);
  HaloBuffers buf;
  exchange_corner_slots(MPI_COMM_WORLD, slot_links(plan), fi, fh, buf);
  long mismatches = test::gather_mismatches(m, fi, fh, plan.held_nodes), total = 0;
  MPI_Allreduce(&mismatches, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(total, 0);
  // Something crossed: the slots received add up to the partition's count.
  long received = 0, all = 0;
  for (const auto& r : plan.recv_slots) received += static_cast<long>(r.size());
  MPI_Allreduce(&received, &all, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(48.0 * static_cast<double>(all), p.bytes_per_step);
  EXPECT_GT(all, 0);
}

}  // namespace
}  // namespace impact

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  // One rank's report is enough (they run the same assertions).
  if (rank != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int failed = RUN_ALL_TESTS();
  int any = 0;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return any;
}
