#include "contact/rod_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace impact {
namespace {

// Self-contact: segments with less than pi r of rod between them (r the
// contact distance over two) are not tested. Two centreline points an arc
// pi r apart are 2r apart when the rod between them is bent into a half
// circle of radius r, the tightest bend its own section allows; closer
// along the rod they would meet only through a tighter bend, and their
// gap is below 2r whenever the rod is nearly straight there.
constexpr double kNeighbourArc = std::numbers::pi / 2;  // times the contact distance
// The candidates' margin, times the contact distance: twice, so that a
// pair whose closest points are within it is searched (detect's end rule
// relies on it).
constexpr double kMarginFactor = 2;

double clamp01(double v) { return std::min(1.0, std::max(0.0, v)); }

std::vector<std::array<int, 2>> segments_of(const RodBatch& r, int first_node) {
  std::vector<std::array<int, 2>> s;
  for (int e = 0; e < r.size(); ++e)
    s.push_back({r.conn[2 * e] - first_node, r.conn[2 * e + 1] - first_node});
  return s;
}

}  // namespace

SegmentClosest closest_points(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), b = d1.dot(d2), c = d1.dot(r),
               f = d2.dot(r);
  auto distance = [&](double s, double t) { return (r + s * d1 - t * d2).norm(); };
  // The point of one segment closest to a point of the other: a clamped
  // projection (a segment of zero length is its first point).
  auto t_of = [&](double s) { return e > 0 ? clamp01((b * s + f) / e) : 0.0; };
  auto s_of = [&](double t) { return a > 0 ? clamp01((b * t - c) / a) : 0.0; };
  SegmentClosest best;
  best.distance = std::numeric_limits<double>::infinity();
  auto consider = [&](double s, double t) {
    const double d = distance(s, t);
    if (d < best.distance) best = {s, t, d};
  };
  // |d1 x d2|^2 from the cross product itself: a e - b^2 cancels for
  // nearly parallel segments.
  const Vec3 n = d1.cross(d2);
  const double denom = n.squaredNorm();
  if (a > 0 && e > 0 && denom <= 1e-24 * a * e) {
    // Parallel: q0 and q1 project to s = -c / a and (b - c) / a on p's
    // line; the middle of their interval's overlap with [0, 1], or p's end
    // nearest it.
    const double u0 = -c / a, u1 = (b - c) / a;
    const double lo = std::max(0.0, std::min(u0, u1)), hi = std::min(1.0, std::max(u0, u1));
    const double s = lo <= hi ? 0.5 * (lo + hi) : clamp01(0.5 * (u0 + u1));
    const double t = t_of(s);
    consider(s_of(t), t);
    return best;
  }
  // The distance is convex in (s, t): its minimum over the unit square is
  // the lines' closest points when they fall inside, else on an edge of the
  // square, each edge a clamped projection. The lines' s from the cross
  // products, s = ((q0 - p0) x d2) . n / |n|^2 (n = d1 x d2: the offset
  // less s d1 is along n), which stay accurate for nearly parallel
  // segments, where the textbook (b f - c e) / (a e - b^2) cancels; clamped,
  // projected to t and back. The least of this and the four edges.
  if (a > 0 && e > 0) {
    const double t = t_of(clamp01((-r).cross(d2).dot(n) / denom));
    consider(s_of(t), t);
  }
  for (const double s : {0.0, 1.0}) consider(s, t_of(s));
  for (const double t : {0.0, 1.0}) consider(s_of(t), t);
  return best;
}

RodContactSearch::RodSide RodContactSearch::side_of(const Model& m, int body) {
  RodSide side;
  const Body& b = m.bodies[body];
  side.body = body;
  side.first_node = b.first_node;
  side.nodes = b.node_count;
  if (const RodBatch* r = m.rod_of(body)) {
    side.radius = r->radius;
    side.closed = r->closed;
    side.segments = segments_of(*r, b.first_node);
    side.length = r->L0;
  }
  const int n = static_cast<int>(side.segments.size());
  // The segment ending where each one starts (rod_setup numbers them along
  // the rod, a closed rod's last one ending at the first node).
  std::vector<int> ending_at(static_cast<std::size_t>(side.nodes), -1);
  for (int e = 0; e < n; ++e) ending_at[side.segments[e][1]] = e;
  std::vector<int> starting_at(static_cast<std::size_t>(side.nodes), -1);
  for (int e = 0; e < n; ++e) starting_at[side.segments[e][0]] = e;
  side.previous.resize(n);
  side.next.resize(n);
  side.arc.resize(n);
  for (int e = 0; e < n; ++e) {
    side.previous[e] = ending_at[side.segments[e][0]];
    side.next[e] = starting_at[side.segments[e][1]];
    side.arc[e] = side.total;
    side.total += side.length[e];
  }
  return side;
}

RodContactSearch::RodContactSearch(const Model& m) {
  for (int k = 0; k < static_cast<int>(m.contacts.size()); ++k) {
    const ContactPair& p = m.contacts[k];
    if (p.kind != ContactPair::Kind::rods) continue;
    RodSide a = side_of(m, p.a), b = side_of(m, p.b);
    broadphase::SegmentSearch tree(b.segments, b.nodes);
    pairs_.push_back({k, p.a == p.b, std::move(a), std::move(b), std::move(tree)});
  }
}

bool RodContactSearch::neighbours(const PairSearch& p, int i, int j) {
  if (!p.self) return false;
  const RodSide& r = p.a;
  const int lo = std::min(i, j), hi = std::max(i, j);
  // The rod between the two segments, along it and (closed) around the
  // other way.
  double between = r.arc[hi] - (r.arc[lo] + r.length[lo]);
  if (r.closed) between = std::min(between, r.total - (r.arc[hi] + r.length[hi]) + r.arc[lo]);
  return between < kNeighbourArc * 2 * r.radius * (1 + 1e-12);
}

template <class F>
void RodContactSearch::candidates(PairSearch& p, const Model& m, const std::vector<Vec3>& x1,
                                  const F& f) {
  const auto& x = m.state.x;
  const RodSide& b = p.b;
  x0_.assign(x.begin() + b.first_node, x.begin() + b.first_node + b.nodes);
  x1_.assign(x1.begin() + b.first_node, x1.begin() + b.first_node + b.nodes);
  p.tree.update(x0_, x1_);
  const RodSide& a = p.a;
  const double margin = kMarginFactor * (a.radius + b.radius);
  for (int i = 0; i < static_cast<int>(a.segments.size()); ++i) {
    broadphase::Box q;
    if (p.self) {
      q = p.tree.swept_box(i);
    } else {
      q.lo = q.hi = x[a.first_node + a.segments[i][0]];
      for (int end : a.segments[i])
        for (const Vec3* y : {&x[a.first_node + end], &x1[a.first_node + end]}) {
          q.lo = q.lo.cwiseMin(*y);
          q.hi = q.hi.cwiseMax(*y);
        }
    }
    q.lo.array() -= margin;
    q.hi.array() += margin;
    hits_.clear();
    p.tree.query(q, stack_, hits_);
    for (int j : hits_) {
      if (p.self && (j <= i || neighbours(p, i, j))) continue;
      f(i, j);
    }
  }
}

void RodContactSearch::detect(const Model& m, const StepTimes& st, std::vector<ContactPoint>& out) {
  if (pairs_.empty()) return;
  const auto& x = m.state.x;
  const auto& v = m.state.v;  // v* (predict_velocities has run)
  const double dt = st.dt_next;
  std::vector<Vec3>& x1 = x1_scratch_;
  x1.resize(x.size());
  for (PairSearch& p : pairs_) {
    for (const RodSide* side : {&p.a, &p.b})
      for (int i = side->first_node; i < side->first_node + side->nodes; ++i)
        x1[i] = x[i] + dt * v[i];
    const RodSide &a = p.a, &b = p.b;
    const double distance = a.radius + b.radius;
    found_.clear();
    candidates(p, m, x1, [&](int i, int j) {
      const int a0 = a.first_node + a.segments[i][0], a1 = a.first_node + a.segments[i][1];
      const int b0 = b.first_node + b.segments[j][0], b1 = b.first_node + b.segments[j][1];
      const SegmentClosest c = closest_points(x[a0], x[a1], x[b0], x[b1]);
      // A closest point at a segment's start is its previous segment's end:
      // that pair reports it (or a closer point), once.
      if ((c.s == 0 && searched(p, a.previous[i], j)) || (c.t == 0 && searched(p, i, b.previous[j])))
        return;
      const Vec3 pa = x[a0] + c.s * (x[a1] - x[a0]), pb = x[b0] + c.t * (x[b1] - x[b0]);
      // A closest point at a segment's end is a closest point of the rods
      // only if the distance grows into the next segment. Where it falls
      // there (the end node less the other point, dotted with the next
      // segment's direction, < 0), the distance being convex in (s, t)
      // over the next pair's square, that pair's closest point is off its
      // start edge and nearer: it reports the contact, and this one would
      // be a second constraint on the same touch, nearly parallel to the
      // first, which the Gauss-Seidel sweeps converge on slowly (impulses
      // traded between the two). Only within twice the radii's sum, the
      // candidates' margin: there the next pair is a candidate too (its
      // closer points are within the margin of each other).
      auto falls_into = [&](const RodSide& side, int next, int node, const Vec3& other) {
        const Vec3 d = x[side.first_node + side.segments[next][1]] - x[node];
        return (x[node] - other).dot(d) < 0;
      };
      if (c.distance < kMarginFactor * distance) {
        if (c.t == 1 && searched(p, i, b.next[j]) && falls_into(b, b.next[j], b1, pa)) return;
        if (c.s == 1 && searched(p, a.next[i], j) && falls_into(a, a.next[i], a1, pb)) return;
      }
      Vec3 n = pa - pb;
      if (c.distance > 1e-12 * distance) {
        n /= c.distance;
      } else {
        // The centrelines cross: the normal of the two directions, turned
        // the way A moves relative to B (it leaves on the side it heads to).
        n = (x[a1] - x[a0]).cross(x[b1] - x[b0]);
        if (n.norm() == 0) return;
        n.normalize();
      }
      const double wa[2] = {1 - c.s, c.s}, wb[2] = {1 - c.t, c.t};
      const Vec3 va = wa[0] * v[a0] + wa[1] * v[a1], vb = wb[0] * v[b0] + wb[1] * v[b1];
      if (c.distance <= 1e-12 * distance && n.dot(va - vb) < 0) n = -n;
      const double g = c.distance - distance;
      if (g + dt * n.dot(va - vb) >= 0) return;
      ContactPoint cp;
      cp.pair = p.pair;
      const int slave = wa[1] > wa[0] ? 1 : 0;
      const int nodes_a[2] = {a0, a1}, nodes_b[2] = {b0, b1};
      const double w = wa[slave];
      cp.node = nodes_a[slave];
      cp.normal = n;
      cp.gap = g / w;
      if (wa[1 - slave] > 0) {
        cp.master_node[cp.masters] = nodes_a[1 - slave];
        cp.N[cp.masters++] = -wa[1 - slave] / w;
        cp.same_side = 1;
      }
      for (int k = 0; k < 2; ++k)
        if (wb[k] > 0) {
          cp.master_node[cp.masters] = nodes_b[k];
          cp.N[cp.masters++] = wb[k] / w;
        }
      found_.push_back({cp, i, j, c.distance, pa, pb});
    });
    // One touch, two contacts: where a rod bends at a node towards the
    // other, both segments at the node can have a closest point near it
    // (each inside its segment), on the same spot of the other rod. Two
    // nearly parallel constraints on one touch make the Gauss-Seidel
    // sweeps trade impulses between them without converging (seen in the
    // plectoneme demo: 50 steps at the sweep budget). Contacts whose
    // segments are the same or adjacent on each rod and whose closest
    // points are within half a radius of each other on both rods
    // are one touch: the nearer one (the first found, if equal) stays.
    // Two touches on either side of a kink are farther apart than that
    // and both stay (RodContactDetect tests in test_rods.cpp). found_ is in
    // the order of A's segments (candidates visits them so): each contact
    // is compared with those of its own segment and the two beside it.
    auto adjacent = [](const RodSide& side, int e, int f) {
      return e == f || side.next[e] == f || side.previous[e] == f;
    };
    const int na = static_cast<int>(a.segments.size());
    found_from_.assign(static_cast<std::size_t>(na) + 1, 0);
    for (const Found& f : found_) ++found_from_[f.i + 1];
    for (int e = 0; e < na; ++e) found_from_[e + 1] += found_from_[e];
    const double near_a = 0.5 * a.radius, near_b = 0.5 * b.radius;
    for (std::size_t k = 0; k < found_.size(); ++k) {
      const Found& f = found_[k];
      bool merged = false;
      for (const int e : {a.previous[f.i], f.i, a.next[f.i]}) {
        if (e < 0) continue;
        for (int l = found_from_[e]; l < found_from_[e + 1] && !merged; ++l) {
          if (static_cast<std::size_t>(l) == k) continue;
          const Found& g = found_[l];
          if (g.distance > f.distance || (g.distance == f.distance && static_cast<std::size_t>(l) > k))
            continue;
          merged = adjacent(b, f.j, g.j) && (f.pa - g.pa).norm() < near_a &&
                   (f.pb - g.pb).norm() < near_b;
        }
      }
      if (!merged) out.push_back(f.cp);
    }
  }
}

std::vector<RodContactSearch::Overlap> RodContactSearch::initial_overlaps(const Model& m,
                                                                          double relative_tol) {
  std::vector<Overlap> found;
  const auto& x = m.state.x;
  for (PairSearch& p : pairs_) {
    Overlap o;
    o.pair = p.pair;
    const double distance = p.a.radius + p.b.radius, tol = relative_tol * distance;
    o.tol = tol;
    candidates(p, m, x, [&](int i, int j) {
      const RodSide &a = p.a, &b = p.b;
      const SegmentClosest c =
          closest_points(x[a.first_node + a.segments[i][0]], x[a.first_node + a.segments[i][1]],
                         x[b.first_node + b.segments[j][0]], x[b.first_node + b.segments[j][1]]);
      const double depth = distance - c.distance;
      if (depth <= tol) return;
      ++o.count;
      if (depth > o.depth) {
        o.depth = depth;
        o.segment_a = i;
        o.segment_b = j;
      }
    });
    if (o.count > 0) found.push_back(o);
  }
  return found;
}

std::size_t RodContactSearch::most_contacts() const {
  // A segment meets a few others at once (a crossing, a coil's neighbours):
  // room for four per segment of A; more only grows the list once.
  std::size_t n = 0;
  for (const PairSearch& p : pairs_) n += 4 * p.a.segments.size();
  return n;
}

}  // namespace impact
