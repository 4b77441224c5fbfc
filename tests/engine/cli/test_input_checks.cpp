// The input checks of issue 14 that the reliability tests do not cover
// (defects 3, 9, 10 and 12's leftovers), through cli_main() in process: a
// bad input is exit 2 with FILE:LINE: KEY and the accepted range or the
// reason, and nothing written. Each test failed before its fix (the comment
// above it says how).
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "cli/cli_fixture.hpp"

namespace impact {
namespace {

using namespace cli_test;  // the fixture is this file's vocabulary

// kBase with a rigid ball (its own body, no contact) for the radius cases.
const std::string kWithBall = replaced(kBase, "  - name: wall\n",
                                       "  - name: ball\n"
                                       "    type: rigid\n"
                                       "    material: al\n"
                                       "    shape:\n"
                                       "      sphere:\n"
                                       "        center: [0.5, 0, 0.5]\n"
                                       "        radius: 0.01\n"
                                       "  - name: wall\n");

// The bad-input contract for `scene`: exit 2 at the line holding `needle`
// and at `key`, with `message` in the text, nothing written.
void expect_refused(const std::string& scene, const std::string& needle, const std::string& key,
                    const std::string& message) {
  BadRun b;
  run_bad(b, scene);
  EXPECT_BAD_INPUT(b, located(b, line_with(scene, needle), key) + " " + message);
}

// ---------------------------------------- defect 9: physical ranges at load

// The cases of the issue. Before the fix the radii, the gravity and the
// hourglass coefficient were accepted and the run ended "unstable at step 0"
// (exit 3, files written); the density and young ended in "bad.yaml: no
// element gives a stable step", without line or key.
TEST(CliRanges, BallRadius) {
  expect_refused(replaced(kWithBall, "radius: 0.01", "radius: 1.0e-300"), "radius: 1.0e-300",
                 "bodies.1.shape.sphere.radius",
                 "must be in [1e-09, 1e+06] m (from 1 nm to 1000 km), got 1.0e-300");
  expect_refused(replaced(kWithBall, "radius: 0.01", "radius: 1.0e200"), "radius: 1.0e200",
                 "bodies.1.shape.sphere.radius",
                 "must be in [1e-09, 1e+06] m (from 1 nm to 1000 km), got 1.0e200");
}

// The magnitude is computed without overflow (a plain norm of 1e300 is inf).
TEST(CliRanges, Gravity) {
  expect_refused(replaced(kBase, "output:\n", "gravity: [0, 0, -1.0e300]\noutput:\n"),
                 "gravity:", "gravity",
                 "magnitude must be in [0, 1e+08] m/s^2 (up to 1e7 g), got 1e+300");
}

TEST(CliRanges, HourglassCoefficient) {
  expect_refused(
      replaced(kBase, "    element: hex8\n",
               "    element: hex8\n    hourglass: {model: viscous, coefficient: 1.0e10}\n"),
      "coefficient: 1.0e10", "bodies.0.hourglass.coefficient",
      "must be in [0, 1] (0.05 to 0.15 in practice; above 1 unstable), got 1.0e10");
}

TEST(CliRanges, DensityAndYoung) {
  expect_refused(replaced(kBase, "density: 2700", "density: 4.9e-324"),
                 "density:", "materials.al.density",
                 "must be in [0.001, 1e+08] kg/m^3 (from below any gas to 1e8), got 4.9e-324");
  expect_refused(
      replaced(kBase, "young: 70.0e9", "young: 1.0e308"), "young:", "materials.al.young",
      "must be in [1, 1e+13] Pa (from 1 Pa to ten times diamond's modulus), got 1.0e308");
}

// A velocity of 1e300 m/s (each component finite) and a yield stress above
// young. Before the fix: accepted (the velocity gave a non-finite energy at
// step 0, exit 3; the yield ran as an elastic bar).
TEST(CliRanges, VelocityAndYieldAboveYoung) {
  expect_refused(
      replaced(kBase, "initial_velocity: [0, 0, -10.0]", "initial_velocity: [0, 0, -1.0e300]"),
      "initial_velocity:", "bodies.0.initial_velocity",
      "magnitude must be in [0, 100000] m/s (up to 100 km/s, above meteoroid impacts), "
      "got 1e+300");
  const std::string j2 =
      replaced(kBase, "    model: elastic\n", "    model: j2_plasticity\n    yield: 1.0e11\n");
  expect_refused(j2, "yield:", "materials.al.yield",
                 "must be at most young (7e+10 Pa; a yield strain above 1 is not a solid's), got "
                 "1.0e11");
}

// The bounds themselves are accepted (closed ranges): the control that the
// check is a range and not a refusal of everything unusual.
TEST(CliRanges, BoundsAreAccepted) {
  BadRun b;
  std::string scene =
      replaced(kBase, "    element: hex8\n",
               "    element: hex8\n    hourglass: {model: viscous, coefficient: 1}\n");
  scene = replaced(scene, "output:\n", "gravity: [0, 0, -1.0e8]\noutput:\n");
  run_bad(b, scene, {"--set", "end_time=1e-7"});
  EXPECT_EQ(b.r.code, 0) << b.r.err;
}

}  // namespace
}  // namespace impact
