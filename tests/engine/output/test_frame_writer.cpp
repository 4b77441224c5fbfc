// Frames (.vtu), the .pvd collection and the text helpers of frame_writer.
// Frames are read back with VTK's own reader and compared exactly.
#include "output/frame_writer.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLUnstructuredGridReader.h>

namespace fs = std::filesystem;
using impact::FrameArray;
using impact::FrameData;

namespace {

class FrameWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("impact_fw_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  // Everything in the folder, to check that nothing stray was left.
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path dir_;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Values that do not survive a round trip through float or a short decimal.
double awkward(int i) { return std::ldexp(1.0, -3) * (i + 1) / 3.0 + 1e-12 * i; }

FrameArray make_array(const std::string& name, int components, std::size_t count, double seed) {
  FrameArray a;
  a.name = name;
  a.components = components;
  a.values.resize(static_cast<std::size_t>(components) * count);
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    a.values[i] = seed + std::sin(static_cast<double>(i) * 0.7 + seed) / 7.0;
  }
  return a;
}

// Two hex8 cells sharing a face: a 3 x 2 x 2 lattice of 12 nodes.
FrameData two_hexes() {
  FrameData f;
  f.vtk_cell_type = 12;
  f.nodes_per_cell = 8;
  const auto node = [](int i, int j, int k) { return i + 3 * (j + 2 * k); };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) {
        f.points.push_back(0.1 * i + awkward(i + j + k));
        f.points.push_back(0.2 * j - awkward(i));
        f.points.push_back(0.3 * k + awkward(k));
      }
  for (int c = 0; c < 2; ++c) {
    const int v[8] = {node(c, 0, 0),     node(c + 1, 0, 0), node(c + 1, 1, 0), node(c, 1, 0),
                      node(c, 0, 1),     node(c + 1, 0, 1), node(c + 1, 1, 1), node(c, 1, 1)};
    f.connectivity.insert(f.connectivity.end(), v, v + 8);
  }
  f.point_data.push_back(make_array("mass", 1, 12, 0.5));
  f.point_data.push_back(make_array("velocity", 3, 12, -227.0));
  f.point_data.push_back(make_array("nodal_stress", 6, 12, 1.0e8));
  f.cell_data.push_back(make_array("plastic_strain", 1, 2, 1e-3));
  f.cell_data.push_back(make_array("direction", 3, 2, 2.0));
  f.cell_data.push_back(make_array("stress", 6, 2, -4.0e8));
  return f;
}

// Three quad4 cells in a row (2D: z = 0), 8 nodes.
FrameData three_quads() {
  FrameData f;
  f.vtk_cell_type = 9;
  f.nodes_per_cell = 4;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 4; ++i) {
      f.points.push_back(i * 1.0e-3 + awkward(i * j));
      f.points.push_back(j * 2.0e-3);
      f.points.push_back(0.0);
    }
  for (int c = 0; c < 3; ++c) {
    const int v[4] = {c, c + 1, c + 5, c + 4};
    f.connectivity.insert(f.connectivity.end(), v, v + 4);
  }
  f.point_data.push_back(make_array("displacement", 3, 8, 1e-6));
  f.point_data.push_back(make_array("temperature", 1, 8, 293.15));
  f.point_data.push_back(make_array("tensor", 6, 8, 3.0));
  f.cell_data.push_back(make_array("stress", 6, 3, 2.5e8));
  f.cell_data.push_back(make_array("plastic_strain", 1, 3, 0.0));
  f.cell_data.push_back(make_array("flux", 3, 3, -1.0));
  return f;
}

vtkSmartPointer<vtkUnstructuredGrid> read_vtu(const std::string& path) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), 0u);
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  return grid;
}

void expect_array(vtkDataArray* got, const FrameArray& want, std::size_t count) {
  ASSERT_NE(got, nullptr) << want.name;
  EXPECT_EQ(got->GetDataType(), VTK_DOUBLE) << want.name;
  ASSERT_EQ(got->GetNumberOfComponents(), want.components) << want.name;
  ASSERT_EQ(got->GetNumberOfTuples(), static_cast<vtkIdType>(count)) << want.name;
  std::size_t mismatches = 0;
  for (std::size_t t = 0; t < count; ++t)
    for (int c = 0; c < want.components; ++c) {
      const double g = got->GetComponent(static_cast<vtkIdType>(t), c);
      const double w = want.values[t * static_cast<std::size_t>(want.components) +
                                   static_cast<std::size_t>(c)];
      if (g != w) ++mismatches;  // exact: Float64 in, Float64 out
    }
  EXPECT_EQ(mismatches, 0u) << want.name;
  if (want.components == 6) {
    const char* names[6] = {"XX", "YY", "ZZ", "XY", "YZ", "XZ"};
    for (int c = 0; c < 6; ++c) {
      const char* n = got->GetComponentName(c);
      ASSERT_NE(n, nullptr) << want.name << " component " << c;
      EXPECT_STREQ(n, names[c]) << want.name;
    }
  }
}

void expect_same(vtkUnstructuredGrid* grid, const FrameData& f) {
  ASSERT_NE(grid, nullptr);
  const std::size_t n_points = f.points.size() / 3;
  const std::size_t npc = static_cast<std::size_t>(f.nodes_per_cell);
  const std::size_t n_cells = f.connectivity.size() / npc;
  ASSERT_EQ(grid->GetNumberOfPoints(), static_cast<vtkIdType>(n_points));
  ASSERT_EQ(grid->GetNumberOfCells(), static_cast<vtkIdType>(n_cells));
  EXPECT_EQ(grid->GetPoints()->GetDataType(), VTK_DOUBLE);
  for (std::size_t p = 0; p < n_points; ++p) {
    double x[3];
    grid->GetPoint(static_cast<vtkIdType>(p), x);
    for (int d = 0; d < 3; ++d) EXPECT_EQ(x[d], f.points[3 * p + static_cast<std::size_t>(d)]);
  }
  vtkNew<vtkIdList> ids;
  for (std::size_t c = 0; c < n_cells; ++c) {
    EXPECT_EQ(grid->GetCellType(static_cast<vtkIdType>(c)), f.vtk_cell_type);
    grid->GetCellPoints(static_cast<vtkIdType>(c), ids);
    ASSERT_EQ(ids->GetNumberOfIds(), static_cast<vtkIdType>(npc));
    for (std::size_t k = 0; k < npc; ++k)
      EXPECT_EQ(ids->GetId(static_cast<vtkIdType>(k)), f.connectivity[c * npc + k]);
  }
  EXPECT_EQ(grid->GetPointData()->GetNumberOfArrays(), static_cast<int>(f.point_data.size()));
  EXPECT_EQ(grid->GetCellData()->GetNumberOfArrays(), static_cast<int>(f.cell_data.size()));
  for (const FrameArray& a : f.point_data)
    expect_array(grid->GetPointData()->GetArray(a.name.c_str()), a, n_points);
  for (const FrameArray& a : f.cell_data)
    expect_array(grid->GetCellData()->GetArray(a.name.c_str()), a, n_cells);
}

// The error names the path and contains `fragment`.
void expect_throws(const std::function<void()>& fn, const std::string& path,
                   const std::string& fragment) {
  try {
    fn();
    ADD_FAILURE() << "no exception; expected one mentioning '" << fragment << "'";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

}  // namespace

TEST_F(FrameWriterTest, Hex8RoundTripsExactly) {
  const FrameData f = two_hexes();
  const std::string path = file("hex_000000.vtu");
  impact::write_vtu(path, f);
  EXPECT_EQ(listing(), std::vector<std::string>{"hex_000000.vtu"});  // no .tmp left
  expect_same(read_vtu(path), f);

  // The fast settings are the ones in the file: appended raw, LZ4, UInt64.
  const std::string head = read_text(path).substr(0, 400);
  EXPECT_NE(head.find("type=\"UnstructuredGrid\""), std::string::npos) << head;
  EXPECT_NE(head.find("header_type=\"UInt64\""), std::string::npos) << head;
  EXPECT_NE(head.find("compressor=\"vtkLZ4DataCompressor\""), std::string::npos) << head;
  const std::string text = read_text(path);
  EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
}

TEST_F(FrameWriterTest, Quad4RoundTripsExactly) {
  const FrameData f = three_quads();
  const std::string path = file("plate_000003.vtu");
  impact::write_vtu(path, f);
  EXPECT_EQ(listing(), std::vector<std::string>{"plate_000003.vtu"});
  expect_same(read_vtu(path), f);
}

TEST_F(FrameWriterTest, OverwritesAnExistingFrame) {
  const std::string path = file("f.vtu");
  impact::write_vtu(path, two_hexes());
  const FrameData q = three_quads();
  impact::write_vtu(path, q);
  EXPECT_EQ(listing(), std::vector<std::string>{"f.vtu"});
  expect_same(read_vtu(path), q);
}

TEST_F(FrameWriterTest, EmptyFrameIsValid) {
  FrameData f;  // no points, no cells, no arrays
  const std::string path = file("empty.vtu");
  impact::write_vtu(path, f);
  expect_same(read_vtu(path), f);
}

TEST_F(FrameWriterTest, BadFramesThrowAndWriteNothing) {
  const std::string path = file("bad.vtu");
  struct Case {
    const char* fragment;
    std::function<void(FrameData&)> spoil;
  };
  const std::vector<Case> cases = {
      {"not a multiple of nodes_per_cell", [](FrameData& f) { f.connectivity.pop_back(); }},
      {"not a multiple of 3", [](FrameData& f) { f.points.pop_back(); }},
      {"refers to node 12", [](FrameData& f) { f.connectivity[13] = 12; }},
      {"refers to node -1", [](FrameData& f) { f.connectivity[0] = -1; }},
      {"'velocity' has 35 values, expected 3 x 12",
       [](FrameData& f) { f.point_data[1].values.pop_back(); }},
      {"'stress' has 13 values, expected 6 x 2",
       [](FrameData& f) { f.cell_data[2].values.push_back(0.0); }},
      {"has 0 components", [](FrameData& f) { f.cell_data[0].components = 0; }},
      {"empty name", [](FrameData& f) { f.point_data[0].name.clear(); }},
      {"'mass' given twice", [](FrameData& f) { f.point_data[1].name = "mass"; }},
      {"nodes_per_cell = 4 but vtk_cell_type 12", [](FrameData& f) { f.nodes_per_cell = 4; }},
      {"unsupported vtk_cell_type 42", [](FrameData& f) { f.vtk_cell_type = 42; }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.fragment);
    FrameData f = two_hexes();
    c.spoil(f);
    expect_throws([&] { impact::write_vtu(path, f); }, path, c.fragment);
    EXPECT_TRUE(listing().empty());
  }

  // A failed write leaves an existing good frame as it was.
  const FrameData good = two_hexes();
  impact::write_vtu(path, good);
  FrameData bad = three_quads();
  bad.connectivity.back() = 99;
  EXPECT_THROW(impact::write_vtu(path, bad), std::runtime_error);
  EXPECT_EQ(listing(), std::vector<std::string>{"bad.vtu"});
  expect_same(read_vtu(path), good);
}

TEST_F(FrameWriterTest, UnwritableFolderThrowsAndLeavesNothing) {
  const std::string path = file("missing/sub/f.vtu");
  expect_throws([&] { impact::write_vtu(path, two_hexes()); }, path, "cannot write");
  EXPECT_TRUE(listing().empty());
}

TEST_F(FrameWriterTest, PvdListsEntriesInOrderWithExactTimes) {
  const std::string path = file("bar.pvd");
  impact::PvdCollection pvd(path);
  const std::vector<double> times = {0.0,   1.0 / 3.0, 0.1,     80.0e-6 / 40.0 * 7.0,
                                     2e-6,  5e-324,    1e300,   -0.0,
                                     std::nextafter(1.0, 2.0)};
  for (std::size_t i = 0; i < times.size(); ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "frames/bar_%06zu.vtu", i);
    pvd.add(times[i], name);
    pvd.write();  // rewritten after every frame, always valid
  }
  pvd.add(times.back(), "frames/a&b <\"q\">.vtu", 1);
  pvd.write();
  EXPECT_EQ(listing(), std::vector<std::string>{"bar.pvd"});

  const std::string xml = read_text(path);
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
                      "byte_order=\"LittleEndian\">\n  <Collection>\n",
                      0),
            0u)
      << xml;
  EXPECT_NE(xml.find("  </Collection>\n</VTKFile>\n"), std::string::npos) << xml;

  // String search: the entries in order, each time parsing back to the same double.
  std::size_t pos = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    pos = xml.find("<DataSet timestep=\"", pos);
    ASSERT_NE(pos, std::string::npos) << i;
    pos += std::strlen("<DataSet timestep=\"");
    const std::size_t end = xml.find('"', pos);
    const double t = std::strtod(xml.substr(pos, end - pos).c_str(), nullptr);
    EXPECT_EQ(t, times[i]) << xml.substr(pos, end - pos);
    EXPECT_EQ(std::signbit(t), std::signbit(times[i]));
    char name[80];  // room for any size_t: GCC checks that (-Wformat-truncation)
    std::snprintf(name, sizeof name, "\" group=\"\" part=\"0\" file=\"frames/bar_%06zu.vtu\"/>",
                  i);
    EXPECT_EQ(xml.compare(end, std::strlen(name), name), 0) << xml.substr(end, 80);
  }

  // And through VTK's XML parser: well formed, escaping undone.
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  ASSERT_EQ(parser->Parse(), 1);
  vtkXMLDataElement* root = parser->GetRootElement();
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->GetName(), "VTKFile");
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  ASSERT_EQ(root->GetNumberOfNestedElements(), 1);
  vtkXMLDataElement* coll = root->GetNestedElement(0);
  EXPECT_STREQ(coll->GetName(), "Collection");
  ASSERT_EQ(coll->GetNumberOfNestedElements(), static_cast<int>(times.size() + 1));
  for (std::size_t i = 0; i < times.size(); ++i) {
    vtkXMLDataElement* ds = coll->GetNestedElement(static_cast<int>(i));
    EXPECT_STREQ(ds->GetName(), "DataSet");
    EXPECT_EQ(std::strtod(ds->GetAttribute("timestep"), nullptr), times[i]);
    EXPECT_STREQ(ds->GetAttribute("part"), "0");
    // (vtkXMLDataParser drops empty attributes: group="" is checked above.)
  }
  vtkXMLDataElement* last = coll->GetNestedElement(static_cast<int>(times.size()));
  EXPECT_STREQ(last->GetAttribute("file"), "frames/a&b <\"q\">.vtu");
  EXPECT_STREQ(last->GetAttribute("part"), "1");

  ASSERT_EQ(pvd.entries().size(), times.size() + 1);
  EXPECT_EQ(pvd.entries()[2].file, "frames/bar_000002.vtu");
  EXPECT_EQ(pvd.path(), path);
}

TEST_F(FrameWriterTest, PvdRefusesNonFiniteTimes) {
  impact::PvdCollection pvd(file("x.pvd"));
  EXPECT_THROW(pvd.add(std::nan(""), "a.vtu"), std::runtime_error);
  EXPECT_THROW(pvd.add(std::numeric_limits<double>::infinity(), "a.vtu"), std::runtime_error);
  EXPECT_TRUE(pvd.entries().empty());
}

TEST_F(FrameWriterTest, EmptyPvdIsValid) {
  const std::string path = file("none.pvd");
  impact::PvdCollection(path).write();
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  ASSERT_EQ(parser->Parse(), 1);
  EXPECT_EQ(parser->GetRootElement()->GetNestedElement(0)->GetNumberOfNestedElements(), 0);
}

TEST_F(FrameWriterTest, AtomicWriteText) {
  const std::string path = file("summary.json");
  impact::atomic_write_text(path, "{\"status\": \"running\"}\n");
  impact::atomic_write_text(path, "{\"status\": \"completed\"}\n");
  EXPECT_EQ(read_text(path), "{\"status\": \"completed\"}\n");
  const std::string binary("a\0b\n", 4);
  impact::atomic_write_text(path, binary);
  EXPECT_EQ(read_text(path), binary);
  impact::atomic_write_text(path, "");
  EXPECT_EQ(read_text(path), "");
  EXPECT_EQ(listing(), std::vector<std::string>{"summary.json"});

  const std::string bad = file("no/such/dir/summary.json");
  expect_throws([&] { impact::atomic_write_text(bad, "x"); }, bad, "cannot open");
  EXPECT_EQ(listing(), std::vector<std::string>{"summary.json"});
}

// The write time of one 100k-hex frame with velocity and stress (printed, not
// asserted). Run with:
//   test_frame_writer --gtest_also_run_disabled_tests --gtest_filter='*WriteSpeed*'
TEST_F(FrameWriterTest, DISABLED_WriteSpeed100kHex) {
  const int nx = 100, ny = 100, nz = 10;  // 100,000 hex, 112,211 nodes
  const auto node = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  FrameData f;
  f.vtk_cell_type = 12;
  f.nodes_per_cell = 8;
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        f.points.push_back(1e-3 * i + 1e-7 * std::sin(j + k));
        f.points.push_back(1e-3 * j + 1e-7 * std::cos(i));
        f.points.push_back(1e-3 * k);
      }
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int v[8] = {node(i, j, k),         node(i + 1, j, k),     node(i + 1, j + 1, k),
                          node(i, j + 1, k),     node(i, j, k + 1),     node(i + 1, j, k + 1),
                          node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)};
        f.connectivity.insert(f.connectivity.end(), v, v + 8);
      }
  const std::size_t n_points = f.points.size() / 3;
  const std::size_t n_cells = f.connectivity.size() / 8;
  f.point_data.push_back(make_array("velocity", 3, n_points, -227.0));
  f.cell_data.push_back(make_array("stress", 6, n_cells, 1e8));

  const std::string path = file("speed.vtu");
  impact::write_vtu(path, f);  // warm up (page cache, LZ4 tables)
  const int repeats = 10;
  double best = 1e30, total = 0.0;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    impact::write_vtu(path, f);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, ms);
    total += ms;
  }
  std::printf("write_vtu: %zu hex, %zu nodes, velocity + stress: best %.1f ms, mean %.1f ms, "
              "%.1f MB\n",
              n_cells, n_points, best, total / repeats,
              static_cast<double>(fs::file_size(path)) / 1e6);
  expect_same(read_vtu(path), f);
}
