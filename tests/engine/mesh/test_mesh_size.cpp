// mesh/mesh_size.hpp: the counts a generator will make, known before it
// runs (the memory estimate refuses a model larger than memory from them),
// against the meshes the generators do make; and the counts a VTK file
// declares in its head.
#include <fstream>

#include "mesh/mesh_fixture.hpp"
#include "mesh/mesh_size.hpp"

namespace impact::mesh_test {
namespace {

// Exact: the generated_size formulas are the generators' own counts.
void expect_exact(const MeshDef& def, ElementType type) {
  const Mesh mesh = generate_mesh(def, type);
  const MeshSize s = generated_size(def, type);
  EXPECT_EQ(s.nodes, mesh.node_count()) << def.generate << " " << element_name(type);
  EXPECT_EQ(s.elements, mesh.element_count()) << def.generate << " " << element_name(type);
}

TEST(MeshSize, GeneratorCountsAreKnownBeforehand) {
  for (const auto& cells : {std::array<int, 3>{1, 1, 1}, {3, 4, 5}, {7, 2, 9}}) {
    expect_exact(box_def(Vec3(1, 2, 3), cells), ElementType::hex8);
    expect_exact(box_def(Vec3(1, 2, 3), cells), ElementType::tet4);
    expect_exact(rectangle_def(1, 2, cells[0], cells[2]), ElementType::quad4);
    expect_exact(rectangle_def(1, 2, cells[0], cells[2]), ElementType::tri3);
  }
  for (int nr : {1, 2, 3, 8, 13}) {
    expect_exact(cylinder_def(0.01, 0.1, nr, 5), ElementType::hex8);
    expect_exact(disc_def(0.01, nr, false), ElementType::quad4);
    expect_exact(sphere_def(0.01, nr), ElementType::hex8);
  }
}

// An upper bound where the generator drops a part (the half disc) or
// shares centres the estimate counts per hex (the tet4 sphere), and never
// more than twice the mesh: the estimate refuses by it.
TEST(MeshSize, UpperBoundsForTheHalfDiscAndTheTet4Sphere) {
  for (int nr : {1, 2, 5, 8}) {
    for (const auto& [def, type] : {std::pair{disc_def(0.01, nr, true), ElementType::quad4},
                                    std::pair{sphere_def(0.01, nr), ElementType::tet4}}) {
      const Mesh mesh = generate_mesh(def, type);
      const MeshSize s = generated_size(def, type);
      EXPECT_GE(s.nodes, mesh.node_count()) << def.generate << " " << nr;
      EXPECT_GE(s.elements, mesh.element_count()) << def.generate << " " << nr;
      EXPECT_LE(s.nodes, 2.0 * mesh.node_count()) << def.generate << " " << nr;
      EXPECT_LE(s.elements, 2.0 * mesh.element_count()) << def.generate << " " << nr;
    }
  }
}

TEST(MeshSize, DeclaredCountsOfVtkFiles) {
  const std::string dir = ::testing::TempDir();
  const std::string vtu = dir + "/declared.vtu", vtk = dir + "/declared.vtk";
  std::ofstream(vtu) << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\">\n"
                        "<UnstructuredGrid><Piece NumberOfCells=\"7\" NumberOfPoints=\"1e12\">\n"
                        "</Piece><Piece NumberOfPoints='5' NumberOfCells='3'></Piece>\n";
  std::ofstream(vtk) << "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                        "POINTS 12 double\n0 0 0\nCELLS 4 20\n";
  const auto a = declared_size(vtu);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->nodes, 1e12 + 5);  // the pieces' sum
  EXPECT_EQ(a->elements, 10);
  const auto b = declared_size(vtk);
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->nodes, 12);
  EXPECT_EQ(b->elements, 4);
  EXPECT_FALSE(declared_size(dir + "/no_such.vtu").has_value());
}

}  // namespace
}  // namespace impact::mesh_test
