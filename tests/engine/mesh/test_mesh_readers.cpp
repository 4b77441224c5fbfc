// Mesh files (engine/mesh/mesh_readers.cpp): Gmsh .msh 4.1 ASCII and binary (a
// hand-written file, the same mesh written here byte by byte, and files made
// by Gmsh 4.8), VTK .vtu and legacy .vtk written here with VTK; blocks, node
// groups, node renumbering, reorientation, body selection; bad inputs: unsupported
// element types, a missing file, truncated and corrupt files, a 2D mesh off
// z = 0, degenerate elements. tests/engine/mesh/data/README.md describes the files.
// Here: what the dispatch and the shared checks do; the formats in
// test_read_gmsh.cpp and test_read_vtk.cpp.
#include "mesh/readers_fixture.hpp"

namespace impact::readers_test {
namespace {

TEST_F(MeshReadersTest, MissingFileAndUnknownExtension) {
  const std::string missing = file("nowhere.msh");
  EXPECT_EQ(error_of([&] { read_mesh_file(missing, kWhere); }),
            kPrefix + missing + ": no such file");
  const std::string stl = write("bar.stl", "solid bar\n");
  EXPECT_EQ(error_of([&] { read_mesh_file(stl, kWhere); }),
            kPrefix + stl +
                ": unknown mesh file type '.stl'; expected .msh (Gmsh 4.1), .vtu (VTK XML) or .vtk "
                "(VTK legacy)");
}

// A 2D mesh: quads in the x-y plane; one node lifted off z = 0 is an error
// naming its tag; degenerate and collapsed elements are errors naming them.
TEST_F(MeshReadersTest, PlanarAndDegenerateChecks) {
  const auto quad_file = [&](const std::string& name, const std::string& coords,
                             const std::string& element) {
    return write(name,
                 "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n" +
                     coords + "$EndNodes\n$Elements\n1 1 1 1\n2 1 3 1\n" + element +
                     "\n$EndElements\n");
  };
  const MeshFile ok =
      read_mesh_file(quad_file("ok.msh", "0 0 0\n1 0 1e-12\n1 1 0\n0 1 -0\n", "5 1 2 3 4"), kWhere);
  EXPECT_EQ(ok.dimension, 2);
  ASSERT_EQ(ok.blocks.size(), 1u);
  EXPECT_EQ(ok.blocks[0].name, "");                      // no physical groups: one unnamed block
  for (const Vec3& x : ok.nodes) EXPECT_EQ(x.z(), 0.0);  // 1e-12 is round-off: snapped
  EXPECT_EQ(select_mesh(ok, ElementType::quad4, {}, kWhere).element_count(), 1);

  const std::string lifted =
      quad_file("lifted.msh", "0 0 0\n1 0 0\n1 1 0.25\n0 1 0\n", "5 1 2 3 4");
  EXPECT_EQ(error_of([&] { read_mesh_file(lifted, kWhere); }),
            kPrefix + lifted +
                ": Gmsh node 3 has z = 0.25: a 2D mesh (quad4, tri3) must lie in the x-y plane, "
                "z = 0 (tolerance 1e-09)");
  const std::string flat = quad_file("flat.msh", "0 0 0\n1 0 0\n2 0 0\n3 0 0\n", "5 1 2 3 4");
  EXPECT_EQ(
      error_of([&] { read_mesh_file(flat, kWhere); }),
      kPrefix + flat + ": Gmsh element 5 (quad4) is degenerate: zero Jacobian at its centroid");
  const std::string twice = quad_file("twice.msh", "0 0 0\n1 0 0\n1 1 0\n0 1 0\n", "5 1 2 3 1");
  EXPECT_EQ(
      error_of([&] { read_mesh_file(twice, kWhere); }),
      kPrefix + twice +
          ": Gmsh element 5 (quad4) uses Gmsh node 1 twice: collapsed elements are not supported");
}

}  // namespace
}  // namespace impact::readers_test
