// FacetTree's own refit (level by level in parallel, issue 12: FCL's is a
// serial recursion) against FCL's refit of the same tree: every box the
// same numbers, after several deformations, on 1 and 2 threads; and the
// segment search of rod contact (SegmentSearch) against brute force.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "boundary_extraction.hpp"
#include "box.hpp"
#include "facet_tree.hpp"
#include "mesh_fixtures.hpp"
#include "segment_search.hpp"

namespace bp = impact::broadphase;
using Eigen::Vector3d;

namespace {

// FCL's tree over the facet boxes, built the way FacetTree builds its own
// (one degenerate triangle lo, hi, hi per facet): the same tree.
struct FclReference {
  fcl::BVHModel<fcl::AABBd> model;
  std::vector<fcl::Vector3d> vertices(const bp::Surface& s, const std::vector<Vector3d>& x) {
    std::vector<fcl::Vector3d> v;
    for (const auto& f : s.facets) {
      const bp::Box b = bp::facet_box(f, x);
      v.push_back(b.lo);
      v.push_back(b.hi);
    }
    return v;
  }
  FclReference(const bp::Surface& s, const std::vector<Vector3d>& x) {
    std::vector<fcl::Triangle> tris;
    for (int f = 0; f < s.facet_count(); ++f) tris.emplace_back(2 * f, 2 * f + 1, 2 * f + 1);
    model.beginModel(s.facet_count(), 2 * s.facet_count());
    model.addSubModel(vertices(s, x), tris);
    model.endModel();
  }
  void refit(const bp::Surface& s, const std::vector<Vector3d>& x) {
    model.beginReplaceModel();
    model.replaceSubModel(vertices(s, x));
    model.endReplaceModel(true, true);  // FCL's bottom-up refit
  }
};

// A twisted and waved copy of the reference positions: facets leave the
// ones they were grouped with, so every level of the tree changes.
std::vector<Vector3d> deformed(const std::vector<Vector3d>& x0, double amount) {
  std::vector<Vector3d> x = x0;
  for (Vector3d& p : x) {
    const double a = amount * p.z();
    const double c = std::cos(a), s = std::sin(a);
    p = Vector3d(c * p.x() - s * p.y(), s * p.x() + c * p.y(),
                 p.z() + 0.3 * amount * std::sin(3.0 * p.x()));
  }
  return x;
}

void expect_same_tree(const fcl::BVHModel<fcl::AABBd>& mine, const fcl::BVHModel<fcl::AABBd>& fcl) {
  ASSERT_EQ(mine.getNumBVs(), fcl.getNumBVs());
  int differing = 0;
  for (int i = 0; i < mine.getNumBVs(); ++i) {
    const auto& a = mine.getBV(i);
    const auto& b = fcl.getBV(i);
    // min and max are exact: the same numbers, not close ones.
    if (a.first_child != b.first_child || a.bv.min_ != b.bv.min_ || a.bv.max_ != b.bv.max_)
      ++differing;
  }
  EXPECT_EQ(differing, 0) << "of " << mine.getNumBVs() << " tree nodes";
}

TEST(FacetTree, RefitGivesFclsBoxes) {
  const bp::testing::VolumeMesh mesh = bp::testing::hex_box(12, 9, 7, 0.1);
  const bp::Surface surface = bp::extract_boundary(bp::VolumeType::hex8, mesh.connectivity);
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    // rebuild_ratio large: never rebuilt, so both trees keep one structure.
    bp::FacetTree tree(surface, mesh.nodes, 1e9);
    FclReference reference(surface, mesh.nodes);
    expect_same_tree(tree.model(), reference.model);
    for (double amount : {0.2, 0.7, 1.5}) {
      const std::vector<Vector3d> x = deformed(mesh.nodes, amount);
      EXPECT_FALSE(tree.refit(x));
      reference.refit(surface, x);
      expect_same_tree(tree.model(), reference.model);
      // The bounds are the root's box.
      EXPECT_EQ(tree.bounds().lo, reference.model.getBV(0).bv.min_);
      EXPECT_EQ(tree.bounds().hi, reference.model.getBV(0).bv.max_);
    }
    EXPECT_EQ(tree.builds(), 1);
    EXPECT_EQ(tree.refits(), 3);
  }
}

// SegmentSearch (rod contact): the hits of a box query are exactly the
// segments whose swept box (the four end positions at both ends of the
// step) overlaps it, by brute force, in increasing order, after the build
// and after refits that carry the points far from where the tree grouped
// them.
TEST(SegmentSearch, QueriesMatchBruteForceOverSweptBoxes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const int points = 201;
  std::vector<std::array<int, 2>> segments;
  for (int k = 0; k + 1 < points; ++k) segments.push_back({k, k + 1});  // a polyline
  bp::SegmentSearch search(segments, points);
  std::vector<Vector3d> x0(points), x1(points);
  for (int k = 0; k < points; ++k) x0[k] = Vector3d(0.01 * k, 0.1 * std::sin(0.1 * k), 0);
  std::vector<int> stack, hits;
  for (int round = 0; round < 4; ++round) {
    for (int k = 0; k < points; ++k) x1[k] = x0[k] + 0.05 * Vector3d(u(rng), u(rng), u(rng));
    search.update(x0, x1);
    for (int q = 0; q < 50; ++q) {
      const Vector3d c(u(rng), u(rng), u(rng));
      const bp::Box box{c - Vector3d::Constant(0.1), c + Vector3d::Constant(0.1)};
      hits.clear();
      search.query(box, stack, hits);
      std::vector<int> expected;
      for (int k = 0; k < search.size(); ++k) {
        bp::Box swept{x0[segments[k][0]], x0[segments[k][0]]};
        for (int end : segments[k])
          for (const Vector3d* y : {&x0[end], &x1[end]}) {
            swept.lo = swept.lo.cwiseMin(*y);
            swept.hi = swept.hi.cwiseMax(*y);
          }
        EXPECT_EQ(search.swept_box(k).lo, swept.lo);
        EXPECT_EQ(search.swept_box(k).hi, swept.hi);
        if (bp::overlaps(box, swept)) expected.push_back(k);
      }
      EXPECT_EQ(hits, expected) << "round " << round << ", query " << q;
    }
    // The next step starts where this one ended, folded back on itself.
    for (int k = 0; k < points; ++k)
      x0[k] =
          Vector3d(x1[k].x() * std::cos(3.0 * round), x1[k].y(), x1[k].x() * std::sin(3.0 * round));
  }
}

}  // namespace
