// halo_exchange.hpp: the plan's corner slots over MPI.
#include "ranks/halo_exchange.hpp"

namespace impact {

namespace {
constexpr int kTag = 17;            // the number: corner slots
constexpr int kDoublesPerSlot = 6;  // f_int and f_hg, three components each
}  // namespace

void exchange_corner_slots(MPI_Comm comm, const ExchangePlan& plan, std::vector<Vec3>& f_int,
                           std::vector<Vec3>& f_hg, HaloBuffers& buf) {
  const int ranks = static_cast<int>(plan.recv_slots.size());
  buf.send.resize(ranks);
  buf.recv.resize(ranks);
  buf.requests.clear();
  buf.requests.reserve(2 * static_cast<std::size_t>(ranks));
  for (int q = 0; q < ranks; ++q) {
    if (q == plan.rank) continue;
    const auto& in = plan.recv_slots[q];
    if (!in.empty()) {
      buf.recv[q].resize(in.size() * kDoublesPerSlot);
      buf.requests.emplace_back();
      MPI_Irecv(buf.recv[q].data(), static_cast<int>(buf.recv[q].size()), MPI_DOUBLE, q, kTag, comm,
                &buf.requests.back());
    }
  }
  for (int q = 0; q < ranks; ++q) {
    if (q == plan.rank) continue;
    const auto& out = plan.send_slots[q];
    if (out.empty()) continue;
    std::vector<double>& b = buf.send[q];
    b.resize(out.size() * kDoublesPerSlot);
    for (std::size_t k = 0; k < out.size(); ++k)
      for (int c = 0; c < 3; ++c) {
        b[kDoublesPerSlot * k + c] = f_int[out[k]][c];
        b[kDoublesPerSlot * k + 3 + c] = f_hg[out[k]][c];
      }
    buf.requests.emplace_back();
    MPI_Isend(b.data(), static_cast<int>(b.size()), MPI_DOUBLE, q, kTag, comm,
              &buf.requests.back());
  }
  MPI_Waitall(static_cast<int>(buf.requests.size()), buf.requests.data(), MPI_STATUSES_IGNORE);
  for (int q = 0; q < ranks; ++q) {
    if (q == plan.rank) continue;
    const auto& in = plan.recv_slots[q];
    for (std::size_t k = 0; k < in.size(); ++k)
      for (int c = 0; c < 3; ++c) {
        f_int[in[k]][c] = buf.recv[q][kDoublesPerSlot * k + c];
        f_hg[in[k]][c] = buf.recv[q][kDoublesPerSlot * k + 3 + c];
      }
  }
}

}  // namespace impact
