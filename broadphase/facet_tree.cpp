#include "facet_tree.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace impact::broadphase {
namespace {

double extent(const fcl::AABBd& b) { return (b.max_ - b.min_).sum(); }

void check(int code, const char* call) {
  if (code != fcl::BVH_OK)
    throw std::runtime_error(std::string("FacetTree: FCL ") + call + " failed with code " +
                             std::to_string(code));
}

}  // namespace

FacetTree::FacetTree(const Surface& s, std::span<const Eigen::Vector3d> x, double rebuild_ratio)
    : surface_(&s), rebuild_ratio_(rebuild_ratio) {
  if (s.facets.empty()) throw std::invalid_argument("FacetTree: empty surface");
  compute_boxes(x);
  const int n = s.facet_count();
  std::vector<fcl::Triangle> tris;
  tris.reserve(static_cast<std::size_t>(n));
  for (int f = 0; f < n; ++f) tris.emplace_back(2 * f, 2 * f + 1, 2 * f + 1);

  model_ = std::make_shared<fcl::BVHModel<fcl::AABBd>>();
  check(model_->beginModel(n, 2 * n), "beginModel");
  check(model_->addSubModel(vertices_, tris), "addSubModel");
  check(model_->endModel(), "endModel");
  object_ = std::make_unique<fcl::CollisionObjectd>(model_);
  index_levels();
  finish_update();
  builds_ = 1;
  fresh_quality_ = quality();
}

void FacetTree::index_levels() {
  // FCL stores a node's children at first_child and first_child + 1.
  const int n = model_->getNumBVs();
  std::vector<int> depth(static_cast<std::size_t>(n), 0);
  int deepest = 0;
  // Children come after their parent in FCL's array (the build recurses
  // depth first, a node before its subtrees): one pass in index order.
  for (int i = 0; i < n; ++i) {
    const auto& node = model_->getBV(i);
    if (node.isLeaf()) continue;
    for (int c : {node.leftChild(), node.rightChild()}) {
      if (c <= i) throw std::logic_error("FacetTree: FCL stored a child before its parent");
      depth[c] = depth[i] + 1;
    }
    deepest = std::max(deepest, depth[i]);
  }
  level_start_.assign(static_cast<std::size_t>(deepest) + 2, 0);
  leaves_.clear();
  for (int i = 0; i < n; ++i) {
    if (model_->getBV(i).isLeaf())
      leaves_.push_back(i);
    else
      ++level_start_[static_cast<std::size_t>(deepest - depth[i]) + 1];
  }
  for (std::size_t l = 1; l < level_start_.size(); ++l) level_start_[l] += level_start_[l - 1];
  internal_by_level_.resize(static_cast<std::size_t>(level_start_.back()));
  std::vector<int> fill(level_start_.begin(), level_start_.end() - 1);
  for (int i = 0; i < n; ++i)
    if (!model_->getBV(i).isLeaf())
      internal_by_level_[static_cast<std::size_t>(fill[deepest - depth[i]]++)] = i;
}

void FacetTree::refit_levels() {
  // The leaves first (each leaf's box is its facet's: FCL's fit of the
  // triangle (lo, hi, hi)), then the internal nodes one level at a time
  // from the deepest, each level in parallel: a node's box is the union
  // of its children's, as FCL's bottom-up refit computes it (min and max
  // are exact, so the tree holds the same numbers as FCL's serial refit).
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, leaves_.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t k = r.begin(); k < r.end(); ++k) {
                        auto& node = model_->getBV(leaves_[k]);
                        const Box& b = boxes_[static_cast<std::size_t>(node.primitiveId())];
                        node.bv = fcl::AABBd(b.lo, b.hi);
                      }
                    });
  for (std::size_t l = 0; l + 1 < level_start_.size(); ++l) {
    tbb::parallel_for(
        tbb::blocked_range<int>(level_start_[l], level_start_[l + 1], 512),
        [&](const tbb::blocked_range<int>& r) {
          for (int k = r.begin(); k < r.end(); ++k) {
            auto& node = model_->getBV(internal_by_level_[static_cast<std::size_t>(k)]);
            node.bv = model_->getBV(node.leftChild()).bv + model_->getBV(node.rightChild()).bv;
          }
        });
  }
}

void FacetTree::compute_boxes(std::span<const Eigen::Vector3d> x) {
  const auto& facets = surface_->facets;
  boxes_.resize(facets.size());
  vertices_.resize(2 * facets.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, facets.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t f = r.begin(); f < r.end(); ++f) {
                        boxes_[f] = broadphase::facet_box(facets[f], x);
                        vertices_[2 * f] = boxes_[f].lo;
                        vertices_[2 * f + 1] = boxes_[f].hi;
                      }
                    });
}

void FacetTree::finish_update() {
  // The geometry's local box is the root's (FCL's computeLocalAABB would
  // take it from the vertices, serially; they give the same box), its
  // radius the root's half diagonal (FCL's is the farthest vertex from the
  // centre: at most that). The object's box follows (identity transform).
  const fcl::AABBd& root = model_->getBV(0).bv;
  model_->aabb_local = root;
  model_->aabb_center = root.center();
  model_->aabb_radius = 0.5 * (root.max_ - root.min_).norm();
  object_->computeAABB();
  bounds_ = {root.min_, root.max_};
}

bool FacetTree::refit(std::span<const Eigen::Vector3d> x) {
  compute_boxes(x);
  refit_levels();
  ++refits_;
  bool rebuilt = false;
  if (degradation() > rebuild_ratio_) {
    // Same vertices again; refit = false makes FCL rebuild the tree on them.
    check(model_->beginReplaceModel(), "beginReplaceModel");
    check(model_->replaceSubModel(vertices_), "replaceSubModel");
    check(model_->endReplaceModel(false, true), "endReplaceModel");
    index_levels();
    ++builds_;
    fresh_quality_ = quality();
    rebuilt = true;
  }
  finish_update();
  return rebuilt;
}

double FacetTree::quality() const {
  // Summed in fixed blocks in a fixed order (the same sum for any thread
  // count; not bitwise the serial sum of before, which only moves the
  // rebuild trigger by rounding).
  const int n = model_->getNumBVs();
  const double internal = tbb::parallel_deterministic_reduce(
      tbb::blocked_range<int>(0, n, 2048), 0.0,
      [&](const tbb::blocked_range<int>& r, double acc) {
        for (int i = r.begin(); i < r.end(); ++i) {
          const auto& node = model_->getBV(i);
          if (!node.isLeaf()) acc += extent(node.bv);
        }
        return acc;
      },
      [](double a, double b) { return a + b; });
  // A single facet has no internal box; all facets at one point, no extent:
  // nothing to degrade.
  const double root = extent(model_->getBV(0).bv);
  return root > 0 ? internal / root : 0.0;
}

void FacetTree::query(const Box& q, std::vector<int>& stack, std::vector<int>& hits) const {
  stack.clear();
  stack.push_back(0);
  while (!stack.empty()) {
    const auto& node = model_->getBV(stack.back());
    stack.pop_back();
    const Box b{node.bv.min_, node.bv.max_};
    if (!overlaps(q, b)) continue;
    if (node.isLeaf()) {
      // The exact test on our own facet box (equal to the leaf's, see the
      // header), the same test the brute force makes.
      const int f = node.primitiveId();
      if (overlaps(q, boxes_[f])) hits.push_back(f);
    } else {
      stack.push_back(node.rightChild());
      stack.push_back(node.leftChild());
    }
  }
}

}  // namespace impact::broadphase
