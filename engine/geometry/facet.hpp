// A boundary facet's area vector, shared by the contact normals
// (contact/contact_geometry.hpp, contact/mortar.cpp) and the penalty springs'
// tributary areas (model/). Orientation: contact/contact_geometry.hpp.
#pragma once

#include <Eigen/Core>

namespace impact {

using Vec3 = Eigen::Vector3d;

// A facet's outward area vector at its centre (the orientations of contact_geometry.hpp): a
// segment's (t.y, -t.x) (its length; per unit depth), a triangle's and a quad's by the right-hand
// rule on the corner loop (the quad's from its diagonals).
inline Vec3 facet_area_vector(const Vec3* c, int n) {
  if (n == 2) {
    const Vec3 t = c[1] - c[0];
    return Vec3(t.y(), -t.x(), 0);
  }
  if (n == 3) return 0.5 * (c[1] - c[0]).cross(c[2] - c[0]);
  return 0.5 * (c[2] - c[0]).cross(c[3] - c[1]);
}

}  // namespace impact
