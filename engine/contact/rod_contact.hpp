// Contact between rods and of a rod with itself (issue 15): centreline
// segment against segment, the sum of the two radii as the contact
// distance. Per step the swept boxes of the segments (x^n to x^n + dt v*)
// go into an FCL BVH (broadphase/segment_search.hpp); each candidate pair's
// closest points at x^n (closest_points, parallel segments included) give
// the gap, the normal and the weights of the four nodes, and the pair is a
// contact when the predicted gap g^n + dt n . (v*_A - v*_B) closes. The
// contact enters the bi-potential solve as a node against master nodes
// (ContactPoint, model/step_types.hpp: the slave is A's node of larger
// weight). Self-contact skips pairs of segments closer along the rod than
// the bend of a radius r (pi r of rod between them: kNeighbourArc) lets
// meet.
#pragma once

#include <array>
#include <vector>

#include "model/model.hpp"
#include "model/step_types.hpp"
#include "segment_search.hpp"

namespace impact {

// The closest points of segments p0-p1 and q0-q1: p0 + s (p1 - p0) and
// q0 + t (q1 - q0), s and t in [0, 1] (Ericson 2005, Real-Time Collision
// Detection, Sec. 5.1.9, clamped form). Parallel segments (the two
// directions' cross product below 1e-12 of their lengths' product) have a
// line of closest points where they overlap: its midpoint, so that rods side
// by side touch at the middle of each segment pair's overlap.
struct SegmentClosest {
  double s = 0, t = 0;
  double distance = 0;
};
SegmentClosest closest_points(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

class RodContactSearch {
 public:
  // The rod pairs of the model (ContactPair::Kind::rods); empty without.
  explicit RodContactSearch(const Model& m);
  bool empty() const { return pairs_.empty(); }

  // Appends the active rod contacts to out (pair by pair, segment of A by
  // segment of B).
  void detect(const Model& m, const StepTimes& st, std::vector<ContactPoint>& out);

  // Rod pairs whose centrelines are closer than the sum of their radii d
  // less relative_tol d at t = 0 (issue 14: refused unless allowed): per
  // pair, the count of segment pairs, the deepest and the tolerance.
  struct Overlap {
    int pair = -1, count = 0;
    int segment_a = -1, segment_b = -1;  // the deepest, element ids in their rods
    double depth = 0, tol = 0;
  };
  std::vector<Overlap> initial_overlaps(const Model& m, double relative_tol);

  // The most contacts detect can append in one step (a bound for reserve).
  std::size_t most_contacts() const;

 private:
  struct RodSide {
    int body = -1, first_node = 0, nodes = 0;
    double radius = 0;
    std::vector<std::array<int, 2>> segments;  // body-local node ids
    std::vector<int> previous;                 // the segment before each (-1 at an open start)
    std::vector<int> next;                     // the segment after each (-1 at an open end)
    std::vector<double> arc, length;           // reference arc length at its start, its length
    double total = 0;
    bool closed = false;
  };
  struct PairSearch {
    int pair = -1;
    bool self = false;
    RodSide a, b;  // b == a for self-contact
    broadphase::SegmentSearch tree;
  };
  static RodSide side_of(const Model& m, int body);
  // Visits every candidate (segment i of A, segment j of B) at positions x
  // (x^n) and the end positions x1, calling f(i, j).
  template <class F>
  void candidates(PairSearch& p, const Model& m, const std::vector<Vec3>& x1, const F& f);
  static bool neighbours(const PairSearch& p, int i, int j);
  // Whether detect visits segments i of A and j of B (-1: no segment).
  static bool searched(const PairSearch& p, int i, int j) {
    return i >= 0 && j >= 0 && !(p.self && (i == j || neighbours(p, i, j)));
  }
  std::vector<PairSearch> pairs_;
  std::vector<Vec3> x0_, x1_;     // scratch: one rod's positions at both ends of the step
  std::vector<Vec3> x1_scratch_;  // scratch: x^n + dt v* of the model's nodes
  std::vector<int> stack_, hits_;
  // detect's contacts of one pair before the same touches are merged.
  struct Found {
    ContactPoint cp;
    int i, j;         // the segments of A and B
    double distance;  // of the centrelines
    Vec3 pa, pb;      // the closest points
  };
  std::vector<Found> found_;
  std::vector<int> found_from_;  // found_'s first entry of each segment of A (it is in A's order)
};

}  // namespace impact
