#include "candidate_search.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "facet_tree.hpp"
#include "self_contact_filter.hpp"

namespace impact::broadphase {

// One surface in the search. Outside the anonymous namespace because
// CandidateSearch::Impl, which has external linkage, holds them.
struct SearchedBody {
  int id = 0;
  Surface surface;
  std::vector<int> nodes;               // slave nodes, sorted
  int node_count = 0;                   // required_node_count(surface), once
  std::vector<Eigen::Vector3d> node_x;  // their positions at the last update
  SelfContactFilter filter;
  std::unique_ptr<FacetTree> tree;  // null until the first update (or no facets)
};

namespace {

// Collects the bodies a query box overlaps in the manager.
bool collect_body(fcl::CollisionObjectd* registered, fcl::CollisionObjectd* /*query*/, void* data) {
  auto* out = static_cast<std::vector<int>*>(data);
  out->push_back(static_cast<int>(reinterpret_cast<std::intptr_t>(registered->getUserData())));
  return false;  // keep going
}

}  // namespace

struct CandidateSearch::Impl {
  SearchOptions options;
  std::vector<SearchedBody> bodies;  // in set_surfaces order
  fcl::DynamicAABBTreeCollisionManagerd manager;

  int slot(int body) const {
    for (std::size_t i = 0; i < bodies.size(); ++i)
      if (bodies[i].id == body) return static_cast<int>(i);
    throw std::invalid_argument("CandidateSearch: unknown body " + std::to_string(body));
  }

  // Slots of the bodies whose boxes overlap body s's box grown by margin.
  std::vector<int> bodies_near(int s, double margin) const;

  // Appends the candidates of slave nodes [first, last) (indices into
  // slave.nodes) against master's facets.
  static void query_nodes(const SearchedBody& slave, const SearchedBody& master, bool self,
                          double margin, std::size_t first, std::size_t last,
                          std::vector<int>& stack, std::vector<int>& hits,
                          std::vector<Candidate>& out) {
    for (std::size_t i = first; i < last; ++i) {
      hits.clear();
      master.tree->query(point_box(slave.node_x[i], margin), stack, hits);
      for (int f : hits)
        if (!self || !slave.filter.excludes(static_cast<int>(i), f))
          out.push_back({slave.id, slave.nodes[i], master.id, f});
    }
  }
};

// The manager keeps a body's box unchanged when the new one is "equal" to it
// (fcl::AABB::equal: relative 100 eps on the corner vectors), so its boxes can
// be stale by ~2e-14 of the coordinates. The query box is grown by 1e-12 of
// the largest coordinate on top of the margin to stay conservative; the exact
// test is made later on the facet boxes, so this costs nothing in accuracy.
std::vector<int> CandidateSearch::Impl::bodies_near(int s, double margin) const {
  double scale = 0;
  for (const SearchedBody& b : bodies)
    if (b.tree)
      scale = std::max({scale, b.tree->bounds().lo.cwiseAbs().maxCoeff(),
                        b.tree->bounds().hi.cwiseAbs().maxCoeff()});
  const double grow = margin + 1e-12 * scale;
  const Box& own = bodies[s].tree->bounds();
  // A throwaway geometry whose local box is set to the query box (the
  // CollisionObject constructor recomputes it, so set it after).
  auto geometry = std::make_shared<fcl::Boxd>(1.0, 1.0, 1.0);
  fcl::CollisionObjectd query(geometry);
  geometry->aabb_local = fcl::AABBd(own.lo - Eigen::Vector3d::Constant(grow),
                                    own.hi + Eigen::Vector3d::Constant(grow));
  query.computeAABB();
  std::vector<int> near;
  manager.collide(&query, &near, collect_body);
  std::sort(near.begin(), near.end());
  return near;
}

CandidateSearch::CandidateSearch(SearchOptions options) : impl_(std::make_unique<Impl>()) {
  if (!(options.rebuild_ratio > 1))
    throw std::invalid_argument("CandidateSearch: rebuild_ratio must be > 1");
  impl_->options = options;
}
CandidateSearch::~CandidateSearch() = default;
CandidateSearch::CandidateSearch(CandidateSearch&&) noexcept = default;
CandidateSearch& CandidateSearch::operator=(CandidateSearch&&) noexcept = default;

void CandidateSearch::set_surfaces(std::vector<BodySurface> surfaces) {
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    validate(surfaces[i].surface);
    for (std::size_t j = 0; j < i; ++j)
      if (surfaces[j].body == surfaces[i].body)
        throw std::invalid_argument("CandidateSearch: body " + std::to_string(surfaces[i].body) +
                                    " given twice");
  }
  impl_->manager.clear();
  impl_->bodies.clear();
  impl_->bodies.resize(surfaces.size());
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    SearchedBody& b = impl_->bodies[i];
    b.id = surfaces[i].body;
    b.surface = std::move(surfaces[i].surface);
    b.nodes = surface_nodes(b.surface);
    b.node_count = required_node_count(b.surface);
    b.filter = SelfContactFilter(b.surface, b.nodes);
  }
}

void CandidateSearch::replace_surface(BodySurface surface) {
  validate(surface.surface);
  SearchedBody& b = impl_->bodies[impl_->slot(surface.body)];
  if (b.tree) {
    impl_->manager.unregisterObject(b.tree->object());
    b.tree.reset();
  }
  b.surface = std::move(surface.surface);
  b.nodes = surface_nodes(b.surface);
  b.node_count = required_node_count(b.surface);
  b.filter = SelfContactFilter(b.surface, b.nodes);
  b.node_x.clear();
}

void CandidateSearch::update(int body, std::span<const Eigen::Vector3d> x) {
  const int s = impl_->slot(body);
  SearchedBody& b = impl_->bodies[s];
  if (static_cast<int>(x.size()) < b.node_count)
    throw std::invalid_argument("CandidateSearch: body " + std::to_string(body) + " has " +
                                std::to_string(x.size()) + " positions, its surface needs " +
                                std::to_string(b.node_count));
  if (b.surface.facets.empty()) return;
  b.node_x.resize(b.nodes.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, b.nodes.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i < r.end(); ++i) b.node_x[i] = x[b.nodes[i]];
                    });
  if (!b.tree) {
    b.tree = std::make_unique<FacetTree>(b.surface, x, impl_->options.rebuild_ratio);
    b.tree->object()->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(s)));
    impl_->manager.registerObject(b.tree->object());
    impl_->manager.setup();
  } else {
    b.tree->refit(x);
    impl_->manager.update(b.tree->object());
  }
}

void CandidateSearch::update(std::span<const BodyPositions> x) {
  for (const BodyPositions& p : x) update(p.body, p.x);
}

std::vector<Candidate> CandidateSearch::find(std::span<const BodyPair> pairs_in,
                                             double margin) const {
  if (!(margin >= 0) || !std::isfinite(margin))
    throw std::invalid_argument("CandidateSearch: margin must be finite and >= 0");
  std::vector<BodyPair> pairs(pairs_in.begin(), pairs_in.end());
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  std::vector<Candidate> out;
  std::vector<int> near;  // bodies near the current slave (pairs are sorted by slave)
  int near_of = -1;
  std::vector<int> stack, hits;
  for (const BodyPair& pair : pairs) {
    const int s = impl_->slot(pair.slave_body), m = impl_->slot(pair.master_body);
    const SearchedBody& slave = impl_->bodies[s];
    const SearchedBody& master = impl_->bodies[m];
    for (const SearchedBody* b : {&slave, &master})
      if (!b->surface.facets.empty() && !b->tree)
        throw std::logic_error("CandidateSearch: body " + std::to_string(b->id) +
                               " was never updated");
    if (!slave.tree || !master.tree) continue;  // no facets, no candidates
    const bool self = s == m;
    if (!self) {
      if (near_of != s) near = impl_->bodies_near(s, margin), near_of = s;
      if (!std::binary_search(near.begin(), near.end(), m)) continue;
    }
    impl_->query_nodes(slave, master, self, margin, 0, slave.nodes.size(), stack, hits, out);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Candidate> CandidateSearch::find_slice(const BodyPair& pair, double margin,
                                                   std::size_t first, std::size_t last) const {
  std::vector<Candidate> out;
  SliceScratch scratch;
  find_slice(pair, margin, first, last, out, scratch);
  return out;
}

void CandidateSearch::find_slice(const BodyPair& pair, double margin, std::size_t first,
                                 std::size_t last, std::vector<Candidate>& out,
                                 SliceScratch& scratch) const {
  if (!(margin >= 0) || !std::isfinite(margin))
    throw std::invalid_argument("CandidateSearch: margin must be finite and >= 0");
  const int s = impl_->slot(pair.slave_body), m = impl_->slot(pair.master_body);
  const SearchedBody& slave = impl_->bodies[s];
  const SearchedBody& master = impl_->bodies[m];
  for (const SearchedBody* b : {&slave, &master})
    if (!b->surface.facets.empty() && !b->tree)
      throw std::logic_error("CandidateSearch: body " + std::to_string(b->id) +
                             " was never updated");
  out.clear();
  if (!slave.tree || !master.tree) return;
  const bool self = s == m;
  // Two bodies whose boxes are further apart than the margin have no
  // candidates: the two trees' root boxes tested directly (the exact boxes,
  // where the manager's may be stale by ~2e-14 of the coordinates; a pair
  // let through here is settled by the facet boxes below, so the candidates
  // are those of find()). No FCL query, nothing allocated.
  if (!self) {
    const Box& own = slave.tree->bounds();
    const Eigen::Vector3d grow = Eigen::Vector3d::Constant(margin);
    if (!overlaps(Box{own.lo - grow, own.hi + grow}, master.tree->bounds())) return;
  }
  impl_->query_nodes(slave, master, self, margin, first, std::min(last, slave.nodes.size()),
                     scratch.stack, scratch.hits, out);
  std::sort(out.begin(), out.end());
}

const Surface& CandidateSearch::surface(int body) const {
  return impl_->bodies[impl_->slot(body)].surface;
}

std::span<const int> CandidateSearch::slave_nodes(int body) const {
  return impl_->bodies[impl_->slot(body)].nodes;
}

TreeStats CandidateSearch::stats(int body) const {
  const SearchedBody& b = impl_->bodies[impl_->slot(body)];
  TreeStats t;
  t.facets = b.surface.facet_count();
  if (b.tree) {
    t.builds = b.tree->builds();
    t.refits = b.tree->refits();
    t.degradation = b.tree->degradation();
  }
  return t;
}

}  // namespace impact::broadphase
