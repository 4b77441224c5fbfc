// Every input the fuzz targets found (tests/fuzz/regressions/TARGET/) is
// replayed through the same loader in every build, the sanitizer pass
// included: each must end as a SceneError (file:line:key; exit 2 in the
// CLI), within the test's time, not as a hang, a crash or another
// exception. A regression list that is empty for a target passes for it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mesh/mesh_readers.hpp"
#include "scene/scene_loader.hpp"

namespace impact {
namespace {

namespace fs = std::filesystem;

const fs::path kRegressions = fs::path(IMPACT_SOURCE_DIR) / "tests/fuzz/regressions";

// Loads `file` as the target would (its bytes under the target's suffix).
void replay(const std::string& target, const fs::path& file) {
  const fs::path copy = fs::temp_directory_path() / ("impact_fuzz_replay." + target);
  fs::copy_file(file, copy, fs::copy_options::overwrite_existing);
  try {
    if (target == "scene")
      (void)load_scene(copy.string());
    else
      (void)read_mesh_file(copy.string(), SourceRef{"fuzz.yaml", 1, "bodies.0.mesh.file"});
    ADD_FAILURE() << file << ": loaded without an error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(copy.string()), std::string::npos)
        << file << ": the message does not name the file: " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << file << ": not a SceneError: " << e.what();
  }
  fs::remove(copy);
}

TEST(FuzzRegressions, EveryFindingIsABadInputError) {
  int replayed = 0;
  for (const char* target : {"scene", "msh", "vtk", "vtu"}) {
    const fs::path dir = kRegressions / target;
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      SCOPED_TRACE(e.path().string());
      replay(target, e.path());
      ++replayed;
    }
  }
  // The yaml-cpp hang at least (tests/fuzz/README.md): a missing folder
  // would otherwise pass with nothing replayed.
  EXPECT_GE(replayed, 1);
}

}  // namespace
}  // namespace impact
