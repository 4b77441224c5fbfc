// The cubed-sphere O-grid (engine/mesh/generate_sphere.cpp): counts,
// conformity, volume, Jacobians, symmetry, placement and its surface group.
#include "mesh/mesh_fixture.hpp"

namespace impact::mesh_test {
namespace {

// --- sphere ---------------------------------------------------------------------

// The six faces of a VTK_HEXAHEDRON, each ordered so that its normal
// (right-hand rule) points out of a positive-Jacobian hex.
constexpr int kHexFace[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

struct HexFaces {
  std::vector<std::array<int, 4>> boundary;  // faces of one hex only, outward order
  int shared = 0;                            // faces of exactly two hexes
  int overused = 0;                          // faces of three or more (never in a mesh)
};

HexFaces hex_faces(const Mesh& mesh) {
  std::map<std::array<int, 4>, std::pair<int, std::array<int, 4>>> uses;
  for (int e = 0; e < mesh.element_count(); ++e) {
    for (const auto& f : kHexFace) {
      std::array<int, 4> ids;
      for (int a = 0; a < 4; ++a) ids[a] = mesh.connectivity[8 * e + f[a]];
      std::array<int, 4> key = ids;
      std::sort(key.begin(), key.end());
      auto& u = uses[key];
      ++u.first;
      u.second = ids;
    }
  }
  HexFaces out;
  for (const auto& [key, u] : uses) {
    if (u.first == 1) out.boundary.push_back(u.second);
    if (u.first == 2) ++out.shared;
    if (u.first > 2) ++out.overused;
  }
  return out;
}

// Volume enclosed by bilinear quads (outward order) about `centre`, by the
// divergence theorem: V = 1/3 sum of int x . (x_s x x_t) ds dt, the integrand
// of degree 2 in each of s and t, so 2-point Gauss is exact.
double enclosed_volume(const Mesh& mesh, const std::vector<std::array<int, 4>>& faces,
                       const Vec3& centre) {
  const double g = 1 / std::sqrt(3.0);
  double sum = 0;
  for (const auto& f : faces) {
    for (const auto& q : kQuadCorner) {
      const double s = g * q[0], t = g * q[1];
      Vec3 x = Vec3::Zero(), xs = Vec3::Zero(), xt = Vec3::Zero();
      for (int a = 0; a < 4; ++a) {
        const Vec3 p = mesh.nodes[f[a]] - centre;
        const double sa = kQuadCorner[a][0], ta = kQuadCorner[a][1];
        x += p * (1 + sa * s) * (1 + ta * t) / 4;
        xs += p * sa * (1 + ta * t) / 4;
        xt += p * (1 + sa * s) * ta / 4;
      }
      sum += x.dot(xs.cross(xt));
    }
  }
  return sum / 3;
}

// Worst scaled Jacobian (det of the three unit edge vectors at a corner) of
// a hex mesh.
double worst_scaled_jacobian(const Mesh& mesh) {
  // At corner a of the reference cube, its three edges go to the corners
  // that differ from it in one coordinate, in x, y, z order: right-handed
  // for a positive-Jacobian hex.
  double worst = 1;
  for (int e = 0; e < mesh.element_count(); ++e) {
    for (int a = 0; a < 8; ++a) {
      Eigen::Matrix3d J;
      for (int d = 0; d < 3; ++d) {
        int b = 0;
        for (int c = 0; c < 8; ++c) {
          bool differs_only_in_d = true;
          for (int dd = 0; dd < 3; ++dd) {
            if ((kHexCorner[c][dd] != kHexCorner[a][dd]) != (dd == d)) differs_only_in_d = false;
          }
          if (differs_only_in_d) b = c;
        }
        const Vec3 edge =
            mesh.nodes[mesh.connectivity[8 * e + b]] - mesh.nodes[mesh.connectivity[8 * e + a]];
        J.col(d) = kHexCorner[b][d] > kHexCorner[a][d] ? edge.normalized() : (-edge).normalized();
      }
      worst = std::min(worst, J.determinant());
    }
  }
  return worst;
}

TEST(Sphere, CountsFollowTheDocumentedMapping) {
  // radial 8 -> k = 4, m = 4: an 8^3 central block and six 8 x 8 x 4 frusta.
  const Mesh m8 = generate_mesh(sphere_def(0.01, 8), ElementType::hex8);
  EXPECT_EQ(m8.type, ElementType::hex8);
  EXPECT_EQ(m8.element_count(), 512 + 6 * 64 * 4);  // 2048
  EXPECT_EQ(m8.node_count(), 729 + 4 * 386);        // 2273
  EXPECT_EQ(m8.node_groups.at("surface").size(), 386u);

  for (int nr = 1; nr <= 12; ++nr) {
    const auto [k, m] = ogrid_km(nr);
    const Mesh mesh = generate_mesh(sphere_def(1.0, nr), ElementType::hex8);
    // (2k)^3 central cells + 6 frusta of (2k)^2 x m; nodes: the central
    // block's (2k+1)^3, then each frustum layer is a closed cube-sphere shell
    // of 6 (2k)^2 + 2 nodes once the seams are merged.
    EXPECT_EQ(mesh.element_count(), 8 * k * k * k + 24 * k * k * m) << nr;
    EXPECT_EQ(mesh.node_count(), (2 * k + 1) * (2 * k + 1) * (2 * k + 1) + m * (24 * k * k + 2))
        << nr;
    EXPECT_EQ(mesh.node_groups.at("surface").size(), static_cast<std::size_t>(24 * k * k + 2))
        << nr;
    // "radial: nr" should look like nr spherical shells of cubic cells,
    // 4/3 pi nr^3 cells; the O-grid has 4 nr^3 for even nr, and fewer for
    // odd nr, whose central block is the smaller part: 56 cells at nr = 3
    // (k = 1, m = 2), 0.50 of 4/3 pi 27, then 0.67 at 5. Within [0.45, 2]
    // for nr >= 2.
    if (nr >= 2) {
      const double ratio = mesh.element_count() / (4.0 / 3.0 * pi * nr * nr * nr);
      EXPECT_GT(ratio, 0.45) << nr;
      EXPECT_LT(ratio, 2.0) << nr;
    }
  }
}

TEST(Sphere, ConformingAndVolumeOfTheInscribedSurface) {
  const double R = 0.02;
  const Vec3 origin(0.1, -0.2, 0.3);
  for (int nr : {1, 2, 3, 5, 8, 12}) {
    const Mesh mesh = generate_mesh(sphere_def(R, nr, origin), ElementType::hex8);
    const auto [k, m] = ogrid_km(nr);
    // Conforming: every face in one or two hexes; the faces in one are the
    // 6 (2k)^2 surface quads, all four nodes on the sphere.
    const HexFaces faces = hex_faces(mesh);
    EXPECT_EQ(faces.overused, 0) << nr;
    ASSERT_EQ(faces.boundary.size(), static_cast<std::size_t>(24 * k * k)) << nr;
    for (const auto& f : faces.boundary) {
      for (int n : f) EXPECT_NEAR((mesh.nodes[n] - origin).norm(), R, 1e-15) << nr;
    }
    // The hexes fill exactly the volume their surface quads enclose (the
    // polyhedral volume, bilinear faces): both sides exact to round-off, so
    // 1e-12 relative; a gap, an overlap or an inverted hex would break it.
    const double volume = measure(mesh);
    const double enclosed = enclosed_volume(mesh, faces.boundary, origin);
    EXPECT_NEAR(volume, enclosed, 1e-12 * enclosed) << nr;
    // Against the ball: each surface quad is a convex combination of its
    // corners, which lie on the sphere, so the mesh is inside the ball
    // (deficit > 0). If all corners of every quad are within an angle rho of
    // the quad's mean direction, every point of the surface is at least
    // R cos(rho) from the centre, and the surface, which encloses the centre,
    // encloses the ball of that radius: deficit <= 1 - cos^3(rho).
    double rho = 0;
    for (const auto& f : faces.boundary) {
      Vec3 mean = Vec3::Zero();
      for (int n : f) mean += (mesh.nodes[n] - origin).normalized();
      mean.normalize();
      for (int n : f) {
        const double c = std::clamp(mean.dot((mesh.nodes[n] - origin).normalized()), -1.0, 1.0);
        rho = std::max(rho, std::acos(c));
      }
    }
    const double ball = 4.0 / 3.0 * pi * R * R * R;
    const double deficit = 1 - volume / ball;
    EXPECT_GT(deficit, 0) << nr;
    EXPECT_LE(deficit, 1 - std::pow(std::cos(rho), 3)) << nr;
    // The surface spacing is about pi R / (4k) at the faces' centres (the
    // disc's rim spacing), so rho ~ pi / (4 sqrt(2) k) = 0.56 / k; measured
    // 0.55 at k = 1, 0.15 at k = 4 (the cube-corner quads are skewed), for
    // bounds of 38% and 3.4% and deficits of 23% and 1.7%.
    EXPECT_LT(rho, 0.75 / k) << nr;
  }
}

TEST(Sphere, PositiveJacobianQualityAndSizes) {
  for (int nr = 1; nr <= 14; ++nr) {
    const double R = 1.0;
    const Mesh mesh = generate_mesh(sphere_def(R, nr), ElementType::hex8);
    // min/max corner det per hex, every corner positive (worst_jacobian_ratio
    // checks). Measured (mesh_generators.cpp): 0.13 at nr = 1, 2, where one
    // frustum cell spans from the block (0.47 to 0.63 R) to R and its outer
    // face has three times the area of its inner one; 0.16 at 3, 0.25 at 4, rising to 0.44 at 8
    // and 0.60 at 14. Asserted with margin: 0.1, and 0.35 from nr = 8.
    const double ratio = worst_jacobian_ratio(mesh);
    EXPECT_GE(ratio, nr >= 8 ? 0.35 : 0.1) << nr;
    // Angles: worst scaled Jacobian 0.675 measured (nr = 1, 2), 0.74 from
    // nr = 6; a folded or flattened corner would be near 0.
    EXPECT_GE(worst_scaled_jacobian(mesh), 0.6) << nr;
    // Sizes as the cylinder's: edges 0.72 h to 2.3 h (h = R / nr, nr = 1 made
    // as 2), asserted within [0.6 h, 2.5 h]; the shortest edge sets the
    // stable step.
    const double h = R / std::max(nr, 2);
    const auto [lo, hi] = edge_range(mesh);
    EXPECT_GE(lo, 0.6 * h) << nr;
    EXPECT_LE(hi, 2.5 * h) << nr;
  }
}

TEST(Sphere, NoDuplicateNodesAndSymmetric) {
  for (int nr : {1, 2, 3, 6, 9}) {
    const double R = 0.05;
    const Mesh mesh = generate_mesh(sphere_def(R, nr), ElementType::hex8);
    // As the cylinder: the shortest edges are 0.72 h, an unmerged seam node
    // would sit ~1e-16 h from its twin.
    EXPECT_GT(min_node_distance(mesh), 0.1 * R / nr) << nr;
    // Mirror-symmetric about the three coordinate planes (the cubed sphere
    // is): every mirrored node has a twin within round-off.
    for (int d = 0; d < 3; ++d) {
      int unmatched = 0;
      for (const Vec3& x : mesh.nodes) {
        Vec3 y = x;
        y[d] = -y[d];
        double best = INFINITY;
        for (const Vec3& z : mesh.nodes) best = std::min(best, (z - y).norm());
        if (best > 1e-14 * R) ++unmatched;
      }
      EXPECT_EQ(unmatched, 0) << nr << " plane " << d;
    }
  }
}

TEST(Sphere, CentredAtOriginWithSurfaceGroup) {
  const double R = 0.01;
  const Vec3 origin(1.0, -2.0, 3.0);
  for (int nr : {1, 4, 7}) {
    const Mesh mesh = generate_mesh(sphere_def(R, nr, origin), ElementType::hex8);
    // One node exactly at the centre (the central block's middle, snapped),
    // and the six poles exactly at +-R along each axis, up to the rounding
    // of origin + R.
    int centre = 0;
    Vec3 lo = mesh.nodes[0], hi = mesh.nodes[0];
    for (const Vec3& x : mesh.nodes) {
      if (x == origin) ++centre;
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    EXPECT_EQ(centre, 1) << nr;
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(lo[d], origin[d] - R) << nr;
      EXPECT_EQ(hi[d], origin[d] + R) << nr;
    }
    // The surface group: exactly the nodes at r = R (1e-14 covers the
    // rounding of the origin shift), each once, ascending.
    const std::vector<int>& surface = mesh.node_groups.at("surface");
    EXPECT_TRUE(std::is_sorted(surface.begin(), surface.end()));
    EXPECT_EQ(std::adjacent_find(surface.begin(), surface.end()), surface.end());
    const std::set<int> in_group(surface.begin(), surface.end());
    for (int i = 0; i < mesh.node_count(); ++i) {
      const double r = (mesh.nodes[i] - origin).norm();
      if (in_group.count(i)) {
        EXPECT_NEAR(r, R, 1e-14) << nr;
      } else {
        EXPECT_LT(r, R * (1 - 0.1 / std::max(nr, 2))) << nr;  // an interior node is a layer inside
      }
    }
    EXPECT_EQ(mesh.node_groups.size(), 1u);
  }
}

TEST(Sphere, Deterministic) {
  const MeshDef def = sphere_def(0.01, 5, Vec3(0.1, 0.2, 0.3));
  const Mesh a = generate_mesh(def, ElementType::hex8);
  const Mesh b = generate_mesh(def, ElementType::hex8);
  ASSERT_EQ(a.node_count(), b.node_count());
  for (int i = 0; i < a.node_count(); ++i) EXPECT_EQ(a.nodes[i], b.nodes[i]);
  EXPECT_EQ(a.connectivity, b.connectivity);
  EXPECT_EQ(a.node_groups, b.node_groups);
}

}  // namespace
}  // namespace impact::mesh_test
