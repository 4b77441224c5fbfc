// Mesh generators (engine/mesh/mesh_generators.cpp): bad sizes, cells and
// families, and generators that do not exist.
#include "mesh/mesh_fixture.hpp"

namespace impact::mesh_test {
namespace {

// --- bad input ------------------------------------------------------------------

void expect_error(const MeshDef& def, ElementType type, const std::string& fragment) {
  try {
    generate_mesh(def, type);
    ADD_FAILURE() << "no error for " << def.generate << ", expected '" << fragment << "'";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scene.yaml:12"), std::string::npos) << what;
    EXPECT_NE(what.find("bodies.0.mesh"), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(MeshErrors, BadSizesCellsAndFamilies) {
  const ElementType hex = ElementType::hex8, quad = ElementType::quad4;
  expect_error(box_def(Vec3(0, 1, 1), {1, 1, 1}), hex, "size[0] (lx) must be a positive");
  expect_error(box_def(Vec3(1, -1, 1), {1, 1, 1}), hex, "size[1] (ly) must be a positive");
  expect_error(box_def(Vec3(1, 1, NAN), {1, 1, 1}), hex, "size[2] (lz) must be a positive");
  expect_error(box_def(Vec3(1, 1, 1), {1, 0, 1}), hex, "cells[1] (ny) must be >= 1");
  expect_error(box_def(Vec3(1, 1, 1), {1, 1, -3}), hex, "cells[2] (nz) must be >= 1");
  expect_error(box_def(Vec3(1, 1, 1), {1, 1, 1}), quad, "makes hex8 elements only");
  expect_error(box_def(Vec3(1, 1, 1), {2000, 2000, 2000}), hex, "too many cells");

  expect_error(rectangle_def(1, 0, 1, 1), quad, "size[1] (ly) must be a positive");
  expect_error(rectangle_def(1, 1, 0, 1), quad, "cells[0] (nx) must be >= 1");
  expect_error(rectangle_def(1, 1, 1, 1), hex, "makes quad4 elements only");

  expect_error(cylinder_def(0, 1, 2, 2), hex, "radius must be a positive");
  expect_error(cylinder_def(1, -1, 2, 2), hex, "length must be a positive");
  expect_error(cylinder_def(1, 1, 0, 2), hex, "cells.radial must be >= 1");
  expect_error(cylinder_def(1, 1, 2, 0), hex, "cells.axial must be >= 1");
  expect_error(cylinder_def(1, 1, 2, 2, 3), hex, "axis must be x, y or z");
  expect_error(cylinder_def(1, 1, 2, 2), quad, "makes hex8 elements only");

  expect_error(disc_def(-0.1, 2, false), quad, "radius must be a positive");
  expect_error(disc_def(1, 0, true), quad, "cells.radial must be >= 1");
  expect_error(disc_def(1, 2, false), hex, "makes quad4 elements only");

  expect_error(sphere_def(0, 2), hex, "radius must be a positive");
  expect_error(sphere_def(1, 0), hex, "cells.radial must be >= 1");
  expect_error(sphere_def(1, 2), quad, "makes hex8 elements only");
  expect_error(sphere_def(1, 100000), hex, "too many cells");

  MeshDef other = box_def(Vec3(1, 1, 1), {1, 1, 1});
  other.generate = "rod";
  expect_error(other, hex, "not available yet");
  other.generate = "torus";
  expect_error(other, hex, "unknown generator 'torus'");
}

}  // namespace
}  // namespace impact::mesh_test
