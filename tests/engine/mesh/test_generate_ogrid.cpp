// O-grids (engine/mesh/generate_ogrid.cpp): the cylinder's counts, volume,
// Jacobians, quality, no duplicate nodes, placement along each axis; the
// disc's area and conformity, and the half disc's axis.
#include "mesh/mesh_fixture.hpp"

namespace impact::mesh_test {
namespace {

// --- cylinder -------------------------------------------------------------------

TEST(Cylinder, CountsFollowTheDocumentedMapping) {
  // radial 8 -> k = 4, m = 4: an 8 x 8 central block plus 4 ring blocks of 8 x 4.
  const Mesh m8 = generate_mesh(cylinder_def(0.01, 0.3, 8, 60), ElementType::hex8);
  EXPECT_EQ(m8.element_count(), (64 + 4 * 8 * 4) * 60);  // 192 per layer, 11520
  EXPECT_EQ(m8.node_count(), (81 + 4 * 8 * 4) * 61);     // 209 per layer, 12749

  for (int nr = 1; nr <= 12; ++nr) {
    const auto [k, m] = ogrid_km(nr);
    const Mesh mesh = generate_mesh(cylinder_def(1.0, 1.0, nr, 2), ElementType::hex8);
    // Per layer: (2k)^2 central cells + 4 blocks of 2k x m; nodes: (2k+1)^2 of
    // the central block, each ring block adds 2k x m once its seams are merged.
    EXPECT_EQ(mesh.element_count(), (4 * k * k + 8 * k * m) * 2) << nr;
    EXPECT_EQ(mesh.node_count(), ((2 * k + 1) * (2 * k + 1) + 8 * k * m) * 3) << nr;
    // "radial: nr" should look like a polar grid of nr rings: pi nr^2 cells
    // per layer; the O-grid has 3 nr^2 for even nr (within 2x for nr >= 2).
    if (nr >= 2) {
      const double ratio = mesh.element_count() / 2.0 / (pi * nr * nr);
      EXPECT_GT(ratio, 0.5) << nr;
      EXPECT_LT(ratio, 2.0) << nr;
    }
  }
}

TEST(Cylinder, VolumeIsTheInscribedPolygonTimesLength) {
  const double R = 0.02, L = 0.15;
  for (int nr : {1, 2, 3, 5, 8, 13}) {
    const Mesh mesh = generate_mesh(cylinder_def(R, L, nr, 4), ElementType::hex8);
    // The rim has N = 8k straight segments, each hex is a straight prism over
    // its bilinear section quad, so the mesh fills exactly the inscribed
    // N-gon times L; 1e-12 covers the round-off of a few hundred terms.
    const int N = 8 * ogrid_km(nr).first;
    const double exact = polygon_area(R, N) * L;
    const double volume = measure(mesh);
    EXPECT_NEAR(volume, exact, 1e-12 * exact) << nr;
    // Against the true cylinder: the N-gon misses 1 - sin(x)/x of pi R^2
    // with x = 2 pi / N, which is below x^2 / 6 (alternating series).
    const double x = 2 * pi / N;
    const double deficit = 1 - volume / (pi * R * R * L);
    EXPECT_GT(deficit, 0) << nr;
    EXPECT_LE(deficit, x * x / 6) << nr;
  }
}

TEST(Cylinder, PositiveJacobianQualityAndSizes) {
  for (int nr = 1; nr <= 16; ++nr) {
    // Axial cells of about the section's cell size, so that the axial edges
    // do not decide the edge range below.
    const double R = 1.0;
    const Mesh mesh = generate_mesh(cylinder_def(R, 1.0, nr, nr), ElementType::hex8);
    // The brief's bound: no element with min/max corner det below ~0.3. The
    // mapping was chosen on this measure (mesh_generators.cpp: worst 0.40 at
    // nr = 1, 2, rising with nr); 0.35 keeps the margin visible, and a broken
    // map (a folded or collapsed cell) would give <= 0.
    EXPECT_GE(worst_jacobian_ratio(mesh), 0.35) << nr;
    // About uniform sizes: edges between 0.73 and 2.3 times h = R / nr
    // (nr = 1 is made as nr = 2), asserted with some slack: [0.6 h, 2.5 h].
    const double h = R / std::max(nr, 2);
    const auto [lo, hi] = edge_range(mesh);
    EXPECT_GE(lo, 0.6 * h) << nr;
    EXPECT_LE(hi, 2.5 * h) << nr;
  }
}

TEST(Cylinder, NoDuplicateNodes) {
  for (int nr : {1, 2, 3, 6, 9}) {
    const double R = 0.05;
    const Mesh mesh = generate_mesh(cylinder_def(R, 0.1, nr, 3), ElementType::hex8);
    // h = R / nr is the nominal cell size; the shortest edges (radial, along
    // the diagonals) are about 0.73 h (0.36 h for nr = 1), a seam node left
    // unmerged would sit ~1e-16 h from its twin. 0.1 h separates them widely.
    EXPECT_GT(min_node_distance(mesh), 0.1 * R / nr) << nr;
  }
}

TEST(Cylinder, BaseAtOriginAlongEachAxis) {
  const double R = 0.03, L = 0.2;
  const Vec3 origin(1.0, -2.0, 3.0);
  for (int axis = 0; axis < 3; ++axis) {
    const Mesh mesh = generate_mesh(cylinder_def(R, L, 4, 5, axis, origin), ElementType::hex8);
    const int iu = (axis + 1) % 3, iv = (axis + 2) % 3;
    Vec3 lo = mesh.nodes[0], hi = mesh.nodes[0];
    double rmax = 0;
    for (const Vec3& x : mesh.nodes) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
      rmax = std::max(rmax, std::hypot(x[iu] - origin[iu], x[iv] - origin[iv]));
    }
    // Along the axis: exactly [origin, origin + L] (layer fractions reach 1
    // exactly); across: the rim points at 0, 90, 180, 270 degrees are exactly
    // at +-R, up to the rounding of origin + R (1e-15 relative).
    EXPECT_EQ(lo[axis], origin[axis]) << axis;
    EXPECT_EQ(hi[axis], origin[axis] + L) << axis;
    for (int d : {iu, iv}) {
      EXPECT_NEAR(lo[d], origin[d] - R, 1e-14) << axis;
      EXPECT_NEAR(hi[d], origin[d] + R, 1e-14) << axis;
    }
    EXPECT_NEAR(rmax, R, 1e-14) << axis;

    for (int n : mesh.node_groups.at("base")) EXPECT_EQ(mesh.nodes[n][axis], origin[axis]);
    for (int n : mesh.node_groups.at("top")) EXPECT_EQ(mesh.nodes[n][axis], origin[axis] + L);
    const std::vector<int>& along = mesh.node_groups.at("axis");
    EXPECT_EQ(along.size(), 6u);  // one per layer
    for (int n : along) {
      EXPECT_EQ(mesh.nodes[n][iu], origin[iu]);
      EXPECT_EQ(mesh.nodes[n][iv], origin[iv]);
    }
    // Lateral surface: 8k rim nodes per layer, all at R (round-off of the
    // cos/sin and of the origin shift, 1e-14 absolute for R = 0.03).
    const std::vector<int>& surface = mesh.node_groups.at("surface");
    EXPECT_EQ(surface.size(), static_cast<std::size_t>(8 * 2 * 6));
    for (int n : surface) {
      const double r = std::hypot(mesh.nodes[n][iu] - origin[iu], mesh.nodes[n][iv] - origin[iv]);
      EXPECT_NEAR(r, R, 1e-14);
    }
    // Positive Jacobian whatever the axis (the permutation is cyclic).
    EXPECT_GE(worst_jacobian_ratio(mesh), 0.35) << axis;
    // Volume unchanged by the axis choice (same bound as above).
    const double exact = polygon_area(R, 16) * L;
    EXPECT_NEAR(measure(mesh), exact, 1e-12 * exact) << axis;
  }
}

TEST(Cylinder, Deterministic) {
  const MeshDef def = cylinder_def(0.01, 0.05, 7, 3, 1, Vec3(0.1, 0.2, 0.3));
  const Mesh a = generate_mesh(def, ElementType::hex8);
  const Mesh b = generate_mesh(def, ElementType::hex8);
  ASSERT_EQ(a.node_count(), b.node_count());
  for (int i = 0; i < a.node_count(); ++i) EXPECT_EQ(a.nodes[i], b.nodes[i]);
  EXPECT_EQ(a.connectivity, b.connectivity);
  EXPECT_EQ(a.node_groups, b.node_groups);
}

// --- disc -----------------------------------------------------------------------

// Edges of a quad mesh (sorted node pair) -> how many quads use them.
std::map<std::pair<int, int>, int> edge_uses(const Mesh& mesh) {
  std::map<std::pair<int, int>, int> uses;
  for (int e = 0; e < mesh.element_count(); ++e) {
    for (int a = 0; a < 4; ++a) {
      int p = mesh.connectivity[4 * e + a], q = mesh.connectivity[4 * e + (a + 1) % 4];
      ++uses[{std::min(p, q), std::max(p, q)}];
    }
  }
  return uses;
}

TEST(Disc, AreaOrientationConformity) {
  const double R = 0.5;
  for (int nr = 1; nr <= 12; ++nr) {
    const Mesh mesh = generate_mesh(disc_def(R, nr, false), ElementType::quad4);
    const auto [k, m] = ogrid_km(nr);
    EXPECT_EQ(mesh.element_count(), 4 * k * k + 8 * k * m) << nr;
    for (const Vec3& x : mesh.nodes) EXPECT_EQ(x.z(), 0.0);
    // Exactly the inscribed 8k-gon: straight-edged quads over the rim's 8k
    // chords (see the cylinder test).
    const double exact = polygon_area(R, 8 * k);
    EXPECT_NEAR(measure(mesh), exact, 1e-12 * exact) << nr;
    EXPECT_GE(worst_jacobian_ratio(mesh), 0.35) << nr;  // as the cylinder
    EXPECT_GT(min_node_distance(mesh), 0.1 * R / nr) << nr;
    // Conforming: each edge in one or two quads, and the edges in one quad
    // are the 8k rim segments (both ends on the circle). With the exact area
    // and positive Jacobians this means the quads tile the polygon.
    int boundary = 0;
    for (const auto& [edge, n] : edge_uses(mesh)) {
      EXPECT_LE(n, 2);
      if (n == 1) {
        ++boundary;
        EXPECT_NEAR(mesh.nodes[edge.first].norm(), R, 1e-15);
        EXPECT_NEAR(mesh.nodes[edge.second].norm(), R, 1e-15);
      }
    }
    EXPECT_EQ(boundary, 8 * k) << nr;
    EXPECT_EQ(mesh.node_groups.at("surface").size(), static_cast<std::size_t>(8 * k)) << nr;
    EXPECT_EQ(mesh.node_groups.count("axis"), 0u);
  }
}

TEST(Disc, HalfIsTheMeridianSection) {
  const double R = 0.5;
  for (int nr = 1; nr <= 12; ++nr) {
    const Mesh mesh = generate_mesh(disc_def(R, nr, true), ElementType::quad4);
    const auto [k, m] = ogrid_km(nr);
    EXPECT_EQ(mesh.element_count(), (4 * k * k + 8 * k * m) / 2) << nr;
    for (const Vec3& x : mesh.nodes) EXPECT_GE(x.x(), 0.0);
    // Half the full disc's polygon, exactly (same round-off bound).
    const double exact = polygon_area(R, 8 * k) / 2;
    EXPECT_NEAR(measure(mesh), exact, 1e-12 * exact) << nr;
    EXPECT_GE(worst_jacobian_ratio(mesh), 0.35) << nr;  // as the cylinder
    EXPECT_GT(min_node_distance(mesh), 0.1 * R / nr) << nr;

    // The axis: 2k+1 central-block nodes plus m on each ring block, at x == 0
    // exactly (positive zero), from y = -R to y = R.
    const std::vector<int>& axis = mesh.node_groups.at("axis");
    EXPECT_EQ(static_cast<int>(axis.size()), 2 * k + 1 + 2 * m) << nr;
    double ylo = 0, yhi = 0;
    for (int n : axis) {
      EXPECT_EQ(mesh.nodes[n].x(), 0.0);
      EXPECT_FALSE(std::signbit(mesh.nodes[n].x()));
      ylo = std::min(ylo, mesh.nodes[n].y());
      yhi = std::max(yhi, mesh.nodes[n].y());
    }
    EXPECT_DOUBLE_EQ(ylo, -R);
    EXPECT_DOUBLE_EQ(yhi, R);
    const std::set<int> on_axis(axis.begin(), axis.end());
    int not_in_group = 0;
    for (int i = 0; i < mesh.node_count(); ++i) {
      if (mesh.nodes[i].x() == 0.0 && !on_axis.count(i)) ++not_in_group;
    }
    EXPECT_EQ(not_in_group, 0);
    // Boundary: 4k rim segments plus 2k + 2m axis segments.
    int rim = 0, cut = 0;
    for (const auto& [edge, n] : edge_uses(mesh)) {
      EXPECT_LE(n, 2);
      if (n != 1) continue;
      if (on_axis.count(edge.first) && on_axis.count(edge.second)) {
        ++cut;
      } else {
        ++rim;
        EXPECT_NEAR(mesh.nodes[edge.first].norm(), R, 1e-15);
        EXPECT_NEAR(mesh.nodes[edge.second].norm(), R, 1e-15);
      }
    }
    EXPECT_EQ(rim, 4 * k) << nr;
    EXPECT_EQ(cut, 2 * k + 2 * m) << nr;
  }
}

}  // namespace
}  // namespace impact::mesh_test
