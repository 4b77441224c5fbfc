// Contact candidates (DESIGN.md stage 4). Node against analytic surface: one
// formula per node, no search structure (AnalyticSurface::project gives the
// signed gap and the normal at the closest point). A node is active when its
// predicted gap g^n + dt_{n+1/2} u*_n, u* = v* - w (w the surface velocity),
// is negative, so that solve_contacts can keep g^{n+1} >= 0 (to first order
// on a curved surface).
//
// A rigid ball (Body::ball_radius) is its centre node: against a surface its
// gap is the centre's less R and its contact point c - R n; against a
// deformable body each node is projected on the sphere about the centre's
// position at t^n, and the contact's master is the centre node (weight 1),
// whose contact point c + R n solve_contacts' lever arms take. The ball's
// velocity there is V* + omega* x (+-R n), from its prediction; its centre
// also meets the body's large facets (detect_ball). A rod meets a ball with
// its centreline segments (detect_rod_ball).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <span>
#include <utility>

#include "contact/contact.hpp"
#include "model/parallel_region.hpp"
#include "contact/contact_geometry.hpp"

namespace impact {

namespace {

// Predicted velocity of the point of a rigid ball at `arm` from its centre
// (node i); a fixed or moving ball does not turn.
Vec3 ball_point_velocity(const Model& m, int i, const Vec3& arm) {
  const int rb = m.rigid_of_node[i];
  if (rb < 0) return m.state.v_star[i];
  return m.state.v_star[i] + m.rigid[rb].omega.cross(arm);
}

// A deformable body (pair.a) against a rigid ball (pair.b). First the
// body's nodes on the sphere (master: the centre node). Then the ball's
// contact point against the body's facets larger than the ball
// (ContactPair::ball_facets, wider than R in the reference mesh): a ball
// small against the elements meets a facet
// between its nodes and would otherwise pass through. The closest point of
// the facet to the centre c, gap = its distance - R, normal the facet's
// outward one there, the slave the centre node (its point c - R n), the
// masters the facet's corners with their N. Facets within the ball's size
// are left to the first pass (the sphere sinks between their nodes by at
// most h^2 / (8 R) < h / 8): both passes on one patch (the sphere's radial
// normals against the facets') over-constrain it, as a full two-pass does
// between bodies (measured on demos/rigid/ball_on_plate.yaml, 1.25 mm
// facets under a 5 mm ball: the peak force 3.5x, a 2% energy error). So is
// a facet with a node in contact (a repeated constraint stalls
// Gauss-Seidel), a closest point at a corner (the corner node's), and one
// on an edge is taken once, from the first facet that has it. Only facets
// the centre is in front of count (a plate's far side is behind it).
void detect_ball(const Model& m, const StepTimes& st, int p, std::vector<ContactPoint>& out,
                 ContactWorkspace& ws) {
  const auto& s = m.state;
  const ContactPair& pair = m.contacts[p];
  const Body& body = m.bodies[pair.a];
  const Body& ball = m.bodies[pair.b];
  const int c = ball.first_node;
  const double R = ball.ball_radius;
  const bool free_ball = m.rigid_of_node[c] >= 0;
  const AnalyticSurface sphere = AnalyticSurface::sphere(s.x[c], R);
  std::vector<char>& touched = ws.ball_touched;
  touched.assign(body.node_count, 0);
  // An eroding body's live boundary nodes (ContactPair::candidates), else
  // every node of the body.
  const bool listed = !pair.candidates.empty();
  const int count = listed ? static_cast<int>(pair.candidates.size()) : body.node_count;
  for (int j = 0; j < count; ++j) {
    const int i = listed ? pair.candidates[j] : body.first_node + j;
    const auto& k = m.info.constraint[i];
    if (k[0] && k[1] && k[2] && !free_ball) continue;  // nothing moves
    const SurfacePoint sp = sphere.project(s.x[i]);
    const double un = (s.v_star[i] - ball_point_velocity(m, c, R * sp.normal)).dot(sp.normal);
    if (sp.gap + st.dt_next * un < 0) {
      ContactPoint cp{p, i, sp.normal, sp.gap, Vec3::Zero()};
      cp.masters = 1;
      cp.master_node[0] = c;
      cp.N[0] = 1;
      out.push_back(cp);
      touched[i - body.first_node] = 1;
    }
  }
  std::vector<std::pair<int, int>>& edges = ws.ball_edges;  // edges already taken this step
  edges.clear();
  edges.reserve(pair.ball_facets.size());  // at most one edge per facet
  const double ball_speed =
      s.v_star[c].norm() + (free_ball ? m.rigid[m.rigid_of_node[c]].omega.norm() * R : 0.0);
  for (const auto& f : pair.ball_facets) {
    const int nf = f[3] >= 0 ? 4 : 3;
    bool skip = false;
    Vec3 x[4];
    for (int k = 0; k < nf; ++k) {
      skip = skip || touched[f[k]];
      x[k] = s.x[body.first_node + f[k]];
    }
    if (skip) continue;
    // Cheap reject: a facet whose nearest point is farther from the sphere
    // than both can close in the step (every point of the facet is within
    // `reach` of corner 0) cannot become active.
    double reach = 0, speed = 0;
    for (int k = 0; k < nf; ++k) {
      reach = std::max(reach, (x[k] - x[0]).norm());
      speed = std::max(speed, s.v_star[body.first_node + f[k]].norm());
    }
    if ((s.x[c] - x[0]).norm() - reach - R > st.dt_next * (speed + ball_speed)) continue;
    const ClosestPoint q =
        closest_point(s.x[c], std::span<const Vec3>(x, static_cast<std::size_t>(nf)));
    if (!(q.gap > 0) || is_vertex_region(q.region)) continue;
    const double gap = q.gap - R;
    Vec3 v_facet = Vec3::Zero();
    for (int k = 0; k < nf; ++k) v_facet += q.N[k] * s.v_star[body.first_node + f[k]];
    const double un = (ball_point_velocity(m, c, -R * q.normal) - v_facet).dot(q.normal);
    if (!(gap + st.dt_next * un < 0)) continue;
    if (is_edge_region(q.region)) {
      const int e = region_index(q.region);
      const int a = f[e], b = f[(e + 1) % nf];
      const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
      if (std::find(edges.begin(), edges.end(), key) != edges.end()) continue;
      edges.push_back(key);
    }
    ContactPoint cp{p, c, q.normal, gap, Vec3::Zero()};
    for (int k = 0; k < nf; ++k) {
      if (q.N[k] == 0) continue;
      cp.master_node[cp.masters] = body.first_node + f[k];
      cp.N[cp.masters] = q.N[k];
      ++cp.masters;
    }
    out.push_back(cp);
  }
}

// A rod (pair.a) against a rigid ball (pair.b): each centreline segment's
// closest point to the centre c, x0 + s (x1 - x0) with s the clamped
// projection (Ericson 2005, Real-Time Collision Detection, Sec. 5.1.2),
// gap = its distance - R - r, normal from c towards it. The rod's nodes as
// spheres of radius r are the ends s = 0, 1; between them the segment
// holds a ball smaller than its length, which would pass between the
// nodes. As a rod pair (rod_contact.hpp, ContactPoint) the slave is the
// segment's node of larger weight w, the constraint per unit of it: the
// other node a master of weight -w_other / w on the slave's side
// (same_side), the centre a master of weight 1 / w (its point c + R n).
// A closest point at a segment's start is the previous segment's end,
// reported by that one; at its end, only when the next segment's closest
// point is its start too (a node nearest the centre, the apex of a bend):
// where the next one holds an inner point it is the nearer, and two
// contacts on one constraint would stall the Gauss-Seidel solve. In
// parallel, each segment its own slot; the active ones in segment order.
void detect_rod_ball(const Model& m, const StepTimes& st, int p, std::vector<ContactPoint>& out,
                     ContactWorkspace& ws) {
  const auto& s = m.state;
  const ContactPair& pair = m.contacts[p];
  const Body& ball = m.bodies[pair.b];
  const int c = ball.first_node;
  const double R = ball.ball_radius, r = pair.rod_radius;
  const bool free_ball = m.rigid_of_node[c] >= 0;
  const int n = static_cast<int>(pair.rod_segments.size());
  ws.rod_ball_points.resize(pair.rod_segments.size());
  ws.surface_active.resize(pair.rod_segments.size());
  {
    const ParallelRegion timed;  // model/parallel_region.hpp
    tbb::parallel_for(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& rg) {
      for (int k = rg.begin(); k < rg.end(); ++k) {
        ws.surface_active[k] = 0;
        const int a0 = pair.rod_segments[k][0], a1 = pair.rod_segments[k][1];
        const auto &k0 = m.info.constraint[a0], &k1 = m.info.constraint[a1];
        if (k0[0] && k0[1] && k0[2] && k1[0] && k1[1] && k1[2] && !free_ball) continue;
        // The clamped projection of c on the segment (geometry/segment.hpp).
        const SegmentPoint sp = closest_on_segment(s.x[c], s.x[a0], s.x[a1]);
        const double t = sp.t;
        if (t == 0 && pair.rod_segment_follows[k]) continue;
        if (const int next = pair.rod_segment_next[k]; t == 1 && next >= 0) {
          const auto& after = pair.rod_segments[next];
          if (closest_on_segment(s.x[c], s.x[after[0]], s.x[after[1]]).t > 0) continue;
        }
        const Vec3 arm = sp.point - s.x[c];
        const double dist = arm.norm();
        if (!(dist > 0)) continue;  // the centreline through the centre: no normal
        const Vec3 normal = arm / dist;
        const double gap = dist - R - r;
        const double w[2] = {1 - t, t};
        const Vec3 v_rod = w[0] * s.v_star[a0] + w[1] * s.v_star[a1];
        const double un = (v_rod - ball_point_velocity(m, c, R * normal)).dot(normal);
        if (!(gap + st.dt_next * un < 0)) continue;
        const int slave = w[1] > w[0] ? 1 : 0;
        const int nodes[2] = {a0, a1};
        ContactPoint cp{p, nodes[slave], normal, gap / w[slave], Vec3::Zero()};
        if (w[1 - slave] > 0) {
          cp.master_node[cp.masters] = nodes[1 - slave];
          cp.N[cp.masters++] = -w[1 - slave] / w[slave];
          cp.same_side = 1;
        }
        cp.master_node[cp.masters] = c;
        cp.N[cp.masters++] = 1 / w[slave];
        ws.rod_ball_points[k] = cp;
        ws.surface_active[k] = 1;
      }
    });
  }
  for (int k = 0; k < n; ++k)
    if (ws.surface_active[k]) out.push_back(ws.rod_ball_points[k]);
}

}  // namespace

void detect_contacts(const Model& m, const StepTimes& st, std::vector<ContactPoint>& out,
                     ContactWorkspace& ws) {
  out.clear();
  const auto& s = m.state;
  for (int p = 0; p < static_cast<int>(m.contacts.size()); ++p) {
    const ContactPair& pair = m.contacts[p];
    if (pair.penalty) continue;
    const Body& slave = m.bodies[pair.a];
    if (pair.kind == ContactPair::Kind::ball) {
      if (pair.rod_radius > 0)
        detect_rod_ball(m, st, p, out, ws);
      else
        detect_ball(m, st, p, out, ws);
      continue;
    }
    if (pair.kind != ContactPair::Kind::surface) continue;
    const Body& surf = m.bodies[pair.b];
    // A ball's centre, or a rod's centreline node, meets the surface at its
    // radius (the rod frictionless: its point is the node's, no turn).
    const double radius = slave.ball_radius > 0 ? slave.ball_radius : pair.rod_radius;
    // The candidates in parallel (each writes its own slot), then the
    // active ones in candidate order: the same contacts, in the same order,
    // for any thread count.
    const std::vector<int>& nodes = pair.candidates;
    const int n = static_cast<int>(nodes.size());
    ws.surface_points.resize(nodes.size());
    ws.surface_active.resize(nodes.size());
    {
      const ParallelRegion timed;  // model/parallel_region.hpp
      tbb::parallel_for(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& r) {
        for (int k = r.begin(); k < r.end(); ++k) {
          const int i = nodes[k];  // not fully constrained (ContactPair::candidates)
          SurfacePoint sp = surf.surface.project(s.x[i]);
          sp.gap -= radius;
          const Vec3 v =
              radius > 0 ? ball_point_velocity(m, i, -radius * sp.normal) : Vec3(s.v_star[i]);
          const double un = (v - surf.surface_velocity(sp.closest)).dot(sp.normal);
          ws.surface_points[k] = sp;
          ws.surface_active[k] = sp.gap + st.dt_next * un < 0;
        }
      });
    }
    for (int k = 0; k < n; ++k)
      if (ws.surface_active[k]) {
        const SurfacePoint& sp = ws.surface_points[k];
        out.push_back({p, nodes[k], sp.normal, sp.gap, surf.surface_velocity(sp.closest)});
      }
  }
}

}  // namespace impact
