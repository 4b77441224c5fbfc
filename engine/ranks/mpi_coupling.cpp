// mpi_coupling.hpp: a rank's Simulation joined to the others over MPI.
#include "ranks/mpi_coupling.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdlib>
#include <limits>
#include <tuple>

#include "ranks/frame_pieces.hpp"

namespace impact {
namespace {

using Clock = std::chrono::steady_clock;

// Times one collective into the coupling's communication seconds.
class CommTimer {
 public:
  explicit CommTimer(double& sum) : sum_(sum), start_(Clock::now()) {}
  ~CommTimer() { sum_ += std::chrono::duration<double>(Clock::now() - start_).count(); }
  CommTimer(const CommTimer&) = delete;
  CommTimer& operator=(const CommTimer&) = delete;

 private:
  double& sum_;
  Clock::time_point start_;
};

// One rank's element check (ElementCheck, element ids in the whole batch).
struct CheckRow {
  double dt_min, inverted_volume;
  int dt_batch, dt_element, inverted_batch, inverted_element, eroded;
};

constexpr int kFlagDoubles = 8;  // RankStepFlags as doubles (pack_flags)

void pack_flags(const RankStepFlags& f, double* out) {
  out[0] = f.bad_node;  // an int: exact in a double
  out[1] = f.bad_position;
  out[2] = f.signal;
  out[3] = f.sweeps;
  out[4] = f.unconverged;
  out[5] = f.row_due;
  out[6] = f.frame_due;
  out[7] = f.frames_left;
}

RankStepFlags unpack_flags(const double* in) {
  RankStepFlags f;
  f.bad_node = static_cast<int>(in[0]);
  f.bad_position = in[1] != 0;
  f.signal = static_cast<int>(in[2]);
  f.sweeps = static_cast<int>(in[3]);
  f.unconverged = in[4] != 0;
  f.row_due = in[5] != 0;
  f.frame_due = in[6] != 0;
  f.frames_left = in[7] != 0;
  return f;
}

// The node fields the outputs read at t^n (write_outputs.cpp: positions,
// v^n from the half steps, contact forces, reactions from f_ext_old).
template <class State, class F>
void for_each_output_field(State& s, F&& f) {
  f(s.x);
  f(s.v);
  f(s.v_old);
  f(s.v_star);
  f(s.f_contact);
  f(s.f_ext_old);
}

}  // namespace

MpiCoupling::MpiCoupling(MPI_Comm comm, LocalModel lm, std::unique_ptr<Model> whole)
    : comm_(comm), lm_(std::move(lm)), whole_(std::move(whole)) {}

void MpiCoupling::exchange_corners(Model& m) {
  const CommTimer timed(comm_seconds_);
  exchange_corner_slots(comm_, lm_.neighbours, m.corner_f_int, m.corner_f_hg, halo_);
  for (const SlotLink& l : lm_.neighbours) bytes_sent_ += 48.0 * static_cast<double>(l.send.size());
}

void MpiCoupling::reduce_check(ElementCheck& c) {
  auto global = [&](int batch, int element) {
    return batch >= 0 && element >= 0 ? lm_.global_element[batch][element] : element;
  };
  const CheckRow mine{c.dt_min,         c.inverted_volume,
                      c.dt_batch,       global(c.dt_batch, c.dt_element),
                      c.inverted_batch, global(c.inverted_batch, c.inverted_element),
                      c.eroded};
  std::vector<CheckRow> rows(static_cast<std::size_t>(lm_.ranks));
  {
    const CommTimer timed(comm_seconds_);
    MPI_Allgather(&mine, sizeof(CheckRow), MPI_BYTE, rows.data(), sizeof(CheckRow), MPI_BYTE,
                  comm_);
    bytes_sent_ += sizeof(CheckRow);
  }
  // The one-process choice: the smallest step, on a tie the first batch
  // and element; the first inverted element of the batches in order.
  ElementCheck out;
  out.dt_min = std::numeric_limits<double>::infinity();
  for (const CheckRow& r : rows) {
    out.eroded += r.eroded;
    if (r.dt_batch >= 0 &&
        (r.dt_min < out.dt_min ||
         (r.dt_min == out.dt_min &&
          std::tie(r.dt_batch, r.dt_element) < std::tie(out.dt_batch, out.dt_element)))) {
      out.dt_min = r.dt_min;
      out.dt_batch = r.dt_batch;
      out.dt_element = r.dt_element;
    }
    if (r.inverted_batch >= 0 &&
        (out.inverted_batch < 0 || std::tie(r.inverted_batch, r.inverted_element) <
                                       std::tie(out.inverted_batch, out.inverted_element))) {
      out.inverted_batch = r.inverted_batch;
      out.inverted_element = r.inverted_element;
      out.inverted_volume = r.inverted_volume;
    }
  }
  // No rank has an element step (rigid bodies only): what they all found.
  if (out.dt_batch < 0) out.dt_min = rows.front().dt_min;
  c = out;
}

void MpiCoupling::sum_energies(const Model& m, const StepTimes& st, std::vector<EnergySums>& sums,
                               RankStepFlags& flags) {
  constexpr int E = static_cast<int>(std::tuple_size_v<EnergySums>);
  // This rank's part: its pure leaves' sums, its divided nodes' terms, its flags.
  send_.clear();
  for (const auto& [first, last] : lm_.my_leaves) {
    const EnergySums s = leaf_energy_sum(m.state, st, first, last);
    send_.insert(send_.end(), s.begin(), s.end());
  }
  for (int i : lm_.my_divided_nodes) {
    const EnergySums t = node_energy_terms(m.state, st, i);
    send_.insert(send_.end(), t.begin(), t.end());
  }
  send_.resize(send_.size() + kFlagDoubles);
  pack_flags(flags, send_.data() + send_.size() - kFlagDoubles);
  const std::size_t nb = lm_.body_first.size();
  bcast_.assign(nb * E + kFlagDoubles, 0.0);
  const CommTimer timed(comm_seconds_);
  if (lm_.rank == 0 && counts_.empty()) {
    counts_.resize(lm_.ranks);
    displs_.resize(lm_.ranks);
    int at = 0;
    for (int q = 0; q < lm_.ranks; ++q) {
      counts_[q] = E * (lm_.leaves_of_rank[q] + lm_.divided_of_rank[q]) + kFlagDoubles;
      displs_[q] = at;
      at += counts_[q];
    }
    recv_.resize(static_cast<std::size_t>(at));
  }
  MPI_Gatherv(send_.data(), static_cast<int>(send_.size()), MPI_DOUBLE, recv_.data(),
              counts_.data(), displs_.data(), MPI_DOUBLE, 0, comm_);
  bytes_sent_ += 8.0 * static_cast<double>(send_.size());
  if (lm_.rank == 0) {
    // The leaves in the one-process order (energy_terms.hpp).
    std::vector<int>&leaf_at = leaf_at_, &node_at = node_at_;
    leaf_at.resize(lm_.ranks);
    node_at.resize(lm_.ranks);
    for (int q = 0; q < lm_.ranks; ++q) {
      leaf_at[q] = displs_[q];
      node_at[q] = displs_[q] + E * lm_.leaves_of_rank[q];
    }
    auto terms = [&](int at) {
      EnergySums t;
      std::copy_n(recv_.begin() + at, E, t.begin());
      return t;
    };
    std::vector<EnergySums>& body = body_sums_;
    body.assign(nb, EnergySums{});
    for (const LocalModel::Leaf& leaf : lm_.leaves) {
      EnergySums s{};
      if (leaf.owner >= 0) {
        s = terms(leaf_at[leaf.owner]);
        leaf_at[leaf.owner] += E;
      } else {
        for (int g = leaf.first; g < leaf.first + leaf.count; ++g) {
          const int q = lm_.node_owner[g];
          add_energy_terms(s, terms(node_at[q]));
          node_at[q] += E;
        }
      }
      add_energy_terms(body[leaf.body], s);
    }
    for (std::size_t b = 0; b < nb; ++b) std::copy(body[b].begin(), body[b].end(), &bcast_[b * E]);
    // The flags: the first bad node, the largest signal and sweeps; rank
    // 0's output schedule.
    RankStepFlags all = flags;
    for (int q = 0; q < lm_.ranks; ++q) {
      const RankStepFlags f = unpack_flags(&recv_[displs_[q] + counts_[q] - kFlagDoubles]);
      if (f.bad_node < all.bad_node) {
        all.bad_node = f.bad_node;
        all.bad_position = f.bad_position;
      }
      all.signal = std::max(all.signal, f.signal);
      all.sweeps = std::max(all.sweeps, f.sweeps);
      all.unconverged = all.unconverged || f.unconverged;
    }
    pack_flags(all, &bcast_[nb * E]);
  }
  MPI_Bcast(bcast_.data(), static_cast<int>(bcast_.size()), MPI_DOUBLE, 0, comm_);
  if (lm_.rank == 0) bytes_sent_ += 8.0 * static_cast<double>(bcast_.size());
  sums.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) std::copy_n(&bcast_[b * E], E, sums[b].begin());
  flags = unpack_flags(&bcast_[nb * E]);
}

void MpiCoupling::write_frame_pieces(const StepView& local, const std::string& dir) {
  impact::write_frame_pieces(lm_, local, dir, frames_++);
}

void MpiCoupling::gather_outputs(const Model& m, const std::vector<ContactPoint>& contacts,
                                 const std::vector<Vec3>& impulses, double dt_n) {
  const CommTimer timed(gather_seconds_);
  // Nodes: the owned ones in increasing global order, then its owned
  // nodes' contacts against surfaces (pair, global node, normal force,
  // tangential force).
  send_.clear();
  for (int i = 0; i < static_cast<int>(lm_.global_node.size()); ++i) {
    if (!lm_.owned[i] || !lm_.row_node[i]) continue;
    for_each_output_field(m.state, [&](const std::vector<Vec3>& a) {
      send_.insert(send_.end(), a[i].data(), a[i].data() + 3);
    });
  }
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const ContactPoint& cp = contacts[k];
    // A pair against a surface has its contacts divided between the ranks;
    // the others' contacts are on every rank (local_model.cpp), summed
    // there as one process sums them.
    if (!lm_.owned[cp.node] || m.contacts[cp.pair].kind != ContactPair::Kind::surface) continue;
    // As solve_contacts sums them (a contact against a surface: weight 1).
    const Vec3 F = impulses[k] / dt_n;
    const double fn = F.dot(cp.normal);
    const Vec3 ft = F - fn * cp.normal;
    send_.insert(send_.end(),
                 {static_cast<double>(cp.pair), static_cast<double>(lm_.global_node[cp.node]), fn,
                  ft.x(), ft.y(), ft.z()});
  }
  int count = static_cast<int>(send_.size());
  std::vector<int> counts(lm_.rank == 0 ? lm_.ranks : 0), displs(counts.size());
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_);
  int total = 0;
  for (std::size_t q = 0; q < counts.size(); ++q) {
    displs[q] = total;
    total += counts[q];
  }
  std::vector<double> all(static_cast<std::size_t>(total));
  MPI_Gatherv(send_.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE,
              0, comm_);
  if (lm_.rank != 0) return;
  Model& w = *whole_;
  // What every rank holds alike: the free rigid bodies, the bodies'
  // surfaces (their motion) and counts; the node ranges stay the whole
  // model's.
  w.rigid = m.rigid;
  for (std::size_t b = 0; b < w.bodies.size(); ++b) {
    const int first = w.bodies[b].first_node, count = w.bodies[b].node_count;
    w.bodies[b] = m.bodies[b];
    w.bodies[b].first_node = first;
    w.bodies[b].node_count = count;
  }
  std::vector<std::size_t> at(displs.begin(), displs.end());
  for (int g = 0; g < w.state.size(); ++g) {
    if (!lm_.row_node_global[g]) continue;
    std::size_t& a = at[static_cast<std::size_t>(lm_.node_owner[g])];
    for_each_output_field(w.state, [&](std::vector<Vec3>& f) {
      f[g] = Vec3(all[a], all[a + 1], all[a + 2]);
      a += 3;
    });
  }
  // The contacts against surfaces, sorted by pair then slave node as one
  // process has them (solve_contacts.cpp; one a node and pair), summed per
  // pair in that order; the other pairs' sums are rank 0's own.
  struct Record {
    int pair, node;
    double fn;
    Vec3 ft;
  };
  std::vector<Record> records;
  for (int q = 0; q < lm_.ranks; ++q)
    for (std::size_t a = at[q]; a < static_cast<std::size_t>(displs[q] + counts[q]); a += 6)
      records.push_back({static_cast<int>(all[a]), static_cast<int>(all[a + 1]), all[a + 2],
                         Vec3(all[a + 3], all[a + 4], all[a + 5])});
  std::sort(records.begin(), records.end(), [](const Record& a, const Record& b) {
    return std::tie(a.pair, a.node) < std::tie(b.pair, b.node);
  });
  for (std::size_t k = 0; k < w.contacts.size(); ++k) {
    ContactPair& p = w.contacts[k];
    const bool divided = p.kind == ContactPair::Kind::surface;
    p.normal_force = divided ? 0.0 : m.contacts[k].normal_force;
    p.tangential_force = divided ? Vec3::Zero() : m.contacts[k].tangential_force;
    p.active = divided ? 0 : m.contacts[k].active;
  }
  for (const Record& r : records) {
    ContactPair& p = w.contacts[r.pair];
    p.normal_force += r.fn;
    p.tangential_force += r.ft;
    p.active += 1;
  }
}

void MpiCoupling::communication(long steps, double& seconds, double& bytes_per_step,
                                double& gather_seconds) {
  double bytes = 0;
  MPI_Allreduce(&comm_seconds_, &seconds, 1, MPI_DOUBLE, MPI_MAX, comm_);
  MPI_Allreduce(&gather_seconds_, &gather_seconds, 1, MPI_DOUBLE, MPI_MAX, comm_);
  MPI_Allreduce(&bytes_sent_, &bytes, 1, MPI_DOUBLE, MPI_SUM, comm_);
  bytes_per_step = steps > 0 ? bytes / static_cast<double>(steps) : 0.0;
}

bool MpiCoupling::agree(long value) {
  long lo = 0, hi = 0;
  MPI_Allreduce(&value, &lo, 1, MPI_LONG, MPI_MIN, comm_);
  MPI_Allreduce(&value, &hi, 1, MPI_LONG, MPI_MAX, comm_);
  return lo == hi && lo >= 0;
}

bool MpiCoupling::all(bool ok) {
  int mine = ok ? 1 : 0, every = 0;
  MPI_Allreduce(&mine, &every, 1, MPI_INT, MPI_LAND, comm_);
  return every != 0;
}

void MpiCoupling::abort(int code) {
  MPI_Abort(comm_, code);
  std::abort();  // MPI_Abort does not return
}

std::pair<int, int> MpiCoupling::body_node(int global) const {
  for (std::size_t b = 0; b < lm_.body_first.size(); ++b)
    if (global >= lm_.body_first[b] && global < lm_.body_first[b] + lm_.body_count[b])
      return {static_cast<int>(b), global - lm_.body_first[b]};
  return {0, global};
}

}  // namespace impact
