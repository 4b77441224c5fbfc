// What the mesh reader tests share: the data files, the error capture, the
// two-hex bar and its checks, a temporary directory per test.
#pragma once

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

namespace impact::readers_test {

namespace fs = std::filesystem;

inline const SourceRef kWhere{"scene.yaml", 7, "bodies[0].mesh.file"};
inline const std::string kPrefix = "scene.yaml:7: bodies[0].mesh.file: ";

inline std::string data(const std::string& name) {
  return std::string(IMPACT_MESH_DATA_DIR) + "/" + name;
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The message of the SceneError that `f` throws ("" and a failure if none).
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no SceneError thrown";
  return "";
}

inline void expect_same(const MeshFile& a, const MeshFile& b) {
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
inline double measure(const MeshFile& f, const MeshBlock& b, int e) {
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
inline const std::vector<int> kTwoHexConnectivity = {0, 1, 4, 3, 6, 7, 10, 9,
                                                     1, 2, 5, 4, 7, 8, 11, 10};

inline void expect_two_hex(const MeshFile& f) {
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
inline std::string two_hex_binary(int size_bytes) {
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

}  // namespace impact::readers_test
