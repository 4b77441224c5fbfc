// Structured grids (engine/mesh/generate_grid.cpp): box and rectangle counts,
// groups, volumes, orientation, and their tet4 / tri3 splits.
#include "mesh/mesh_fixture.hpp"

namespace impact::mesh_test {
namespace {

// --- box and rectangle ----------------------------------------------------------

TEST(Box, CountsGroupsAndVolume) {
  const Vec3 origin(1, -2, 0.5), size(0.3, 0.4, 0.5);
  const Mesh mesh = generate_mesh(box_def(size, {3, 4, 5}, origin), ElementType::hex8);
  EXPECT_EQ(mesh.type, ElementType::hex8);
  EXPECT_EQ(mesh.node_count(), 4 * 5 * 6);
  EXPECT_EQ(mesh.element_count(), 3 * 4 * 5);
  ASSERT_EQ(mesh.connectivity.size(), 8u * 60u);

  // Faces: the node count of each face and the coordinate, exactly.
  const std::map<std::string, std::pair<int, double>> faces = {
      {"xmin", {5 * 6, origin.x()}}, {"xmax", {5 * 6, origin.x() + size.x()}},
      {"ymin", {4 * 6, origin.y()}}, {"ymax", {4 * 6, origin.y() + size.y()}},
      {"zmin", {4 * 5, origin.z()}}, {"zmax", {4 * 5, origin.z() + size.z()}}};
  for (const auto& [name, expect] : faces) {
    ASSERT_TRUE(mesh.node_groups.count(name)) << name;
    const std::vector<int>& g = mesh.node_groups.at(name);
    EXPECT_EQ(static_cast<int>(g.size()), expect.first) << name;
    const int dir = name[0] - 'x';
    for (int n : g) EXPECT_EQ(mesh.nodes[n][dir], expect.second) << name;
  }

  // Gauss volume of 60 hexes: each term carries ~1e-16 relative round-off,
  // so 1e-12 is generous and far below any missing or overlapping cell (1/60).
  const double volume = size.prod();
  EXPECT_NEAR(measure(mesh), volume, 1e-12 * volume);
  // A brick: every corner det is the cell volume / 8.
  for (int e = 0; e < mesh.element_count(); ++e) {
    for (double d : corner_dets(mesh, e)) EXPECT_NEAR(d, volume / 60 / 8, 1e-12 * volume);
  }
  // Smallest spacing is 0.1 (x); any duplicate would give 0.
  EXPECT_NEAR(min_node_distance(mesh), 0.1, 1e-12);
}

TEST(Rectangle, CountsGroupsAreaOrientation) {
  const Mesh mesh = generate_mesh(rectangle_def(2.0, 0.5, 8, 3), ElementType::quad4);
  EXPECT_EQ(mesh.type, ElementType::quad4);
  EXPECT_EQ(mesh.node_count(), 9 * 4);
  EXPECT_EQ(mesh.element_count(), 8 * 3);
  for (const Vec3& x : mesh.nodes) EXPECT_EQ(x.z(), 0.0);
  EXPECT_EQ(mesh.node_groups.at("xmin").size(), 4u);
  EXPECT_EQ(mesh.node_groups.at("xmax").size(), 4u);
  EXPECT_EQ(mesh.node_groups.at("ymin").size(), 9u);
  EXPECT_EQ(mesh.node_groups.at("ymax").size(), 9u);
  for (int n : mesh.node_groups.at("xmax")) EXPECT_EQ(mesh.nodes[n].x(), 2.0);
  for (int n : mesh.node_groups.at("ymax")) EXPECT_EQ(mesh.nodes[n].y(), 0.5);
  // Same round-off argument as the box.
  EXPECT_NEAR(measure(mesh), 1.0, 1e-12);
  // Counter-clockwise: every corner det is +cell area / 4.
  EXPECT_DOUBLE_EQ(worst_jacobian_ratio(mesh), 1.0);
  EXPECT_NEAR(min_node_distance(mesh), 0.5 / 3, 1e-12);
}

// --- tet4 and tri3 from the box, the sphere and the rectangle ---------------

MeshDef generated(const std::string& g) {
  MeshDef d;
  d.generate = g;
  d.where = SourceRef{"test.yaml", 1, "bodies.0.mesh"};
  return d;
}

double tet_volume(const Mesh& m, int e) {
  const int* c = &m.connectivity[4 * e];
  const Vec3& x0 = m.nodes[c[0]];
  return (m.nodes[c[1]] - x0).cross(m.nodes[c[2]] - x0).dot(m.nodes[c[3]] - x0) / 6.0;
}

// Faces met once are the boundary; a face met more than twice, or an interior
// face met once (a crack), would break conformity. Returns the boundary count.
int boundary_triangles(const Mesh& m) {
  std::map<std::array<int, 3>, int> count;
  static constexpr int kFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  for (int e = 0; e < m.element_count(); ++e)
    for (const auto& f : kFaces) {
      std::array<int, 3> k{m.connectivity[4 * e + f[0]], m.connectivity[4 * e + f[1]],
                           m.connectivity[4 * e + f[2]]};
      std::sort(k.begin(), k.end());
      ++count[k];
    }
  int boundary = 0;
  for (const auto& [k, n] : count) {
    EXPECT_LE(n, 2);
    boundary += n == 1;
  }
  return boundary;
}

// The box as tet4: 6 positive tets a cell, filling the box exactly (volumes
// of straight-sided tets of a rectangular cell: round-off, 1e-12), and
// conforming: the boundary is 2 triangles per boundary quad, no more.
TEST(MeshGenerators, BoxAsTet4ConformsAndFills) {
  MeshDef d = generated("box");
  d.size = Vec3(0.3, 0.2, 0.1);
  d.cells = {3, 4, 2};
  const Mesh m = generate_mesh(d, ElementType::tet4);
  ASSERT_EQ(m.type, ElementType::tet4);
  EXPECT_EQ(m.element_count(), 6 * 24);
  EXPECT_EQ(m.node_count(), 4 * 5 * 3);
  double v = 0;
  for (int e = 0; e < m.element_count(); ++e) {
    EXPECT_GT(tet_volume(m, e), 0) << e;
    v += tet_volume(m, e);
  }
  EXPECT_NEAR(v, 0.3 * 0.2 * 0.1, 1e-12 * 0.006);
  EXPECT_EQ(boundary_triangles(m), 2 * 2 * (3 * 4 + 4 * 2 + 3 * 2));
}

// The sphere as tet4 (24 tets a hex: face and cell centres): all positive,
// conforming (4 boundary triangles per boundary quad of the hex O-grid), and
// its volume that of the hex mesh to round-off (1e-12): the flux of x through
// a bilinear face equals that through its 4-triangle fan about the mean of
// its corners, so the 24 tets have the trilinear hex's exact volume
// (measured: equal to 12 digits).
TEST(MeshGenerators, SphereAsTet4ConformsAndFills) {
  MeshDef d = generated("sphere");
  d.radius = 0.01;
  d.radial = 4;
  const Mesh hex = generate_mesh(d, ElementType::hex8);
  const Mesh m = generate_mesh(d, ElementType::tet4);
  EXPECT_EQ(m.element_count(), 24 * hex.element_count());
  double v = 0;
  for (int e = 0; e < m.element_count(); ++e) {
    ASSERT_GT(tet_volume(m, e), 0) << e;
    v += tet_volume(m, e);
  }
  const double vh = measure(hex);
  std::printf("sphere radial 4: tet4 volume %.12g, hex8 %.12g, sphere %.12g\n", v, vh,
              4.0 / 3.0 * pi * 1e-6);
  EXPECT_NEAR(v, vh, 1e-12 * vh);
  const int surface_quads = static_cast<int>(hex.node_groups.at("surface").size()) - 2;
  EXPECT_EQ(boundary_triangles(m), 4 * surface_quads);
  EXPECT_EQ(m.node_groups.at("surface"), hex.node_groups.at("surface"));
}

// The rectangle as tri3: 2 counter-clockwise triangles a cell, the area exact.
TEST(MeshGenerators, RectangleAsTri3) {
  MeshDef d = generated("rectangle");
  d.size = Vec3(0.3, 0.2, 0);
  d.cells = {3, 4, 1};
  const Mesh m = generate_mesh(d, ElementType::tri3);
  ASSERT_EQ(m.type, ElementType::tri3);
  EXPECT_EQ(m.element_count(), 24);
  double a = 0;
  for (int e = 0; e < m.element_count(); ++e) {
    const Vec3 p = m.nodes[m.connectivity[3 * e + 1]] - m.nodes[m.connectivity[3 * e]];
    const Vec3 q = m.nodes[m.connectivity[3 * e + 2]] - m.nodes[m.connectivity[3 * e]];
    const double ae = 0.5 * (p.x() * q.y() - p.y() * q.x());
    EXPECT_GT(ae, 0) << e;
    a += ae;
  }
  EXPECT_NEAR(a, 0.06, 1e-12 * 0.06);
}

}  // namespace
}  // namespace impact::mesh_test
