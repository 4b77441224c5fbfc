// libFuzzer target: the YAML scene loader (engine/scene/), inputs as scene
// files. Seeds: the demos' scenes (tests/fuzz/README.md).
#include "fuzz_input.hpp"
#include "scene/scene_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = impact::fuzz::input_file(data, size, ".yaml");
  impact::fuzz::expect_scene_error_only([&] { (void)impact::load_scene(path); });
  return 0;
}
