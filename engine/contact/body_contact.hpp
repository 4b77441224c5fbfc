// Contact between deformable bodies (and of a body with itself): the
// broadphase (FCL BVHs, broadphase/) finds candidate (slave node, master
// facet) pairs on the predicted positions; exact closest-point geometry
// (contact_geometry.hpp) gives the gap, the normal and the master shape
// functions at x^n. Two-pass: for a pair [A, B] the nodes of A are slaves on
// the facets of B and those of B on the facets of A. The first pass takes
// the finer surface's nodes as slaves; the second skips the facets whose
// nodes are all in contact from the first (there it would repeat the same
// constraint, and redundant constraints stall the Gauss-Seidel solve). The
// first pass's slaves whose facets the master covers take mortar weights
// (mortar.hpp) in place of the closest point's N_i.
//
// A rod against a solid (ContactPair::rod_radius > 0) is one pass: the rod's
// nodes, spheres of the section's radius r about the centreline, are the
// slaves on the solid's facets (its surface here holds the rod's segments,
// two-node facets, for the slave node list only). The gap is the node's
// signed distance to the facet less r; the closest point's direction is
// the normal on edges and corners too (a sphere meets a convex edge along
// it, so the sharp-feature and facing filters of two solids do not apply;
// no mortar). Its facet is the nearest closest point's, by the distance
// alone (no preference for an interior projection, which on a concave part
// would pass over a nearer edge); one per node. The solid's nodes are not
// slaves on the rod.
#pragma once

#include <memory>
#include <vector>

#include "candidate.hpp"
#include "candidate_search.hpp"
#include "contact/contact_geometry.hpp"
#include "contact/mortar.hpp"
#include "model/checkpoint_io.hpp"
#include "model/boundary.hpp"
#include "model/model.hpp"
#include "model/step_types.hpp"

namespace impact {

class BodyContactSearch {
 public:
  // Builds the boundary surfaces of every deformable body that a body pair
  // names; nothing (no tree) when the model has no such pair.
  explicit BodyContactSearch(const Model& m);
  ~BodyContactSearch();
  BodyContactSearch(BodyContactSearch&&) noexcept;
  BodyContactSearch& operator=(BodyContactSearch&&) noexcept;

  bool empty() const { return pairs_.empty(); }
  // Appends the active contacts of the bi-potential body pairs to `out`:
  // candidates on x^n + dt v*, active when the predicted gap closes.
  void detect(const Model& m, const StepTimes& st, std::vector<ContactPoint>& out);
  // Replaces `out` by the contacts of the penalty body pairs: candidates on
  // x^n, active when g^n < 0.
  void detect_penalty(const Model& m, std::vector<ContactPoint>& out);

  // The body pairs whose surfaces overlap at t = 0 (issue 14): per pair of
  // two bodies (not self-contact) and per body of it, its nodes closest to a
  // facet of the other on its far side, deeper than tol[body]: how many,
  // the deepest and how deep. Run before the first step, on x^0; changes
  // nothing the steps read.
  struct Overlap {
    int pair = -1, body = -1, count = 0, node = -1;
    double depth = 0;
  };
  std::vector<Overlap> initial_overlaps(const Model& m, const std::vector<double>& tol);

  // A body's surface after its elements eroded (README "Failure and
  // erosion"): its live boundary again, its tree rebuilt on the next
  // detection (the other bodies' trees kept), the mortar integrals that
  // named its facets dropped. Nothing for a body in no body pair.
  void refresh(const Model& m, int body);

  // The state a step leaves for the next (a checkpoint, README "Restart"):
  // the mortar integrals kept per slave facet. The rest is rebuilt each step.
  void save(ByteSink& out) const;
  void load(ByteSource& in);

 private:
  static void facets_around_nodes(const broadphase::Surface& surface, int node_count,
                                  std::vector<int>& start, std::vector<int>& list);
  struct PairDirection {
    int pair, slave, master;
    bool second = false;  // the second pass of a two-pass pair
    bool penalty = false;
    // A rod's nodes as the slaves: spheres of this radius (0: a solid's
    // nodes), ContactPair::rod_radius.
    double radius = 0;
  };
  // mortar: false for the check at t = 0 (initial_overlaps), which must
  // leave the kept mortar integrals as they were.
  void detect_pairs(const Model& m, double dt, bool penalty, std::vector<ContactPoint>& out,
                    bool mortar = true);
  // The first pass's mortar weights (mortar.hpp) in place of the closest
  // point's N_i, for its active slaves whose support the master covers.
  void mortar_weights(const Model& m, int pair_direction,
                      const std::vector<broadphase::Candidate>& cands,
                      const std::vector<std::size_t>& group);
  // A slave facet's mortar integrals, kept while its candidate master
  // facets stay the same and no corner (its own or theirs) has moved along
  // the facet by more than kMortarSlide of its size relative to its first
  // corner.
  struct MortarCache {
    bool valid = false;
    std::vector<int> masters;   // the candidate master facets, sorted
    std::vector<Vec3> offsets;  // the corners relative to the slave facet's first, when integrated
    MortarFacet integrals;
  };
  std::vector<std::vector<MortarCache>> mortar_cache_;  // per entry of pairs_, per slave facet
  bool any_penalty_ = false, any_bipotential_ = false;
  std::unique_ptr<broadphase::CandidateSearch> search_;
  std::vector<PairDirection> pairs_;
  std::vector<int> bodies_;                      // bodies with a surface
  std::vector<char> rod_body_;                   // per body in bodies_: a rod (segments as facets)
  std::vector<std::vector<Vec3>> predicted_;     // per body in bodies_, local node ids
  std::vector<std::vector<Vec3>> node_normals_;  // per body in bodies_, at x^n
  std::vector<std::vector<Vec3>>
      facet_areas_;  // per body in bodies_, per facet: its area vector at x^n
  // Per body in bodies_: the facets around each surface node (local ids), CSR.
  std::vector<std::vector<int>> facet_start_, node_facets_;
  std::vector<std::size_t> slice_offsets_;  // where each slice's candidates go
  double margin_ = 0;                    // candidate search margin (m)
  double depth_limit_ = 0;               // deeper than this behind a facet: not its contact
  std::vector<char> first_pass_active_;  // local slave nodes of the last first pass in contact
  std::vector<ContactPoint> best_;       // per candidate group (slave node): its contact
  std::vector<char> found_;              // ... and whether it is active
  // Per-step buffers, kept so that their capacity is (no allocation once
  // the contacts have reached their size): the candidates of a pair
  // direction (per slice of slave nodes, and concatenated), the first
  // candidate of each slave node's group, and mortar_weights' arrays.
  std::vector<std::vector<broadphase::Candidate>> parts_;
  std::vector<broadphase::CandidateSearch::SliceScratch> slice_scratch_;  // per slice
  std::vector<broadphase::Candidate> cands_;
  std::vector<std::size_t> group_;
  struct MortarScratch {  // one per thread
    std::vector<int> facets;
    std::vector<MortarMaster> masters;
    std::vector<Vec3> offsets;
  };
  struct MortarBuffers {
    std::vector<int> group_of, slot_of, needed;
    std::vector<const MortarFacet*> integrals;
    std::vector<MortarScratch> scratch;
  };
  MortarBuffers mortar_;
};

}  // namespace impact
