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
// velocity there is V* + omega* x (+-R n), from its prediction.
#include "stages.hpp"

namespace impact {

namespace {

// Predicted velocity of the point of a rigid ball at `arm` from its centre
// (node i); a fixed or moving ball does not turn.
Vec3 ball_point_velocity(const Model& m, int i, const Vec3& arm) {
  const int rb = m.rigid_of_node[i];
  if (rb < 0) return m.state.v_star[i];
  return m.state.v_star[i] + m.rigid[rb].omega.cross(arm);
}

}  // namespace

void detect_contacts(const Model& m, const StepTimes& st, std::vector<ContactPoint>& out) {
  out.clear();
  const auto& s = m.state;
  for (int p = 0; p < static_cast<int>(m.contacts.size()); ++p) {
    const ContactPair& pair = m.contacts[p];
    if (pair.penalty) continue;
    const Body& slave = m.bodies[pair.a];
    if (pair.kind == ContactPair::Kind::ball) {
      const Body& ball = m.bodies[pair.b];
      const int c = ball.first_node;
      const AnalyticSurface sphere = AnalyticSurface::sphere(s.x[c], ball.ball_radius);
      for (int i = slave.first_node; i < slave.first_node + slave.node_count; ++i) {
        const auto& k = m.info.constraint[i];
        if (k[0] && k[1] && k[2] && m.rigid_of_node[c] < 0) continue;  // nothing moves
        const SurfacePoint sp = sphere.project(s.x[i]);
        const double un =
            (s.v_star[i] - ball_point_velocity(m, c, ball.ball_radius * sp.normal)).dot(sp.normal);
        if (sp.gap + st.dt_next * un < 0) {
          ContactPoint cp{p, i, sp.normal, sp.gap, Vec3::Zero()};
          cp.masters = 1;
          cp.master_node[0] = c;
          cp.N[0] = 1;
          out.push_back(cp);
        }
      }
      continue;
    }
    if (pair.kind != ContactPair::Kind::surface) continue;
    const Body& surf = m.bodies[pair.b];
    const double radius = slave.ball_radius;
    for (int i = slave.first_node; i < slave.first_node + slave.node_count; ++i) {
      const auto& c = m.info.constraint[i];
      if (c[0] && c[1] && c[2]) continue;  // fully constrained: nothing to solve
      SurfacePoint sp = surf.surface.project(s.x[i]);
      sp.gap -= radius;
      const Vec3 v =
          radius > 0 ? ball_point_velocity(m, i, -radius * sp.normal) : Vec3(s.v_star[i]);
      const double un = (v - surf.velocity).dot(sp.normal);
      if (sp.gap + st.dt_next * un < 0) out.push_back({p, i, sp.normal, sp.gap, surf.velocity});
    }
  }
}

}  // namespace impact
