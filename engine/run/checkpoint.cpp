// Checkpoints and resume (README "Restart"). A checkpoint is written at the
// end of a step, after x^{n+1} and t^{n+1} (Simulation::advance): the state
// between two steps, which the next step's force evaluation starts from, as
// the uninterrupted run's does. It holds, after a header that names the
// build and the model:
//   RUN      the step's time levels, what the element pass found, the
//            energies with their running maxima, the result's extremes,
//            the checkpoint count;
//   (model)  every changing array of the Model (model/checkpoint_io.hpp);
//   MORTAR   the body contact search's kept mortar integrals;
//   OUTPUT   the writer's counters (rows and frames due, history.csv's
//            length, the .pvd entries);
//   END      nothing after it.
// Nothing that changes from step to step is left out, so a resumed run
// repeats the uninterrupted one's arithmetic exactly: its history.csv,
// frames and summary.json (but for wall times) are bitwise the same, for
// any thread count on either side (results do not depend on it).
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "build_id.hpp"
#include "output/checkpoint_file.hpp"
#include "run/simulation.hpp"

namespace impact {
namespace {

constexpr char kMagic[9] = "IMPACTCK";
// Raised when the layout of a checkpoint changes (the build id changes with
// every commit anyway; this guards uncommitted builds).
// 2: erosion (live elements, damage, the eroded sink); 3: rod nodes' rotations.
// 5: the ranks (issue 17); 6: the energy sums' bounds.
constexpr std::uint32_t kFormat = 6;

// The run's scalars that carry from one step to the next.
struct RunState {
  StepTimes times;
  ElementCheck check;
  double kinetic, internal, hourglass, contact_work, friction, external, external_nodal;
  double initial, scale, error, max_abs_error, eroded;
  double dt_min, dt_max, dt_initial;
  long contact_unconverged_steps;
  int contact_max_sweeps;
  long checkpoints;
};

std::string hex(std::uint64_t v) {
  char b[24];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

std::string scene_and_overrides(const SceneDef& d) {
  std::string s = d.file;
  for (const std::string& o : d.overrides) s += " --set " + o;
  return s;
}

}  // namespace

template <>
struct Bitwise<RunState> : std::true_type {};  // plain structs of numbers

namespace {


// Counts what would be written (impact check's size of a checkpoint).
class CountingSink : public ByteSink {
 public:
  void write(const void*, std::size_t bytes) override { bytes_ += bytes; }
  std::uint64_t bytes() const { return bytes_; }

 private:
  std::uint64_t bytes_ = 0;
};

}  // namespace

std::string Simulation::checkpoint_file(const std::string& dir) const {
  return options_.ranks ? checkpoint_path(dir, options_.ranks->rank()) : checkpoint_path(dir);
}

OutputWriter::Counters Simulation::writer_counters() {
  if (writer_) return writer_->counters();
  OutputWriter::Counters none;
  none.pvd.resize(model_.bodies.size());
  return none;
}

void Simulation::save_checkpoint(const OutputWriter::Counters& counters) {
  if (fingerprint_ == 0) fingerprint_ = model_fingerprint(model_);
  CheckpointFileSink out(checkpoint_file(output_dir()));
  write_checkpoint(out, counters);
  out.commit();
}

std::uint64_t Simulation::checkpoint_bytes() const {
  CountingSink out;
  OutputWriter::Counters counters;
  counters.pvd.resize(model_.bodies.size());
  write_checkpoint(out, counters);
  return out.bytes();
}

void Simulation::write_checkpoint(ByteSink& out, const OutputWriter::Counters& counters) const {
  out.write(kMagic, 8);
  out.put(kFormat);
  out.put_string(IMPACT_BUILD_ID);
  out.put(fingerprint_);
  out.put_string(scene_and_overrides(model_.def));
  // On MPI ranks: which rank of how many, and the frames its pieces count.
  out.tag("RANKS   ");
  out.put(options_.ranks ? options_.ranks->ranks() : 1);
  out.put(options_.ranks ? options_.ranks->rank() : 0);
  out.put(options_.ranks ? options_.ranks->frames_written() : 0);
  out.tag("RUN     ");
  const Energies& e = energies_;
  out.put(RunState{times_,
                   check_,
                   e.kinetic,
                   e.internal,
                   e.hourglass,
                   e.contact_work,
                   e.friction,
                   e.external,
                   e.external_nodal,
                   e.initial,
                   e.scale,
                   e.error,
                   e.max_abs_error,
                   e.eroded,
                   result_.dt_min,
                   result_.dt_max,
                   dt_initial_,
                   result_.contact_unconverged_steps,
                   result_.contact_max_sweeps,
                   checkpoints_});
  out.put_vector(e.body_kinetic);
  out.put_vector(e.body_internal);
  out.put_vector(e.body_eroded);
  out.put_vector(e.fold_exponents);
  save_model_state(model_, out);
  body_search_.save(out);
  counters.save(out);
  out.tag("END     ");
}

void Simulation::resume(const std::string& dir) {
  CheckpointFileSource in(checkpoint_file(dir));
  char magic[8];
  if (in.remaining() < 8) in.fail("not an impact checkpoint (too short)");
  in.read(magic, 8);
  if (std::memcmp(magic, kMagic, 8) != 0) in.fail("not an impact checkpoint");
  const auto format = in.get<std::uint32_t>();
  const std::string build = in.get_string();
  if (format != kFormat || build != IMPACT_BUILD_ID)
    in.fail("written by " + build + " (format " + std::to_string(format) + "); this is " +
            IMPACT_BUILD_ID + " (format " + std::to_string(kFormat) +
            "): a checkpoint is resumed only by the build that wrote it");
  const auto fingerprint = in.get<std::uint64_t>();
  const std::string written_for = in.get_string();
  fingerprint_ = model_fingerprint(model_);
  if (fingerprint != fingerprint_)
    in.fail("of another scene: it was written for " + written_for +
            " (model fingerprint " + hex(fingerprint) + "), this is " +
            scene_and_overrides(model_.def) + " (" + hex(fingerprint_) +
            "); resume with the same scene file, unchanged, the same --set options and the "
            "same meshes");
  in.expect("RANKS   ");
  const int ranks = in.get<int>(), rank = in.get<int>(), frames = in.get<int>();
  const int my_ranks = options_.ranks ? options_.ranks->ranks() : 1;
  if (ranks != my_ranks || rank != (options_.ranks ? options_.ranks->rank() : 0))
    in.fail("written by rank " + std::to_string(rank) + " of a run on " + std::to_string(ranks) +
            " MPI rank" + (ranks == 1 ? "" : "s") + "; resume it " +
            (ranks == 1 ? std::string("as one process") : "with mpirun -np " + std::to_string(ranks)));
  if (options_.ranks) options_.ranks->set_frames_written(frames);
  in.expect("RUN     ");
  const auto r = in.get<RunState>();
  Energies& e = energies_;
  in.get_vector(e.body_kinetic, model_.bodies.size(), "body energies");
  in.get_vector(e.body_internal, model_.bodies.size(), "body energies");
  in.get_vector(e.body_eroded, model_.bodies.size(), "body energies");
  in.get_vector(e.fold_exponents, model_.bodies.size(), "energy sums' bounds");
  load_model_state(model_, in);
  // The eroded elements' counts and the bodies' surfaces as they were
  // (before the mortar integrals, which name the facets of those surfaces).
  for (std::size_t bi = 0; bi < model_.bodies.size(); ++bi) {
    Body& body = model_.bodies[bi];
    body.eroded = 0;
    for (int k : body.batches)
      for (std::uint8_t a : model_.batches[k].alive) body.eroded += a == 0;
    if (body.eroded > 0) refresh_surfaces(static_cast<int>(bi));
  }
  body_search_.load(in);
  auto counters = std::make_unique<OutputWriter::Counters>(
      OutputWriter::Counters::load(in, model_.bodies.size()));
  in.expect("END     ");
  if (in.remaining() != 0) in.fail("damaged: bytes after its end");
  // history.csv must still hold what the checkpoint counts (the writer cuts
  // it back to that length).
  const std::filesystem::path history = std::filesystem::path(dir) / "history.csv";
  std::error_code ec;
  const auto size = std::filesystem::file_size(history, ec);
  if (ec || size < counters->history_bytes)
    throw CheckpointError(history.string() + ": " +
                          (ec ? std::string("missing") : std::to_string(size) + " bytes") +
                          "; the checkpoint continues a history.csv of at least " +
                          std::to_string(counters->history_bytes) + " bytes");

  times_ = r.times;
  check_ = r.check;
  e.kinetic = r.kinetic;
  e.internal = r.internal;
  e.hourglass = r.hourglass;
  e.contact_work = r.contact_work;
  e.friction = r.friction;
  e.external = r.external;
  e.external_nodal = r.external_nodal;
  e.initial = r.initial;
  e.scale = r.scale;
  e.error = r.error;
  e.max_abs_error = r.max_abs_error;
  e.eroded = r.eroded;
  result_.dt_min = r.dt_min;
  result_.dt_max = r.dt_max;
  dt_initial_ = r.dt_initial;
  result_.contact_unconverged_steps = r.contact_unconverged_steps;
  result_.contact_max_sweeps = r.contact_max_sweeps;
  result_.steps = times_.step;
  result_.final_time = times_.t;
  checkpoints_ = r.checkpoints;
  // The checkpoint is the state between two steps: the next one starts
  // with the force evaluation.
  forces_ready_ = false;
  options_.out_dir = dir;
  resume_ = std::move(counters);
}

}  // namespace impact
