// Penalty contact, the baseline (issue 3): on the same scene (the 1D bar on
// the rigid wall) the bi-potential contact keeps the element step, while the
// penalty step falls with the spring stiffness, as 1 / sqrt(scale) once the
// springs dominate (REFERENCES.md: dt <= 2 / sqrt(k / m); OpenRadioss
// measured the same law). Both numbers are printed.
#include <cmath>

#include "setup/build_model.hpp"
#include "verification_support.hpp"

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

// contact = false: the same bar without its contact pair (and the pair's
// probe), in free flight.
Steps run(const std::vector<std::string>& sets, std::string* status = nullptr,
          bool contact = true) {
  std::vector<std::string> all{"output.frames=0"};
  all.insert(all.end(), sets.begin(), sets.end());
  SceneDef def = load_scene(kBar, all);
  if (!contact) {
    def.contacts.clear();
    def.output.probes.clear();
  }
  Simulation sim(build_model(def), RunOptions{"", true, false, 1});
  Steps s;
  s.element = sim.element_check().dt_min;
  s.stable = sim.stable_step();
  double t0 = -1, t1 = -1;
  sim.on_step = [&](const Simulation& x) {
    s.max_energy_error = x.energies().max_abs_error;
    if (!x.model().contacts.empty() && x.model().contacts[0].normal_force > 0) {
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
  // The step the run starts from against its closed form: the bar's hex8
  // are 10 x 10 x 1 mm bricks, whose step length is exactly h = V / A_max =
  // 1 mm (element_kernel.hpp: L_S reproduces V / A_max on a rectangular
  // brick), and the bar at rest in its own frame (uniform velocity: no bulk
  // viscosity) has dt_e = h / c, c = sqrt(E / rho) at nu = 0. Tolerance 1e-9
  // of it: L_S's closed-form eigenvalue is an upper bound within 1e-10
  // (element_kernel.hpp), so the length is within 1e-10 below h.
  const double c = std::sqrt(70e9 / 2700), h = 1e-3;
  EXPECT_NEAR(bi.stable, h / c, 1e-9 * h / c);
  // Contact adds no limit: the struck bar takes as many steps as the same
  // bar in free flight (no contact pair), within one. Both without bulk
  // viscosity, whose linear term cuts the step by 6% whenever any element
  // has div v < 0, which a translating bar has at round-off level (measured:
  // 361 steps in free flight with it, 340 without), so that the comparison
  // would measure round-off. The one step: the struck bar's compressed
  // elements (strain v / c = 0.2% for 39 of the 60 us) have a step shorter
  // by about that strain, 0.45 of a step over the run (measured 341 against
  // 340). A contact that limited the step as the softest penalty spring
  // below does (0.976 of the element step) would take 8 steps more.
  const std::vector<std::string> no_q{"bulk_viscosity.linear=0", "bulk_viscosity.quadratic=0"};
  const Steps struck = run(no_q), free_flight = run(no_q, nullptr, false);
  std::printf("without bulk viscosity: bipotential %ld steps, free flight %ld steps\n",
              struck.steps, free_flight.steps);
  EXPECT_GE(struck.steps, free_flight.steps);
  EXPECT_LE(struck.steps, free_flight.steps + 1);
  double previous = bi.stable;
  std::vector<Steps> pen;
  for (const char* scale : {"0.1", "1", "3"}) {
    const Steps p =
        run({"contacts.0.method=penalty", std::string("contacts.0.penalty.scale=") + scale});
    std::printf(
        "penalty scale %5s: stable step %.4g s (%.3f of the element step), %ld steps, "
        "contact %.4g us\n",
        scale, p.stable, p.stable / p.element, p.steps, p.duration * 1e6);
    // No check that p.element == bi.element: the element pass at t = 0 does
    // not see the contact method (the same mesh at rest), so that equality
    // held by construction. What the springs do to the step is checked:
    // omega^2 = (2 / dt_e)^2 + k / m with k / m = 2 scale c^2 / h^2 on the
    // bar's end nodes (its 10 mm x 10 mm end on 1 mm elements: k = scale M A / 4
    // per corner node, m = rho A h / 8), so the step is 2 / sqrt(4 + 2 scale)
    // of the element step (0.976, 0.816, 0.632). Tolerance 0.5%: the bound
    // takes a node's whole area vector (Simulation's constructor), which on
    // a corner node includes its two side facets' shares, k larger by
    // sqrt(1 + 2 (1 mm / 10 mm)^2) = 1.00995, the step smaller by up to 0.3%
    // (at scale 3; measured 0.631).
    const double law = 2 / std::sqrt(4 + 2 * std::stod(scale));
    EXPECT_NEAR(p.stable / p.element, law, 0.005 * law) << scale;
    EXPECT_LT(p.stable, previous);  // stiffer springs, smaller step
    previous = p.stable;
    pen.push_back(p);
  }
  // At scale 3 the spring term has taken over (0.63 of the element step,
  // checked above) and the run takes 1.5x the steps.
  EXPECT_GT(pen[2].steps, 3 * bi.steps / 2);
  // A stiff enough penalty reproduces the contact duration 2L/c within 3%,
  // as the bi-potential does (scale 1 here, measured 39.49 us, +0.5%).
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
  std::printf("penalty scale    30: %s, max |energy error| %.3g\n", status.c_str(),
              stiff.max_energy_error);
  EXPECT_GT(stiff.max_energy_error, 0.01) << status;
  const Steps slow =
      run({"contacts.0.method=penalty", "contacts.0.penalty.scale=30", "time_step.cfl=0.5"});
  std::printf("penalty scale    30 at cfl 0.5: %ld steps, max |energy error| %.3g\n", slow.steps,
              slow.max_energy_error);
  EXPECT_LT(slow.max_energy_error, 0.005);
}

}  // namespace
}  // namespace impact
