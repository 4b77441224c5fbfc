// Penalty contact, the baseline (issue 3): on the same scene (the 1D bar on
// the rigid wall) the bi-potential contact keeps the element step, while the
// penalty step falls with the spring stiffness, as 1 / sqrt(scale) once the
// springs dominate (REFERENCES.md: dt <= 2 / sqrt(k / m); OpenRadioss
// measured the same law). Both numbers are printed. With them, the stops
// the energy balance cannot see, since what trips them is one of its terms:
// contact that creates energy, an internal energy below zero.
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
Steps run(const std::vector<std::string>& sets, std::string* status = nullptr, bool contact = true,
          double* contact_work = nullptr) {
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
  if (contact_work) *contact_work = r.energies.contact_work;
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
  // bar, REFERENCES.md), at scale 30:
  // - at the bi-potential's own step (1.66e-7 s, fixed, allow_unstable) the
  //   springs have omega dt = 0.9 sqrt(4 + 2 scale) = 7 > 2: central
  //   difference diverges and the run stops as unstable;
  // - at its own stable step (cfl 0.9, which folds the springs in) the
  //   integration is stable (omega dt <= 1.8) and the balance holds, but
  //   the stiff springs chatter: a node caught deep in at one step is
  //   pushed out at the next, and the contact gives the bar energy it never
  //   took (contact work -0.156 J of 1.35 J by step 66): stopped by the
  //   check that contact creates no energy (Simulation::check_stability);
  // - at cfl 0.5 it completes: balance within 0.5% (measured 4.7e-6),
  //   contact work -0.0095 J (-0.7%), bound -2% of the impact's 1.35 J.
  // (With the kinetic energy of the interpolated v^n the cfl 0.9 run showed
  // balance spikes of 3-15% instead, the m |dv|^2 / 8 of the springs'
  // impulses: account_energy.cpp.)
  std::string status;
  const Steps at_element_step = run({"contacts.0.method=penalty", "contacts.0.penalty.scale=30",
                                     "time_step={fixed: 1.66e-7, allow_unstable: true}"},
                                    &status);
  std::printf("penalty scale    30 at the bi-potential's step: %s after %ld steps\n",
              status.c_str(), at_element_step.steps);
  EXPECT_EQ(status.rfind("unstable", 0), 0u) << status;
  const Steps stiff = run({"contacts.0.method=penalty", "contacts.0.penalty.scale=30"}, &status);
  std::printf("penalty scale    30 at cfl 0.9: %s after %ld steps\n", status.c_str(), stiff.steps);
  EXPECT_NE(status.find("contact created energy"), std::string::npos) << status;
  double contact_work = 0;
  const Steps slow =
      run({"contacts.0.method=penalty", "contacts.0.penalty.scale=30", "time_step.cfl=0.5"},
          nullptr, true, &contact_work);
  std::printf(
      "penalty scale    30 at cfl 0.5: %ld steps, max |energy error| %.3g, contact work "
      "%.4g J\n",
      slow.steps, slow.max_energy_error, contact_work);
  EXPECT_LT(slow.max_energy_error, 0.005);
  EXPECT_GT(contact_work, -0.02 * 1.35);
}

// A rubber block pressed and sheared on a plane in one-point hex8 with the
// stiffness hourglass control (demos/seeds/rubber_block.yaml as it was
// until 2026-12-21): once its bottom slips, the hourglass modes grow and
// the elements' internal energy falls below zero, while the balance,
// whose terms they both are, stays within 1e-3. The run stops (exit 3)
// when internal < -10% of the largest energy, as the balance's bound:
// measured at t = 59.1 ms, internal -1.99 mJ against 19.6 mJ. The same
// block fully integrated (hex8_full, the demo now) completes: the rubber
// study's 8 runs (demos/seeds/rubber/study.csv).
TEST(StabilityStops, InternalEnergyBelowZeroIsUnstable) {
  double t_stop = 0;
  const RunResult r = test::run_scene("rubber_hourglass", R"(
end_time: 0.073
materials:
  mooney: {model: mooney_rivlin, density: 1100, c10: 0.1863e6, c01: 0.00979e6, bulk: 20.0e6}
bodies:
  - name: block
    type: deformable
    material: mooney
    mesh: {generate: box, size: [0.01, 0.01, 0.005], cells: [10, 10, 5], origin: [-0.005, -0.005, 0]}
    element: hex8
    hourglass: {model: stiffness, coefficient: 0.05}
  - name: ground
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
contacts:
  - {pair: [block, ground], method: bipotential, friction: 0.5}
boundary_conditions:
  - nodes: {body: block, box: [[-1, -1, 0.005], [1, 1, 1]]}
    motion:
      table: [[0, 0, 0, 0], [1.0e-3, 0, 0, -0.05], [1.0e-2, 0, 0, -0.05], [1.1e-2, 0, 0, 0],
              [1.2e-2, 0, 0, 0], [1.3e-2, 0.05, 0, 0]]
output: {frames: 0}
)", {},
                                      [&](const Simulation& s) { t_stop = s.times().t; });
  std::printf("rubber block, one-point hex8 with stiffness hourglass: %s at %.4g s: %s\n",
              r.status.c_str(), t_stop, r.diagnostic.c_str());
  EXPECT_EQ(r.status, "unstable");
  EXPECT_NE(r.diagnostic.find("the internal energy fell below zero"), std::string::npos)
      << r.diagnostic;
  // After the slip (the shear starts at 12 ms; the bottom lets go near
  // 45 ms) and before the end.
  EXPECT_GT(t_stop, 0.045);
  EXPECT_LT(t_stop, 0.073);
}

}  // namespace
}  // namespace impact
