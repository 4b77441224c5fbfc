#include "output/write_outputs.hpp"
#include "model/parallel_region.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace impact {
namespace {

namespace fs = std::filesystem;

// VTK_HEXAHEDRON 12, VTK_QUAD 9, VTK_TETRA 10, VTK_TRIANGLE 5.
int vtk_cell_type(ElementType t) {
  switch (t) {
    case ElementType::hex8:
      return 12;
    case ElementType::quad4:
      return 9;
    case ElementType::tet4:
      return 10;
    case ElementType::tri3:
      return 5;
  }
  return 0;
}

// The frame fields of SCENE.md, one bit each, in the order of kFrameFields:
// output.fields becomes a mask once, in the constructor; a frame tests bits.
constexpr const char* kFrameFields[] = {"displacement", "velocity",   "contact_force",
                                        "stress",       "von_mises",  "plastic_strain",
                                        "pressure",     "temperature"};
enum FrameField : unsigned {
  kDisplacement = 1u << 0,
  kVelocity = 1u << 1,
  kContactForce = 1u << 2,
  kStress = 1u << 3,
  kVonMises = 1u << 4,
  kPlasticStrain = 1u << 5,
  kPressure = 1u << 6,
  kTemperature = 1u << 7,
};
unsigned field_bit(const std::string& name) {
  for (unsigned k = 0; k < std::size(kFrameFields); ++k)
    if (name == kFrameFields[k]) return 1u << k;
  return 0;
}

// Von Mises stress of a Voigt stress.
double von_mises(const Vec6& s) {
  const double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

}  // namespace

std::vector<std::string> history_columns(const Model& m) {
  std::vector<std::string> cols{
      "time",          "step",        "dt",           "kinetic",
      "internal",      "hourglass",   "contact_work", "friction_dissipation",
      "external_work", "energy_error"};
  using Q = Probe::Quantity;
  for (std::size_t k = 0; k < m.probes.size(); ++k) {
    const Probe& p = m.probes[k];
    const ProbeDef& d = m.def.output.probes[k];
    const std::string& b = d.body;
    const std::string pair = d.pair_a + "~" + d.pair_b;
    switch (p.quantity) {
      case Q::bbox:
        for (const char* s : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"})
          cols.push_back(b + "." + s);
        break;
      case Q::velocity:
        for (const char* s : {"vx", "vy", "vz"}) cols.push_back(b + "." + s);
        break;
      case Q::angular_velocity:
        for (const char* s : {"wx", "wy", "wz"}) cols.push_back(b + "." + s);
        break;
      case Q::position:
        for (const char* s : {"cx", "cy", "cz"}) cols.push_back(b + "." + s);
        break;
      case Q::energy:
        for (const char* s : {"kinetic", "internal"}) cols.push_back(b + "." + s);
        break;
      case Q::normal_force:
        cols.push_back(pair + ".fn");
        break;
      case Q::tangential_force:
        cols.push_back(pair + ".ft");
        break;
      case Q::eroded:
        for (const char* s : {"eroded", "eroded_energy"}) cols.push_back(b + "." + s);
        break;
      case Q::reaction:
        for (const char* s : {"fx", "fy", "fz", "mx", "my", "mz"})
          cols.push_back(b + "." + d.nodes.group + "." + s);
        break;
    }
  }
  return cols;
}

OutputWriter::OutputWriter(const Model& m, const std::string& dir, bool quiet)
    : dir_(dir), quiet_(quiet) {
  std::error_code ec;
  const fs::path frames = fs::path(dir) / "frames";
  fs::create_directories(frames, ec);
  if (ec) throw OutputError("cannot create the folder " + frames.string() + ": " + ec.message());
  lock_ = std::make_unique<OutputFolderLock>(dir);
  remove_stale_outputs(dir);
  history_path_ = (fs::path(dir) / "history.csv").string();
  for (const Body& b : m.bodies) pvd_.emplace_back((fs::path(dir) / (b.name + ".pvd")).string());
  end_time_ = m.def.end_time;
  interval_ = m.def.output.history_interval > 0 ? m.def.output.history_interval : end_time_ / 200;
  frames_total_ = m.def.output.frames;
  fields_ = frame_fields(m);
  start_ = last_progress_ = std::chrono::steady_clock::now();
}

OutputWriter::OutputWriter(const Model& m, const std::string& dir, bool quiet,
                           const Counters& resume)
    : dir_(dir), quiet_(quiet) {
  lock_ = std::make_unique<OutputFolderLock>(dir);
  history_path_ = (fs::path(dir) / "history.csv").string();
  end_time_ = m.def.end_time;
  interval_ = m.def.output.history_interval > 0 ? m.def.output.history_interval : end_time_ / 200;
  frames_total_ = m.def.output.frames;
  fields_ = frame_fields(m);
  start_ = last_progress_ = std::chrono::steady_clock::now();
  rows_ = resume.rows;
  frames_written_ = resume.frames_written;
  history_bytes_ = resume.history_bytes;
  resumed_ = true;
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "frames", ec);
  const auto size = fs::file_size(history_path_, ec);
  if (ec || size < history_bytes_)
    throw OutputError(history_path_ + ": " +
                          (ec ? "missing" : "has " + std::to_string(size) + " bytes") +
                          ", the checkpoint needs the first " + std::to_string(history_bytes_) +
                          " bytes that the interrupted run wrote");
  // What the interrupted run wrote after its checkpoint goes: the continued
  // run writes it again, the same.
  fs::resize_file(history_path_, history_bytes_, ec);
  if (ec) throw OutputError(history_path_ + ": cannot cut it back: " + ec.message());
  for (const char* stale : {"summary.json", "history.png"}) {
    fs::remove(fs::path(dir) / stale, ec);
    if (ec) throw OutputError((fs::path(dir) / stale).string() + ": cannot remove: " + ec.message());
  }
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    pvd_.emplace_back((fs::path(dir) / (m.bodies[b].name + ".pvd")).string());
    for (const PvdEntry& e : resume.pvd[b]) pvd_[b].add(e.time, e.file, e.part);
    for (int k = frames_written_; k < frames_total_; ++k) {
      char idx[16];
      std::snprintf(idx, sizeof idx, "%06d", k);
      for (const char* ext : {".vtu", ".pvtu"}) {  // .pvtu: on MPI ranks (write_pieces)
        const fs::path f = fs::path(dir) / "frames" / (m.bodies[b].name + "_" + idx + ext);
        fs::remove(f, ec);
        if (ec) throw OutputError(f.string() + ": cannot remove: " + ec.message());
      }
    }
    if (m.bodies[b].node_count > 0) pvd_[b].write();
  }
}

OutputWriter::Counters OutputWriter::counters() {
  flush();
  Counters c{rows_, frames_written_, history_bytes_, {}};
  for (const PvdCollection& p : pvd_) c.pvd.push_back(p.entries());
  return c;
}

void OutputWriter::Counters::save(ByteSink& out) const {
  out.tag("OUTPUT  ");
  out.put<std::int64_t>(rows);
  out.put<std::int32_t>(frames_written);
  out.put<std::uint64_t>(history_bytes);
  for (const auto& entries : pvd) {
    out.put<std::uint64_t>(entries.size());
    for (const PvdEntry& e : entries) {
      out.put(e.time);
      out.put<std::int32_t>(e.part);
      out.put_string(e.file);
    }
  }
}

OutputWriter::Counters OutputWriter::Counters::load(ByteSource& in, std::size_t bodies) {
  in.expect("OUTPUT  ");
  Counters c;
  c.rows = in.get<std::int64_t>();
  c.frames_written = in.get<std::int32_t>();
  c.history_bytes = in.get<std::uint64_t>();
  c.pvd.resize(bodies);
  for (auto& entries : c.pvd) {
    const auto n = in.get<std::uint64_t>();
    if (n > in.remaining()) in.fail("damaged: more frames than the file holds");
    for (std::uint64_t k = 0; k < n; ++k) {
      PvdEntry e;
      e.time = in.get<double>();
      e.part = in.get<std::int32_t>();
      e.file = in.get_string();
      entries.push_back(std::move(e));
    }
  }
  return c;
}

void OutputWriter::open_history(const Model& m) {
  history_.open(history_path_, resumed_ ? std::ios::app : std::ios::trunc | std::ios::out);
  if (!history_)
    throw OutputError(history_path_ + ": cannot open for writing: " + std::strerror(errno));
  if (resumed_) return;
  const auto cols = history_columns(m);
  std::string header;
  for (std::size_t k = 0; k < cols.size(); ++k) header += (k ? "," : "") + cols[k];
  header += "\n";
  history_ << header;
  history_.flush();
  if (!history_)
    throw OutputError(history_path_ + ": cannot write the header: " + std::strerror(errno));
  history_bytes_ = header.size();
}

std::pair<bool, bool> OutputWriter::due(double t, bool final) const {
  // A row is due at every multiple of the interval (the first step at or
  // past it), a frame at k T / (N - 1); both at t = 0 (N = 1: only the end).
  const double slack = 1e-9 * end_time_;
  const bool row = final || t + slack >= rows_ * interval_;
  bool frame = false;
  if (frames_total_ > 0) {
    const double next =
        frames_total_ == 1 ? end_time_ : end_time_ * frames_written_ / (frames_total_ - 1);
    frame = frames_written_ < frames_total_ && (final || t + slack >= next);
  }
  return {row, frame};
}

void OutputWriter::write(const StepView& sim, bool final) {
  const double t = sim.times().t;
  const double slack = 1e-9 * end_time_;
  const auto [row, frame_due] = due(t, final);
  wrote_row_ = wrote_frame_ = false;
  if (row) {
    history_row(sim);
    while (rows_ * interval_ <= t + slack) ++rows_;
    wrote_row_ = true;
  }
  if (frame_due) {
    frame(sim);
    wrote_frame_ = true;
  }
  if (!quiet_) progress(sim);
}

void OutputWriter::write_last(const StepView& sim) {
  if (!wrote_row_) history_row(sim);
  if (!wrote_frame_ && frames_written_ < frames_total_) frame(sim);
  wrote_row_ = wrote_frame_ = true;
}

namespace {

// A body probe's centre of mass and mean velocity v^n from its first pass.
void mass_centre(const std::array<ExactSum, ProbeNodeSums::kSlots>& s, Vec3& com, Vec3& vel) {
  const double mt = s[0].value();
  com = Vec3(s[1].value(), s[2].value(), s[3].value()) / mt;
  vel = Vec3(s[4].value(), s[5].value(), s[6].value()) / mt;
}

}  // namespace

void sum_probe_nodes(const StepView& v, const std::vector<char>* owned, const ProbeNodeSums* first,
                     ProbeNodeSums& out) {
  using Q = Probe::Quantity;
  const Model& m = v.model();
  const NodalState& st = m.state;
  const std::size_t np = m.probes.size();
  out.sums.resize(np);
  out.box.resize(np);
  auto mine = [&](int i) { return !owned || (*owned)[static_cast<std::size_t>(i)]; };
  for (std::size_t pi = 0; pi < np; ++pi) {
    const Probe& p = m.probes[pi];
    auto& s = out.sums[pi];
    s.fill(ExactSum{});
    out.box[pi].fill(std::numeric_limits<double>::infinity());
    if (p.on_pair() || p.quantity == Q::energy || p.quantity == Q::eroded) continue;
    if (p.quantity == Q::reaction) {
      if (first) continue;
      // The force the boundary conditions apply: on a held component,
      // f_ext less gravity (the reaction predict_velocities and the contact
      // solve put there; account_energy has swapped this step's f_ext into
      // f_ext_old); a rod node's moment likewise from m_ext. Free
      // components carry none.
      for (int i : p.nodes) {
        if (!mine(i)) continue;
        const auto& c = m.info.constraint[i];
        for (int k = 0; k < 3; ++k)
          if (c[k]) s[k].add(st.f_ext_old[i][k] - st.mass[i] * m.gravity[k]);
      }
      // Rods are not divided between MPI ranks (ranks_unsupported): one
      // process only.
      if (!owned)
        for (int r : p.rod_nodes)
          for (int k = 0; k < 3; ++k) s[3 + k].add(m.rod_nodes.m_ext_old[r][k]);
      continue;
    }
    const Body& body = m.bodies[p.body];
    const int i0 = body.first_node, i1 = body.first_node + body.node_count;
    if (p.quantity == Q::bbox) {
      if (first) continue;
      auto& box = out.box[pi];
      for (int i = i0; i < i1; ++i) {
        if (!mine(i)) continue;
        // + 0.0 makes -0 +0: std::min keeps the first of equal values, so a
        // -0 and a +0 would otherwise give the one met first, which
        // depends on the order (ranks) and shows in the row ("-0").
        for (int k = 0; k < 3; ++k) {
          box[k] = std::min(box[k], st.x[i][k] + 0.0);
          box[3 + k] = std::min(box[3 + k], -st.x[i][k] + 0.0);
        }
      }
      continue;
    }
    if (!first) {
      for (int i = i0; i < i1; ++i) {
        if (!mine(i)) continue;
        const double mi = st.mass[i];
        const Vec3 vn = v.velocity_at_n(i);
        s[0].add(mi);
        for (int k = 0; k < 3; ++k) {
          s[1 + k].add(mi * st.x[i][k]);
          s[4 + k].add(mi * vn[k]);
        }
      }
      continue;
    }
    if (p.quantity != Q::angular_velocity || body.ball_radius > 0) continue;
    // About the centre of mass: I = sum m (|r|^2 1 - r r^T), L = sum m r x
    // (v^n - V), r = x - c.
    Vec3 com, vel;
    mass_centre(first->sums[pi], com, vel);
    for (int i = i0; i < i1; ++i) {
      if (!mine(i)) continue;
      const Vec3 r = st.x[i] - com;
      const double mi = st.mass[i], r2 = r.squaredNorm();
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) s[3 * a + c].add(mi * ((a == c ? r2 : 0.0) - r[a] * r[c]));
      const Vec3 L = mi * r.cross(v.velocity_at_n(i) - vel);
      for (int k = 0; k < 3; ++k) s[9 + k].add(L[k]);
    }
  }
}

void OutputWriter::history_row(const StepView& sim) {
  const Model& m = sim.model();
  const StepTimes& st = sim.times();
  const Energies& e = sim.energies();
  // Formatted into row_, which keeps its capacity: no allocation per row.
  std::string& row = row_;
  row.clear();
  auto put = [&row](double v) {
    char buf[32];
    const int n = std::snprintf(buf, sizeof buf, "%.9g", v);
    row += ',';
    row.append(buf, static_cast<std::size_t>(n));
  };
  {
    char buf[32];
    const int n = std::snprintf(buf, sizeof buf, "%.9g,%ld", st.t, st.step);
    row.append(buf, static_cast<std::size_t>(n));
  }
  for (double v : {st.dt_next, e.kinetic, e.internal, e.hourglass, e.contact_work, e.friction,
                   e.external, e.error})
    put(v);
  using Q = Probe::Quantity;
  const ProbeNodeSums *first = sim.probe_sums, *moments = sim.probe_moments;
  if (!first) {
    sum_probe_nodes(sim, nullptr, nullptr, probe_sums_);
    sum_probe_nodes(sim, nullptr, &probe_sums_, probe_moments_);
    first = &probe_sums_;
    moments = &probe_moments_;
  }
  for (std::size_t pi = 0; pi < m.probes.size(); ++pi) {
    const Probe& p = m.probes[pi];
    const auto& s = first->sums[pi];
    if (p.on_pair()) {
      const ContactPair& c = m.contacts[p.pair];
      put(p.quantity == Q::normal_force ? c.normal_force : c.tangential_force.norm());
      continue;
    }
    if (p.quantity == Q::reaction) {
      for (int k = 0; k < 6; ++k) put(s[k].value());
      continue;
    }
    const int b = p.body;
    const Body& body = m.bodies[b];
    if (p.quantity == Q::bbox) {
      const auto& box = first->box[pi];
      // A rigid ball: its centre +- R.
      for (int k = 0; k < 3; ++k) put(box[k] - body.ball_radius), put(-box[3 + k] + body.ball_radius);
    } else if (p.quantity == Q::energy) {
      put(e.body_kinetic[b]);
      put(e.body_internal[b]);
    } else if (p.quantity == Q::eroded) {
      put(static_cast<double>(body.eroded));
      put(e.body_eroded[b]);
    } else {
      Vec3 com, vel;
      mass_centre(s, com, vel);
      Vec3 out = p.quantity == Q::velocity ? vel : com;
      if (p.quantity == Q::angular_velocity && body.ball_radius > 0) {
        // A ball's node is its centre: its spin is its rigid body's, at t^n
        // (weighted as velocity_at_n weighs the half steps).
        out = Vec3::Zero();
        const double w = half_step_weight(sim.times());
        for (const RigidBody& rb : m.rigid)
          if (rb.body == b) out = rb.omega_old + w * (rb.omega - rb.omega_old);
      } else if (p.quantity == Q::angular_velocity) {
        // omega = I^{-1} L about the centre of mass (lumped point masses).
        const auto& t = moments->sums[pi];
        Eigen::Matrix3d I;
        for (int a = 0; a < 3; ++a)
          for (int c = 0; c < 3; ++c) I(a, c) = t[3 * a + c].value();
        const Vec3 L(t[9].value(), t[10].value(), t[11].value());
        out = I.completeOrthogonalDecomposition().solve(L);
      }
      for (int k = 0; k < 3; ++k) put(out[k]);
    }
  }
  row += '\n';
  history_.write(row.data(), static_cast<std::streamsize>(row.size()));
  history_.flush();
  if (!history_) throw OutputError(history_path_ + ": cannot write a row: " + std::strerror(errno));
  history_bytes_ += row.size();
}

namespace {

// The k-th array of `arrays`, named and sized for `count` points or cells;
// its storage is the last frame's, so that a frame allocates nothing.
std::vector<double>& array_at(std::vector<FrameArray>& arrays, std::size_t& k, const char* name,
                              int components, std::size_t count) {
  if (arrays.size() <= k) arrays.resize(k + 1);
  FrameArray& a = arrays[k++];
  a.name = name;
  a.components = components;
  a.values.resize(static_cast<std::size_t>(components) * count);
  return a.values;
}

}  // namespace

unsigned frame_fields(const Model& m) {
  unsigned fields = 0;
  for (const std::string& f : m.def.output.fields) fields |= field_bit(f);
  return fields;
}

void fill_body_frame(const StepView& sim, int bi, unsigned fields, FrameData& fd) {
  const Model& m = sim.model();
  const Body& body = m.bodies[bi];
  auto wants = [&](FrameField f) { return (fields & f) != 0; };
  const int i0 = body.first_node, n = body.node_count;
  const auto points = static_cast<std::size_t>(n);
  // Copies only, node by node and element by element: filled in parallel
  // (the values do not depend on the split), into the last frame's buffers.
  // On the 97k block (1 thread, 701 steps, 100 frames) the step's thread
  // spends 2.1 ms a frame here (write_outputs 0.40 s against 0.19 s with
  // no frames); the in-line writer's fill was about 7 ms (perf: 5% of a
  // 13.7 s run with 100 frames).
  std::size_t np = 0;
  fd.points.resize(3 * points);
  double* const xs = fd.points.data();
  double* const us = wants(kDisplacement)
                         ? array_at(fd.point_data, np, "displacement", 3, points).data()
                         : nullptr;
  double* const vs =
      wants(kVelocity) ? array_at(fd.point_data, np, "velocity", 3, points).data() : nullptr;
  double* const fc = wants(kContactForce)
                          ? array_at(fd.point_data, np, "contact_force", 3, points).data()
                          : nullptr;
  fd.point_data.resize(np);
  {
    const ParallelRegion timed;  // model/parallel_region.hpp
    tbb::parallel_for(tbb::blocked_range<int>(0, n, 4096), [&](const tbb::blocked_range<int>& r) {
      for (int i = r.begin(); i < r.end(); ++i) {
        const int g = i0 + i;
        const Vec3 u = m.state.x[g] - m.info.X[g];
        const Vec3 v = vs ? sim.velocity_at_n(g) : Vec3::Zero();
        for (int k = 0; k < 3; ++k) {
          xs[3 * i + k] = m.state.x[g][k];
          if (us) us[3 * i + k] = u[k];
          if (vs) vs[3 * i + k] = v[k];
          if (fc) fc[3 * i + k] = m.state.f_contact[g][k];
        }
      }
    });
  }

  // A rod (issue 15): its elements as VTK_LINE cells, point data `radius`
  // and the section frame d1, d2, d3, cell data the material resultants
  // of the midpoint frame: axial_force N3, shear_force (N1, N2),
  // bending_moment (M1, M2), torsion_moment M3 (ParaView: Tube by radius).
  for (const RodBatch& rb : m.rods) {
    if (rb.body != bi) continue;
    double* const rad = array_at(fd.point_data, np, "radius", 1, points).data();
    double* d[3];
    for (int k = 0; k < 3; ++k)
      d[k] = array_at(fd.point_data, np, k == 0 ? "d1" : k == 1 ? "d2" : "d3", 3, points).data();
    fd.point_data.resize(np);
    for (int j = 0; j < n; ++j) {
      rad[j] = rb.radius;
      const Mat3 R = m.rod_nodes.q[rb.first_rod_node + j].toRotationMatrix();
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) d[k][3 * j + c] = R(c, k);
    }
    const auto ne = static_cast<std::size_t>(rb.size());
    fd.vtk_cell_type = 3;  // VTK_LINE
    fd.nodes_per_cell = 2;
    fd.connectivity.clear();
    for (int c : rb.conn) fd.connectivity.push_back(c - i0);
    std::size_t nc = 0;
    double* const axial = array_at(fd.cell_data, nc, "axial_force", 1, ne).data();
    double* const shear = array_at(fd.cell_data, nc, "shear_force", 2, ne).data();
    double* const bend = array_at(fd.cell_data, nc, "bending_moment", 2, ne).data();
    double* const tors = array_at(fd.cell_data, nc, "torsion_moment", 1, ne).data();
    fd.cell_data.resize(nc);
    for (std::size_t e = 0; e < ne; ++e) {
      axial[e] = rb.N[e].z();
      shear[2 * e] = rb.N[e].x();
      shear[2 * e + 1] = rb.N[e].y();
      bend[2 * e] = rb.M[e].x();
      bend[2 * e + 1] = rb.M[e].y();
      tors[e] = rb.M[e].z();
    }
    fd.field_strings.assign(1, {"body", body.name});
    return;
  }

  // The live elements only (README "Failure and erosion"): per batch that
  // can erode the list of its live elements, in element order.
  std::vector<std::vector<int>> live(body.batches.size());
  std::size_t cells = 0;
  bool damage_field = false;
  fd.connectivity.clear();
  for (std::size_t k = 0; k < body.batches.size(); ++k) {
    const ElementBatch& b = m.batches[body.batches[k]];
    fd.vtk_cell_type = vtk_cell_type(b.type);
    fd.nodes_per_cell = b.npe;
    if (!b.erodes()) {
      for (int c : b.conn) fd.connectivity.push_back(c - i0);
      cells += static_cast<std::size_t>(b.size());
      continue;
    }
    damage_field = damage_field || b.failure.any();
    for (int e = 0; e < b.size(); ++e) {
      if (!b.live(e)) continue;
      live[k].push_back(e);
      for (int i = 0; i < b.npe; ++i) fd.connectivity.push_back(b.conn[e * b.npe + i] - i0);
    }
    cells += live[k].size();
  }
  const bool ball = body.ball_radius > 0;
  if (ball) {
    // A rigid ball is its centre: one VTK vertex, no stress, with its
    // radius (ParaView: a Glyph filter, sphere, scaled by `radius`).
    fd.vtk_cell_type = 1;
    fd.nodes_per_cell = 1;
    fd.connectivity.assign(1, 0);
    cells = 1;
  }
  std::size_t nc = 0;
  if (ball) array_at(fd.cell_data, nc, "radius", 1, 1)[0] = body.ball_radius;
  double* const stress = wants(kStress) ? array_at(fd.cell_data, nc, "stress", 6, cells).data()
                                        : nullptr;
  double* const vm =
      wants(kVonMises) ? array_at(fd.cell_data, nc, "von_mises", 1, cells).data() : nullptr;
  double* const pr =
      wants(kPressure) ? array_at(fd.cell_data, nc, "pressure", 1, cells).data() : nullptr;
  double* const eps = wants(kPlasticStrain)
                          ? array_at(fd.cell_data, nc, "plastic_strain", 1, cells).data()
                          : nullptr;
  double* const temp =
      wants(kTemperature) ? array_at(fd.cell_data, nc, "temperature", 1, cells).data() : nullptr;
  // A body whose material can fail: its points' largest damage per cell.
  double* const dmg =
      damage_field ? array_at(fd.cell_data, nc, "damage", 1, cells).data() : nullptr;
  fd.cell_data.resize(nc);
  if (ball) {
    if (stress) std::fill_n(stress, 6, 0.0);
    for (double* a : {vm, pr, eps, temp})
      if (a) a[0] = 0.0;
  }
  std::size_t first = 0;  // the batch's first cell in the frame
  for (std::size_t bk = 0; bk < body.batches.size(); ++bk) {
    const ElementBatch& b = m.batches[body.batches[bk]];
    const auto& mat = m.materials[b.material];
    const bool listed = b.erodes();
    const int count = listed ? static_cast<int>(live[bk].size()) : b.size();
    // One value per cell: a multi-point element (hex8_full) writes the
    // volume average over its points (reference weights w0_q; with F-bar
    // every point's current volume is J_e w0_q, the same proportions).
    {
      const ParallelRegion timed;  // model/parallel_region.hpp
      tbb::parallel_for(
          tbb::blocked_range<int>(0, count, 2048), [&](const tbb::blocked_range<int>& r) {
            for (int j = r.begin(); j < r.end(); ++j) {
              const int e = listed ? live[bk][j] : j;
              Vec6 s = Vec6::Zero();
              double ep = 0, th = 0, wsum = 0, d = 0;
              for (int q = 0; q < b.points; ++q) {
                const int p = e * b.points + q;
                const double w = b.points == 1 ? 1.0 : b.point_weight(e, q);
                s += w * b.stress[p];
                if (eps) ep += w * materials::equivalent_plastic_strain(mat, b.state, p);
                if (temp) th += w * materials::temperature(mat, b.state, p);
                if (!b.damage.empty()) d = std::max(d, b.damage[p]);
                wsum += w;
              }
              if (b.points > 1) {
                s /= wsum;
                ep /= wsum;
                th /= wsum;
              }
              const std::size_t c = first + static_cast<std::size_t>(j);
              if (dmg) dmg[c] = d;
              if (stress)
                for (int k = 0; k < 6; ++k) stress[6 * c + static_cast<std::size_t>(k)] = s[k];
              if (vm) vm[c] = von_mises(s);
              if (pr) pr[c] = -(s[0] + s[1] + s[2]) / 3.0;
              if (eps) eps[c] = ep;
              if (temp) temp[c] = th;
            }
          });
    }
    first += static_cast<std::size_t>(count);
  }
  fd.field_strings.assign(1, {"body", body.name});
}

std::string piece_name(const std::string& body, const std::string& index, int rank) {
  char r[16];
  std::snprintf(r, sizeof r, "%04d", rank);
  return body + "_" + index + "_" + r + ".vtu";
}

void OutputWriter::write_pieces(int ranks, std::vector<FrameData> layout) {
  pieces_ = ranks;
  piece_layout_ = std::move(layout);
}

bool OutputWriter::frames_left() const { return frames_written_ < frames_total_; }

void OutputWriter::frame(const StepView& sim) {
  const Model& m = sim.model();
  // The frame before this one must be on disk before its buffers are
  // refilled (and its error, if any, stops the run here).
  flush();
  frame_data_.resize(m.bodies.size());
  std::vector<std::pair<int, std::string>> bodies;  // index, name
  for (int bi = 0; bi < static_cast<int>(m.bodies.size()); ++bi) {
    if (m.bodies[bi].node_count == 0) continue;
    if (pieces_ == 0) fill_body_frame(sim, bi, fields_, frame_data_[static_cast<std::size_t>(bi)]);
    bodies.emplace_back(bi, m.bodies[bi].name);
  }
  char idx[16];
  std::snprintf(idx, sizeof idx, "%06d", frames_written_);
  ++frames_written_;
  // Written while the run goes on (one frame in flight; the files are
  // the same bytes as when written in line): on the 97k block with 100
  // frames in 142 steps, 1 thread, this takes the frames' share of the wall
  // time from 43.7% (the in-line writer) to 3.5%; with both cores stepping,
  // 55.4% to 36.3% (tests/bench/bench_output.py, tests/bench/README.md).
  pending_frame_ = std::async(std::launch::async, [this, bodies = std::move(bodies),
                                                   t = sim.times().t, index = std::string(idx)] {
    const auto began = std::chrono::steady_clock::now();
    for (const auto& [bi, name] : bodies) {
      if (pieces_ > 0) {
        // On MPI ranks: the ranks' pieces, written by each
        // (ranks/frame_pieces.cpp), joined by a .pvtu.
        const std::string file = "frames/" + name + "_" + index + ".pvtu";
        std::vector<std::string> sources;
        for (int r = 0; r < pieces_; ++r) sources.push_back(piece_name(name, index, r));
        write_pvtu((fs::path(dir_) / file).string(), sources,
                   piece_layout_[static_cast<std::size_t>(bi)]);
        pvd_[bi].add(t, file);
      } else {
        const std::string file = "frames/" + name + "_" + index + ".vtu";
        write_vtu((fs::path(dir_) / file).string(), frame_data_[static_cast<std::size_t>(bi)]);
        pvd_[bi].add(t, file);
      }
      pvd_[bi].write();
    }
    // Read by the step's thread only after flush() (the future's get()
    // orders it after this write).
    frame_thread_seconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  });
}

void OutputWriter::flush() {
  if (pending_frame_.valid()) pending_frame_.get();
}

OutputWriter::~OutputWriter() {
  try {
    flush();
  } catch (...) {
    // Dropped: the run already ends with the error that destroys the writer.
  }
}

void OutputWriter::progress(const StepView& sim) {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_progress_ < std::chrono::seconds(1)) return;
  last_progress_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double t = sim.times().t;
  const double frac = end_time_ > 0 ? t / end_time_ : 1;
  const double sps = wall > 0 ? sim.times().step / wall : 0;
  const double eta = frac > 0 ? wall * (1 - frac) / frac : 0;
  std::fprintf(stderr, "\r%5.1f%%  t = %.4g s  step %ld  %.3g steps/s  ETA %.0f s   ", 100 * frac,
               t, sim.times().step, sps, eta);
  progress_shown_ = true;
}

void OutputWriter::finish_progress() {
  if (progress_shown_) std::fprintf(stderr, "\n");
  progress_shown_ = false;
}

void OutputWriter::summary(const Model& m, const RunResult& r) {
  flush();
  atomic_write_text((fs::path(dir_) / "summary.json").string(), summary_json(m, r));
}

std::string summary_json(const Model& m, const RunResult& r) {
  const long elements = m.element_count();
  const double us =
      elements > 0 && r.steps > 0 ? r.wall_seconds * 1e6 / (double(elements) * r.steps) : 0;
  // ordered_json keeps the keys in the order written (SCENE.md "Outputs").
  // Doubles are written as a text that reads back to the same double
  // (nlohmann's Grisu2: the shortest such text nearly always, now and then
  // one digit more; "2.0" for a whole number, an exponent below 1e-4 and
  // from 1e15); NaN and infinities, which JSON has no text for, as null.
  nlohmann::ordered_json j;
  j["title"] = m.def.title;
  j["status"] = r.status;
  if (!r.diagnostic.empty()) j["diagnostic"] = r.diagnostic;
  j["steps"] = r.steps;
  j["final_time"] = r.final_time;
  j["wall_seconds"] = r.wall_seconds;
  j["elements"] = elements;
  j["nodes"] = m.state.size();
  j["threads"] = r.threads;
  // On MPI ranks (issue 17): threads is then per rank.
  if (r.ranks > 1) {
    j["ranks"] = r.ranks;
    j["communication_seconds"] = r.communication_seconds;
    j["bytes_per_step"] = r.bytes_per_step;
    j["output_gather_seconds"] = r.output_gather_seconds;
  }
  j["us_per_element_cycle"] = us;
  j["energy_error"] = r.energies.error;
  j["max_abs_energy_error"] = r.energies.max_abs_error;
  j["dt_min"] = r.dt_min;
  j["dt_max"] = r.dt_max;
  j["contact_max_sweeps"] = r.contact_max_sweeps;
  j["contact_unconverged_steps"] = r.contact_unconverged_steps;
  // Where a material can fail or erode (README "Failure and erosion").
  const bool erodes = std::any_of(m.batches.begin(), m.batches.end(),
                                  [](const ElementBatch& b) { return b.erodes(); });
  if (erodes) {
    long eroded = 0;
    for (const Body& b : m.bodies) eroded += b.eroded;
    j["eroded_elements"] = eroded;
  }
  nlohmann::ordered_json energies;
  energies["kinetic"] = r.energies.kinetic;
  energies["internal"] = r.energies.internal;
  energies["hourglass"] = r.energies.hourglass;
  energies["contact_work"] = r.energies.contact_work;
  energies["friction_dissipation"] = r.energies.friction;
  energies["external_work"] = r.energies.external;
  if (erodes) energies["eroded"] = r.energies.eroded;
  j["energies"] = std::move(energies);
  nlohmann::ordered_json profile = nlohmann::ordered_json::object();
  for (int k = 0; k < StepProfile::kStages; ++k)
    profile[StepProfile::kNames[k]] = r.profile.seconds[k];
  j["profile"] = std::move(profile);
  // Strings must be UTF-8 in JSON: a title or diagnostic that is not (a
  // Latin-1 scene file) has its invalid bytes written as U+FFFD rather than
  // failing the run's last write; valid UTF-8 passes through unescaped.
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace impact
