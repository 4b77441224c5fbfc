// The penalty baseline's springs (DESIGN.md "Contact": RADIOSS-like).
#include <algorithm>
#include <cmath>

#include "geometry/facet.hpp"
#include "model/boundary.hpp"
#include "setup/setup_parts.hpp"

namespace impact {

// Penalty springs of a body's boundary nodes, in the way of RADIOSS and
// LS-DYNA (a solid's segment of area A on an element of volume V gets
// k = f K A^2 / V): per unit area facing the contact, scale * M / L with M =
// rho c^2 the dilatational modulus of the adjacent element (its stiffness
// along the contact normal) and L = V / A its depth under the facet; a node
// takes 1/n of each of its n-cornered facets' area vectors (2D: the segment's
// length times the thickness, or 2 pi r, at its midpoint). A node's spring
// is then k = density * (area facing the normal): uniform pressure on a flat
// patch gives uniform penetration (the contact patch test), edge and corner
// nodes carrying their share. Times the scene's penalty.scale.
ContactPair::PenaltySprings penalty_springs(const Model& m, int body, double scale) {
  const Body& b = m.bodies[body];
  ContactPair::PenaltySprings out;
  out.density.assign(b.node_count, 0.0);
  out.area.assign(b.node_count, Vec3::Zero());
  for (int bi : b.batches) {
    const ElementBatch& batch = m.batches[bi];
    const auto& mat = m.materials[batch.material];
    const double modulus =
        materials::density(mat) * std::pow(materials::reference_wave_speed(mat), 2);
    std::vector<int> conn(batch.conn.begin(), batch.conn.end());
    for (int& n : conn) n -= b.first_node;
    const auto surface = broadphase::extract_boundary(boundary_type(batch.type), conn);
    for (int f = 0; f < surface.facet_count(); ++f) {
      const auto& facet = surface.facets[f];
      const int nf = broadphase::facet_size(facet);
      const int e = surface.facet_element[f];
      Vec3 c[4];
      for (int i = 0; i < nf; ++i) c[i] = m.info.X[b.first_node + facet[i]];
      Vec3 area = facet_area_vector(c, nf);
      if (nf == 2)  // a segment's area: its length times the depth (2 pi r at its midpoint)
        area *= batch.formulation == Formulation::axisymmetric
                    ? kTwoPi * 0.5 * (c[0].x() + c[1].x())
                    : m.def.thickness;
      const double A = area.norm();
      if (!(A > 0)) continue;
      const double depth = batch.volume0[e] / A;  // L = V / A
      const double density = scale * modulus / depth;
      for (int i = 0; i < nf; ++i) {
        out.area[facet[i]] += area / nf;
        out.density[facet[i]] = std::max(out.density[facet[i]], density);
      }
    }
  }
  return out;
}

}  // namespace impact
