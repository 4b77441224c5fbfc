// VTK .vtu and legacy .vtk (engine/mesh/read_vtk.cpp): blocks and groups,
// mixed cells and voxels, unsupported cells and bad files.
#include "mesh/readers_fixture.hpp"

namespace impact::readers_test {
namespace {

// --- VTK ------------------------------------------------------------------------

// The two-hex bar as a VTK grid: cells hex 0, hex 1 and the quad of the face
// x = 0; cell data `ids_name` (1, 2, 3), field data naming 1 "steel" (3D) and
// 3 "left" (2D), meshio's {name: [id, dim]}; id 2 has no name.
vtkNew<vtkUnstructuredGrid> two_hex_grid(const char* ids_name) {
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  for (int p = 0; p < 12; ++p) points->InsertNextPoint(grid_point(p).data());
  grid->SetPoints(points);
  for (int e = 0; e < 2; ++e) {
    vtkIdType c[8];
    for (int a = 0; a < 8; ++a) c[a] = kTwoHexConnectivity[8 * e + a];
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, c);
  }
  const vtkIdType face[4] = {0, 3, 9, 6};
  grid->InsertNextCell(VTK_QUAD, 4, face);
  vtkNew<vtkIntArray> ids;
  ids->SetName(ids_name);
  for (int v : {1, 2, 3}) ids->InsertNextValue(v);
  grid->GetCellData()->AddArray(ids);
  for (const auto& [name, id, dim] : {std::tuple{"steel", 1, 3}, std::tuple{"left", 3, 2}}) {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    a->InsertNextValue(id);
    a->InsertNextValue(dim);
    grid->GetFieldData()->AddArray(a);
  }
  return grid;
}

std::string write_vtu(vtkUnstructuredGrid* grid, const std::string& path) {
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName(path.c_str());
  w->SetInputData(grid);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();  // raw bytes: truncation cuts binary data
  EXPECT_EQ(w->Write(), 1);
  return path;
}

TEST_F(MeshReadersTest, VtuWithBlocksAndGroups) {
  const std::string path = write_vtu(two_hex_grid("block"), file("bar.vtu"));
  const MeshFile f = read_mesh_file(path, kWhere);
  EXPECT_EQ(f.dimension, 3);
  ASSERT_EQ(f.nodes.size(), 12u);
  for (int p = 0; p < 12; ++p) EXPECT_EQ(f.nodes[p], grid_point(p));
  ASSERT_EQ(f.blocks.size(), 2u);
  EXPECT_EQ(f.blocks[0].name, "steel");
  EXPECT_EQ(f.blocks[0].id, 1);
  EXPECT_EQ(f.blocks[1].name, "2");
  EXPECT_EQ(f.blocks[1].id, 2);
  EXPECT_EQ(f.blocks[1].file_tags, std::vector<std::int64_t>{1});
  const std::map<std::string, std::vector<int>> groups = {{"left", {0, 3, 6, 9}}};
  EXPECT_EQ(f.node_groups, groups);

  const Mesh all = select_mesh(f, ElementType::hex8, {}, kWhere);
  EXPECT_EQ(all.connectivity, kTwoHexConnectivity);
  const Mesh second = select_mesh(f, ElementType::hex8, {"2"}, kWhere);
  EXPECT_EQ(second.node_count(), 8);
  EXPECT_EQ(second.connectivity, (std::vector<int>{0, 1, 3, 2, 4, 5, 7, 6}));
  EXPECT_TRUE(second.node_groups.empty());  // "left" is on the first hex only: dropped

  // The same with Gmsh's array name, and no block array at all.
  const MeshFile g =
      read_mesh_file(write_vtu(two_hex_grid("gmsh:physical"), file("g.vtu")), kWhere);
  expect_same(f, g);
  const MeshFile none = read_mesh_file(write_vtu(two_hex_grid("other"), file("n.vtu")), kWhere);
  ASSERT_EQ(none.blocks.size(), 1u);
  EXPECT_EQ(none.blocks[0].name, "");
  EXPECT_EQ(none.blocks[0].element_count(), 2);
  EXPECT_TRUE(none.node_groups.empty());
}

// Legacy .vtk, hex and tet cells with CellEntityIds: two blocks; a voxel is
// read as a hex in VTK_HEXAHEDRON order.
TEST_F(MeshReadersTest, LegacyVtkMixedAndVoxel) {
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  for (int p = 0; p < 12; ++p) points->InsertNextPoint(grid_point(p).data());
  grid->SetPoints(points);
  const vtkIdType voxel[8] = {0, 1, 3, 4,
                              6, 7, 9, 10};  // lexicographic corners of cell x in [0, 1]
  grid->InsertNextCell(VTK_VOXEL, 8, voxel);
  const vtkIdType tet[4] = {1, 2, 4, 7};
  grid->InsertNextCell(VTK_TETRA, 4, tet);
  vtkNew<vtkIntArray> ids;
  ids->SetName("CellEntityIds");
  ids->InsertNextValue(4);
  ids->InsertNextValue(9);
  grid->GetCellData()->AddArray(ids);
  const std::string path = file("mixed.vtk");
  vtkNew<vtkUnstructuredGridWriter> w;
  w->SetFileName(path.c_str());
  w->SetInputData(grid);
  w->SetFileTypeToBinary();
  ASSERT_EQ(w->Write(), 1);

  const MeshFile f = read_mesh_file(path, kWhere);
  ASSERT_EQ(f.blocks.size(), 2u);
  EXPECT_EQ(f.blocks[0].name, "4");
  EXPECT_EQ(f.blocks[0].family, CellFamily::hex8);
  EXPECT_EQ(f.blocks[0].connectivity, (std::vector<int>{0, 1, 4, 3, 6, 7, 10, 9}));
  EXPECT_EQ(f.blocks[1].name, "9");
  EXPECT_EQ(f.blocks[1].family, CellFamily::tet4);
  EXPECT_DOUBLE_EQ(measure(f, f.blocks[1], 0), 1.0 / 6);
  EXPECT_NE(
      error_of([&] { select_mesh(f, ElementType::hex8, {}, kWhere); }).find("mix element families"),
      std::string::npos);
}

TEST_F(MeshReadersTest, VtkUnsupportedCellAndBadFiles) {
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  for (int p = 0; p < 12; ++p) points->InsertNextPoint(grid_point(p).data());
  grid->SetPoints(points);
  const vtkIdType wedge[6] = {0, 1, 3, 6, 7, 9};
  grid->InsertNextCell(VTK_WEDGE, 6, wedge);
  const std::string path = write_vtu(grid, file("wedge.vtu"));
  EXPECT_EQ(error_of([&] { read_mesh_file(path, kWhere); }),
            kPrefix + path +
                ": 1 cell of VTK type 13 (vtkWedge) is not supported; supported: hex8, quad4, "
                "tet4, tri3");

  const std::string full = slurp(write_vtu(two_hex_grid("block"), file("full.vtu")));
  for (const double cut : {0.0, 0.1, 0.5, 0.8, 0.95}) {
    const std::string cut_path =
        write("cut.vtu", full.substr(0, static_cast<std::size_t>(cut * full.size())));
    // "not a VTK XML UnstructuredGrid file (or a truncated one)" at 0, else
    // "VTK cannot read it (truncated or corrupt file?): " and VTK's reason,
    // e.g. "Error parsing XML in stream at line 14, column 8, byte index 876:
    // unclosed token"; nothing printed by VTK itself.
    const std::string msg = error_of([&] { read_mesh_file(cut_path, kWhere); });
    EXPECT_EQ(
        msg.rfind(kPrefix + cut_path + (cut == 0 ? ": not a VTK XML" : ": VTK cannot read it"), 0),
        0u)
        << msg;
  }
  const std::string text = write("text.vtu", "hello\n");
  EXPECT_EQ(error_of([&] { read_mesh_file(text, kWhere); }),
            kPrefix + text + ": not a VTK XML UnstructuredGrid file (or a truncated one)");
  const std::string legacy = write("text.vtk", "hello\n");
  EXPECT_EQ(error_of([&] { read_mesh_file(legacy, kWhere); }),
            kPrefix + legacy + ": not a legacy VTK unstructured grid (DATASET UNSTRUCTURED_GRID)");

  // A legacy binary file cut short anywhere past its header.
  vtkNew<vtkUnstructuredGridWriter> w;
  const std::string vtk = file("full.vtk");
  w->SetFileName(vtk.c_str());
  w->SetInputData(two_hex_grid("block"));
  w->SetFileTypeToBinary();
  ASSERT_EQ(w->Write(), 1);
  const std::string whole = slurp(vtk);
  for (const double cut : {0.3, 0.5, 0.8, 0.95}) {
    const std::string cut_path =
        write("cut.vtk", whole.substr(0, static_cast<std::size_t>(cut * whole.size())));
    EXPECT_THROW(read_mesh_file(cut_path, kWhere), SceneError) << cut;
  }
}

}  // namespace
// A legacy .vtk cut inside its points: VTK's reader warns through its
// output window and vtkLogger, which printed a raw coloured line on stderr
// beside our message (issue 14, defect 12). Now stderr stays empty (VTK
// reads in a child process whose logger is silent, read_vtk.cpp).
TEST_F(MeshReadersTest, VtkSaysNothingOnStderr) {
  const std::string path = write("cut.vtk",
                                 "# vtk DataFile Version 3.0\ncut\nASCII\nDATASET "
                                 "UNSTRUCTURED_GRID\nPOINTS 8 double\n0 0 0\n1 0 0\n1 1 0\n");
  ::testing::internal::CaptureStderr();
  const std::string message = error_of([&] { read_mesh_file(path, kWhere); });
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed, "");
  EXPECT_EQ(message, kPrefix + path + ": the file holds no cells");
}

}  // namespace impact::readers_test
