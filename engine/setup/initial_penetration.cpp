// Initial penetration (issue 14, defect 10): a contact pair whose surfaces
// overlap at t = 0 beyond a small tolerance is refused at the contact's key,
// naming the nodes, the depth and the pair, unless the contact says
// allow_initial_penetration: true. Such a run pushes the nodes out in its
// first steps with forces no physics gave: a rigid ball placed 5 mm into a
// plate "completed" with contact work -1788 J against 20 J of kinetic
// energy.
//
// Checked here for the pairs whose gap is a closed form at t = 0: a body's
// boundary nodes against an analytic surface (its candidates, gap() of
// geometry/analytic_surface.hpp; a rod's less its radius r), a body's nodes
// against a rigid ball (|x - c| - R) and a rod's centreline segments
// against a ball (their distance to c, less R + r; the message counts and
// names segments, whose nodes may both be outside). Two meshed bodies
// overlapping (a rod's nodes on a solid's facets too) are found by the
// contact search (contact/), which setup/ may not include: checked when the
// run starts (Simulation::refuse_initial_overlaps).
#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/segment.hpp"
#include "model/boundary.hpp"
#include "setup/setup_parts.hpp"

namespace impact {

// The tolerance: 1e-6 of the body's size (1 um on a 1 m body). A body
// placed touching a surface (gap 0, or a rounding below it: 1e-16 of the
// coordinates) passes; a mesh's faceted curve inside a cavity of the same
// radius has its nodes on the curve, within rounding.
void check_initial_penetration(const Model& m, const SceneDef& def) {
  for (std::size_t k = 0; k < m.contacts.size() && k < def.contacts.size(); ++k) {
    const ContactPair& p = m.contacts[k];
    const ContactDef& cd = def.contacts[k];
    if (cd.allow_initial_penetration || p.kind == ContactPair::Kind::bodies) continue;
    const Body& body = m.bodies[p.a];
    const Body& other = m.bodies[p.b];
    double tol = 1e-6 * reference_size(m, body);
    if (p.kind == ContactPair::Kind::ball) tol = std::min(tol, 1e-6 * other.ball_radius);
    const auto gap = [&](int i) {
      const Vec3& x = m.info.X[i];
      if (p.kind == ContactPair::Kind::ball)
        return (x - m.info.X[other.first_node]).norm() - other.ball_radius;
      return other.surface.gap(x) - p.rod_radius;  // a rod: its section's surface
    };
    int count = 0, deepest = -1;
    double depth = 0;
    const auto visit = [&](int i) {
      const double g = gap(i);
      if (!(g < -tol)) return;
      ++count;
      if (-g > depth) depth = -g, deepest = i;
    };
    if (p.kind == ContactPair::Kind::ball && !p.rod_segments.empty()) {
      // A rod: the ball's centre against each centreline segment, gap =
      // distance - R - r; the segments (elements) inside are counted and
      // the deepest named, with its point nearest the centre (which may lie
      // between its nodes, both outside).
      const Vec3& c = m.info.X[other.first_node];
      int element = -1;
      Vec3 point = Vec3::Zero();
      for (std::size_t e = 0; e < p.rod_segments.size(); ++e) {
        const auto& seg = p.rod_segments[e];
        const Vec3 x = closest_on_segment(c, m.info.X[seg[0]], m.info.X[seg[1]]).point;
        const double g = (x - c).norm() - other.ball_radius - p.rod_radius;
        if (!(g < -tol)) continue;
        ++count;
        if (-g > depth) depth = -g, element = static_cast<int>(e), point = x;
      }
      if (count == 0) continue;
      const auto& seg = p.rod_segments[element];
      throw SceneError(cd.where, initial_segment_overlap_text(body, other.name, count, element,
                                                              seg[0], seg[1], point, depth, tol));
    } else if (p.kind == ContactPair::Kind::ball) {
      for (int i = body.first_node; i < body.first_node + body.node_count; ++i) visit(i);
    } else {
      for (int i : p.candidates) visit(i);
    }
    if (count == 0) continue;
    throw SceneError(cd.where,
                     initial_overlap_text(m, body, other.name, count, deepest, depth, tol));
  }
}

}  // namespace impact
