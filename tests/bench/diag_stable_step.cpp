// What sets the stable step of a run: after running a scene (default the
// issue-12 Taylor bar, demos/taylor_bar/taylor_3d.yaml at 15,552 hex8), the
// one-point hex8 elements with the smallest steps, and for each the factors
// of dt_e = L / (Q + sqrt(Q^2 + c^2)) (element_kernel.hpp): the bound length
// L_S against the face length V / A_max, the wave speed c against the
// elastic speed, the bulk-viscosity term Q. It also prints what the step
// would be with each factor removed, so that the figure says which factor
// costs what.
//
//   ./build/release/tests/bench/diag_stable_step [SCENE] [--set KEY=VALUE ...]
//
// Not a test; prints. Sets go to the scene as `impact run --set`.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "elements/element_kernel.hpp"
#include "elements/hex8.hpp"
#include "run/simulation.hpp"
#include "scene/scene_loader.hpp"
#include "setup/build_model.hpp"

#ifndef IMPACT_SOURCE_DIR
#error "IMPACT_SOURCE_DIR must be defined"
#endif

using namespace impact;

int main(int argc, char** argv) {
  std::string scene = std::string(IMPACT_SOURCE_DIR) + "/demos/taylor_bar/taylor_3d.yaml";
  std::vector<std::string> sets = {"bodies.0.mesh.cells.axial=81", "output.frames=0"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--set" && i + 1 < argc)
      sets.push_back(argv[++i]);
    else
      scene = a;
  }
  Simulation sim(build_model(load_scene(scene, sets)), RunOptions{"", true, false, 0});
  const RunResult r = sim.run();
  const Model& m = sim.model();
  std::printf("%s: %s, %ld steps, dt %.4g .. %.4g s\n", scene.c_str(), r.status.c_str(), r.steps,
              r.dt_min, r.dt_max);
  const double cl = m.def.bulk_viscosity.linear, cq = m.def.bulk_viscosity.quadratic;
  struct Row {
    double dt, LS, LA, c, c0, Q, ev;
    int e;
  };
  std::vector<Row> rows;
  for (const ElementBatch& b : m.batches) {
    if (b.rigid || b.type != ElementType::hex8 || b.points != 1) continue;
    const double c0 = materials::reference_wave_speed(m.materials[b.material]);
    for (int e = 0; e < b.size(); ++e) {
      double x[8], y[8], z[8], vx[8], vy[8], vz[8], d[24];
      for (int i = 0; i < 8; ++i) {
        const int n = b.conn[8 * e + i];
        x[i] = m.state.x[n].x(), y[i] = m.state.x[n].y(), z[i] = m.state.x[n].z();
        vx[i] = m.state.v[n].x(), vy[i] = m.state.v[n].y(), vz[i] = m.state.v[n].z();
      }
      const double V = hex8::volume_gradient(x, y, z, d, d + 8, d + 16);
      double div = 0;
      for (int i = 0; i < 8; ++i) div += vx[i] * d[i] + vy[i] * d[8 + i] + vz[i] * d[16 + i];
      const double ev = div / V;
      const double LS = kernel::stable_length_3d(d, d + 8, d + 16, 8, V, b.mass_factor[e]);
      const double LA = V / hex8::max_face_area(x, y, z);
      const double c = b.wave_speed[e];
      const double Q = ev < 0 ? cl * c + cq * LS * (-ev) : 0.0;
      rows.push_back({b.dt_element[e], LS, LA, c, c0, Q, ev, e});
    }
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.dt < b.dt; });
  std::printf("the 10 smallest element steps at the end (Q = C_l c + C_q L |div v| when "
              "compressing):\n");
  std::printf("%8s %11s %11s %11s %7s %9s %7s %11s\n", "element", "dt_e (s)", "L_S (m)",
              "V/A_max", "L_S/L_A", "c/c0", "Q/c", "div v (1/s)");
  for (std::size_t k = 0; k < std::min<std::size_t>(10, rows.size()); ++k) {
    const Row& w = rows[k];
    std::printf("%8d %11.4e %11.4e %11.4e %7.4f %9.5f %7.4f %11.3e\n", w.e, w.dt, w.LS, w.LA,
                w.LS / w.LA, w.c / w.c0, w.Q / w.c, w.ev);
  }
  // The smallest step over the mesh with one factor changed at a time.
  double with_la = 1e30, no_q = 1e30, elastic_c = 1e30;
  for (const Row& w : rows) {
    with_la = std::min(with_la, w.LA / (w.Q + std::sqrt(w.Q * w.Q + w.c * w.c)));
    no_q = std::min(no_q, w.LS / w.c);
    elastic_c = std::min(elastic_c, w.LS / (w.Q + std::sqrt(w.Q * w.Q + w.c0 * w.c0)));
  }
  const double now = rows.empty() ? 0 : rows.front().dt;
  std::printf("smallest element step %.4e s; with V / A_max instead of L_S %.4e (%+.1f%%), "
              "without bulk viscosity in the step %.4e (%+.1f%%), with the reference wave speed "
              "%.4e (%+.1f%%); the run's step is cfl %.2f times the smallest\n",
              now, with_la, 100 * (with_la / now - 1), no_q, 100 * (no_q / now - 1), elastic_c,
              100 * (elastic_c / now - 1), m.def.time_step.cfl);
  return 0;
}
