// Candidates between line segments (rod centrelines, issue 15): the swept
// box of every segment over a step, in an FCL BVH (facet_tree.hpp), and a
// box query against it. FCL stays behind this header, as behind
// candidate_search.hpp.
//
// A segment (a, b) moves from x0 to x1 over the step: its swept volume lies
// in the convex hull of its four end positions, whose box is the leaf box.
// The tree holds them as four-point facets (a, b, a', b') over the 2N
// positions x0 then x1, so FacetTree's refit, rebuild and exact leaf test
// serve unchanged.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <span>
#include <vector>

#include "box.hpp"

namespace impact::broadphase {

class FacetTree;

class SegmentSearch {
 public:
  // segments: point ids (0 <= id < points) of each segment's two ends.
  SegmentSearch(std::vector<std::array<int, 2>> segments, int points);
  ~SegmentSearch();
  SegmentSearch(SegmentSearch&&) noexcept;
  SegmentSearch& operator=(SegmentSearch&&) noexcept;

  // The points at the start (x0) and the end (x1) of the step: refits the
  // tree (builds it the first time; rebuilds it when the refit has
  // degraded, as CandidateSearch does, rebuild_ratio 4).
  void update(std::span<const Eigen::Vector3d> x0, std::span<const Eigen::Vector3d> x1);

  // The swept box of segment k after the last update.
  const Box& swept_box(int k) const;

  // Appends to hits every segment whose swept box overlaps q, in
  // increasing order. stack is the caller's scratch space: concurrent
  // queries are safe.
  void query(const Box& q, std::vector<int>& stack, std::vector<int>& hits) const;

  int size() const { return static_cast<int>(segments_.size()); }

 private:
  std::vector<std::array<int, 2>> segments_;
  int points_ = 0;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace impact::broadphase
