// halo_exchange.hpp: the plan's corner slots over MPI.
#include "ranks/halo_exchange.hpp"

namespace impact {

namespace {
constexpr int kTag = 17;            // the number: corner slots
constexpr int kDoublesPerSlot = 6;  // f_int and f_hg, three components each
}  // namespace

void exchange_corner_slots(MPI_Comm comm, const std::vector<SlotLink>& links,
                           std::vector<Vec3>& f_int, std::vector<Vec3>& f_hg, HaloBuffers& buf) {
  const std::size_t n = links.size();
  buf.send.resize(n);
  buf.recv.resize(n);
  buf.requests.clear();
  buf.requests.reserve(2 * n);
  for (std::size_t l = 0; l < n; ++l) {
    if (links[l].recv.empty()) continue;
    buf.recv[l].resize(links[l].recv.size() * kDoublesPerSlot);
    buf.requests.emplace_back();
    MPI_Irecv(buf.recv[l].data(), static_cast<int>(buf.recv[l].size()), MPI_DOUBLE, links[l].rank,
              kTag, comm, &buf.requests.back());
  }
  for (std::size_t l = 0; l < n; ++l) {
    const auto& out = links[l].send;
    if (out.empty()) continue;
    std::vector<double>& b = buf.send[l];
    b.resize(out.size() * kDoublesPerSlot);
    for (std::size_t k = 0; k < out.size(); ++k)
      for (int c = 0; c < 3; ++c) {
        b[kDoublesPerSlot * k + c] = f_int[out[k]][c];
        b[kDoublesPerSlot * k + 3 + c] = f_hg[out[k]][c];
      }
    buf.requests.emplace_back();
    MPI_Isend(b.data(), static_cast<int>(b.size()), MPI_DOUBLE, links[l].rank, kTag, comm,
              &buf.requests.back());
  }
  MPI_Waitall(static_cast<int>(buf.requests.size()), buf.requests.data(), MPI_STATUSES_IGNORE);
  for (std::size_t l = 0; l < n; ++l) {
    const auto& in = links[l].recv;
    for (std::size_t k = 0; k < in.size(); ++k)
      for (int c = 0; c < 3; ++c) {
        f_int[in[k]][c] = buf.recv[l][kDoublesPerSlot * k + c];
        f_hg[in[k]][c] = buf.recv[l][kDoublesPerSlot * k + 3 + c];
      }
  }
}

}  // namespace impact
