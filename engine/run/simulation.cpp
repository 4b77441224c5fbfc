#include "run/simulation.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <chrono>
#include <climits>
#include <cmath>
#include <limits>
#include <sstream>

#include "model/boundary.hpp"
#include "model/parallel_region.hpp"

namespace impact {
namespace {

using Clock = std::chrono::steady_clock;

std::string where_element(const Model& m, int batch, int element) {
  const int body = m.body_of_batch(batch);
  if (body < 0) return "no element";
  return std::string(batch <= -2 ? "rod element " : "element ") + std::to_string(element) +
         " of body '" + m.bodies[body].name + "'";
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace

Simulation::Simulation(Model model, RunOptions options)
    : model_(std::move(model)),
      options_(std::move(options)),
      body_search_(options_.contact_model ? *options_.contact_model : model_),
      rod_search_(model_) {
  if (RankCoupling* rc = options_.ranks)
    element_workspace_.before_gather = [rc](Model& m) { rc->exchange_corners(m); };
  check_ = compute_internal_forces(model_, 0.0, element_workspace_);
  if (options_.ranks) options_.ranks->reduce_check(check_);
  forces_ready_ = true;
  const std::size_t nb = model_.bodies.size();
  energies_.body_kinetic.assign(nb, 0.0);
  energies_.body_internal.assign(nb, 0.0);
  energies_.body_eroded.assign(nb, 0.0);
  energies_.fold_exponents = lowest_fold_exponents(nb);
  // An erosion step above an element's step in the initial mesh would erode
  // it before anything moves: refused (README "Failure and erosion").
  if (check_.eroded > 0) {
    for (const ElementBatch& b : model_.batches) {
      if (!b.erodes()) continue;
      int count = 0, first = -1;
      for (int e = 0; e < b.size(); ++e)
        if (b.alive[e] == 2) {
          ++count;
          if (first < 0) first = e;
        }
      if (count == 0) continue;
      const MaterialDef& md = model_.def.materials[b.material];
      throw SceneError(md.erosion_where,
                       std::to_string(count) + " element" + (count == 1 ? "" : "s") + " of body '" +
                           model_.bodies[b.body].name + "' (the first: element " +
                           std::to_string(first) + (count == 1 ? ") has" : ") have") +
                           " a stable step below erosion.min_time_step " +
                           fmt(b.erosion_min_time_step) +
                           " s in the initial mesh: they would erode before anything moves");
    }
  }
  // The stiffest spring over its node's mass; against another body's facet
  // also over the lightest master node (k (1/m_s + 1/m_m), REFERENCES.md
  // "Stable step"), bounded by taking the whole area vector. The bound takes
  // sum_i N_i^2 <= 1, true of the closest point's N_i; of mortar weights
  // (mortar.hpp, which may be negative) measured <= 1.000001 on the patch
  // test and 0.9993 on bench_contact's block on block.
  // On MPI ranks from the whole model (every rank the same step); a rank's
  // springs are its nodes' (ranks/local_model.cpp).
  const Model& springs_model = options_.contact_model ? *options_.contact_model : model_;
  for (const ContactPair& p : springs_model.contacts) {
    if (!p.penalty) continue;
    const bool bodies = p.kind == ContactPair::Kind::bodies;
    auto lightest = [&](int body) {
      double w = 0;
      const Body& b = springs_model.bodies[body];
      for (int j = 0; j < b.node_count; ++j)
        w = std::max(w, springs_model.state.inv_mass[b.first_node + j]);
      return w;
    };
    for (int side = 0; side < (bodies ? 2 : 1); ++side) {
      const Body& b = springs_model.bodies[side == 0 ? p.a : p.b];
      const auto& springs = side == 0 ? p.springs_a : p.springs_b;
      const double other = bodies ? lightest(side == 0 ? p.b : p.a) : 0.0;
      for (int j = 0; j < b.node_count; ++j)
        penalty_k_over_m_ =
            std::max(penalty_k_over_m_, springs.density[j] * springs.area[j].norm() *
                                            (springs_model.state.inv_mass[b.first_node + j] + other));
    }
  }
  refuse_initial_overlaps();
  const auto& ts = model_.def.time_step;
  if (check_.inverted_batch >= 0)
    throw SceneError(model_.def.file + ": " +
                     where_element(model_, check_.inverted_batch, check_.inverted_element) +
                     " is inverted in the initial mesh");
  // Only rigid bodies and surfaces: no element limits the step, the scene gives it.
  if (std::isinf(check_.dt_min) && check_.dt_min > 0 && !ts.fixed)
    throw SceneError(
        ts.fixed_where.line > 0 ? ts.fixed_where : SourceRef{model_.def.file, 0, "time_step"},
        "no deformable body limits the step: give time_step.fixed");
  // Not reached from a scene whose constants are in range (scene/ranges.hpp);
  // named at the element's body all the same.
  if (!(check_.dt_min > 0))
    throw SceneError(
        model_.body_of_batch(check_.dt_batch) >= 0
            ? model_.def.bodies[model_.bodies[model_.body_of_batch(check_.dt_batch)].def_index]
                  .where
            : SourceRef{model_.def.file, 0, "bodies"},
        where_element(model_, check_.dt_batch, check_.dt_element) + " gives a stable step of " +
            fmt(check_.dt_min) + " s: its size or its material's constants are out of range");
  if (ts.fixed && *ts.fixed > stable_step() && !ts.allow_unstable) {
    throw SceneError(ts.fixed_where, "fixed step " + fmt(*ts.fixed) +
                                         " s exceeds the stable step " + fmt(stable_step()) +
                                         " s (" +
                                         where_element(model_, check_.dt_batch, check_.dt_element) +
                                         "); set time_step.allow_unstable: true to run it anyway");
  }
  dt_initial_ = choose_step();
  // A step so small that the run would never end (cfl 1e-300, a fixed
  // 1e-300): refused with the count, as impact check estimates it from the
  // first step (a lower bound: the step can fall as elements distort).
  {
    const double dt = ts.fixed ? *ts.fixed : ts.cfl * stable_step();
    const double steps = std::ceil(model_.def.end_time / dt);
    if (!(steps <= ts.max_steps)) {
      const SourceRef& at = ts.fixed                   ? ts.fixed_where
                            : ts.cfl_where.key.empty() ? ts.where
                                                       : ts.cfl_where;
      throw SceneError(at, "about " + fmt(steps) + " steps to end_time " +
                               fmt(model_.def.end_time) + " s (step " + fmt(dt) +
                               " s at the start), more than time_step.max_steps = " +
                               fmt(ts.max_steps) + "; raise time_step.max_steps to run it");
    }
  }
  // One rank's share: the whole model's, in its order.
  const double e0 =
      options_.ranks ? options_.ranks->initial_energy() : initial_kinetic_energy(model_);
  energies_.initial = e0;
  energies_.scale = e0;
  result_.dt_min = std::numeric_limits<double>::infinity();
  result_.dt_max = 0;
  // The most contacts a step can hold: one per slave node and pair (a body
  // pair's two passes take both bodies' nodes), plus a ball's contacts on
  // facets. Reserved once, so that the contact lists, and the contact
  // stages' buffers sized from their capacity, do not grow while the run
  // goes (the step allocates nothing once running; test_allocations).
  std::size_t most = 0, most_penalty = 0;
  for (const ContactPair& p : model_.contacts) {
    std::size_t n = static_cast<std::size_t>(model_.bodies[p.a].node_count);
    if (p.kind == ContactPair::Kind::bodies)
      n += static_cast<std::size_t>(model_.bodies[p.b].node_count);
    if (p.kind == ContactPair::Kind::ball) n += p.ball_facets.size();
    if (p.kind == ContactPair::Kind::rods) n = 0;  // rod_search_'s bound, below
    (p.penalty && p.kind == ContactPair::Kind::bodies ? most_penalty : most) += n;
  }
  most += rod_search_.most_contacts();
  contacts_.reserve(most);
  penalty_contacts_.reserve(most_penalty);
}

Simulation::~Simulation() = default;

// Two meshed bodies overlapping at t = 0 (issue 14; surfaces and balls:
// setup/initial_penetration.cpp, with the same tolerance and message):
// refused at the contact's key unless it allows it. The contact search
// finds the nodes at most half the smallest facet edge behind the other
// body's surface (its depth limit): a deeper overlap shows there too unless
// no node of either body lies in that layer.
void Simulation::refuse_initial_overlaps() {
  // Rods: centrelines closer than the sum of the radii, less 1e-6 of it.
  if (!rod_search_.empty()) {
    for (const RodContactSearch::Overlap& o : rod_search_.initial_overlaps(model_, 1e-6)) {
      const ContactDef& cd = model_.def.contacts[o.pair];
      if (cd.allow_initial_penetration) continue;
      const ContactPair& p = model_.contacts[o.pair];
      throw SceneError(cd.where,
                       std::to_string(o.count) + " segment pair" + (o.count == 1 ? "" : "s") +
                           " of the rods '" + model_.bodies[p.a].name + "' and '" +
                           model_.bodies[p.b].name + "' " + (o.count == 1 ? "is" : "are") +
                           " closer than the sum of their radii at t = 0, up to " + fmt(o.depth) +
                           " m (element " + std::to_string(o.segment_a) + " against element " +
                           std::to_string(o.segment_b) + "); the tolerance is " + fmt(o.tol) +
                           " m: place them apart, or give the contact "
                           "allow_initial_penetration: true to run it so");
    }
  }
  if (body_search_.empty()) return;
  std::vector<double> tol(model_.bodies.size(), 0.0);
  for (std::size_t b = 0; b < model_.bodies.size(); ++b)
    tol[b] = 1e-6 * reference_size(model_, model_.bodies[b]);
  for (const BodyContactSearch::Overlap& o : body_search_.initial_overlaps(model_, tol)) {
    const ContactDef& cd = model_.def.contacts[o.pair];
    if (cd.allow_initial_penetration) continue;
    const ContactPair& p = model_.contacts[o.pair];
    const int b = model_.info.body[o.node];
    const Body& other = model_.bodies[b == p.a ? p.b : p.a];
    throw SceneError(cd.where, initial_overlap_text(model_, model_.bodies[b], other.name, o.count,
                                                    o.node, o.depth, tol[b]));
  }
}

double Simulation::stable_step() const {
  // Penalty springs stiffen their nodes: omega_i^2 = (2 / dt_e)^2 + k_i / m_i
  // (the element's highest frequency plus the spring's on the node,
  // REFERENCES.md "Stable step": dt <= 2 / sqrt(k / m) for a spring on a
  // mass against a rigid surface), so the step is 2 / max_i omega_i.
  const double we = 2.0 / check_.dt_min;
  return penalty_k_over_m_ > 0 ? 2.0 / std::sqrt(we * we + penalty_k_over_m_) : check_.dt_min;
}

double Simulation::choose_step() const {
  const auto& ts = model_.def.time_step;
  double dt = ts.fixed ? *ts.fixed : ts.cfl * stable_step();
  const double remaining = model_.def.end_time - times_.t;
  if (remaining <= 0) return dt;
  // End exactly on end_time without a sliver of a last step.
  if (remaining <= dt * (1 + 1e-9))
    dt = remaining;
  else if (remaining < 2 * dt)
    dt = 0.5 * remaining;
  return dt;
}

Vec3 Simulation::velocity_at_n(int i) const {
  return impact::velocity_at_n(model_.state, times_, i);
}

int Simulation::first_non_finite_node() const {
  const auto& s = model_.state;
  const ParallelRegion timed;  // model/parallel_region.hpp
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<int>(0, s.size(), 4096), std::numeric_limits<int>::max(),
      [&](const tbb::blocked_range<int>& r, int acc) {
        for (int i = r.begin(); i < r.end() && i < acc; ++i)
          if (!s.x[i].allFinite() || !s.v[i].allFinite()) return i;
        return acc;
      },
      [](int a, int b) { return std::min(a, b); });
}

bool Simulation::check_stability(std::string& why) {
  const StepTimes& st = times_;
  // The diagnostic's prefix, formed only when the run stops (the step
  // allocates nothing while it runs).
  auto at = [&] { return "t = " + fmt(st.t) + " s, step " + std::to_string(st.step) + ": "; };
  if (check_.inverted_batch >= 0) {
    why = at() + where_element(model_, check_.inverted_batch, check_.inverted_element) +
          " inverted (volume " + fmt(check_.inverted_volume) + ")";
    return false;
  }
  if (options_.ranks) {
    if (flags_.bad_node != INT_MAX) {
      const auto [b, node] = options_.ranks->body_node(flags_.bad_node);
      why = at() + "node " + std::to_string(node) + " of body '" + model_.bodies[b].name +
            "' has a non-finite " + (flags_.bad_position ? "position" : "velocity");
      return false;
    }
  } else if (const int bad = first_non_finite_node(); bad != std::numeric_limits<int>::max()) {
    const int b = model_.info.body[bad];
    why = at() + "node " + std::to_string(bad - model_.bodies[b].first_node) + " of body '" +
          model_.bodies[b].name + "' has a non-finite " +
          (model_.state.x[bad].allFinite() ? "velocity" : "position");
    return false;
  }
  // Infinite: no deformable element (rigid bodies only, the fixed step).
  if (std::isnan(check_.dt_min)) {
    why = at() + "the stable step is not finite (wave speed " + "non-finite)";
    return false;
  }
  const auto& ts = model_.def.time_step;
  if (ts.fixed && !ts.allow_unstable && *ts.fixed > stable_step()) {
    why = at() + "the fixed step " + fmt(*ts.fixed) + " s exceeds the stable step " +
          fmt(stable_step()) + " s of " + where_element(model_, check_.dt_batch, check_.dt_element);
    return false;
  }
  if (st.dt_next < 1e-4 * dt_initial_ && model_.def.end_time - st.t > st.dt_next * (1 + 1e-9)) {
    why = at() + "the stable step fell from " + fmt(dt_initial_) + " s to " + fmt(st.dt_next) +
          " s (" + where_element(model_, check_.dt_batch, check_.dt_element) + ")";
    return false;
  }
  // SCENE.md / REFERENCES.md: a run whose balance is off by more than 10% of
  // the largest energy is stopped. Not in the first kEnergyGraceSteps steps
  // (model/step_types.hpp); a real instability grows geometrically and is still caught
  // a few steps on.
  if (!std::isfinite(energies_.error) ||
      (st.step >= kEnergyGraceSteps && std::abs(energies_.error) > 0.1)) {
    const Energies& e = energies_;
    why = at() + "energy_error reached " + fmt(e.error) + " (kinetic " + fmt(e.kinetic) +
          ", internal " + fmt(e.internal) + ", hourglass " + fmt(e.hourglass) + ", E0 " +
          fmt(e.initial) + " J); the stable step is " + fmt(stable_step()) + " s (" +
          where_element(model_, check_.dt_batch, check_.dt_element) +
          (stable_step() < check_.dt_min ? ", lowered by penalty springs)" : ")");
    return false;
  }
  // Contact creates no energy: the bi-potential's impulses dissipate, and a
  // penalty spring gives back at most what it stored. Contact work below
  // -10% of the largest energy (the balance's bound) is energy the contact
  // put into the bodies, which the balance cannot see (it is one of its
  // terms): stiff penalty springs chattering, a node caught deep in at one
  // step and pushed out at the next (demos/studies/penalty_scale.yaml:
  // -1.2 J on a 1.35 J impact at scale 10, -5.6 J at 30, the bar rebounding
  // faster than it struck).
  if (st.step >= kEnergyGraceSteps && energies_.contact_work < -0.1 * energies_.scale) {
    const Energies& e = energies_;
    why = at() + "contact created energy: contact_work " + fmt(e.contact_work) +
          " J against the largest energy " + fmt(e.scale) +
          " J (contact takes energy out, or stores and returns it)" +
          (penalty_k_over_m_ > 0 ? "; the penalty springs are too stiff for this mesh: lower "
                                   "contacts[].penalty.scale or use bipotential"
                                 : "");
    return false;
  }
  // The internal energy is the work the elements' stresses took in from a
  // stress-free start: stored strain energy plus the plastic and the bulk
  // viscosity's work, none of them negative. Below -10% of the largest
  // energy it is no longer an energy of the material: elements turning
  // inside out through their hourglass modes give their "strain energy"
  // to the kinetic one, and the balance, of which both are terms, stays
  // closed (demos/seeds/rubber_block.yaml in one-point hex8 with the
  // stiffness hourglass control: -18 mJ after the slip, balanced to 1e-3).
  if (st.step >= kEnergyGraceSteps && energies_.internal < -0.1 * energies_.scale) {
    const Energies& e = energies_;
    why = at() + "the internal energy fell below zero: " + fmt(e.internal) +
          " J against the largest energy " + fmt(e.scale) + " J (hourglass " + fmt(e.hourglass) +
          " J): elements are deforming through their hourglass or inverting modes (a stiffer " +
          "hourglass control, a finer mesh or a fully integrated element)";
    return false;
  }
  return true;
}

bool Simulation::step() {
  if (finished_) return false;
  StepTimes& st = times_;
  auto& prof = result_.profile.seconds;
  auto t0 = Clock::now();
  auto lap = [&](int k) {
    const auto t1 = Clock::now();
    prof[k] += std::chrono::duration<double>(t1 - t0).count();
    t0 = t1;
  };

  if (!forces_ready_) {
    const double dt_min = check_.dt_min;
    check_ = compute_internal_forces(model_, st.dt_prev, element_workspace_);
    if (options_.ranks) options_.ranks->reduce_check(check_);
    if (check_.eroded > 0) erode();
    // Every element has eroded: what is left are free masses; the last
    // step is kept.
    if (std::isinf(check_.dt_min) && std::isfinite(dt_min)) check_.dt_min = dt_min;
  }
  forces_ready_ = false;
  lap(0);
  st.dt_next = choose_step();
  st.dt_n = st.step == 0 ? 0.5 * st.dt_next : 0.5 * (st.dt_prev + st.dt_next);
  apply_loads(model_, st);  // prescribed motion needs dt_next
  lap(1);
  body_search_.detect_penalty(model_, penalty_contacts_);
  apply_penalty_contacts(model_, st, penalty_contacts_,
                         options_.ranks ? &penalty_records_ : nullptr);
  lap(3);
  predict_velocities(model_, st);
  lap(2);
  detect_contacts(model_, st, contacts_, contact_workspace_);
  body_search_.detect(model_, st, contacts_);
  rod_search_.detect(model_, st, contacts_);
  lap(3);
  contact_stats_ = solve_contacts(model_, st, contacts_, contact_workspace_);
  const bool final = st.t >= model_.def.end_time * (1 - 1e-12);
  // A signal asked the run to stop: this step's outputs are its last.
  int signal = options_.interrupt ? static_cast<int>(*options_.interrupt) : 0;
  lap(4);
  if (RankCoupling* rc = options_.ranks) {
    // One rank's share: what every rank must agree on travels with the
    // energies (run/rank_coupling.hpp).
    flags_ = RankStepFlags{};
    if (const int bad = first_non_finite_node(); bad != std::numeric_limits<int>::max()) {
      flags_.bad_node = rc->global_node_id(bad);
      flags_.bad_position = !model_.state.x[bad].allFinite();
    }
    flags_.signal = signal;
    flags_.sweeps = contact_stats_.sweeps;
    flags_.unconverged = !contact_stats_.converged;
    if (writer_) {
      const auto [row, frame] = writer_->due(st.t, final);
      flags_.row_due = row;
      flags_.frame_due = frame;
      flags_.frames_left = writer_->frames_left();
    }
    rc->sum_energies(model_, st, energies_.fold_exponents, energy_sums_, flags_);
    signal = flags_.signal;
    contact_stats_.sweeps = flags_.sweeps;
    contact_stats_.converged = !flags_.unconverged;
    account_energy(model_, st, energies_, &energy_sums_);
  } else {
    account_energy(model_, st, energies_);
  }
  if (!contact_stats_.converged) ++result_.contact_unconverged_steps;
  result_.contact_max_sweeps = std::max(result_.contact_max_sweeps, contact_stats_.sweeps);
  lap(5);

  std::string why;
  if (!check_stability(why)) {
    result_.status = "unstable";
    result_.diagnostic = why;
    result_.exit_code = 3;
    finished_ = true;
    return false;
  }
  result_.dt_min = std::min(result_.dt_min, st.dt_next);
  result_.dt_max = std::max(result_.dt_max, st.dt_next);
  // Outputs are written here, before the positions advance, so that every
  // output of a step is at the one time level t^n (positions, v^n, energies).
  // Interrupted: the outputs due now, then the row and frame of t^n if they
  // were not due (the checkpoint keeps the counters without those).
  // One rank's share: rank 0 writes the history, its probes from the node
  // sums all ranks add when a row is due; each rank writes its pieces of a
  // frame (an interrupted run writes a row and a frame).
  if (RankCoupling* rc = options_.ranks) {
    if (flags_.row_due || signal != 0)
      rc->gather_outputs(StepView{model_, times_, energies_}, contacts_, contact_workspace_.impulses,
                         st.dt_n > 0 ? st.dt_n : st.dt_next, penalty_records_);
    if (options_.write && (flags_.frame_due || (signal != 0 && flags_.frames_left)))
      rc->write_frame_pieces(StepView{model_, times_, energies_}, output_dir());
  }
  const Model& written = options_.ranks && options_.ranks->output_model()
                             ? *options_.ranks->output_model()
                             : model_;
  const StepView view{written, times_, energies_,
                      options_.ranks ? options_.ranks->probe_sums() : nullptr,
                      options_.ranks ? options_.ranks->probe_moments() : nullptr};
  std::unique_ptr<OutputWriter::Counters> stop_counters;
  if (writer_ && signal != 0 && !final) {
    writer_->write(view, false);
    stop_counters = std::make_unique<OutputWriter::Counters>(writer_->counters());
    writer_->write_last(view);
  } else if (options_.ranks && signal != 0 && !final) {
    stop_counters = std::make_unique<OutputWriter::Counters>(writer_counters());  // no writer here
  } else if (writer_) {
    writer_->write(view, final);
  }
  if (on_step) on_step(*this);
  lap(6);
  if (final || signal != 0) {
    finished_ = true;
    result_.steps = st.step;
    result_.final_time = st.t;
    if (!final) {
      interrupted(signal);
      // The step is finished, so that a resumed run continues it exactly.
      if (checkpointing()) {
        advance();
        save_checkpoint(*stop_counters);
      }
    }
    return false;
  }
  advance();
  result_.steps = st.step;
  result_.final_time = st.t;
  lap(7);
  // A checkpoint after the first step that ends at or past each multiple of
  // the interval (never after the last: the run is then complete); its time
  // is the outputs'.
  if (checkpointing() &&
      st.t >= (checkpoints_ + 1) * model_.def.output.checkpoint_interval * (1 - 1e-12)) {
    while (st.t >= (checkpoints_ + 1) * model_.def.output.checkpoint_interval * (1 - 1e-12))
      ++checkpoints_;
    save_checkpoint(writer_counters());
    lap(6);
  }
  return true;
}

void Simulation::erode() {
  finish_erosion(model_, erosion_);
  Energies& e = energies_;
  for (std::size_t b = 0; b < model_.bodies.size(); ++b) {
    if (erosion_.count[b] == 0) continue;
    model_.bodies[b].eroded += erosion_.count[b];
    const double w = erosion_.energy[b];
    e.internal -= w;
    e.body_internal[b] -= w;
    e.eroded += w;
    e.body_eroded[b] += w;
    refresh_surfaces(static_cast<int>(b));
  }
  check_.eroded = 0;
}

void Simulation::refresh_surfaces(int body) {
  const Body& b = model_.bodies[body];
  for (ContactPair& p : model_.contacts) {
    if (p.a != body) continue;
    if (p.kind == ContactPair::Kind::surface) p.candidates = boundary_nodes(model_, b, true);
    if (p.kind == ContactPair::Kind::ball) {
      p.candidates = boundary_nodes(model_, b, false);
      p.ball_facets = ball_facets(model_, b, model_.bodies[p.b].ball_radius);
    }
  }
  body_search_.refresh(model_, body);
}

void Simulation::advance() {
  StepTimes& st = times_;
  advance_positions(model_, st);
  for (Body& b : model_.bodies) {
    if (b.type != BodyType::surface) continue;
    if (!b.surface.rotated) {
      b.surface.offset += st.dt_next * b.velocity;
      continue;
    }
    // A rotating surface: on its motion law's frame at t^{n+1}
    // (step/prescribe_motion.cpp).
    b.surface.offset = b.next_offset;
    b.surface.rotation = b.next_rotation;
  }
  st.t = next_time(model_, st);
  st.dt_prev = st.dt_next;
  ++st.step;
}

void Simulation::interrupted(int signal) {
  const std::string name = signal == SIGINT    ? "SIGINT"
                           : signal == SIGTERM ? "SIGTERM"
                                               : "signal " + std::to_string(signal);
  result_.status = "interrupted";
  result_.diagnostic = "interrupted by " + name + " at t = " + fmt(times_.t) + " s, step " +
                       std::to_string(times_.step);
  result_.exit_code = 128 + signal;
}

RunResult Simulation::run() {
  const auto start = Clock::now();
  // An output that cannot be written stops the run (exit status 4): the
  // summary says so where it can still be written; when the folder itself
  // cannot be made nothing is written.
  auto output_failed = [&](const OutputError& e) {
    result_.status = "output_failed";
    result_.diagnostic = e.what();
    result_.exit_code = 4;
  };
  // One rank's share of a model: rank 0 alone writes, from the whole model.
  RankCoupling* const rc = options_.ranks;
  bool abort_ranks = false;
  try {
    const Model* whole = rc ? rc->output_model() : &model_;
    if (options_.write && whole) {
      writer_ = resume_
                    ? std::make_unique<OutputWriter>(*whole, output_dir(), options_.quiet, *resume_)
                    : std::make_unique<OutputWriter>(*whole, output_dir(), options_.quiet);
      writer_->open_history(*whole);
      if (rc) {
        // Frames in pieces, one a rank (ranks/frame_pieces.hpp): their
        // arrays as this rank's pieces have them.
        std::vector<FrameData> layout(model_.bodies.size());
        const StepView local{model_, times_, energies_};
        for (int b = 0; b < static_cast<int>(model_.bodies.size()); ++b)
          if (model_.bodies[b].type != BodyType::surface)
            fill_body_frame(local, b, frame_fields(model_), layout[b]);
        writer_->write_pieces(rc->ranks(), std::move(layout));
      }
    }
  } catch (const OutputError& e) {
    output_failed(e);
  }
  // The ranks step together or not at all.
  if (rc && !rc->all(result_.exit_code == 0) && result_.exit_code == 0) {
    result_.status = "output_failed";
    result_.diagnostic = "rank 0 could not open the outputs";
    result_.exit_code = 4;
  }
  if (result_.exit_code == 0) {
    try {
      while (step()) {
      }
      if (writer_) writer_->flush();  // the last frame on disk, or its error
    } catch (const OutputError& e) {
      output_failed(e);
      // Rank 0 stopped mid-run, the other ranks wait for it in the step:
      // once its summary is written, the MPI run ends (MPI_Abort).
      abort_ranks = rc != nullptr;
    }
  }
  result_.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  result_.energies = energies_;
  result_.threads = options_.threads;
  result_.ranks = options_.ranks ? options_.ranks->ranks() : 1;
  if (rc && !abort_ranks)
    rc->communication(result_.steps, result_.communication_seconds, result_.bytes_per_step,
                      result_.output_gather_seconds);
  if (!std::isfinite(result_.dt_min)) result_.dt_min = 0;
  if (writer_) {
    writer_->finish_progress();
    try {
      writer_->flush();  // after an error elsewhere: the frame in flight ends first
    } catch (const OutputError& e) {
      if (result_.exit_code != 4) output_failed(e);
    }
    result_.profile.frame_thread_seconds = writer_->frame_thread_seconds();
    try {
      writer_->summary(rc ? *rc->output_model() : model_, result_);
      result_.summary_written = true;
    } catch (const OutputError& e) {
      if (result_.exit_code != 4) output_failed(e);
    }
  }
  if (abort_ranks) rc->abort(result_.exit_code);
  return result_;
}

}  // namespace impact
