// What OutputWriter writes (engine/output/write_outputs.cpp): summary.json's
// exact text. history.csv and the frames are checked through whole runs
// (tests/engine/cli/test_cli.cpp, CliRun; test_frames_python.py).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "model/model.hpp"
#include "output/write_outputs.hpp"
#include "scene/scene_loader.hpp"
#include "setup/build_model.hpp"

namespace impact {
namespace {

const std::string kBarScene = std::string(IMPACT_SOURCE_DIR) + "/demos/bar/bar.yaml";

// The exact text of summary.json for a run result with every kind of value
// (output/write_outputs.cpp writes it with nlohmann-json). Pins the key order of SCENE.md, two-space indent,
// nested objects, number text (a text that reads back to the same double,
// "2.0" for whole numbers, an exponent below 1e-4 and from 1e15),
// null for NaN and infinity, the escapes of a title (quote, backslash,
// controls; "/" and UTF-8 as they are) and U+FFFD for a byte that is not
// UTF-8.
TEST(Summary, ExactTextOfEveryKindOfValue) {
  Model m = build_model(load_scene(kBarScene));  // 100 hex8, 404 nodes
  m.def.title = "a \"quoted\" title\\ with/slash\n\t\x01 \xc3\xa9 \xff";
  RunResult r;
  r.status = "unstable";
  r.diagnostic = "t = 1e-06 s: element 3 inverted";
  r.steps = 362;
  r.final_time = 6e-05;
  r.wall_seconds = 0;  // us_per_element_cycle 0 exactly
  r.threads = 2;
  r.energies.error = std::nan("");
  r.energies.max_abs_error = 1.0 / 3.0;
  r.dt_min = 1e-7;
  r.dt_max = 1.7675649108958682e-07;
  r.contact_max_sweeps = 1;
  r.contact_unconverged_steps = 0;
  r.energies.kinetic = 2.0;
  r.energies.internal = 0.1;
  r.energies.hourglass = 1e-4;  // the smallest written without an exponent
  r.energies.contact_work = 1e15;  // the smallest written with one
  r.energies.friction = std::numeric_limits<double>::infinity();
  r.energies.external = 123456.0;
  r.profile.seconds.fill(0.0);
  r.profile.seconds[0] = 0.25;
  std::string profile;
  for (int k = 0; k < StepProfile::kStages; ++k)
    profile.append(k ? ",\n" : "")
        .append("    \"")
        .append(StepProfile::kNames[k])
        .append(k ? "\": 0.0" : "\": 0.25");
  const std::string expected =
      "{\n"
      "  \"title\": \"a \\\"quoted\\\" title\\\\ with/slash\\n\\t\\u0001 \xc3\xa9 \xef\xbf\xbd\",\n"
      "  \"status\": \"unstable\",\n"
      "  \"diagnostic\": \"t = 1e-06 s: element 3 inverted\",\n"
      "  \"steps\": 362,\n"
      "  \"final_time\": 6e-05,\n"
      "  \"wall_seconds\": 0.0,\n"
      "  \"elements\": 100,\n"
      "  \"nodes\": 404,\n"
      "  \"threads\": 2,\n"
      "  \"us_per_element_cycle\": 0.0,\n"
      "  \"energy_error\": null,\n"
      "  \"max_abs_energy_error\": 0.3333333333333333,\n"
      "  \"dt_min\": 1e-07,\n"
      "  \"dt_max\": 1.7675649108958682e-07,\n"
      "  \"contact_max_sweeps\": 1,\n"
      "  \"contact_unconverged_steps\": 0,\n"
      "  \"energies\": {\n"
      "    \"kinetic\": 2.0,\n"
      "    \"internal\": 0.1,\n"
      "    \"hourglass\": 0.0001,\n"
      "    \"contact_work\": 1e+15,\n"
      "    \"friction_dissipation\": null,\n"
      "    \"external_work\": 123456.0\n"
      "  },\n"
      "  \"profile\": {\n" +
      profile +
      "\n"
      "  }\n"
      "}\n";
  EXPECT_EQ(summary_json(m, r), expected);

  // Without a diagnostic (a completed run) the key is left out.
  r.diagnostic.clear();
  EXPECT_EQ(summary_json(m, r).find("diagnostic"), std::string::npos);
}

}  // namespace
}  // namespace impact
