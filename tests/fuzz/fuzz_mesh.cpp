// libFuzzer targets: the mesh readers (engine/mesh/), one build per format:
// FUZZ_SUFFIX is ".msh" (Gmsh 4.1), ".vtk" (legacy) or ".vtu" (XML).
// Seeds: tests/engine/mesh/data and demos/plate/plate.msh.
#include "fuzz_input.hpp"
#include "mesh/mesh_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = impact::fuzz::input_file(data, size, FUZZ_SUFFIX);
  const impact::SourceRef where{"fuzz.yaml", 1, "bodies.0.mesh.file"};
  impact::fuzz::expect_scene_error_only([&] { (void)impact::read_mesh_file(path, where); });
  return 0;
}
