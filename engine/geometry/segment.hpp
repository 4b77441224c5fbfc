// The closest point of a straight segment to a point: the one projection
// that a rod's centreline against a ball's centre (contact/detect_contacts.cpp
// and its check at t = 0, setup/initial_penetration.cpp) and a facet's edges
// (contact/contact_geometry.cpp) share. Here, below both contact/ and setup/
// (which may not include contact/).
#pragma once

#include <Eigen/Core>
#include <algorithm>

namespace impact {

using Vec3 = Eigen::Vector3d;

struct SegmentPoint {
  double t = 0;               // along a -> b, in [0, 1]
  Vec3 point = Vec3::Zero();  // a + t (b - a)
};

// The orthogonal projection of x on the line a-b, clamped to the segment; a
// zero-length segment (a = b) is its end a (t = 0).
inline SegmentPoint closest_on_segment(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0 ? std::clamp((x - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return {t, a + t * d};
}

}  // namespace impact
