// Gmsh .msh 4.1 (engine/mesh/read_gmsh.cpp): ASCII and binary, files written
// by Gmsh, reorientation, mixed blocks, unsupported types, truncated and
// corrupt files. tests/engine/mesh/data/README.md describes the files.
#include "mesh/readers_fixture.hpp"

namespace impact::readers_test {
namespace {

TEST_F(MeshReadersTest, AsciiMsh41HandWritten) {
  const MeshFile f = read_mesh_file(data("two_hex.msh"), kWhere);
  expect_two_hex(f);
  const Mesh m = select_mesh(f, ElementType::hex8, {}, kWhere);
  EXPECT_EQ(m.type, ElementType::hex8);
  EXPECT_EQ(m.node_count(), 12);
  EXPECT_EQ(m.connectivity, kTwoHexConnectivity);
  EXPECT_EQ(m.node_groups, f.node_groups);
  for (int e = 0; e < 2; ++e) EXPECT_DOUBLE_EQ(measure(f, f.blocks[0], e), 1.0);
  EXPECT_EQ(select_mesh(f, ElementType::hex8, {"bar"}, kWhere).connectivity, m.connectivity);
}

TEST_F(MeshReadersTest, BinaryMsh41MatchesAscii) {
  const MeshFile ascii = read_mesh_file(data("two_hex.msh"), kWhere);
  for (const int size_bytes : {8, 4}) {
    SCOPED_TRACE(size_bytes);
    const std::string path = write("two_hex_bin.msh", two_hex_binary(size_bytes));
    const MeshFile bin = read_mesh_file(path, kWhere);
    expect_two_hex(bin);
    expect_same(ascii, bin);
  }
}

// Files written by Gmsh 4.8 (data/gmsh_box.geo): the same extruded bar, ASCII
// and binary, agree node for node, and Gmsh's hexahedron order is VTK's (unit
// volumes, none reoriented).
TEST_F(MeshReadersTest, GmshWrittenAsciiAndBinaryAgree) {
  const MeshFile a = read_mesh_file(data("gmsh_box.msh"), kWhere);
  const MeshFile b = read_mesh_file(data("gmsh_box_bin.msh"), kWhere);
  expect_same(a, b);
  ASSERT_EQ(a.blocks.size(), 1u);
  EXPECT_EQ(a.blocks[0].name, "bar");
  EXPECT_EQ(a.blocks[0].element_count(), 2);
  EXPECT_TRUE(a.blocks[0].reoriented.empty());
  for (int e = 0; e < 2; ++e) EXPECT_DOUBLE_EQ(measure(a, a.blocks[0], e), 1.0);
  ASSERT_EQ(a.node_groups.count("bottom"), 1u);
  EXPECT_EQ(a.node_groups.at("bottom").size(), 6u);
  for (int n : a.node_groups.at("bottom")) EXPECT_EQ(a.nodes[n].z(), 0.0);
}

// A plate whose curve loop is clockwise: Gmsh writes clockwise quads, the
// reader mirrors them (positive area) and says which; $Periodic is skipped.
TEST_F(MeshReadersTest, GmshClockwisePlateIsReoriented) {
  const MeshFile f = read_mesh_file(data("gmsh_plate_cw.msh"), kWhere);
  expect_same(f, read_mesh_file(data("gmsh_plate_cw_bin.msh"), kWhere));
  EXPECT_EQ(f.dimension, 2);
  ASSERT_EQ(f.blocks.size(), 1u);
  const MeshBlock& b = f.blocks[0];
  EXPECT_EQ(b.name, "plate");
  EXPECT_EQ(b.family, CellFamily::quad4);
  EXPECT_EQ(b.reoriented, (std::vector<int>{0, 1}));
  // Gmsh placed the middle nodes at x = 1 +- 4e-12: areas 1 to 1e-11.
  for (int e = 0; e < 2; ++e) EXPECT_NEAR(measure(f, b, e), 1.0, 1e-11);
  for (const Vec3& x : f.nodes) EXPECT_EQ(x.z(), 0.0);
  ASSERT_EQ(f.node_groups.size(), 2u);
  for (int n : f.node_groups.at("left")) EXPECT_EQ(f.nodes[n].x(), 0.0);
  for (int n : f.node_groups.at("right")) EXPECT_EQ(f.nodes[n].x(), 2.0);
  EXPECT_EQ(f.node_groups.at("left").size(), 2u);

  const Mesh m = select_mesh(f, ElementType::quad4, {}, kWhere);
  EXPECT_EQ(m.element_count(), 2);
  EXPECT_EQ(m.node_count(), 6);
  EXPECT_EQ(error_of([&] { select_mesh(f, ElementType::hex8, {}, kWhere); }),
            kPrefix + f.path + ": the file holds quad4 elements but the body's element is hex8; " +
                "the file has 'plate' (quad4, 2 elements)");
}

TEST_F(MeshReadersTest, MixedHexTetGivesTwoBlocks) {
  const MeshFile f = read_mesh_file(data("mixed.msh"), kWhere);
  ASSERT_EQ(f.blocks.size(), 2u);
  EXPECT_EQ(f.blocks[0].name, "steel");
  EXPECT_EQ(f.blocks[0].family, CellFamily::hex8);
  EXPECT_EQ(f.blocks[0].element_count(), 1);
  EXPECT_EQ(f.blocks[1].name, "rubber");
  EXPECT_EQ(f.blocks[1].family, CellFamily::tet4);
  EXPECT_EQ(f.blocks[1].element_count(), 2);
  EXPECT_EQ(f.blocks[1].reoriented, std::vector<int>{1});  // the second tet is written inside out
  for (int e = 0; e < 2; ++e) EXPECT_DOUBLE_EQ(measure(f, f.blocks[1], e), 1.0 / 6);
  EXPECT_EQ(describe_blocks(f), "'steel' (hex8, 1 element), 'rubber' (tet4, 2 elements)");

  EXPECT_EQ(error_of([&] { select_mesh(f, ElementType::hex8, {}, kWhere); }),
            kPrefix + f.path +
                ": the file mix element families: 'steel' (hex8, 1 element), 'rubber' (tet4, 2 "
                "elements); a body has one family (hex8 here): choose its blocks");
  const Mesh steel = select_mesh(f, ElementType::hex8, {"steel"}, kWhere);
  EXPECT_EQ(steel.element_count(), 1);
  EXPECT_EQ(steel.node_count(), 8);  // nodes 9 and 10 are the tets' only
  EXPECT_EQ(steel.connectivity, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(
      error_of([&] { select_mesh(f, ElementType::hex8, {"rubber"}, kWhere); }),
      kPrefix + f.path +
          ": the blocks chosen hold tet4 elements but the body's "
          "element is hex8; the file has 'steel' (hex8, 1 element), 'rubber' (tet4, 2 elements)");
  EXPECT_EQ(error_of([&] { select_mesh(f, ElementType::hex8, {"lead"}, kWhere); }),
            kPrefix + f.path + ": no block named 'lead'; the file has 'steel' (hex8, 1 element), " +
                "'rubber' (tet4, 2 elements)");
}

TEST_F(MeshReadersTest, UnsupportedElementTypesNamedWithCount) {
  const std::string wedge = data("gmsh_wedge.msh");
  EXPECT_EQ(error_of([&] { read_mesh_file(wedge, kWhere); }),
            kPrefix + wedge +
                ": 8 elements of Gmsh type 6 (6-node prism) are not supported; supported: hex8, "
                "quad4, tet4, tri3");
  const std::string order2 = data("gmsh_box_order2.msh");
  EXPECT_EQ(error_of([&] { read_mesh_file(order2, kWhere); }),
            kPrefix + order2 +
                ": 2 elements of Gmsh type 12 (27-node hexahedron, 2nd order) are not supported; "
                "supported: hex8, quad4, tet4, tri3");
}

// Every prefix of the file short of its last $End line is an error (a
// SceneError, never a crash or an allocation of a corrupt count).
TEST_F(MeshReadersTest, TruncatedMshIsAnError) {
  for (const bool binary : {false, true}) {
    SCOPED_TRACE(binary ? "binary" : "ascii");
    const std::string full = binary ? two_hex_binary(8) : slurp(data("two_hex.msh"));
    const std::size_t complete = full.rfind("$EndNodeData") + std::strlen("$EndNodeData");
    // Cut just after $EndElements (and its line end) the file is complete:
    // $NodeData is optional.
    const std::size_t elements_end = full.find("$EndElements") + std::strlen("$EndElements");
    for (std::size_t n = 0; n < complete; ++n) {
      if (n == elements_end || n == elements_end + 1) {
        EXPECT_NO_THROW(read_mesh_file(write("cut.msh", full.substr(0, n)), kWhere));
        continue;
      }
      const std::string path = write("cut.msh", full.substr(0, n));
      EXPECT_THROW(read_mesh_file(path, kWhere), SceneError) << n << " bytes";
    }
    const std::string path = write("cut.msh", full.substr(0, full.find("$EndNodes") - 30));
    const std::string msg = error_of([&] { read_mesh_file(path, kWhere); });
    EXPECT_NE(msg.find("truncated file?"), std::string::npos) << msg;
  }
  // ASCII errors name the line: here the last node coordinate line, cut off.
  const std::string ascii = slurp(data("two_hex.msh"));
  const std::string path = write("cut.msh", ascii.substr(0, ascii.find("0 1 1\n1 1 1") + 6));
  EXPECT_EQ(
      error_of([&] { read_mesh_file(path, kWhere); }),
      kPrefix + path + ":43: unexpected end of file, expected a node coordinate (truncated file?)");
}

TEST_F(MeshReadersTest, CorruptCountsAreErrorsNotAllocations) {
  std::string bin = two_hex_binary(8);
  // $Nodes' total node count (second size_t after the section name) set to 2^40.
  const std::size_t at = bin.find("$Nodes\n") + 7 + 8;
  const std::uint64_t huge = std::uint64_t{1} << 40;
  std::memcpy(&bin[at], &huge, 8);
  const std::string path = write("huge.msh", bin);
  const std::string msg = error_of([&] { read_mesh_file(path, kWhere); });
  EXPECT_NE(msg.find("1099511627776 nodes cannot fit in the rest of the file"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("(byte "), std::string::npos) << msg;
}

TEST_F(MeshReadersTest, MshFormatErrors) {
  const std::string v22 = write("old.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n");
  EXPECT_EQ(error_of([&] { read_mesh_file(v22, kWhere); }),
            kPrefix + v22 +
                ":2: Gmsh MSH version 2.2 is not supported: save the mesh as MSH 4.1 (gmsh -format "
                "msh41, or Mesh.MshFileVersion = 4.1)");
  const std::string text = write("text.msh", "hello\n");
  EXPECT_NE(error_of([&] { read_mesh_file(text, kWhere); }).find("expected a section ($Name)"),
            std::string::npos);
  const std::string parts =
      write("parts.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PartitionedEntities\n");
  EXPECT_EQ(error_of([&] { read_mesh_file(parts, kWhere); }),
            kPrefix + parts +
                ":4: partitioned Gmsh meshes are not supported: save the mesh unpartitioned");
  const std::string empty = write("empty.msh", "");
  EXPECT_EQ(error_of([&] { read_mesh_file(empty, kWhere); }),
            kPrefix + empty + ":1: the file is empty");

  std::string s = slurp(data("two_hex.msh"));
  s.replace(s.find("30 7 37 97 67"), 13, "30 7 37 99 67");
  const std::string undefined = write("undefined.msh", s);
  EXPECT_EQ(error_of([&] { read_mesh_file(undefined, kWhere); }),
            kPrefix + undefined + ": Gmsh element 30 uses node 99, which $Nodes does not define");

  s = slurp(data("two_hex.msh"));
  s.replace(s.find("0 1 1\n1 1 1"), 11, "0 1 1\n1 x 1");
  const std::string bad = write("bad.msh", s);
  EXPECT_EQ(error_of([&] { read_mesh_file(bad, kWhere); }),
            kPrefix + bad + ":43: expected a node coordinate (a number), got 'x'");

  s = slurp(data("two_hex.msh"));
  s.replace(s.find("1 0 0 0 2 1 1 1 2 1 1"), 21, "1 0 0 0 2 1 1 2 2 1 1 1");
  s.replace(s.find("3 2 \"bar\""), 9, "3 2 \"bar\"\n3 1 \"rod\"");
  s.replace(s.find("$PhysicalNames\n3"), 16, "$PhysicalNames\n4");
  const std::string two_groups = write("two_groups.msh", s);
  EXPECT_EQ(
      error_of([&] { read_mesh_file(two_groups, kWhere); }),
      kPrefix + two_groups +
          ": entity 1 (dimension 3) is in 2 physical groups ('bar', 'rod'): each element must "
          "be in one block");
}

}  // namespace
}  // namespace impact::readers_test
