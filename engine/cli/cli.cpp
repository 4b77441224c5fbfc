#include "cli/cli.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <new>
#include <optional>
#include <stdexcept>
#include <sstream>

#include "output/frame_writer.hpp"
#include "ranks/partition.hpp"
#ifdef IMPACT_MPI
#include "ranks/rank_run.hpp"
#endif
#include "plot_script.hpp"
#include "run/simulation.hpp"
#include "scene/scene_loader.hpp"
#include "setup/build_model.hpp"
#include "setup/memory_estimate.hpp"
#include "study/load_study.hpp"
#include "study/run_study.hpp"
#include "study/spawn_process.hpp"

namespace impact {
namespace {

// Printed after a usage error (the synopsis of SCENE.md "Command line");
// `--help` prints the full description that CLI11 formats from the options.
const char* kUsage =
    "usage:\n"
    "  impact run SCENE.yaml [--out DIR] [--threads N] [--set KEY=VALUE ...] [--quiet] [--plot]\n"
    "             [--resume DIR]\n"
    "  impact check SCENE.yaml [--threads N] [--set KEY=VALUE ...]\n"
    "  impact study STUDY.yaml [--out DIR] [--threads N]\n"
    "  impact --help | impact run --help\n";

const char* kExitStatus =
    "exit status: 0 completed, 1 internal error, 2 bad input, usage or a model larger\n"
    "than memory (nothing written), 3 unstable run, 4 an output cannot be written\n"
    "(the message names the file and --out or output.dir; also a failed --plot),\n"
    "130 / 143 interrupted by SIGINT / SIGTERM (the step's frame, history row and\n"
    "summary.json with status interrupted written, and a checkpoint where\n"
    "output.checkpoint_interval asks for them; a second signal exits at once)";

const char* kStudyExitStatus =
    "exit status: 0 every run ended (an unstable or failed run is a row of\n"
    "study.csv with its status, not a failure of the study), 1 internal error,\n"
    "2 bad study file (FILE:LINE: KEY, checked against the scene before any run;\n"
    "nothing written), 4 an output of the study cannot be written or drawn,\n"
    "130 / 143 interrupted by SIGINT / SIGTERM (the running runs are stopped\n"
    "with their outputs, the rows so far written)";

// A command line that cli_main refuses with exit status 2 and the usage.
struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct Args {
  std::string command, scene, out, resume;
  int threads = 0;
  int ranks = 0;  // check --ranks N: print the partition between N ranks
  bool quiet = false, plot = false;
  std::vector<std::string> sets;
  std::string help;  // not empty: print it and exit 0 (--help anywhere)
};

// --threads: a whole number >= 1, checked on the text before CLI11 converts
// it, so that the message says what was expected and what it got.
CLI::Validator whole_number_at_least_one() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        int n = 0;
        const char* end = v.data() + v.size();
        const auto [ptr, ec] = std::from_chars(v.data(), end, n);
        if (ec != std::errc() || ptr != end || n < 1)
          return "expected a whole number >= 1, got '" + v + "'";
        return {};
      },
      "");
}

// --set: KEY=VALUE with a KEY (the loader checks the path and the value).
CLI::Validator key_equals_value() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        if (v.find('=') == std::string::npos || v.front() == '=')
          return "expected KEY=VALUE, got '" + v + "'";
        return {};
      },
      "");
}

// Throws UsageError with the message cli_main prints before the usage.
// Options given twice take the last value, as before CLI11 (a script may
// append --threads 1 to a command line that has one).
Args parse(const std::vector<std::string>& argv) {
  Args a;
  CLI::App app("impact: an explicit finite-element impact engine.", "impact");
  // Left-over arguments are collected, not thrown: the messages below name
  // the argument ("unknown option '--bogus'"), which ExtrasError does not
  // carry apart from its text.
  app.allow_extras();
  app.require_subcommand(0, 1);
  app.footer(kExitStatus);
  // CLI11 2.1 does not wrap: the descriptions below break their own lines
  // (a "\n" in a description continues in the description column).
  app.get_formatter()->column_width(24);
  app.get_formatter()->label("REQUIRED", "(required)");

  auto* run = app.add_subcommand(
      "run",
      "Runs the scene to its end_time and writes, under output.dir (or --out):\n"
      "frames/NAME_NNNNNN.vtu and NAME.pvd per body, history.csv, summary.json.");
  auto* check =
      app.add_subcommand("check",
                         "Validates the scene and describes the model (bodies, elements, nodes,\n"
                         "materials, contacts, the stable step, the number of steps, memory, an\n"
                         "estimate of the wall time); runs nothing, writes nothing.");
  auto* study = app.add_subcommand(
      "study",
      "A sweep over a scene (SCENE.md \"Studies\"): every combination of vary as\n"
      "one impact run into OUT/runs/NNN/, then OUT/study.csv, OUT/chart_K.png and\n"
      "OUT/study.md; runs complete from an earlier study with the same scene\n"
      "and overrides are skipped.");

  auto scene = [&](CLI::App* c, const char* name, const char* what) {
    c->add_option(name, a.scene, what)->type_name("")->required();
  };
  auto threads = [&](CLI::App* c, const char* what) {
    c->add_option("--threads", a.threads, what)
        ->type_name("N")
        ->check(whole_number_at_least_one())
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  };
  auto sets = [&](CLI::App* c) {
    // One KEY=VALUE per --set (no greedy list: `--set a=1 SCENE` keeps SCENE).
    c->add_option("--set", a.sets,
                  "override a scalar of the scene by its dotted path, e.g.\n"
                  "--set time_step.cfl=0.5 --set bodies.0.mesh.cells.axial=120")
        ->type_name("KEY=VALUE")
        ->allow_extra_args(false)
        ->check(key_equals_value());
  };
  auto out = [&](CLI::App* c, const char* what) {
    c->add_option("--out", a.out, what)
        ->type_name("DIR")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  };

  scene(run, "SCENE", "the scene file (YAML, SCENE.md)");
  out(run, "write the outputs to DIR instead of the scene's output.dir");
  threads(run,
          "use N worker threads (default: all cores); results are\n"
          "bitwise identical for any N");
  sets(run);
  run->add_option("--resume", a.resume,
                   "continue the run whose outputs are in DIR from its checkpoint\n"
                   "(DIR/checkpoint.bin, written every output.checkpoint_interval);\n"
                   "the same scene and --set options; the outputs go on in DIR,\n"
                   "bitwise those of an uninterrupted run")
      ->type_name("DIR")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  run->add_flag("-q,--quiet", a.quiet, "no progress line and no profile on stderr");
  run->add_flag("--plot", a.plot,
                "draw DIR/history.png (energies and energy error against\n"
                "time) with Debian's /usr/bin/python3 and matplotlib");
  run->footer(kExitStatus);

  scene(check, "SCENE", "the scene file (YAML, SCENE.md)");
  threads(check, "use N worker threads for the calibration steps\n(default: all cores)");
  check->add_option("--ranks", a.ranks,
                    "also print how the model divides between N MPI ranks\n"
                    "(METIS: elements, shared nodes, imbalance, bytes a step)")
      ->type_name("N")
      ->check(whole_number_at_least_one())
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  sets(check);
  check->footer("exit status: 0 valid, 2 bad input or usage");

  scene(study, "STUDY", "the study file (YAML, SCENE.md \"Studies\")");
  out(study, "write the study to DIR instead of its out: (default\nout/<study name> beside the study file)");
  threads(study,
          "N worker threads in all (default: all cores), divided\n"
          "between the study's parallel runs (at least 1 each)");
  study->footer(kStudyExitStatus);

  for (CLI::App* c : {run, check, study}) c->allow_extras();

  // CLI11 takes the arguments in reverse order (it parses from the back).
  std::vector<std::string> args(argv.rbegin(), argv.rend());
  try {
    app.parse(args);
  } catch (const CLI::CallForHelp&) {
    // `impact --help`: every command with its options; `impact run --help`:
    // that command's.
    a.help = app.get_subcommands().empty() ? app.help("", CLI::AppFormatMode::All) : app.help();
    if (a.help.back() != '\n') a.help += '\n';
    return a;
  } catch (const CLI::RequiredError& e) {
    // The only required argument is the file of the command chosen.
    const auto chosen = app.get_subcommands();
    if (chosen.size() == 1 && a.scene.empty()) {
      const std::string name = chosen.front()->get_name();
      throw UsageError(name + ": no " + (name == "study" ? "study" : "scene") + " file given");
    }
    throw UsageError(e.what());
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  const auto chosen = app.get_subcommands();
  const std::vector<std::string> extra = app.remaining(true);
  if (!extra.empty()) {
    const std::string& x = extra.front();
    // check writes nothing: an --out there is refused by name, not ignored.
    if (!chosen.empty() && chosen.front()->get_name() == "check" &&
        (x == "--out" || x.starts_with("--out=")))
      throw UsageError("check writes nothing: --out is an option of run");
    if (x.size() > 1 && x[0] == '-') throw UsageError("unknown option '" + x + "'");
    if (chosen.empty()) throw UsageError("unknown command '" + x + "'");
    throw UsageError("unexpected argument '" + x + "'");
  }
  if (chosen.empty()) throw UsageError("no command given (run, check or study)");
  a.command = chosen.front()->get_name();
  return a;
}

std::string fmt(double v, int prec = 4) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", prec, v);
  return b;
}

// "" or, when output.frames asks for more frames than the run has steps
// (a step writes at most one frame, output/write_outputs.cpp), how many
// will be written by the first step's count of steps.
std::string frames_notice(const Simulation& sim) {
  const SceneDef& d = sim.model().def;
  const double dt = d.time_step.fixed ? *d.time_step.fixed : d.time_step.cfl * sim.stable_step();
  const double outputs = std::ceil(d.end_time / dt) + 1;  // the steps' outputs, t = 0 included
  if (!(d.output.frames > outputs)) return {};
  return "output.frames asks for " + std::to_string(d.output.frames) +
         " frames, but a step writes at most one and the run has about " +
         std::to_string(static_cast<long>(outputs) - 1) + " steps: about " +
         std::to_string(static_cast<long>(outputs)) +
         " frames will be written (fewer than requested)";
}

// `check` ends after this: the wall-time calibration steps `sim` itself
// (no copy: on a 1M-element model the copy doubled the peak memory).
void describe(Simulation& sim, std::ostream& out) {
  const Model& m = sim.model();
  const SceneDef& d = m.def;
  out << "scene      " << d.file << (d.title.empty() ? "" : "  (" + d.title + ")") << "\n";
  const char* dim = d.dimension == Dimension::three_d        ? "3d"
                    : d.dimension == Dimension::plane_strain ? "plane_strain"
                                                             : "axisymmetric";
  out << "dimension  " << dim << "\n";
  out << "materials\n";
  for (std::size_t k = 0; k < d.materials.size(); ++k) {
    const auto& md = d.materials[k];
    // The model's own dilatational speed at F = I (with an eos, its bulk
    // modulus rho0 c0^2 instead of Hencky's); m.materials is in scene order.
    out << "  " << md.name << ": " << md.model;
    if (md.formulation == "hypoelastic") out << " (hypoelastic update)";
    if (md.eos)
      out << " with eos " << md.eos->model << " (c0 " << fmt(md.eos->c0) << " m/s, s "
          << fmt(md.eos->s) << ", gamma0 " << fmt(md.eos->gamma0) << ")";
    out << ", density " << fmt(md.density) << " kg/m3, "
        << "wave speed " << fmt(materials::reference_wave_speed(m.materials[k])) << " m/s\n";
  }
  auto vec = [](const Vec3& v) {
    std::string t = "(";
    t.append(fmt(v.x())).append(", ").append(fmt(v.y())).append(", ").append(fmt(v.z()));
    return t.append(")");
  };
  out << "bodies\n";
  for (const Body& b : m.bodies) {
    out << "  " << b.name << ": " << body_type_name(b.type);
    if (b.ball_radius > 0) {
      out << " ball, radius " << fmt(b.ball_radius) << " m, mass "
          << fmt(m.state.mass[b.first_node]) << " kg";
    } else if (b.type != BodyType::surface) {
      int ne = 0;
      std::string type;
      for (int bi : b.batches) {
        ne += m.batches[bi].size();
        type = m.batches[bi].element_label();
      }
      if (const RodBatch* r = m.rod_of(static_cast<int>(&b - m.bodies.data()))) {
        ne += r->size();
        type = "rod";
      }
      double mass = 0;
      for (int i = b.first_node; i < b.first_node + b.node_count; ++i) mass += m.state.mass[i];
      out << ", " << ne << " " << type << ", " << b.node_count << " nodes, mass " << fmt(mass)
          << " kg";
    } else {
      const AnalyticSurface& sf = b.surface;
      switch (sf.kind) {
        case AnalyticSurface::Kind::plane:
          out << ", plane through " << vec(sf.point) << " normal " << vec(sf.normal);
          break;
        case AnalyticSurface::Kind::sphere:
          out << ", sphere centre " << vec(sf.point) << " radius " << fmt(sf.radius)
              << (sf.inside ? " (inside)" : "");
          break;
        case AnalyticSurface::Kind::cylinder:
          out << ", cylinder through " << vec(sf.point) << " axis " << vec(sf.axis) << " radius "
              << fmt(sf.radius) << (sf.inside ? " (inside)" : "");
          break;
        case AnalyticSurface::Kind::parabolic_cylinder:
          out << ", parabolic cylinder vertex " << vec(sf.point) << " axis " << vec(sf.axis)
              << " normal " << vec(sf.normal) << " curvature " << fmt(sf.curvature);
          break;
      }
      const auto law = std::find_if(m.motions.begin(), m.motions.end(), [&](const PrescribedMotion& pm) {
        return pm.surface == static_cast<int>(&b - m.bodies.data());
      });
      if (law != m.motions.end())
        out << ", moving by a velocity table of " << law->law.table.size() << " rows";
      else if (b.velocity.squaredNorm() > 0)
        out << ", moving at " << vec(b.velocity) << " m/s";
    }
    out << "\n";
  }
  for (const PrescribedMotion& pm : m.motions) {
    if (pm.surface >= 0) continue;
    const int body = m.info.body[pm.nodes.front()];
    out << "motion     " << pm.nodes.size() << " nodes of " << m.bodies[body].name << ": ";
    if (pm.law.kind == MotionLaw::Kind::table)
      out << "velocity table of " << pm.law.table.size() << " rows\n";
    else
      out << "rotation " << fmt(pm.law.angular_velocity) << " rad/s about " << vec(pm.law.axis)
          << " through " << vec(pm.law.point) << ", the point moving at " << vec(pm.law.velocity)
          << " m/s\n";
  }
  out << "contacts\n";
  if (m.contacts.empty()) out << "  none\n";
  for (const ContactPair& p : m.contacts) {
    out << "  " << p.name << ": " << (p.penalty ? "penalty (scale " + fmt(p.penalty_scale) + ")" : std::string("bipotential"))
        << ", friction " << fmt(p.mu);
    if (p.orthotropic) out << " / " << fmt(p.mu2) << " (orthotropic)";
    if (p.kind == ContactPair::Kind::bodies)
      out << (p.rod_radius > 0 ? ", rod nodes (spheres of the section's radius) on the facets"
              : p.a == p.b     ? ", self-contact"
                               : ", two-pass node-to-facet");
    if (p.kind == ContactPair::Kind::ball)
      out << (p.rod_radius > 0 ? ", rod segments on the ball" : ", nodes on the ball");
    out << "\n";
  }
  const ElementCheck& c = sim.element_check();
  const double stable = sim.stable_step();
  const double dt = d.time_step.fixed ? *d.time_step.fixed : d.time_step.cfl * stable;
  if (const int body = m.body_of_batch(c.dt_batch); body >= 0)
    out << "stable step " << fmt(stable) << " s (" << (c.dt_batch <= -2 ? "rod element " : "element ")
        << c.dt_element << " of body '" << m.bodies[body].name << "'";
  else
    out << "stable step " << fmt(stable) << " s (no element limits it";
  if (stable < c.dt_min) out << "; the elements alone allow " << fmt(c.dt_min) << " s, penalty springs cut it";
  out << "), step used " << fmt(dt) << " s\n";
  // end_time over the first step: a lower bound (the step falls as elements
  // distort; a 3D Taylor bar predicted 1,604 took 13,185), said so.
  out << "steps      at least about " << static_cast<long>(std::ceil(d.end_time / dt))
      << " to end_time " << fmt(d.end_time)
      << " s (end_time / the first step: a lower bound, the step falls as elements distort)\n";
  if (const std::string n = frames_notice(sim); !n.empty()) out << "frames     " << n << "\n";
  // The measured peak of a run (setup/memory_estimate.hpp), the figure
  // build_model() refuses a model larger than memory by.
  const double bytes = model_bytes(m);
  // What the checkpoint size line below reports: the state at t = 0,
  // before the calibration steps it.
  const double checkpoint_mib =
      d.output.checkpoint_interval > 0 ? sim.checkpoint_bytes() / 1048576.0 : 0.0;
  const double memory = machine_memory_bytes();
  // Wall time: a short calibration run of the model itself (no outputs:
  // the writer is made by run(), which check never calls): the first
  // steps, at most 20 or about half a second.
  const auto t0 = std::chrono::steady_clock::now();
  int steps = 0;
  double wall = 0;
  while (steps < 20 && wall < 0.5 && sim.step()) {
    ++steps;
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (steps > 0) {
    const double per_step = wall / steps;
    out << "wall time  at least about " << fmt(per_step * std::ceil(d.end_time / dt), 3)
        << " s (";
    if (m.element_count() > 0)
      out << fmt(per_step * 1e6 / m.element_count(), 3) << " us per element-cycle";
    else
      out << fmt(per_step * 1e6, 3) << " us per step";
    out << " over " << steps << " calibration steps, " << tbb::info::default_concurrency()
        << " threads available)\n";
  }
  out << "elements   " << m.element_count() << ", nodes " << m.state.size() << ", memory about "
      << fmt(bytes / 1048576.0, 3) << " MiB (this machine: " << memory_text(memory) << ")\n";
  if (const double every = d.output.checkpoint_interval; every > 0)
    out << "checkpoints every " << fmt(every) << " s of simulated time (" << std::floor(d.end_time / every)
        << " in the run), each " << fmt(checkpoint_mib, 3)
        << " MiB, the latest kept as checkpoint.bin\n";
}

// Runs the embedded plot script with Debian's python3 (the python3 on PATH
// may be another interpreter that cannot see python3-matplotlib), without a
// shell: posix_spawn with the argument vector {python3, -c, SCRIPT, DIR}
// (study/spawn_process.hpp), so that nothing in DIR (a scene's output.dir)
// is ever read as a command. The script sees sys.argv == ["-c", DIR]. A plot
// that cannot be drawn is an output that cannot be written: the message
// says why, cli_main returns 4.
bool plot_history(const std::string& dir, std::ostream& err) {
  const ProcessExit e = run_process({kSystemPython, "-c", kPlotScript, dir});
  if (e.ok()) return true;
  if (!e.error.empty()) {
    err << "impact: --plot: " << e.error << "; " << dir << "/history.png not written\n";
    return false;
  }
  err << "impact: --plot: " << kSystemPython << " (the plot script, demos/plot_history.py) "
      << e.describe() << "; " << dir << "/history.png not written (is python3-matplotlib installed?)\n";
  return false;
}

// SIGINT and SIGTERM during a run: the first sets g_signal, and the run ends
// at its next step's outputs (a history row, a frame and summary.json with
// status interrupted; exit 128 + the signal, 130 / 143); a second one ends
// the process at once, removing the temporary file being written, if any,
// so that no .tmp survives and no final name holds a part of a file.
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int signal) {
  if (g_signal != 0) {
    remove_pending_tmp();
    _exit(128 + signal);
  }
  g_signal = signal;
}

// Installs the handlers for its lifetime (cli_main may be called again in
// the same process: tests) and restores the previous ones.
class StopSignals {
 public:
  StopSignals() {
    g_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

// "output folder DIR, given by --out" or "... by output.dir at FILE:LINE":
// the setting to change when the folder cannot be written.
std::string output_folder_origin(const Args& a, const Simulation& sim) {
  std::string s = "output folder " + sim.output_dir() + ", given by ";
  if (!a.out.empty()) return s + "--out";
  const SourceRef& w = sim.model().def.output.dir_where;
  if (!w.set_key.empty()) return s + "--set " + w.set_key;
  s += "output.dir at " + w.file;
  if (w.line > 0) s += ":" + std::to_string(w.line);
  return s;
}

// This process's executable: the study runs each run as a child process
// of the same binary (study/run_study.hpp says why).
std::string self_executable() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's path (/proc/self/exe): " + ec.message());
  return p.string();
}

// `impact study`: the study file checked against its scene (exit 2, nothing
// written), then its runs, study.csv, the charts and study.md.
int study_command(const Args& a, std::ostream& err) {
  StudyDef study;
  try {
    study = load_study(a.scene, a.out);
  } catch (const SceneError& e) {
    err << "impact: " << e.what() << "\n";
    return 2;
  }
  StudyOptions options;
  options.impact_binary = self_executable();
  options.threads = a.threads > 0 ? a.threads : tbb::info::default_concurrency();
  options.interrupt = &g_signal;
  const StopSignals stop_signals;
  return run_study(study, options, err).exit_code;
}

// The number of processes an MPI launcher started this one among: Open
// MPI's mpirun sets OMPI_COMM_WORLD_SIZE, MPICH's and Intel MPI's Hydra
// PMI_SIZE; 1 when neither is set.
int launcher_processes() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) {
      int n = 0;
      const auto [ptr, ec] = std::from_chars(v, v + std::strlen(v), n);
      if (ec == std::errc() && n > 1) return n;
    }
  return 1;
}

// `impact run` or `check` of a parsed command line; on_ranks: this process
// is one of an MPI run's ranks (issue 17), which runs its share.
int run_scene(const Args& a, std::ostream& out, std::ostream& err, bool on_ranks) {
#ifdef IMPACT_MPI
  std::unique_ptr<MpiCoupling> coupling;  // outlives sim, which uses it
#else
  (void)on_ranks;
#endif
  const int threads = a.threads > 0 ? a.threads : tbb::info::default_concurrency();
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  std::unique_ptr<Simulation> sim;
  try {
    SceneDef def = load_scene(a.scene, a.sets);
    RunOptions opts;
    opts.out_dir = a.out;
    opts.quiet = a.quiet;
    // What TBB really runs: a request above the cores is capped by TBB.
    opts.threads = std::min(threads, tbb::info::default_concurrency());
    if (a.threads > opts.threads && !a.quiet)
      err << "impact: --threads " << a.threads << ": " << opts.threads
          << " used (the cores available to this process)\n";
    opts.interrupt = &g_signal;
#ifdef IMPACT_MPI
    if (on_ranks)
      sim = rank_simulation(build_model(def), opts, coupling);
    else
#endif
      sim = std::make_unique<Simulation>(build_model(def), opts);
    if (!a.resume.empty()) {
      if (!a.out.empty() && a.out != a.resume) {
        err << "impact: --resume " << a.resume << " continues the outputs in " << a.resume
            << ": give no --out, or the same folder\n";
        return 2;
      }
#ifdef IMPACT_MPI
      if (on_ranks) {
        // Every rank resumes from its checkpoint, all of one step, or none.
        std::string why;
        try {
          sim->resume(a.resume);
        } catch (const CheckpointError& e) {
          why = e.what();
        }
        if (!coupling->agree(why.empty() ? sim->times().step : -1)) {
          err << "impact: cannot resume: "
              << (why.empty() ? "the ranks' checkpoints in " + a.resume +
                                    " are not all of one step, or another rank's cannot be read"
                              : why)
              << "; nothing written\n";
          return 2;
        }
      } else
#endif
        sim->resume(a.resume);
    }
  } catch (const CheckpointError& e) {
    err << "impact: cannot resume: " << e.what() << "; nothing written\n";
    return 2;
  } catch (const SceneError& e) {
    err << "impact: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    err << "impact: " << a.scene
        << ": out of memory while building the model (it needs more memory than this machine "
           "has); nothing written\n";
    return 2;
  } catch (const std::exception& e) {
    // Not a SceneError, so not foreseen; still a scene that cannot be run.
    err << "impact: " << a.scene << ": cannot build the model: " << e.what() << "\n";
    return 2;
  }
  if (a.command == "check") {
    std::optional<Partition> partition;
    if (a.ranks > 0) {
      try {
        partition = partition_model(sim->model(), a.ranks);
      } catch (const std::invalid_argument& e) {
        err << "impact: --ranks " << a.ranks << ": " << e.what() << "\n";
        return 2;
      }
    }
    describe(*sim, out);
    if (partition) out << describe_partition(*partition);
    return 0;
  }
  if (const std::string n = frames_notice(*sim); !n.empty() && !a.quiet)
    err << "impact: notice: " << n << "\n";
  const RunResult r = [&] {
    const StopSignals stop_signals;
    return sim->run();
  }();
  if (r.exit_code == 4) {
    err << "impact: cannot write the outputs: " << r.diagnostic << "\n  ("
        << output_folder_origin(a, *sim)
        << (r.summary_written ? "; summary.json says status output_failed)\n" : ")\n");
    return 4;
  }
  if (r.status == "interrupted") {
    err << "impact: " << r.diagnostic << "; its frame, history row and summary.json are written\n";
    return r.exit_code;
  }
  if (a.plot && !plot_history(sim->output_dir(), err)) return r.exit_code == 3 ? 3 : 4;
  if (r.exit_code == 3) {
    err << "impact: unstable: " << r.diagnostic << "\n";
    return 3;
  }
  if (r.contact_unconverged_steps > 0)
    err << "impact: warning: the contact solve ran out of sweeps in " << r.contact_unconverged_steps
        << " steps (see summary.json)\n";
  if (!a.quiet) {
    err << "completed " << r.steps << " steps to t = " << fmt(r.final_time) << " s in "
        << fmt(r.wall_seconds, 3) << " s; energy error " << fmt(r.energies.error, 3)
        << " (max " << fmt(r.energies.max_abs_error, 3) << ")\n";
    double total = 0;
    for (double s : r.profile.seconds) total += s;
    err << "where the time went:\n";
    for (int k = 0; k < StepProfile::kStages; ++k)
      err << "  " << StepProfile::kNames[k] << std::string(26 - std::strlen(StepProfile::kNames[k]), ' ')
          << fmt(r.profile.seconds[k], 3) << " s  " << fmt(total > 0 ? 100 * r.profile.seconds[k] / total : 0, 3)
          << "%\n";
    if (r.profile.frame_thread_seconds > 0)
      err << "  (frames written on their own thread: " << fmt(r.profile.frame_thread_seconds, 3)
          << " s, beside the steps)\n";
  }
  return 0;
}

// The command of a parsed command line (cli_main catches what escapes it).
int run_command(const Args& a, std::ostream& out, std::ostream& err) {
  if (a.command == "study") return study_command(a, err);
  const int launched = launcher_processes();
  if (a.command != "run" || launched == 1) return run_scene(a, out, err, false);
#ifdef IMPACT_MPI
  // `mpirun -np N impact run` (issue 17): this process runs one rank's
  // share; rank 0 alone writes and reports.
  const MpiSession mpi;
  if (mpi.size() != launched) {
    // Each process would run the whole scene into the same outputs.
    err << "impact: started as one of " << launched << " MPI processes, but MPI counts "
        << mpi.size() << ": the launcher is not of the MPI this impact is built with (Open MPI's "
        << "mpirun or mpiexec); nothing written\n";
    return 2;
  }
  std::ostringstream quiet_out, quiet_err;
  return mpi.rank() == 0 ? run_scene(a, out, err, true) : run_scene(a, quiet_out, quiet_err, true);
#else
  err << "impact: started as one of " << launched
      << " MPI processes, but this impact is built without MPI: each would run the whole "
         "scene into the same outputs; run it as one process (impact run SCENE); nothing "
         "written\n";
  return 2;
#endif
}

}  // namespace

int cli_main(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err) {
  Args a;
  try {
    a = parse(argv);
  } catch (const UsageError& e) {
    err << "impact: " << e.what() << "\n" << kUsage;
    return 2;
  }
  if (!a.help.empty()) {
    out << a.help;
    return 0;
  }
  // Nothing ends in std::terminate: what escapes the command is reported
  // with an exit status of the contract (README "Outputs").
  try {
    return run_command(a, out, err);
  } catch (const std::bad_alloc&) {
    err << "impact: out of memory (the model needs more memory than this machine has)\n";
    return 2;
  } catch (const std::exception& e) {
    err << "impact: internal error: " << e.what() << "\n";
    return 1;
  } catch (...) {
    err << "impact: internal error (an exception of unknown type)\n";
    return 1;
  }
}

}  // namespace impact
