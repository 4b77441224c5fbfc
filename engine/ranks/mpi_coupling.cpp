// mpi_coupling.hpp: a rank's Simulation joined to the others over MPI.
#include "ranks/mpi_coupling.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdlib>
#include <limits>
#include <tuple>

#include "ranks/frame_pieces.hpp"
#include "step/stages.hpp"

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

// RankStepFlags as doubles that every rank's maximum combines: the first
// bad node as -(2 node + 1 if its velocity is the non-finite one), the
// largest signal and sweeps, any rank unconverged, rank 0's output
// schedule (the others send 0).
constexpr int kFlagDoubles = 7;

void pack_flags(const RankStepFlags& f, double* out) {
  out[0] = -(2.0 * f.bad_node + (f.bad_position ? 0 : 1));  // exact: below 2^53
  out[1] = f.signal;
  out[2] = f.sweeps;
  out[3] = f.unconverged;
  out[4] = f.row_due;
  out[5] = f.frame_due;
  out[6] = f.frames_left;
}

RankStepFlags unpack_flags(const double* in) {
  RankStepFlags f;
  const auto code = static_cast<long long>(-in[0]);
  f.bad_node = static_cast<int>(code / 2);
  f.bad_position = code % 2 == 0;
  f.signal = static_cast<int>(in[1]);
  f.sweeps = static_cast<int>(in[2]);
  f.unconverged = in[3] != 0;
  f.row_due = in[4] != 0;
  f.frame_due = in[5] != 0;
  f.frames_left = in[6] != 0;
  return f;
}

// The reduction of sum_energies' buffer, one element of Q folds (two
// doubles each, which add: exactly, model/folded_sum.hpp), Q largest terms
// and the flags (a maximum; NaN wins). The element is one MPI datatype, so
// MPI never splits it: its size gives Q.
void fold_reduce(void* in, void* inout, int* len, MPI_Datatype* type) {
  int bytes = 0;
  MPI_Type_size(*type, &bytes);
  const std::size_t n = static_cast<std::size_t>(bytes) / sizeof(double);
  const std::size_t q = (n - kFlagDoubles) / 3;
  for (int e = 0; e < *len; ++e) {
    const double* a = static_cast<const double*>(in) + static_cast<std::size_t>(e) * n;
    double* b = static_cast<double*>(inout) + static_cast<std::size_t>(e) * n;
    for (std::size_t i = 0; i < 2 * q; ++i) b[i] += a[i];
    for (std::size_t i = 2 * q; i < n; ++i) b[i] = a[i] > b[i] || a[i] != a[i] ? a[i] : b[i];
  }
}

}  // namespace

MpiCoupling::MpiCoupling(MPI_Comm comm, LocalModel lm, std::unique_ptr<Model> whole)
    : comm_(comm), lm_(std::move(lm)), whole_(std::move(whole)) {}

MpiCoupling::~MpiCoupling() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (finalized) return;
  if (fold_type_ != MPI_DATATYPE_NULL) MPI_Type_free(&fold_type_);
  if (fold_op_ != MPI_OP_NULL) MPI_Op_free(&fold_op_);
}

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

void MpiCoupling::sum_energies(const Model& m, const StepTimes& st,
                               std::vector<EnergyExponents>& exponents,
                               std::vector<EnergySums>& sums, RankStepFlags& flags) {
  constexpr std::size_t E = std::tuple_size_v<EnergySums>;
  EnergyParts parts;
  parts.owned = &lm_.owned;
  parts.body_nodes = &lm_.body_count;
  // Every rank's folds of its owned nodes added, with the flags: one
  // MPI_Allreduce (twice on a step whose terms outgrew their bounds).
  parts.reduce = [&](std::vector<EnergyFolds>& folds) {
    const std::size_t q = folds.size() * E;
    fold_buffer_.resize(3 * q + kFlagDoubles);
    double* buf = fold_buffer_.data();
    for (std::size_t b = 0; b < folds.size(); ++b)
      for (std::size_t k = 0; k < E; ++k) {
        const FoldedSum& f = folds[b].f[k];
        buf[2 * (b * E + k)] = f.fold1();
        buf[2 * (b * E + k) + 1] = f.fold2();
        buf[2 * q + b * E + k] = f.max_abs();
      }
    pack_flags(flags, buf + 3 * q);
    if (fold_type_ == MPI_DATATYPE_NULL) {
      MPI_Type_contiguous(static_cast<int>(fold_buffer_.size()), MPI_DOUBLE, &fold_type_);
      MPI_Type_commit(&fold_type_);
      MPI_Op_create(&fold_reduce, 1, &fold_op_);
    }
    {
      const CommTimer timed(comm_seconds_);
      MPI_Allreduce(MPI_IN_PLACE, buf, 1, fold_type_, fold_op_, comm_);
    }
    bytes_sent_ += 8.0 * static_cast<double>(fold_buffer_.size());
    for (std::size_t b = 0; b < folds.size(); ++b)
      for (std::size_t k = 0; k < E; ++k)
        folds[b].f[k] = FoldedSum::from_parts(buf[2 * (b * E + k)], buf[2 * (b * E + k) + 1],
                                              buf[2 * q + b * E + k]);
    flags = unpack_flags(buf + 3 * q);
  };
  sum_node_energies(m, st, parts, exponents, sums);
}

void MpiCoupling::write_frame_pieces(const StepView& local, const std::string& dir) {
  impact::write_frame_pieces(lm_, local, dir, frames_++);
}

void MpiCoupling::reduce_probe_sums(ProbeNodeSums& p, bool boxes) {
  const std::size_t np = p.sums.size();
  if (np == 0) return;
  constexpr int W = ExactSum::kWords, S = ProbeNodeSums::kSlots;
  std::vector<std::int64_t>& words = probe_words_;  // keeps its capacity
  words.resize(np * S * W);
  for (std::size_t q = 0; q < np; ++q)
    for (int k = 0; k < S; ++k) p.sums[q][k].to_words(&words[(q * S + k) * W]);
  MPI_Allreduce(MPI_IN_PLACE, words.data(), static_cast<int>(words.size()), MPI_INT64_T, MPI_SUM,
                comm_);
  for (std::size_t q = 0; q < np; ++q)
    for (int k = 0; k < S; ++k) p.sums[q][k] = ExactSum::from_words(&words[(q * S + k) * W]);
  if (boxes)
    MPI_Allreduce(MPI_IN_PLACE, p.box.data(), static_cast<int>(6 * np), MPI_DOUBLE, MPI_MIN, comm_);
}

void MpiCoupling::gather_outputs(const StepView& local, const std::vector<ContactPoint>& contacts,
                                 const std::vector<Vec3>& impulses, double dt_n,
                                 const std::vector<PenaltyRecord>& penalty) {
  const CommTimer timed(gather_seconds_);
  const Model& m = local.model();
  // The probes' node sums (write_outputs.hpp): each rank's owned nodes,
  // the registers added on every rank (the second pass needs the first's
  // centres of mass).
  sum_probe_nodes(local, &lm_.owned, nullptr, probe_sums_);
  reduce_probe_sums(probe_sums_, true);
  bool spin = false;
  for (const Probe& p : m.probes) spin = spin || p.quantity == Probe::Quantity::angular_velocity;
  if (spin) {
    sum_probe_nodes(local, &lm_.owned, &probe_sums_, probe_moments_);
    reduce_probe_sums(probe_moments_, false);
  }
  // Its owned nodes' contacts against surfaces (pair, global node, normal
  // force, tangential force), to rank 0.
  send_.clear();
  auto record = [&](int pair, int node, double fn, const Vec3& ft) {
    send_.insert(send_.end(), {static_cast<double>(pair), static_cast<double>(lm_.global_node[node]),
                               fn, ft.x(), ft.y(), ft.z()});
  };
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
    record(cp.pair, cp.node, fn, ft);
  }
  // Penalty springs against surfaces likewise (a pair is one method or
  // the other).
  for (const PenaltyRecord& r : penalty)
    if (lm_.owned[r.node]) record(r.pair, r.node, r.fn, r.ft);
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
