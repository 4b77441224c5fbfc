// The cubed-sphere O-grid (hex8, tet4).
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "mesh/generator_support.hpp"

namespace impact::generators {

// sphere: the cubed-sphere O-grid of the file comment, hex8.
//
// Reference cube [-1, 1]^3; a point c on its surface (one coordinate exactly
// +-1) has the equiangular direction
//   d(c) = normalize(tan(c_x pi/4), tan(c_y pi/4), tan(c_z pi/4))
// (tan(+-pi/4) taken as exactly +-1), which on a face's centre lines is the
// disc's rim parameterisation (cos(t pi/4), sin(t pi/4)). The central block's
// surface is the bulged cube
//   B(c) = (1 - b) a c + b sqrt(3) a d(c),   b = kBulge,
// the blend of the cube of half-width a and the sphere through its corners.
// Its interior is the transfinite (Gordon-Hall) interpolation of its six
// faces over a uniform (2k)^3 grid of (u, v, w) in [-1, 1]^3: the sum of the
// three face blends minus the twelve edge blends plus the trilinear corner
// blend, which reproduces B on every face (the 3D Coons patch). Each of the six
// frusta is a 2k x 2k x m grid of the radial blend
//   P(c, r) = (1 - r) B(c) + r R d(c),   r = l / m,
// c on its face of the cube. Both B and d are computed from c alone, so the
// seams between blocks are bit-identical except at the central block's
// surface, where the Gordon-Hall sum agrees with B to round-off and the
// merge joins them.
//
// Sizes: k, m as for the disc (ogrid_counts: k cells from the centre to the
// block face, m across the frustum, nr = 1 made as nr = 2); the block's
// half-width is a = s R with s = k / (m + sqrt(3) k), which makes the central
// block's cells (edge a / k) as long as the frusta's shortest radial edges,
// those along the cube's diagonals ((R - sqrt(3) a) / m). For k = m, s =
// 0.366 and both are 0.73 R / nr. (The disc's s = 0.40-0.45 would leave
// 0.44 R / nr along the diagonals in 3D and cut the stable step by 40%.)
// The bulge b = 0.4 as for the disc; measured over nr = 1..30 on the eight
// corner Jacobians of each hex: positive everywhere, worst scaled Jacobian
// 0.675 (nr = 1, 2; 0.74 from nr = 6), worst min/max corner det 0.13 at
// nr = 1, 2 (one frustum cell spans from the block, 0.47 to 0.63 R, to R:
// its outer face has three times the area of its inner one), 0.25 at 4,
// 0.44 at 8, 0.69 at 20; edges between 0.72 and 2.3 R / nr (1.57 for even
// nr); largest/smallest cell volume about 7.5 at most (the outer frustum
// cells subtend the same solid angle as the inner ones at up to twice the
// radius); the stable-step length V / A_max (volume over largest face) is
// >= 0.57 R / nr from nr = 4 (0.59 at nr = 20 to 30, the central block's
// corner cells and the frusta's diagonal cells alike; 0.47 at nr = 1, 2).
// b = 0.3 or 0.5 lower the worst scaled Jacobian to 0.65 and 0.61, and
// b = 0.2, 0.3 the stable-step length to 0.55, 0.58 R / nr (nr = 20).
//
// Counts: (2k)^3 + 6 (2k)^2 m cells (4 nr^3 for even nr, about the 4/3 pi nr^3
// of nr spherical shells of cubic cells); (2k+1)^3 + m (24 k^2 + 2) nodes
// (every frustum layer l >= 1 is a cube-sphere shell of 24 k^2 + 2 nodes). For
// radial 8: 2048 cells, 2273 nodes, 386 on the surface. Nodes are numbered by
// first appearance: the central block (u fastest, then v, w), then the
// frusta on +x, +y, -x, -y, +z, -z.
//
// The frustum on the face with outward normal e is the +x frustum rotated by
// a proper rotation (a signed permutation of determinant +1) taking +x to e:
// the +x hex (l, j1, j2) (l+1, j1, j2) (l+1, j1+1, j2) (l, j1+1, j2), then
// the same at j2+1, runs radial, +y, +z, which is right-handed, and a
// rotation keeps it so: every Jacobian is positive. Group "surface": the
// nodes on the sphere (r = R), ascending.
Mesh make_sphere(const MeshDef& def, ElementType type) {
  if (type != ElementType::tet4) require_type(def, type, ElementType::hex8);
  require_positive(def, def.radius, "radius");
  require_cells(def, def.radial, "cells.radial");
  const OGridCounts c = ogrid_counts(def.radial);
  const int k = c.k, m = c.m, w = 2 * k + 1;
  {
    const double kk = k, mm = m;
    const double nodes = (2 * kk + 1) * (2 * kk + 1) * (2 * kk + 1) + mm * (24 * kk * kk + 2);
    const double cells = 8 * kk * kk * kk + 24 * kk * kk * mm;
    require_fits(def, nodes, 8 * cells);
  }
  const double R = def.radius;
  const double a = R * k / (m + std::numbers::sqrt3 * k);
  const double quarter = std::numbers::pi / 4;
  // tan(t pi/4), exactly +-1 at the cube's faces and 0 at its centre lines.
  const auto eq = [&](double t) { return t == 1 || t == -1 ? t : std::tan(t * quarter); };
  const auto direction = [&](const Vec3& p) {
    return Vec3(eq(p.x()), eq(p.y()), eq(p.z())).normalized();
  };
  const auto bulged = [&](const Vec3& p) {
    return ((1 - kBulge) * a * p + kBulge * std::numbers::sqrt3 * a * direction(p)).eval();
  };
  const double snap = 1e-12 * R;
  const auto clean = [&](Vec3 p) {
    for (int d = 0; d < 3; ++d) {
      if (std::abs(p[d]) < snap) p[d] = 0.0;  // also turns -0.0 into +0.0
    }
    return p;
  };
  // Merge tolerance: far below the shortest edge (0.72 R / nr) and far above
  // round-off (1e-16 R), as for the O-grid section.
  NodeMerger<3> merger(1e-9 * R / def.radial);
  std::vector<char> on_surface;
  const auto add = [&](const Vec3& p, bool seam, bool surface) {
    const int id = seam ? merger.add(clean(p)) : merger.add_unique(clean(p));
    if (static_cast<std::size_t>(id) >= on_surface.size()) on_surface.resize(id + 1, 0);
    if (surface) on_surface[id] = 1;
    return id;
  };
  const auto frac = [&](int i) { return static_cast<double>(i - k) / k; };  // in [-1, 1]
  Mesh mesh;
  mesh.type = ElementType::hex8;
  const auto hex = [&](const std::vector<int>& id, int stride1, int stride2, int base) {
    // base = corner 0; strides along the element's first, second and third
    // directions are 1, stride1, stride2 (a structured block).
    const int c0 = base, c1 = base + 1, c2 = base + 1 + stride1, c3 = base + stride1;
    mesh.connectivity.insert(mesh.connectivity.end(),
                             {id[c0], id[c1], id[c2], id[c3], id[c0 + stride2], id[c1 + stride2],
                              id[c2 + stride2], id[c3 + stride2]});
  };

  // Central block: Gordon-Hall interpolation of the bulged faces.
  {
    std::vector<int> id(static_cast<std::size_t>(w) * w * w);
    for (int l = 0; l < w; ++l) {
      for (int j = 0; j < w; ++j) {
        for (int i = 0; i < w; ++i) {
          const Vec3 p(frac(i), frac(j), frac(l));
          Vec3 f;  // blend weights of the +1 faces
          for (int d = 0; d < 3; ++d) f[d] = 0.5 * (1 + p[d]);
          const auto weight = [&](int d, int side) { return side > 0 ? f[d] : 1 - f[d]; };
          Vec3 x = Vec3::Zero();
          for (int d = 0; d < 3; ++d) {
            for (int side : {-1, 1}) {
              Vec3 q = p;
              q[d] = side;
              x += weight(d, side) * bulged(q);
            }
          }
          for (int d = 0; d < 3; ++d) {
            const int e = (d + 1) % 3;
            for (int sd : {-1, 1}) {
              for (int se : {-1, 1}) {
                Vec3 q = p;
                q[d] = sd;
                q[e] = se;
                x -= weight(d, sd) * weight(e, se) * bulged(q);
              }
            }
          }
          for (int sx : {-1, 1}) {
            for (int sy : {-1, 1}) {
              for (int sz : {-1, 1}) {
                x += weight(0, sx) * weight(1, sy) * weight(2, sz) * bulged(Vec3(sx, sy, sz));
              }
            }
          }
          const bool seam = i == 0 || j == 0 || l == 0 || i == w - 1 || j == w - 1 || l == w - 1;
          id[i + w * (j + w * l)] = add(x, seam, false);
        }
      }
    }
    for (int l = 0; l < 2 * k; ++l) {
      for (int j = 0; j < 2 * k; ++j) {
        for (int i = 0; i < 2 * k; ++i) hex(id, w, w * w, i + w * (j + w * l));
      }
    }
  }
  // Frusta: the +x one's points c = (1, t1, t2), rotated to each face.
  const auto rotate = [](const Vec3& p, int face) -> Vec3 {
    switch (face) {
      case 1:
        return Vec3(-p.y(), p.x(), p.z());  // +y: a quarter turn about z
      case 2:
        return Vec3(-p.x(), -p.y(), p.z());  // -x: a half turn about z
      case 3:
        return Vec3(p.y(), -p.x(), p.z());  // -y
      case 4:
        return Vec3(-p.z(), p.y(), p.x());  // +z: a quarter turn about y
      case 5:
        return Vec3(p.z(), p.y(), -p.x());  // -z
      default:
        return p;  // +x
    }
  };
  const int layer = m + 1;
  for (int face = 0; face < 6; ++face) {
    // id[l + layer (j1 + w j2)]: radial fastest, so that the element's first
    // direction is radial.
    std::vector<int> id(static_cast<std::size_t>(layer) * w * w);
    for (int j2 = 0; j2 < w; ++j2) {
      for (int j1 = 0; j1 < w; ++j1) {
        const Vec3 q = rotate(Vec3(1, frac(j1), frac(j2)), face);  // exact: +-1, (j - k) / k
        const Vec3 inner = bulged(q), outer = R * direction(q);
        for (int l = 0; l <= m; ++l) {
          const double r = static_cast<double>(l) / m;
          const bool seam = l == 0 || j1 == 0 || j2 == 0 || j1 == w - 1 || j2 == w - 1;
          id[l + layer * (j1 + w * j2)] = add((1 - r) * inner + r * outer, seam, l == m);
        }
      }
    }
    for (int j2 = 0; j2 < 2 * k; ++j2) {
      for (int j1 = 0; j1 < 2 * k; ++j1) {
        for (int l = 0; l < m; ++l) hex(id, layer, layer * w, l + layer * (j1 + w * j2));
      }
    }
  }
  mesh.nodes.reserve(merger.points().size());
  for (const Vec3& p : merger.points()) mesh.nodes.push_back(def.origin + p);
  auto& surface = mesh.node_groups["surface"];
  for (int i = 0; i < static_cast<int>(on_surface.size()); ++i) {
    if (on_surface[i]) surface.push_back(i);
  }
  // tet4: after the surface group, which keeps the corner nodes on r = R (the
  // new face-centre nodes of the surface faces lie just inside the sphere).
  if (type == ElementType::tet4) split_hexes_with_centres(mesh);
  return mesh;
}

}  // namespace impact::generators
