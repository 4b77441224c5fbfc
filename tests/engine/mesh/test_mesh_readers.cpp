// Mesh files (engine/mesh_readers.cpp): Gmsh .msh 4.1 ASCII and binary (a
// hand-written file, the same mesh written here byte by byte, and files made
// by Gmsh 4.8), VTK .vtu and legacy .vtk written here with VTK; blocks, node
// groups, node renumbering, reorientation, body selection; bad inputs: unsupported
// element types, a missing file, truncated and corrupt files, a 2D mesh off
// z = 0, degenerate elements. tests/engine/mesh/data/README.md describes the files.
#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <Eigen/Geometry>  // cross()
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "mesh/mesh_readers.hpp"

namespace impact {
namespace {

namespace fs = std::filesystem;

const SourceRef kWhere{"scene.yaml", 7, "bodies[0].mesh.file"};
const std::string kPrefix = "scene.yaml:7: bodies[0].mesh.file: ";

std::string data(const std::string& name) { return std::string(IMPACT_MESH_DATA_DIR) + "/" + name; }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The message of the SceneError that `f` throws ("" and a failure if none).
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no SceneError thrown";
  return "";
}

void expect_same(const MeshFile& a, const MeshFile& b) {
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_EQ(a.nodes, b.nodes);  // exact: both files hold the same doubles
  EXPECT_EQ(a.node_tags, b.node_tags);
  ASSERT_EQ(a.blocks.size(), b.blocks.size());
  for (std::size_t i = 0; i < a.blocks.size(); ++i) {
    EXPECT_EQ(a.blocks[i].name, b.blocks[i].name);
    EXPECT_EQ(a.blocks[i].id, b.blocks[i].id);
    EXPECT_EQ(a.blocks[i].family, b.blocks[i].family);
    EXPECT_EQ(a.blocks[i].connectivity, b.blocks[i].connectivity);
    EXPECT_EQ(a.blocks[i].file_tags, b.blocks[i].file_tags);
    EXPECT_EQ(a.blocks[i].reoriented, b.blocks[i].reoriented);
  }
  EXPECT_EQ(a.node_groups, b.node_groups);
}

// Signed volume (hex8, tet4) or area (quad4, tri3) of element e, exact for
// the parallelepipeds and parallelograms of these meshes: 8 (resp. 4) times
// the centroid Jacobian, or the simplex formula.
double measure(const MeshFile& f, const MeshBlock& b, int e) {
  const int n = nodes_per_cell(b.family);
  const auto x = [&](int a) { return f.nodes[b.connectivity[n * e + a]]; };
  switch (b.family) {
    case CellFamily::hex8: {
      const Vec3 d0 = (x(1) + x(2) + x(5) + x(6) - x(0) - x(3) - x(4) - x(7)) / 4;
      const Vec3 d1 = (x(2) + x(3) + x(6) + x(7) - x(0) - x(1) - x(4) - x(5)) / 4;
      const Vec3 d2 = (x(4) + x(5) + x(6) + x(7) - x(0) - x(1) - x(2) - x(3)) / 4;
      return d0.cross(d1).dot(d2);
    }
    case CellFamily::quad4: {  // shoelace
      double a = 0;
      for (int i = 0; i < 4; ++i)
        a += x(i).x() * x((i + 1) % 4).y() - x((i + 1) % 4).x() * x(i).y();
      return a / 2;
    }
    case CellFamily::tet4:
      return (x(1) - x(0)).cross(x(2) - x(0)).dot(x(3) - x(0)) / 6;
    case CellFamily::tri3:
      return ((x(1) - x(0)).cross(x(2) - x(0))).z() / 2;
  }
  return 0;
}

class MeshReadersTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("impact_mr_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream(file(name), std::ios::binary) << bytes;
    return file(name);
  }

  fs::path dir_;
};

// --- the 2 x 1 x 1 hex bar of data/two_hex.msh --------------------------------
//
// Node p = i + 3 j + 6 k at (i, j, k), i = 0..2, j, k = 0..1, has Gmsh tag
// 10 p + 7 (sparse); the file lists them shuffled, so that read in tag order
// node p gets index p. Physical groups: volume "bar" (2), face x = 0 "left"
// (1), point "tip" (3) at node 11.

Vec3 grid_point(int p) { return Vec3(p % 3, (p / 3) % 2, p / 6); }
const std::vector<int> kTwoHexConnectivity = {0, 1, 4, 3, 6, 7, 10, 9, 1, 2, 5, 4, 7, 8, 11, 10};

void expect_two_hex(const MeshFile& f) {
  EXPECT_EQ(f.dimension, 3);
  ASSERT_EQ(f.nodes.size(), 12u);
  for (int p = 0; p < 12; ++p) {
    EXPECT_EQ(f.node_tags[p], 10 * p + 7);
    EXPECT_EQ(f.nodes[p], grid_point(p)) << p;
  }
  ASSERT_EQ(f.blocks.size(), 1u);
  const MeshBlock& b = f.blocks[0];
  EXPECT_EQ(b.name, "bar");
  EXPECT_EQ(b.id, 2);
  EXPECT_EQ(b.family, CellFamily::hex8);
  EXPECT_EQ(b.connectivity, kTwoHexConnectivity);
  EXPECT_EQ(b.file_tags, (std::vector<std::int64_t>{10, 20}));
  EXPECT_TRUE(b.reoriented.empty());
  const std::map<std::string, std::vector<int>> groups = {{"left", {0, 3, 6, 9}}, {"tip", {11}}};
  EXPECT_EQ(f.node_groups, groups);
}

// Writes two_hex.msh as a binary .msh 4.1 with `size_t` of `size_bytes`, the
// layout of the Gmsh manual: ASCII section names, $MeshFormat header and
// $PhysicalNames; little-endian int (4 bytes), size_t, double (8 bytes)
// elsewhere. The nodes are in 10 blocks so that $Nodes' first binary byte is
// 0x0a, a line feed, which a reader that skips blanks would eat.
std::string two_hex_binary(int size_bytes) {
  std::string s;
  const auto raw = [&s](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
  const auto i32 = [&](int v) { raw(&v, 4); };
  const auto sz = [&](std::uint64_t v) {
    if (size_bytes == 8) {
      raw(&v, 8);
    } else {
      const auto w = static_cast<std::uint32_t>(v);
      raw(&w, 4);
    }
  };
  const auto f64 = [&](double v) { raw(&v, 8); };
  s += "$MeshFormat\n4.1 1 " + std::to_string(size_bytes) + "\n";
  i32(1);
  s += "\n$EndMeshFormat\n";
  s += "$PhysicalNames\n3\n0 3 \"tip\"\n2 1 \"left\"\n3 2 \"bar\"\n$EndPhysicalNames\n";
  s += "$Entities\n";
  sz(1), sz(0), sz(1), sz(1);
  i32(1), f64(2), f64(1), f64(1), sz(1), i32(3);                                 // point 1
  i32(1), f64(0), f64(0), f64(0), f64(0), f64(1), f64(1), sz(1), i32(1), sz(0);  // surface 1
  i32(1), f64(0), f64(0), f64(0), f64(2), f64(1), f64(1), sz(1), i32(2), sz(1), i32(1);  // volume 1
  s += "\n$EndEntities\n";
  s += "$Nodes\n";
  const std::vector<int> order = {11, 0, 5, 1, 6, 2,
                                  3,  4, 7, 8, 9, 10};  // shuffled, as in two_hex.msh
  const std::vector<int> block_sizes = {1, 1, 1, 1, 1, 1, 1, 1, 2, 2};
  sz(block_sizes.size()), sz(12), sz(7), sz(117);
  std::size_t next = 0;
  for (const int n : block_sizes) {
    i32(3), i32(1), i32(0), sz(n);
    for (int k = 0; k < n; ++k) sz(10 * order[next + k] + 7);
    for (int k = 0; k < n; ++k)
      for (int c = 0; c < 3; ++c) f64(grid_point(order[next + k])[c]);
    next += n;
  }
  s += "\n$EndNodes\n";
  s += "$Elements\n";
  sz(3), sz(4), sz(10), sz(40);
  i32(0), i32(1), i32(15), sz(1), sz(40), sz(117);
  i32(2), i32(1), i32(3), sz(1), sz(30), sz(7), sz(37), sz(97), sz(67);
  i32(3), i32(1), i32(5), sz(2);
  for (int e = 0; e < 2; ++e) {
    sz(10 * (e + 1));
    for (int a = 0; a < 8; ++a) sz(10 * kTwoHexConnectivity[8 * e + a] + 7);
  }
  s += "\n$EndElements\n";
  // A binary section the reader must step over: node data, values as bytes.
  s += "$NodeData\n1\n\"temperature\"\n1\n0.0\n3\n0\n1\n2\n";
  for (int p : {0, 1}) sz(10 * p + 7), f64(20.0 + p);
  s += "\n$EndNodeData\n";
  return s;
}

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
}  // namespace impact
