// One body's facet boxes in an FCL BVHModel<AABB>: FCL builds the tree and
// refits it bottom-up every step; the margin query that walks it is ours.
// Internal to broadphase/ (it includes FCL headers; candidate_search.hpp
// does not).
//
// FCL is fed one degenerate triangle (lo, hi, hi) per facet, lo and hi being
// the corners of the facet's box, rather than the surface's own triangles.
// FCL's AABB of that triangle is exactly the facet box, so a tree leaf is
// the facet box for triangles, quads (which FCL cannot hold as one
// primitive) and 2D segments alike, and leaf id == facet id. Splitting quads
// into two triangles was rejected: the union of the two triangle boxes can
// miss corners of the quad's box, so the tree would not answer the same
// question as the brute force.
#pragma once

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/utility.h>  // fcl::fit, which BVH_model's refit uses but does not include
#include <fcl/narrowphase/collision_object.h>

#include <memory>
#include <span>
#include <vector>

#include "box.hpp"
#include "surface.hpp"

namespace impact::broadphase {

class FacetTree {
 public:
  // Builds the tree on positions x. rebuild_ratio: see refit().
  FacetTree(const Surface& s, std::span<const Eigen::Vector3d> x, double rebuild_ratio);

  // New positions, same topology. Refits bottom-up, in parallel one tree
  // level at a time (FCL's own refit, endReplaceModel(true, true), is
  // serial: the same boxes), then the geometry's and the object's boxes
  // (the caller updates the manager). Rebuilds instead, with FCL's
  // replaceSubModel and endReplaceModel(false), when the refit has degraded
  // (degradation() > rebuild_ratio). Returns true on a rebuild. FCL's copy
  // of the vertices is brought up to date on a rebuild only: nothing here
  // reads it in between.
  bool refit(std::span<const Eigen::Vector3d> x);

  // Appends to hits every facet whose box overlaps q (box.hpp). stack is
  // scratch space owned by the caller, so concurrent queries are safe.
  void query(const Box& q, std::vector<int>& stack, std::vector<int>& hits) const;

  // Quality of a tree: the summed extent (dx + dy + dz) of its internal
  // boxes over the extent of its root box. Scale-free: a rigid motion or a
  // uniform stretch leaves it unchanged, while motion that carries facets away
  // from the ones they were grouped with (twist, folding over, strong shear)
  // swells the internal boxes faster than the root. degradation() is the
  // current quality over the quality right after the last build.
  // Rejected: the same sum without normalising (it fires on every uniform
  // stretch and misses a beam wound onto itself, whose root box shrinks);
  // normalising by the leaves (leaves swell as much under distortion, so it
  // never fires); volume or surface area in place of the extent (they vanish
  // for the flat boxes of 2D bodies and axis-aligned faces).
  // Measured (30x30x10 and 120x4x4 hex blocks, query visits of the refit tree
  // over a fresh one, margin h/2): twist 3.98x at degradation 5.2, beam wound
  // twice 1.72x at 3.3, random noise of 4 h only 1.05x at 3.6, and a wave of
  // amplitude 12 h 0.62x at 2.0 (FCL's mean split can do worse than the refit).
  // So the trigger is a heuristic, not a promise: its job is to fire on large
  // relative motion and never on small; each rebuild resets the reference, so
  // rebuilds stay rare (one per doubling) whether or not they pay.
  double quality() const;
  double degradation() const { return fresh_quality_ > 0 ? quality() / fresh_quality_ : 1.0; }

  const Box& bounds() const { return bounds_; }
  const Box& facet_box(int f) const { return boxes_[f]; }
  fcl::CollisionObjectd* object() const { return object_.get(); }
  const fcl::BVHModel<fcl::AABBd>& model() const { return *model_; }
  int builds() const { return builds_; }
  int refits() const { return refits_; }

 private:
  void compute_boxes(std::span<const Eigen::Vector3d> x);
  void index_levels();   // after a build: the nodes by level, for refit_levels
  void refit_levels();   // the tree's boxes from boxes_, bottom-up in parallel
  void finish_update();  // local AABB, object AABB, bounds

  const Surface* surface_;  // owned by the caller, outlives the tree
  double rebuild_ratio_;
  std::vector<Box> boxes_;               // facet boxes at the last update
  std::vector<fcl::Vector3d> vertices_;  // 2 per facet: lo, hi
  std::shared_ptr<fcl::BVHModel<fcl::AABBd>> model_;
  std::unique_ptr<fcl::CollisionObjectd> object_;
  Box bounds_;
  // The tree's leaves, and its internal nodes deepest level first: level l
  // is internal_by_level_[level_start_[l] .. level_start_[l + 1]).
  std::vector<int> leaves_, internal_by_level_, level_start_;
  double fresh_quality_ = 1;
  int builds_ = 0, refits_ = 0;
};

}  // namespace impact::broadphase
