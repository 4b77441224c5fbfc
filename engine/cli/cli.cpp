#include "cli/cli.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <sstream>

#include "plot_script.hpp"
#include "scene/scene_loader.hpp"
#include "run/simulation.hpp"
#include "setup/build_model.hpp"

namespace impact {
namespace {

const char* kUsage =
    "usage:\n"
    "  impact run SCENE.yaml [--out DIR] [--threads N] [--set KEY=VALUE ...] [--quiet] [--plot]\n"
    "  impact check SCENE.yaml [--set KEY=VALUE ...]\n"
    "  impact --help | impact run --help\n";

const char* kRunHelp =
    "impact run SCENE.yaml [options]\n"
    "  Runs the scene to its end_time and writes, under output.dir (or --out):\n"
    "  frames/NAME_NNNNNN.vtu and NAME.pvd per body, history.csv, summary.json.\n"
    "options:\n"
    "  --out DIR         write the outputs to DIR instead of the scene's output.dir\n"
    "  --threads N       use N worker threads (default: all cores); results are\n"
    "                    bitwise identical for any N\n"
    "  --set KEY=VALUE   override a scalar of the scene by its dotted path, e.g.\n"
    "                    --set time_step.cfl=0.5 --set bodies.0.mesh.cells.axial=120\n"
    "  --quiet           no progress line and no profile on stderr\n"
    "  --plot            draw DIR/history.png (energies and energy error against time)\n"
    "                    with Debian's /usr/bin/python3 and matplotlib\n"
    "exit status: 0 completed, 2 bad input (nothing written), 3 unstable run\n";

const char* kCheckHelp =
    "impact check SCENE.yaml [--set KEY=VALUE ...]\n"
    "  Validates the scene and describes the model (bodies, elements, nodes,\n"
    "  materials, contacts, the stable step, the number of steps); runs nothing.\n";

struct Args {
  std::string command, scene, out;
  int threads = 0;
  bool quiet = false, help = false, plot = false;
  std::vector<std::string> sets;
};

// Throws std::invalid_argument with a usage message.
Args parse(const std::vector<std::string>& a) {
  Args r;
  std::size_t i = 0;
  if (a.empty()) throw std::invalid_argument("no command given");
  if (a[0] == "--help" || a[0] == "-h") {
    r.help = true;
    return r;
  }
  r.command = a[i++];
  if (r.command != "run" && r.command != "check" && r.command != "study")
    throw std::invalid_argument("unknown command '" + r.command + "'");
  auto value = [&](const std::string& opt) -> std::string {
    if (i >= a.size()) throw std::invalid_argument(opt + " needs a value");
    return a[i++];
  };
  for (; i < a.size();) {
    const std::string s = a[i++];
    if (s == "--help" || s == "-h") {
      r.help = true;
    } else if (s == "--out") {
      r.out = value(s);
    } else if (s.rfind("--out=", 0) == 0) {
      r.out = s.substr(6);
    } else if (s == "--threads" || s.rfind("--threads=", 0) == 0) {
      const std::string v = s == "--threads" ? value(s) : s.substr(10);
      std::size_t used = 0;
      int n = 0;
      try {
        n = std::stoi(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != v.size() || n < 1)
        throw std::invalid_argument("--threads: expected a whole number >= 1, got '" + v + "'");
      r.threads = n;
    } else if (s == "--set" || s.rfind("--set=", 0) == 0) {
      const std::string v = s == "--set" ? value(s) : s.substr(6);
      if (v.find('=') == std::string::npos || v.front() == '=')
        throw std::invalid_argument("--set: expected KEY=VALUE, got '" + v + "'");
      r.sets.push_back(v);
    } else if (s == "--plot") {
      r.plot = true;
    } else if (s == "--quiet" || s == "-q") {
      r.quiet = true;
    } else if (!s.empty() && s[0] == '-') {
      throw std::invalid_argument("unknown option '" + s + "'");
    } else if (r.scene.empty()) {
      r.scene = s;
    } else {
      throw std::invalid_argument("unexpected argument '" + s + "'");
    }
  }
  if (!r.help && r.scene.empty()) throw std::invalid_argument(r.command + ": no scene file given");
  return r;
}

std::string fmt(double v, int prec = 4) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", prec, v);
  return b;
}

void describe(const Simulation& sim, std::ostream& out) {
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
    if (md.eos)
      out << " with eos " << md.eos->model << " (c0 " << fmt(md.eos->c0) << " m/s, s "
          << fmt(md.eos->s) << ", gamma0 " << fmt(md.eos->gamma0) << ")";
    out << ", density " << fmt(md.density) << " kg/m3, "
        << "wave speed " << fmt(materials::reference_wave_speed(m.materials[k])) << " m/s\n";
  }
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
      double mass = 0;
      for (int i = b.first_node; i < b.first_node + b.node_count; ++i) mass += m.state.mass[i];
      out << ", " << ne << " " << type << ", " << b.node_count << " nodes, mass " << fmt(mass)
          << " kg";
    } else {
      const AnalyticSurface& sf = b.surface;
      auto vec = [](const Vec3& v) {
        std::string t = "(";
        t.append(fmt(v.x())).append(", ").append(fmt(v.y())).append(", ").append(fmt(v.z()));
        return t.append(")");
      };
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
      if (b.velocity.squaredNorm() > 0) out << ", moving at " << vec(b.velocity) << " m/s";
    }
    out << "\n";
  }
  out << "contacts\n";
  if (m.contacts.empty()) out << "  none\n";
  for (const ContactPair& p : m.contacts) {
    out << "  " << p.name << ": " << (p.penalty ? "penalty (scale " + fmt(p.penalty_scale) + ")" : std::string("bipotential"))
        << ", friction " << fmt(p.mu);
    if (p.orthotropic) out << " / " << fmt(p.mu2) << " (orthotropic)";
    if (p.kind == ContactPair::Kind::bodies)
      out << (p.a == p.b ? ", self-contact" : ", two-pass node-to-facet");
    if (p.kind == ContactPair::Kind::ball) out << ", nodes on the ball";
    out << "\n";
  }
  const ElementCheck& c = sim.element_check();
  const double stable = sim.stable_step();
  const double dt = d.time_step.fixed ? *d.time_step.fixed : d.time_step.cfl * stable;
  if (c.dt_batch >= 0)
    out << "stable step " << fmt(stable) << " s (element " << c.dt_element << " of body '"
        << m.bodies[m.batches[c.dt_batch].body].name << "'";
  else
    out << "stable step " << fmt(stable) << " s (no element limits it";
  if (stable < c.dt_min) out << "; the elements alone allow " << fmt(c.dt_min) << " s, penalty springs cut it";
  out << "), step used " << fmt(dt) << " s\n";
  out << "steps      about " << static_cast<long>(std::ceil(d.end_time / dt)) << " to end_time "
      << fmt(d.end_time) << " s (more if elements distort)\n";
  // Per element: corner slots and connectivity, then per integration point
  // F, stress and state (hex8_full has 8), then the per-element rest.
  double bytes = m.state.size() * (11 * 24.0 + 16);
  for (const ElementBatch& b : m.batches) bytes += b.size() * (b.npe * 28.0 + b.points * 160.0 + 140);
  // Wall time: a short calibration run on a copy of the model (no outputs):
  // the first steps, at most 20 or about half a second.
  {
    Simulation cal(m, RunOptions{"", true, false, 0});
    const auto t0 = std::chrono::steady_clock::now();
    int steps = 0;
    double wall = 0;
    while (steps < 20 && wall < 0.5 && cal.step()) {
      ++steps;
      wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    if (steps > 0) {
      const double per_step = wall / steps;
      out << "wall time  about " << fmt(per_step * std::ceil(d.end_time / dt), 3) << " s (";
      if (m.element_count() > 0)
        out << fmt(per_step * 1e6 / m.element_count(), 3) << " us per element-cycle";
      else
        out << fmt(per_step * 1e6, 3) << " us per step";
      out << " over " << steps << " calibration steps, " << tbb::info::default_concurrency()
          << " threads available)\n";
    }
  }
  out << "elements   " << m.element_count() << ", nodes " << m.state.size() << ", memory about "
      << fmt(bytes / 1048576.0, 3) << " MiB\n";
}

// Feeds the embedded plot script to Debian's python3 (the python3 on PATH may
// be another interpreter that cannot see python3-matplotlib).
bool plot_history(const std::string& dir, std::ostream& err) {
  const std::string cmd = "/usr/bin/python3 - '" + dir + "'";
  FILE* p = popen(cmd.c_str(), "w");
  if (!p) {
    err << "impact: --plot: cannot start /usr/bin/python3\n";
    return false;
  }
  std::fputs(kPlotScript, p);
  const int status = pclose(p);
  if (status != 0) {
    err << "impact: --plot: the plot script failed (is python3-matplotlib installed?)\n";
    return false;
  }
  return true;
}

}  // namespace

int cli_main(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err) {
  Args a;
  try {
    a = parse(argv);
  } catch (const std::invalid_argument& e) {
    err << "impact: " << e.what() << "\n" << kUsage;
    return 2;
  }
  if (a.help) {
    out << (a.command == "run" ? kRunHelp : a.command == "check" ? kCheckHelp : kUsage);
    if (a.command.empty()) out << "\n" << kRunHelp << "\n" << kCheckHelp;
    return 0;
  }
  if (a.command == "study") {
    err << "impact: study is not implemented yet\n";
    return 2;
  }
  const int threads = a.threads > 0 ? a.threads : tbb::info::default_concurrency();
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  std::unique_ptr<Simulation> sim;
  try {
    SceneDef def = load_scene(a.scene, a.sets);
    RunOptions opts;
    opts.out_dir = a.out;
    opts.quiet = a.quiet;
    opts.threads = threads;
    sim = std::make_unique<Simulation>(build_model(def), opts);
  } catch (const SceneError& e) {
    err << "impact: " << e.what() << "\n";
    return 2;
  }
  if (a.command == "check") {
    describe(*sim, out);
    return 0;
  }
  RunResult r;
  try {
    r = sim->run();
  } catch (const std::exception& e) {
    err << "impact: " << e.what() << "\n";
    return 4;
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
  }
  return 0;
}

}  // namespace impact
