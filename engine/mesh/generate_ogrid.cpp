// O-grids: disc (quad4, tri3; half: a meridian section) and cylinder (hex8).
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
namespace {

// The O-grid cross-section of the file comment, centred at (0, 0).
struct Section {
  std::vector<Vec2> points;
  std::vector<std::array<int, 4>> quads;  // counter-clockwise
  std::vector<int> rim;                   // points on the circle, ascending
};

Vec2 rotate_quarter(const Vec2& p, int q) {
  switch (q & 3) {
    case 1:
      return Vec2(-p.y(), p.x());
    case 2:
      return Vec2(-p.x(), -p.y());
    case 3:
      return Vec2(p.y(), -p.x());
    default:
      return p;
  }
}

Section make_ogrid(double R, int nr) {
  const OGridCounts c = ogrid_counts(nr);
  const int k = c.k, m = c.m, w = 2 * k + 1;
  const double a = c.s * R;
  const double quarter = std::numbers::pi / 4;
  // Unit vector at angle t pi/4 and the central block's east side S(t).
  const auto arc = [&](double t) { return Vec2(std::cos(t * quarter), std::sin(t * quarter)); };
  const auto side = [&](double t) {
    return ((1 - kBulge) * Vec2(a, a * t) + kBulge * std::numbers::sqrt2 * a * arc(t)).eval();
  };
  const double snap = 1e-12 * R;
  const auto clean = [&](Vec2 p) {
    for (int d = 0; d < 2; ++d) {
      if (std::abs(p[d]) < snap) p[d] = 0.0;  // also turns -0.0 into +0.0
    }
    return p;
  };
  // Merge tolerance: far below the smallest node spacing (>= 0.73 R / nr, or
  // 0.36 R for nr = 1: the file comment) and far above round-off (1e-16 R).
  NodeMerger<2> merger(1e-9 * R / nr);
  Section sec;
  std::vector<char> on_rim;
  // `seam`: on a block boundary, where a twin from another block may exist.
  const auto add = [&](const Vec2& p, bool seam, bool rim) {
    const int id = seam ? merger.add(clean(p)) : merger.add_unique(clean(p));
    if (static_cast<std::size_t>(id) >= on_rim.size()) on_rim.resize(id + 1, 0);
    if (rim) on_rim[id] = 1;
    return id;
  };
  const auto frac = [&](int i) { return static_cast<double>(i - k) / k; };  // in [-1, 1]

  // Central block: Coons patch of its four sides, (2k+1)^2 points (i, j).
  {
    const Vec2 c00(-a, -a), c10(a, -a), c01(-a, a), c11(a, a);
    std::vector<int> id(static_cast<std::size_t>(w) * w);
    for (int j = 0; j < w; ++j) {
      for (int i = 0; i < w; ++i) {
        const double u = frac(i), v = frac(j);
        const double fu = 0.5 * (1 + u), fv = 0.5 * (1 + v);
        const Vec2 east = side(v), north = rotate_quarter(side(-u), 1);
        const Vec2 west = rotate_quarter(side(-v), 2), south = rotate_quarter(side(u), 3);
        const Vec2 x =
            (1 - fu) * west + fu * east + (1 - fv) * south + fv * north -
            ((1 - fu) * (1 - fv) * c00 + fu * (1 - fv) * c10 + (1 - fu) * fv * c01 + fu * fv * c11);
        id[i + w * j] = add(x, i == 0 || j == 0 || i == w - 1 || j == w - 1, false);
      }
    }
    // (i, j) (i+1, j) (i+1, j+1) (i, j+1): counter-clockwise.
    for (int j = 0; j < 2 * k; ++j) {
      for (int i = 0; i < 2 * k; ++i) {
        sec.quads.push_back(
            {id[i + w * j], id[i + 1 + w * j], id[i + 1 + w * (j + 1)], id[i + w * (j + 1)]});
      }
    }
  }
  // Ring blocks: the east block's P(t, r), rotated by q quarter turns.
  for (int q = 0; q < 4; ++q) {
    std::vector<int> id(static_cast<std::size_t>(w) * (m + 1));
    for (int l = 0; l <= m; ++l) {
      const double r = static_cast<double>(l) / m;
      for (int j = 0; j < w; ++j) {
        const double t = frac(j);
        const Vec2 p = (1 - r) * side(t) + r * R * arc(t);
        id[j + w * l] = add(rotate_quarter(p, q), l == 0 || j == 0 || j == w - 1, l == m);
      }
    }
    // Radial (l) runs along +x and tangential (j) along +y in the east block:
    // (l, j) (l+1, j) (l+1, j+1) (l, j+1) is counter-clockwise.
    for (int l = 0; l < m; ++l) {
      for (int j = 0; j < 2 * k; ++j) {
        sec.quads.push_back(
            {id[j + w * l], id[j + w * (l + 1)], id[j + 1 + w * (l + 1)], id[j + 1 + w * l]});
      }
    }
  }
  sec.points = merger.points();
  for (int i = 0; i < static_cast<int>(on_rim.size()); ++i) {
    if (on_rim[i]) sec.rim.push_back(i);
  }
  return sec;
}

// The half x >= 0 of a section: x = 0 is a grid line (column k of the block,
// t = 0 of the north and south blocks), so every quad lies on one side; keep
// those whose centroid has x > 0 and renumber the points they use in their
// old order.
Section keep_half(const Section& full) {
  Section half;
  std::vector<int> renumber(full.points.size(), -1);
  std::vector<std::array<int, 4>> kept;
  for (const auto& q : full.quads) {
    double cx = 0;
    for (int v : q) cx += full.points[v].x();
    if (cx > 0) kept.push_back(q);
  }
  for (const auto& q : kept) {
    for (int v : q) renumber[v] = 0;
  }
  for (std::size_t i = 0; i < full.points.size(); ++i) {
    if (renumber[i] == 0) {
      renumber[i] = static_cast<int>(half.points.size());
      half.points.push_back(full.points[i]);
    }
  }
  for (auto q : kept) {
    for (int& v : q) v = renumber[v];
    half.quads.push_back(q);
  }
  for (int v : full.rim) {
    if (renumber[v] >= 0) half.rim.push_back(renumber[v]);
  }
  std::sort(half.rim.begin(), half.rim.end());
  return half;
}

double ogrid_node_estimate(int nr) {
  const OGridCounts c = ogrid_counts(nr);
  return (2.0 * c.k + 1) * (2.0 * c.k + 1) + 4.0 * (2.0 * c.k) * c.m;
}

}  // namespace

// disc: quad4 in the plane z = 0 (origin.z ignored, as for the rectangle), the
// section moved to the origin.
// Groups: "surface" (the rim), and for the half disc "axis" (x = 0).
Mesh make_disc(const MeshDef& def, ElementType type) {
  require_type(def, type, ElementType::quad4);
  require_positive(def, def.radius, "radius");
  require_cells(def, def.radial, "cells.radial");
  require_fits(def, ogrid_node_estimate(def.radial), 4.0 * ogrid_node_estimate(def.radial));

  Section sec = make_ogrid(def.radius, def.radial);
  if (def.half) sec = keep_half(sec);
  Mesh mesh;
  mesh.type = ElementType::quad4;
  mesh.nodes.reserve(sec.points.size());
  for (const Vec2& p : sec.points) {
    mesh.nodes.emplace_back(def.origin.x() + p.x(), def.origin.y() + p.y(), 0.0);
  }
  mesh.connectivity.reserve(4 * sec.quads.size());
  for (const auto& q : sec.quads)
    mesh.connectivity.insert(mesh.connectivity.end(), q.begin(), q.end());
  mesh.node_groups["surface"] = sec.rim;
  if (def.half) {
    std::vector<int>& axis = mesh.node_groups["axis"];
    for (int i = 0; i < static_cast<int>(sec.points.size()); ++i) {
      if (sec.points[i].x() == 0.0) axis.push_back(i);
    }
  }
  return mesh;
}

// cylinder: the section in the plane (u, v) extruded along w in `axial`
// layers, node (p, layer) = p + n2 layer. (u, v, w) map to (x, y, z) by the
// cyclic permutation that puts w on the axis: z-axis (u, v, w) -> (x, y, z),
// x-axis -> (y, z, x), y-axis -> (z, x, y). A cyclic permutation is a
// rotation, so the counter-clockwise section quad (seen from +w) as the
// bottom face and the same quad one layer up as the top face keep the
// VTK_HEXAHEDRON orientation with a positive Jacobian.
// Groups: "base" (w = 0), "top" (w = length), "axis" (u = v = 0), "surface"
// (the lateral surface, r = R).
Mesh make_cylinder(const MeshDef& def, ElementType type) {
  require_type(def, type, ElementType::hex8);
  require_positive(def, def.radius, "radius");
  require_positive(def, def.length, "length");
  require_cells(def, def.radial, "cells.radial");
  require_cells(def, def.axial, "cells.axial");
  if (def.axis < 0 || def.axis > 2) {
    fail(def, "axis must be x, y or z (got index " + std::to_string(def.axis) + ")");
  }
  const double n2_estimate = ogrid_node_estimate(def.radial);
  require_fits(def, n2_estimate * (def.axial + 1.0), 8.0 * n2_estimate * def.axial);

  const Section sec = make_ogrid(def.radius, def.radial);
  const int n2 = static_cast<int>(sec.points.size());
  const int na = def.axial;
  // Components of (x, y, z) that receive u, v and w.
  const int iu = (def.axis + 1) % 3, iv = (def.axis + 2) % 3, iw = def.axis;
  Mesh mesh;
  mesh.type = ElementType::hex8;
  mesh.nodes.reserve(static_cast<std::size_t>(n2) * (na + 1));
  for (int layer = 0; layer <= na; ++layer) {
    const double w = def.length * (static_cast<double>(layer) / na);
    for (const Vec2& p : sec.points) {
      Vec3 x = def.origin;
      x[iu] += p.x();
      x[iv] += p.y();
      x[iw] += w;
      mesh.nodes.push_back(x);
    }
  }
  mesh.connectivity.reserve(8 * sec.quads.size() * na);
  for (int layer = 0; layer < na; ++layer) {
    for (const auto& q : sec.quads) {
      for (int up = 0; up <= 1; ++up) {
        for (int v : q) mesh.connectivity.push_back(v + n2 * (layer + up));
      }
    }
  }
  std::vector<int> centre;
  for (int i = 0; i < n2; ++i) {
    if (sec.points[i].x() == 0.0 && sec.points[i].y() == 0.0) centre.push_back(i);
  }
  auto& base = mesh.node_groups["base"];
  auto& top = mesh.node_groups["top"];
  for (int i = 0; i < n2; ++i) {
    base.push_back(i);
    top.push_back(i + n2 * na);
  }
  auto& axis = mesh.node_groups["axis"];
  auto& surface = mesh.node_groups["surface"];
  for (int layer = 0; layer <= na; ++layer) {
    for (int i : centre) axis.push_back(i + n2 * layer);
    for (int i : sec.rim) surface.push_back(i + n2 * layer);
  }
  return mesh;
}

}  // namespace impact::generators
