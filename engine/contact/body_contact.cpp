#include "contact/body_contact.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "boundary_extraction.hpp"
#include "candidate_search.hpp"
#include "contact/contact_geometry.hpp"
#include "contact/mortar.hpp"
#include "model/parallel_region.hpp"

namespace impact {
namespace {

// Below this fraction of the search margin a slave is "on" the facet's edge.
constexpr double kCoincident = 1e-6;
// A slave less than this fraction of the margin (2e-3 of the smallest edge) beside a facet's edge
// or corner (measured along the facet) is above or below the facet, not beside it: round-off of
// matching meshes and the nm drifts of a deforming one put such nodes a hair outside.
constexpr double kBeside = 1e-2;

// Outward unit normal of a facet at its centre (facet_area_vector).
Vec3 facet_normal(const Vec3* c, int n) { return facet_area_vector(c, n).normalized(); }

// A slave node's outward normal and the master facet's must be opposed by at
// least this cosine (about 78 degrees apart from head-on) for the facet to count.
constexpr double kFacing = 0.2;

// See BodyContactSearch: a second-pass contact whose closest point has at
// least this share of its shape-function weight on first-pass slaves in
// contact is theirs already (a node right above a covered node: 0.9997).
constexpr double kCovered = 0.99;

// A master node whose (area-weighted) normal is further than this cosine
// (about 26 degrees) from a facet's normal sits on a sharp feature of the
// surface: an edge or a corner of the body (a box's edge: 45 degrees), not a
// faceted smooth surface (a cylinder of 24 facets: 3.75 degrees).
constexpr double kSmooth = 0.9;

// BodyContactSearch::MortarCache: a slave facet's mortar integrals are
// recomputed once the facets' corners have slid along it by this fraction
// of its size since they were integrated (the weights move by about as
// much: a 0.5% staleness of the load distribution while surfaces slide; none
// while they only press).
constexpr double kMortarSlide = 5e-3;
// Mortar weights below this fraction of the whole are quadrature round-off
// (on matching meshes every weight but the facing node's is ~1e-16).
// Dropping real ones costs the patch test: at 1e-3 the nodal pressures
// spread 200.1..200.6 MPa, at 1e-2 196.9..202.9 (the solve is 10-25%
// cheaper with fewer masters).
constexpr double kMortarDrop = 1e-9;

// True when the closest point lies on an edge or a vertex of the facet that
// is a sharp feature of the master surface. Such a contact is left to the
// other pass: the feature's own nodes are slaves against the other surface
// (two-pass, or the same body's slaves in self-contact), where their normal
// is well defined. Taken here, a node beside a box's edge would get the
// oblique direction to the edge as its normal and push the edge sideways,
// and two contacts on one corner would fight (Gauss-Seidel stalls).
bool on_sharp_feature(const ClosestPoint& cp, const broadphase::Facet& f, int nf,
                      const Vec3& facet_n, const Vec3* master_normals) {
  if (cp.inside) return false;
  const int k = region_index(cp.region);
  if (k < 0) return false;
  const int a = f[k];
  if (master_normals[a].dot(facet_n) < kSmooth) return true;
  if (is_edge_region(cp.region)) return master_normals[f[(k + 1) % nf]].dot(facet_n) < kSmooth;
  return false;
}

}  // namespace

// The facets around each node of a surface (for the mortar supports), CSR.
void BodyContactSearch::facets_around_nodes(const broadphase::Surface& surface, int node_count,
                                            std::vector<int>& start, std::vector<int>& list) {
  start.assign(node_count + 1, 0);
  for (const auto& f : surface.facets)
    for (int i = 0; i < broadphase::facet_size(f); ++i) ++start[f[i] + 1];
  for (int i = 0; i < node_count; ++i) start[i + 1] += start[i];
  list.resize(start[node_count]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int fi = 0; fi < surface.facet_count(); ++fi) {
    const auto& f = surface.facets[fi];
    for (int i = 0; i < broadphase::facet_size(f); ++i) list[fill[f[i]]++] = fi;
  }
}

void BodyContactSearch::refresh(const Model& m, int body) {
  const auto it = std::find(bodies_.begin(), bodies_.end(), body);
  if (it == bodies_.end()) return;  // in no body pair
  const std::size_t k = static_cast<std::size_t>(it - bodies_.begin());
  broadphase::BodySurface s{body, body_boundary(m, m.bodies[body])};
  facets_around_nodes(s.surface, m.bodies[body].node_count, facet_start_[k], node_facets_[k]);
  search_->replace_surface(std::move(s));
  // The kept mortar integrals name facets by their index, which the new
  // surface renumbers: those of every direction with the body on a side go.
  for (std::size_t d = 0; d < pairs_.size(); ++d)
    if (pairs_[d].slave == body || pairs_[d].master == body) mortar_cache_[d].clear();
}

BodyContactSearch::BodyContactSearch(const Model& m) {
  double h_min = std::numeric_limits<double>::infinity();
  std::vector<broadphase::BodySurface> surfaces;
  std::vector<double> mean_edge(m.bodies.size(), 0.0);
  for (int p = 0; p < static_cast<int>(m.contacts.size()); ++p) {
    const ContactPair& c = m.contacts[p];
    if (c.kind != ContactPair::Kind::bodies) continue;
    for (int b : {c.a, c.b}) {
      if (std::find(bodies_.begin(), bodies_.end(), b) != bodies_.end()) continue;
      const Body& body = m.bodies[b];
      if (const RodBatch* rod = m.rod_of(b)) {
        // A rod: its segments as two-node facets, so that its nodes are the
        // slave nodes; never a master, nor in the margin.
        broadphase::BodySurface s{b, {}};
        for (int e = 0; e < rod->size(); ++e)
          s.surface.facets.push_back(
              {rod->conn[2 * e] - body.first_node, rod->conn[2 * e + 1] - body.first_node, -1, -1});
        facet_start_.emplace_back();
        node_facets_.emplace_back();
        surfaces.push_back(std::move(s));
        bodies_.push_back(b);
        rod_body_.push_back(1);
        continue;
      }
      broadphase::BodySurface s{b, body_boundary(m, body)};
      // The smallest facet edge sets the margin and the depth limit; the
      // mean one says which surface is the finer.
      double sum = 0;
      int edges = 0;
      for (const auto& f : s.surface.facets) {
        const int k = broadphase::facet_size(f);
        for (int i = 0; i < k; ++i, ++edges) {
          const double d =
              (m.info.X[body.first_node + f[i]] - m.info.X[body.first_node + f[(i + 1) % k]])
                  .norm();
          h_min = std::min(h_min, d);
          sum += d;
        }
      }
      mean_edge[b] = edges > 0 ? sum / edges : 0.0;
      facet_start_.emplace_back();
      node_facets_.emplace_back();
      facets_around_nodes(s.surface, body.node_count, facet_start_.back(), node_facets_.back());
      surfaces.push_back(std::move(s));
      bodies_.push_back(b);
      rod_body_.push_back(0);
    }
    (c.penalty ? any_penalty_ : any_bipotential_) = true;
    if (c.rod_radius > 0) {  // a rod (a) on a solid (b): one pass, the rod's nodes the slaves
      pairs_.push_back({p, c.a, c.b, false, c.penalty, c.rod_radius});
      continue;
    }
    if (c.a == c.b) {
      pairs_.push_back({p, c.a, c.a, false, c.penalty});
      continue;
    }
    // The finer surface's nodes are the first pass's slaves (the coarser
    // facets then hold them, and the second pass adds what they miss).
    const bool b_first = mean_edge[c.b] < mean_edge[c.a];
    const int first = b_first ? c.b : c.a, other = b_first ? c.a : c.b;
    pairs_.push_back({p, first, other, false, c.penalty});
    pairs_.push_back({p, other, first, true, c.penalty});
  }
  if (pairs_.empty()) return;
  mortar_cache_.resize(pairs_.size());
  // Candidates are sought on the predicted positions within 0.2 of the
  // smallest facet edge: the exact test is the predicted gap below; a node
  // more than half an edge behind a facet is on its far side, not in contact.
  margin_ = 0.2 * h_min;
  depth_limit_ = 0.5 * h_min;
  search_ = std::make_unique<broadphase::CandidateSearch>();
  search_->set_surfaces(std::move(surfaces));
  predicted_.resize(bodies_.size());
}

void BodyContactSearch::save(ByteSink& out) const {
  out.tag("MORTAR  ");
  out.put<std::uint64_t>(mortar_cache_.size());
  for (const auto& caches : mortar_cache_) {
    out.put<std::uint64_t>(caches.size());
    for (const MortarCache& c : caches) {
      out.put<std::uint8_t>(c.valid);
      out.put_vector(c.masters);
      out.put_vector(c.offsets);
      out.put(c.integrals);
    }
  }
}

void BodyContactSearch::load(ByteSource& in) {
  in.expect("MORTAR  ");
  const auto n = in.get<std::uint64_t>();
  if (n != mortar_cache_.size())
    in.fail("of another model: " + std::to_string(n) + " contact pair directions, " +
            std::to_string(mortar_cache_.size()) + " in this model");
  for (auto& caches : mortar_cache_) {
    // Sized on a pair direction's first mortar step: 0 before it, else its
    // slave surface's facet count.
    const auto facets = in.get<std::uint64_t>();
    if (facets > in.remaining()) in.fail("damaged: more facets than the file holds");
    caches.assign(facets, MortarCache{});
    for (MortarCache& c : caches) {
      c.valid = in.get<std::uint8_t>() != 0;
      in.get_vector(c.masters);
      in.get_vector(c.offsets);
      c.integrals = in.get<MortarFacet>();
    }
  }
}

BodyContactSearch::~BodyContactSearch() = default;
BodyContactSearch::BodyContactSearch(BodyContactSearch&&) noexcept = default;
BodyContactSearch& BodyContactSearch::operator=(BodyContactSearch&&) noexcept = default;

void BodyContactSearch::detect(const Model& m, const StepTimes& st,
                               std::vector<ContactPoint>& out) {
  if (any_bipotential_) detect_pairs(m, st.dt_next, false, out);
}

void BodyContactSearch::detect_penalty(const Model& m, std::vector<ContactPoint>& out) {
  out.clear();
  if (any_penalty_) detect_pairs(m, 0.0, true, out);
}

// dt = 0 (penalty): the trees on x^n and the test g^n < 0.
std::vector<BodyContactSearch::Overlap> BodyContactSearch::initial_overlaps(
    const Model& m, const std::vector<double>& tol) {
  std::vector<Overlap> found;
  if (pairs_.empty()) return found;
  std::vector<ContactPoint> cps;
  for (bool penalty : {false, true})
    if (penalty ? any_penalty_ : any_bipotential_) detect_pairs(m, 0.0, penalty, cps, false);
  for (const ContactPoint& cp : cps) {
    const ContactPair& p = m.contacts[cp.pair];
    if (p.a == p.b || !(cp.gap < -tol[m.info.body[cp.node]])) continue;
    const int body = m.info.body[cp.node];
    auto it = std::find_if(found.begin(), found.end(),
                           [&](const Overlap& o) { return o.pair == cp.pair && o.body == body; });
    if (it == found.end()) {
      found.push_back({cp.pair, body, 0, -1, 0.0});
      it = found.end() - 1;
    }
    ++it->count;
    if (-cp.gap > it->depth) it->depth = -cp.gap, it->node = cp.node;
  }
  return found;
}

void BodyContactSearch::detect_pairs(const Model& m, double dt, bool penalty,
                                     std::vector<ContactPoint>& out, bool mortar) {
  const auto& s = m.state;
  // Refit the trees on x^n + dt v* (DESIGN.md stage 4).
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const Body& b = m.bodies[bodies_[k]];
    auto& xp = predicted_[k];
    xp.resize(b.node_count);
    // The candidate search's update is parallel inside (broadphase/ does
    // not see model/'s clock): timed as one region with the positions.
    const ParallelRegion timed;  // model/parallel_region.hpp
    tbb::parallel_for(tbb::blocked_range<int>(0, b.node_count, 4096),
                      [&](const tbb::blocked_range<int>& r) {
                        for (int i = r.begin(); i < r.end(); ++i)
                          xp[i] = s.x[b.first_node + i] + dt * s.v_star[b.first_node + i];
                      });
    search_->update(bodies_[k], xp);
  }
  node_normals_.resize(bodies_.size());
  facet_areas_.resize(bodies_.size());
  // Outward normals of the surface nodes at x^n (area-weighted facet
  // normals), to tell which facet a node on an edge or corner of the other
  // body really faces. The facets' area vectors in parallel, then each
  // node's sum over the facets around it in increasing facet order (the
  // order the serial scatter over facets added them: the same sums).
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    if (rod_body_[k]) continue;  // a rod's slaves need no normal
    const Body& b = m.bodies[bodies_[k]];
    auto& nn = node_normals_[k];
    if (nn.size() != static_cast<std::size_t>(b.node_count)) nn.assign(b.node_count, Vec3::Zero());
    const auto& facets = search_->surface(bodies_[k]).facets;
    auto& areas = facet_areas_[k];
    areas.resize(facets.size());
    const std::vector<int>& start = facet_start_[k];
    const std::vector<int>& around = node_facets_[k];
    const ParallelRegion timed;  // model/parallel_region.hpp
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, facets.size(), 1024),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t fi = r.begin(); fi < r.end(); ++fi) {
                          const auto& f = facets[fi];
                          const int nf = broadphase::facet_size(f);
                          Vec3 c[4];
                          for (int i = 0; i < nf; ++i) c[i] = s.x[b.first_node + f[i]];
                          areas[fi] = facet_area_vector(c, nf);
                        }
                      });
    tbb::parallel_for(tbb::blocked_range<int>(0, b.node_count, 2048),
                      [&](const tbb::blocked_range<int>& r) {
                        for (int i = r.begin(); i < r.end(); ++i) {
                          if (start[i] == start[i + 1]) continue;  // not on the surface
                          Vec3 v = Vec3::Zero();
                          for (int j = start[i]; j < start[i + 1]; ++j) v += areas[around[j]];
                          if (v.squaredNorm() > 0) v.normalize();
                          nn[i] = v;
                        }
                      });
  }
  for (const PairDirection& pd : pairs_) {
    if (pd.penalty != penalty) continue;
    const broadphase::BodyPair bp{pd.slave, pd.master};
    const Vec3* slave_normals =
        node_normals_[std::find(bodies_.begin(), bodies_.end(), pd.slave) - bodies_.begin()].data();
    const Vec3* master_normals =
        node_normals_[std::find(bodies_.begin(), bodies_.end(), pd.master) - bodies_.begin()]
            .data();
    // The query in slices of slave nodes over the threads, concatenated in
    // order: the same sorted list as one find().
    const std::size_t n_slaves = search_->slave_nodes(pd.slave).size();
    constexpr std::size_t kSlice = 512;
    const std::size_t slices = (n_slaves + kSlice - 1) / kSlice;
    auto& parts = parts_;
    if (parts.size() < slices) parts.resize(slices);
    if (slice_scratch_.size() < slices) slice_scratch_.resize(slices);
    {
      const ParallelRegion timed;  // model/parallel_region.hpp
      tbb::parallel_for(std::size_t{0}, slices, [&](std::size_t i) {
        // A rod's node: its sphere's radius beyond the margin.
        search_->find_slice(bp, margin_ + pd.radius, i * kSlice,
                            std::min(n_slaves, (i + 1) * kSlice), parts[i], slice_scratch_[i]);
      });
    }
    // Concatenated in slice order, each slice copied in parallel to its place.
    auto& cands = cands_;
    auto& at = slice_offsets_;
    at.assign(slices + 1, 0);
    for (std::size_t i = 0; i < slices; ++i) at[i + 1] = at[i] + parts[i].size();
    cands.resize(at[slices]);
    {
      const ParallelRegion timed;  // model/parallel_region.hpp
      tbb::parallel_for(std::size_t{0}, slices, [&](std::size_t i) {
        std::copy(parts[i].begin(), parts[i].end(),
                  cands.begin() + static_cast<std::ptrdiff_t>(at[i]));
      });
    }
    const Body& sb = m.bodies[pd.slave];
    const Body& mb = m.bodies[pd.master];
    const auto& surf = search_->surface(pd.master);
    // first_pass_active_: the first pass marks its slaves in contact, the
    // second (the next entry, the same pair) reads them as its masters.
    if (!pd.second) first_pass_active_.assign(sb.node_count, 0);
    // A second-pass closest point carried (to kCovered of its weight) by
    // master nodes that are first-pass slaves in contact repeats their
    // constraints.
    auto covered = [&](const broadphase::Facet& f, int nf, const ClosestPoint& cp) {
      if (!pd.second) return false;
      double w = 0;
      for (int i = 0; i < nf; ++i)
        if (first_pass_active_[f[i]]) w += cp.N[i];
      return w >= kCovered;
    };
    // Candidates come sorted by slave node: one group per node.
    auto& group = group_;
    group.clear();
    for (std::size_t k = 0; k < cands.size(); ++k)
      if (k == 0 || cands[k].slave_node != cands[k - 1].slave_node) group.push_back(k);
    group.push_back(cands.size());
    const int groups = static_cast<int>(group.size()) - 1;
    found_.assign(groups, 0);
    best_.resize(groups);
    // Per node (in parallel, each writing its own slot), the facet with the
    // nearest closest point (for a solid's node an interior projection
    // preferred), if its predicted gap closes.
    {
      const ParallelRegion timed;  // model/parallel_region.hpp
      tbb::parallel_for(
          tbb::blocked_range<int>(0, groups, 64), [&](const tbb::blocked_range<int>& r) {
            for (int g = r.begin(); g < r.end(); ++g) {
              const std::size_t k0 = group[g], k1 = group[g + 1];
              const int node = sb.first_node + cands[k0].slave_node;
              const auto& c = m.info.constraint[node];
              if (c[0] && c[1] && c[2]) continue;
              ContactPoint& best = best_[g];
              double best_dist = std::numeric_limits<double>::infinity();
              bool best_inside = false, found = false;
              for (std::size_t k = k0; k < k1; ++k) {
                const auto& f = surf.facets[cands[k].master_facet];
                const int nf = broadphase::facet_size(f);
                Vec3 corners[4];
                for (int i = 0; i < nf; ++i) corners[i] = s.x[mb.first_node + f[i]];
                ClosestPoint cp = closest_point(s.x[node], std::span<const Vec3>(corners, nf));
                // A slave (almost) on an edge or a corner of the facet, or right
                // above or below one (within kBeside of the margin sideways), as
                // on matching meshes where nodes meet nodes: the direction from
                // the closest point is round-off; take the facet's normal there.
                if (!cp.inside) {
                  const Vec3 nf_dir = facet_normal(corners, nf);
                  const Vec3 d = s.x[node] - cp.point;
                  if (d.norm() < kCoincident * margin_ ||
                      (d - d.dot(nf_dir) * nf_dir).norm() < kBeside * margin_) {
                    cp.normal = nf_dir;
                    cp.gap = d.dot(nf_dir);
                    cp.inside = true;
                  }
                }
                if (cp.gap < -depth_limit_ || covered(f, nf, cp)) continue;
                // A rod's node is a sphere: every facet faces it, and on an
                // edge or a corner the closest point's direction is its normal.
                if (pd.radius == 0 &&
                    on_sharp_feature(cp, f, nf, facet_normal(corners, nf), master_normals))
                  continue;
                // A facet the node's own surface does not face (their normals not
                // opposed, e.g. the side of the other body's corner that a corner
                // node touches) is not its contact.
                if (pd.radius == 0 && cp.normal.dot(slave_normals[cands[k0].slave_node]) > -kFacing)
                  continue;
                const double dist = (s.x[node] - cp.point).norm();
                // A solid's node: an interior projection first, then the
                // distance. A rod's node (a sphere): the distance alone. On a
                // concave part of the solid (a step, a groove, a hole's rim)
                // a farther facet the node projects inside would beat the
                // nearer edge, and the section would sink into that edge.
                const bool better = pd.radius > 0
                                        ? dist < best_dist
                                        : (cp.inside && !best_inside) ||
                                              (cp.inside == best_inside && dist < best_dist);
                if (!better) continue;
                best_inside = cp.inside;
                best_dist = dist;
                found = true;
                best = ContactPoint{};
                best.pair = pd.pair;
                best.node = node;
                best.normal = cp.normal;
                best.gap = cp.gap - pd.radius;  // a rod: its section's surface
                best.masters = nf;
                for (int i = 0; i < nf; ++i) {
                  best.master_node[i] = mb.first_node + f[i];
                  best.N[i] = cp.N[i];
                }
              }
              if (!found) continue;
              Vec3 u = s.v_star[best.node];
              for (int i = 0; i < best.masters; ++i) u -= best.N[i] * s.v_star[best.master_node[i]];
              found_[g] = best.gap + dt * u.dot(best.normal) < 0;
            }
          });
    }
    if (mortar && !pd.second && pd.slave != pd.master && pd.radius == 0)
      mortar_weights(m, static_cast<int>(&pd - pairs_.data()), cands, group);
    // In node order (deterministic): the first pass marks its slaves in contact.
    for (int g = 0; g < groups; ++g) {
      if (!found_[g]) continue;
      if (!pd.second && pd.slave != pd.master) first_pass_active_[cands[group[g]].slave_node] = 1;
      out.push_back(best_[g]);
    }
  }
}

// The slave node's support: the facets around it that face the contact
// (outward normal within 60 degrees of -n); a box edge's side facets are not
// part of the face it presses with. Each must be covered by facing master
// facets for the mortar integrals to hold the node's whole support; a node
// at the rim of the contact (its support partly off the master), or with
// more than kMaxMasters weights, keeps its closest point's N_i.
void BodyContactSearch::mortar_weights(const Model& m, int pair_direction,
                                       const std::vector<broadphase::Candidate>& cands,
                                       const std::vector<std::size_t>& group) {
  constexpr double kSupportFacing = -0.5;
  const PairDirection& pd = pairs_[pair_direction];
  const auto& s = m.state;
  const int ks =
      static_cast<int>(std::find(bodies_.begin(), bodies_.end(), pd.slave) - bodies_.begin());
  const Body& sb = m.bodies[pd.slave];
  const Body& mb = m.bodies[pd.master];
  const auto& ssurf = search_->surface(pd.slave);
  const auto& msurf = search_->surface(pd.master);
  const auto& start = facet_start_[ks];
  const auto& around = node_facets_[ks];
  const int groups = static_cast<int>(group.size()) - 1;
  std::vector<int>& group_of = mortar_.group_of;
  group_of.assign(sb.node_count, -1);
  for (int g = 0; g < groups; ++g) group_of[cands[group[g]].slave_node] = g;
  auto corners_of = [&](const broadphase::Facet& f, int nf, Vec3* c) {
    for (int i = 0; i < nf; ++i) c[i] = s.x[sb.first_node + f[i]];
  };
  const auto& areas = facet_areas_[ks];
  auto facing = [&](int fi, const Vec3& n) {
    return areas[fi].dot(n) < kSupportFacing * areas[fi].norm();
  };
  // The facets the active slaves' supports need, in facet order.
  std::vector<int>& slot_of = mortar_.slot_of;
  std::vector<int>& needed = mortar_.needed;
  slot_of.assign(ssurf.facet_count(), -1);
  needed.clear();
  for (int g = 0; g < groups; ++g) {
    if (!found_[g]) continue;
    const int ln = cands[group[g]].slave_node;
    for (int k = start[ln]; k < start[ln + 1]; ++k)
      if (slot_of[around[k]] < 0 && facing(around[k], best_[g].normal)) slot_of[around[k]] = 0;
  }
  for (int fi = 0; fi < ssurf.facet_count(); ++fi)
    if (slot_of[fi] == 0) {
      slot_of[fi] = static_cast<int>(needed.size());
      needed.push_back(fi);
    }
  auto& cache = mortar_cache_.at(pair_direction);
  cache.resize(ssurf.facets.size());
  std::vector<const MortarFacet*>& integrals = mortar_.integrals;
  integrals.assign(needed.size(), nullptr);
  // Per thread (its index in the arena: no two running tasks share one).
  if (mortar_.scratch.size() < static_cast<std::size_t>(tbb::this_task_arena::max_concurrency()))
    mortar_.scratch.resize(tbb::this_task_arena::max_concurrency());
  const bool radial = m.dimension == Dimension::axisymmetric;
  // Each facet against the candidate master facets of its corners (the
  // cached integrals while they hold).
  {
    const ParallelRegion timed;  // model/parallel_region.hpp
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, needed.size(), 16),
        [&](const tbb::blocked_range<std::size_t>& r) {
          MortarScratch& scratch = mortar_.scratch[tbb::this_task_arena::current_thread_index()];
          std::vector<int>& facets = scratch.facets;
          std::vector<MortarMaster>& masters = scratch.masters;
          std::vector<Vec3>& offsets = scratch.offsets;
          for (std::size_t j = r.begin(); j < r.end(); ++j) {
            const auto& f = ssurf.facets[needed[j]];
            const int nf = broadphase::facet_size(f);
            facets.clear();
            for (int i = 0; i < nf; ++i) {
              const int g = group_of[f[i]];
              if (g < 0) continue;
              for (std::size_t k = group[g]; k < group[g + 1]; ++k)
                facets.push_back(cands[k].master_facet);
            }
            std::sort(facets.begin(), facets.end());
            facets.erase(std::unique(facets.begin(), facets.end()), facets.end());
            Vec3 c[4];
            corners_of(f, nf, c);
            offsets.clear();
            for (int i = 0; i < nf; ++i) offsets.push_back(c[i] - c[0]);
            for (int mf : facets) {
              const auto& F = msurf.facets[mf];
              for (int i = 0; i < broadphase::facet_size(F); ++i)
                offsets.push_back(s.x[mb.first_node + F[i]] - c[0]);
            }
            MortarCache& entry = cache[needed[j]];
            integrals[j] = &entry.integrals;
            if (entry.valid && entry.masters == facets && entry.offsets.size() == offsets.size()) {
              const Vec3& a = areas[needed[j]];
              const Vec3 n = a.normalized();
              const double size =
                  nf == 2 ? a.norm() : std::sqrt(a.norm());  // a segment's area vector: its length
              double slid = 0;
              for (std::size_t i = 0; i < offsets.size(); ++i) {
                const Vec3 d = offsets[i] - entry.offsets[i];
                slid = std::max(slid, (d - d.dot(n) * n).norm());
              }
              if (slid <= kMortarSlide * size) continue;
            }
            masters.clear();
            for (int mf : facets) {
              const auto& F = msurf.facets[mf];
              MortarMaster mm;
              mm.corners = broadphase::facet_size(F);
              for (int i = 0; i < mm.corners; ++i) {
                mm.node[i] = mb.first_node + F[i];
                mm.x[i] = s.x[mm.node[i]];
              }
              masters.push_back(mm);
            }
            integrate_mortar_facet(std::span<const Vec3>(c, nf), masters, radial, entry.integrals);
            entry.valid = true;
            entry.masters = facets;
            entry.offsets = offsets;
          }
        });
  }
  // Every thread's buffers as large as the largest any thread needed: which
  // thread meets the largest facet depends on timing, so without this a
  // buffer could first grow on any later step (the step allocates nothing
  // once running, test_allocations); with it they grow only when a facet
  // needs more than any facet before it.
  std::size_t most_facets = 0, most_masters = 0, most_offsets = 0;
  for (const MortarScratch& sc : mortar_.scratch) {
    most_facets = std::max(most_facets, sc.facets.capacity());
    most_masters = std::max(most_masters, sc.masters.capacity());
    most_offsets = std::max(most_offsets, sc.offsets.capacity());
  }
  for (MortarScratch& sc : mortar_.scratch) {
    sc.facets.reserve(most_facets);
    sc.masters.reserve(most_masters);
    sc.offsets.reserve(most_offsets);
  }
  // Each active slave's weights: kappa_j = sum_F int psi_s N_j / sum_F int psi_s.
  {
    const ParallelRegion timed;  // model/parallel_region.hpp
    tbb::parallel_for(tbb::blocked_range<int>(0, groups, 64),
                      [&](const tbb::blocked_range<int>& r) {
                        for (int g = r.begin(); g < r.end(); ++g) {
                          if (!found_[g]) continue;
                          ContactPoint& cp = best_[g];
                          const int ln = cands[group[g]].slave_node;
                          std::array<int, 2 * MortarFacet::kMaxNodes> node;
                          std::array<double, 2 * MortarFacet::kMaxNodes> w;
                          int count = 0, support = 0;
                          double total = 0;
                          bool complete = true;
                          for (int k = start[ln]; k < start[ln + 1] && complete; ++k) {
                            const int fi = around[k];
                            if (!facing(fi, cp.normal)) continue;
                            const MortarFacet& mf = *integrals[slot_of[fi]];
                            complete = mf.complete();
                            ++support;
                            const auto& f = ssurf.facets[fi];
                            int corner = 0;
                            while (f[corner] != ln) ++corner;
                            for (int j = 0; j < mf.count && complete; ++j) {
                              int at = 0;
                              while (at < count && node[at] != mf.node[j]) ++at;
                              if (at == count) {
                                if (count == static_cast<int>(node.size())) {
                                  complete = false;
                                  break;
                                }
                                node[count] = mf.node[j];
                                w[count++] = 0;
                              }
                              w[at] += mf.integral[corner][j];
                              total += mf.integral[corner][j];
                            }
                          }
                          if (!complete || support == 0 || !(total > 0)) continue;
                          int kept = 0;
                          double sum = 0;
                          for (int j = 0; j < count; ++j)
                            if (std::abs(w[j]) > kMortarDrop * total) {
                              node[kept] = node[j];
                              w[kept++] = w[j];
                              sum += w[j];
                            }
                          if (kept == 0 || kept > kMaxMasters) continue;
                          cp.masters = kept;
                          for (int j = 0; j < kept; ++j) {
                            cp.master_node[j] = node[j];
                            cp.N[j] = w[j] / sum;
                          }
                        }
                      });
  }
}

}  // namespace impact
