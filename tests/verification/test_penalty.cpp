// Penalty contact, the baseline (issue 3): on the same scene (the 1D bar on
// the rigid wall) the bi-potential contact keeps the element step, while the
// penalty step falls with the spring stiffness, as 1 / sqrt(scale) once the
// springs dominate (REFERENCES.md: dt <= 2 / sqrt(k / m); OpenRadioss
// measured the same law). Both numbers are printed.
#include <cmath>

#include "verification_support.hpp"
#include "setup/build_model.hpp"

namespace impact {
namespace {

#ifndef IMPACT_SOURCE_DIR
#error "IMPACT_SOURCE_DIR must be defined"
#endif

// The bar demo itself (demos/bar/bar.yaml: 100 hex8, 1e-7 m above the wall).
const std::string kBar = std::string(IMPACT_SOURCE_DIR) + "/demos/bar/bar.yaml";

struct Steps {
  double element = 0, stable = 0;  // at t = 0
  long steps = 0;
  double duration = 0;
  double max_energy_error = 0;
};

Steps run(const std::vector<std::string>& sets, std::string* status = nullptr) {
  std::vector<std::string> all{"output.frames=0"};
  all.insert(all.end(), sets.begin(), sets.end());
  const SceneDef def = load_scene(kBar, all);
  Simulation sim(build_model(def), RunOptions{"", true, false, 1});
  Steps s;
  s.element = sim.element_check().dt_min;
  s.stable = sim.stable_step();
  double t0 = -1, t1 = -1;
  sim.on_step = [&](const Simulation& x) {
    s.max_energy_error = x.energies().max_abs_error;
    if (x.model().contacts[0].normal_force > 0) {
      if (t0 < 0) t0 = x.times().t;
      t1 = x.times().t;
    }
  };
  const RunResult r = sim.run();
  if (status)
    *status = r.status + (r.diagnostic.empty() ? "" : ": " + r.diagnostic);
  else
    EXPECT_EQ(r.status, "completed") << r.diagnostic;
  s.steps = r.steps;
  s.duration = t1 - t0;
  return s;
}

TEST(Penalty, StepShrinksWithStiffnessWhileBipotentialKeepsTheElementStep) {
  const Steps bi = run({});
  std::printf("bipotential: element step %.4g s, stable step %.4g s, %ld steps\n", bi.element,
              bi.stable, bi.steps);
  EXPECT_EQ(bi.stable, bi.element);  // contact adds no limit: exactly the element step
  double previous = bi.stable;
  std::vector<Steps> pen;
  for (const char* scale : {"0.1", "1", "3"}) {
    const Steps p = run({"contacts.0.method=penalty", std::string("contacts.0.penalty.scale=") + scale});
    std::printf("penalty scale %5s: stable step %.4g s (%.3f of the element step), %ld steps, "
                "contact %.4g us\n",
                scale, p.stable, p.stable / p.element, p.steps, p.duration * 1e6);
    EXPECT_EQ(p.element, bi.element);  // the same elements
    EXPECT_LT(p.stable, previous);     // stiffer springs, smaller step
    previous = p.stable;
    pen.push_back(p);
  }
  // The spring term k / m takes over: omega^2 = (2 / dt_e)^2 + k / m with
  // k / m = 2 scale c^2 / h^2 on the bar's end nodes (its 10 mm x 10 mm end
  // on 1 mm elements: k = scale M A / 4 per corner node, m = rho A h / 8),
  // so at scale 3 the step is 2 / sqrt(4 + 6) = 0.63 of the element step
  // (measured 0.63) and the run takes 1.5x the steps.
  EXPECT_NEAR(pen[2].stable / bi.element, 2 / std::sqrt(10.0), 0.01);
  EXPECT_GT(pen[2].steps, 3 * bi.steps / 2);
  // A stiff enough penalty reproduces the contact duration 2L/c within 3%,
  // as the bi-potential does (scale 1 here, measured 39.49 us, +0.5%).
  const double c = std::sqrt(70e9 / 2700);
  EXPECT_NEAR(pen[1].duration, 2 * 0.1 / c, 0.03 * 2 * 0.1 / c);
  // Where this baseline fails (OpenRadioss failed at scale 100 on the Taylor
  // bar, REFERENCES.md): with the springs dominating, the step bound holds
  // but at cfl 0.9 the springs ring at omega dt ~ 1.8 and the energy
  // balance breaks: measured max |energy error| 0.17% at scale 3, then
  // spikes of 3-15% at scales 10, 30, 100 (the run stops when one passes
  // 10%, which one is chaotic under 1e-10 changes of dt). Asserted: above
  // 1% at scale 30 (stopped or not), and below 0.5% at cfl 0.5 (measured
  // 0.12%).
  std::string status;
  const Steps stiff = run({"contacts.0.method=penalty", "contacts.0.penalty.scale=30"}, &status);
  std::printf("penalty scale    30: %s, max |energy error| %.3g\n", status.c_str(), stiff.max_energy_error);
  EXPECT_GT(stiff.max_energy_error, 0.01) << status;
  const Steps slow = run({"contacts.0.method=penalty", "contacts.0.penalty.scale=30", "time_step.cfl=0.5"});
  std::printf("penalty scale    30 at cfl 0.5: %ld steps, max |energy error| %.3g\n", slow.steps,
              slow.max_energy_error);
  EXPECT_LT(slow.max_energy_error, 0.005);
}

}  // namespace
}  // namespace impact
