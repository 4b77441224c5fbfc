// The mortar integrals of engine/contact/mortar.hpp: the dual basis's
// biorthogonality (matching facets give the node-to-node weights), the
// patch identity sum_s int psi_s N_m = int N_m on non-matching grids (what
// makes the contact patch test pass), coverage, and the facing rule.
// Tolerances: the integrals are exact polynomials on parallelograms (degree
// 4 against a degree-5 rule), so 1e-12 relative is round-off.
#include <gtest/gtest.h>

#include <vector>

#include "contact/mortar.hpp"

namespace impact {
namespace {

constexpr double kRoundOff = 1e-12;

// A w x w grid of quads over [x0, x0 + L]^2 at height z, node ids from
// `first`; `down` reverses the loops (outward normal -z: a lower body's top
// has +z, an upper body's bottom -z).
struct Grid {
  int n;
  double h, x0, z;
  int first;
  bool down;
  Vec3 node(int i, int j) const { return Vec3(x0 + i * h, x0 + j * h, z); }
  int id(int i, int j) const { return first + j * (n + 1) + i; }
  MortarMaster facet(int i, int j) const {
    MortarMaster f;
    f.corners = 4;
    const int ci[4] = {i, i + 1, i + 1, i}, cj[4] = {j, j, j + 1, j + 1};
    for (int k = 0; k < 4; ++k) {
      const int kk = down ? 3 - k : k;
      f.x[kk] = node(ci[k], cj[k]);
      f.node[kk] = id(ci[k], cj[k]);
    }
    return f;
  }
  std::vector<MortarMaster> facets() const {
    std::vector<MortarMaster> out;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) out.push_back(facet(i, j));
    return out;
  }
};

MortarFacet integrate(const MortarMaster& slave, const std::vector<MortarMaster>& masters, bool radial = false) {
  MortarFacet out;
  integrate_mortar_facet(std::span<const Vec3>(slave.x.data(), slave.corners), masters, radial, out);
  return out;
}

double weight(const MortarFacet& f, int corner, int node) {
  for (int j = 0; j < f.count; ++j)
    if (f.node[j] == node) return f.integral[corner][j];
  return 0.0;
}

TEST(Mortar, MatchingFacetsGiveNodeToNodeWeights) {
  // A slave quad (normal +z) under the same quad of a master (normal -z).
  const Grid slave{1, 0.002, 0.0, 0.0, 0, false}, master{1, 0.002, 0.0, 0.0, 100, true};
  const MortarMaster s = slave.facet(0, 0);
  const MortarFacet f = integrate(s, master.facets());
  ASSERT_TRUE(f.complete());
  EXPECT_NEAR(f.area, 4e-6, kRoundOff * 4e-6);
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) {
      // int psi_i N_k = delta_ik int phi_i = delta_ik A / 4 (master node
      // 100 + id is the one above slave node id).
      const int mnode = 100 + s.node[k];
      EXPECT_NEAR(weight(f, i, mnode), i == k ? 1e-6 : 0.0, kRoundOff * 1e-6) << i << " " << k;
    }
}

TEST(Mortar, TriangleDualBasisIsBiorthogonal) {
  MortarMaster s, m;
  s.corners = m.corners = 3;
  s.x = {Vec3(0, 0, 0), Vec3(0.003, 0, 0), Vec3(0.001, 0.002, 0), Vec3::Zero()};
  s.node = {0, 1, 2, -1};
  // The same triangle facing it (loop reversed), node ids 10 + i.
  m.x = {s.x[2], s.x[1], s.x[0], Vec3::Zero()};
  m.node = {12, 11, 10, -1};
  const MortarFacet f = integrate(s, {m});
  ASSERT_TRUE(f.complete());
  const double A = 0.5 * 0.003 * 0.002;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(weight(f, i, 10 + k), i == k ? A / 3 : 0.0, kRoundOff * A);
}

// The identity the patch test rests on: over a 3 x 3 slave grid under a
// 2 x 2 master grid (non-matching), sum over slave facets and corners of
// int psi_s N_m is int N_m over the face, the master node's share h^2 (1,
// 1/2, 1/4 inside, on an edge, at a corner).
TEST(Mortar, SlaveDualBasisSumsToTheMasterShares) {
  const Grid slave{3, 0.01 / 3, 0.0, 0.0, 0, false}, master{2, 0.005, 0.0, 0.0, 100, true};
  const auto masters = master.facets();
  std::vector<double> share(9, 0.0);
  for (const MortarMaster& s : slave.facets()) {
    const MortarFacet f = integrate(s, masters);
    ASSERT_TRUE(f.complete());
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < f.count; ++j) share[f.node[j] - 100] += f.integral[i][j];
  }
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) {
      const double exact = 0.005 * 0.005 * (i == 1 ? 1.0 : 0.5) * (j == 1 ? 1.0 : 0.5);
      EXPECT_NEAR(share[j * 3 + i], exact, kRoundOff * 1e-4) << i << " " << j;
    }
}

TEST(Mortar, PartialCoverAndNonFacingFacets) {
  const Grid slave{1, 0.002, 0.0, 0.0, 0, false};
  const MortarMaster s = slave.facet(0, 0);
  // A master quad shifted by half its size along x and y.
  Grid half{1, 0.002, 0.001, 0.0, 100, true};
  const MortarFacet f = integrate(s, {half.facet(0, 0)});
  EXPECT_FALSE(f.complete());
  // The overlap is [0.001, 0.002] x [0.001, 0.002]: a quarter of the area.
  EXPECT_NEAR(f.covered, 0.25 * f.area, kRoundOff * f.area);
  // A master facet with the slave's own orientation (not facing) is skipped.
  const Grid same{1, 0.002, 0.0, 0.0, 100, false};
  const MortarFacet g = integrate(s, same.facets());
  EXPECT_EQ(g.covered, 0.0);
  EXPECT_EQ(g.count, 0);
}

// 2D with the axisymmetric measure r dr: slave segments of [0, 0.01] in 3
// (outward normal +y: running in -x) under master segments in 2 (normal -y,
// running in +x); sum_s int psi_s N_m r dr = int N_m r dr.
TEST(Mortar, SegmentsWithTheRadialMeasure) {
  std::vector<MortarMaster> masters;
  for (int k = 0; k < 2; ++k) {
    MortarMaster m;
    m.corners = 2;
    m.x[0] = Vec3(0.005 * k, 0, 0);
    m.x[1] = Vec3(0.005 * (k + 1), 0, 0);
    m.node[0] = 100 + k;
    m.node[1] = 101 + k;
    masters.push_back(m);
  }
  std::vector<double> share(3, 0.0);
  double area = 0;
  for (int k = 0; k < 3; ++k) {
    const Vec3 a(0.01 * (k + 1) / 3, 0, 0), b(0.01 * k / 3, 0, 0);
    const Vec3 seg[2] = {a, b};
    MortarFacet f;
    integrate_mortar_facet(std::span<const Vec3>(seg, 2), masters, true, f);
    ASSERT_TRUE(f.complete());
    area += f.area;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < f.count; ++j) share[f.node[j] - 100] += f.integral[i][j];
  }
  EXPECT_NEAR(area, 0.5 * 0.01 * 0.01, kRoundOff * 1e-4);  // int_0^R r dr
  // int N_m r dr on elements of h = 0.005: h (2 r_m + r_other) / 6 per side.
  const double h = 0.005;
  const double exact[3] = {h * h / 6, h * (2 * h + 0) / 6 + h * (2 * h + 2 * h) / 6, h * (2 * 2 * h + h) / 6};
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(share[j], exact[j], kRoundOff * 1e-4) << j;
}

}  // namespace
}  // namespace impact
