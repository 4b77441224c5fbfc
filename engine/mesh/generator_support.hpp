// What the mesh generators share (mesh_generators.cpp dispatches to them):
// argument checks, the node merger of the O-grids, the O-grid's counts, and
// each family's generator. Private to mesh/.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "mesh/mesh_generators.hpp"

namespace impact::generators {

using Vec2 = Eigen::Vector2d;

[[noreturn]] inline void fail(const MeshDef& def, const std::string& what) {
  throw SceneError(def.where, what);
}

inline std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

inline void require_positive(const MeshDef& def, double v, const std::string& name) {
  if (!(v > 0) || !std::isfinite(v)) {
    fail(def, name + " must be a positive finite length in metres (got " + number(v) + ")");
  }
}

inline void require_cells(const MeshDef& def, int n, const std::string& name) {
  if (n < 1) fail(def, name + " must be >= 1 (got " + std::to_string(n) + ")");
}

inline void require_type(const MeshDef& def, ElementType type, ElementType wanted) {
  if (type != wanted) {
    fail(def, "generator '" + def.generate + "' makes " + element_name(wanted) +
                  " elements only, not " + element_name(type));
  }
}

// Node and connectivity counts must fit the int indices of Mesh.
inline void require_fits(const MeshDef& def, double nodes, double connectivity_entries) {
  const double limit = static_cast<double>(std::numeric_limits<int>::max());
  if (nodes > limit || connectivity_entries > limit) {
    fail(def, "too many cells: " + number(nodes) + " nodes, " + number(connectivity_entries) +
                  " connectivity entries (at most " + number(limit) + ")");
  }
}

// Joins points closer than `tol`: a hash grid of cell 2 tol, so a point within
// tol of another is in the same cell or one of the 3^D - 1 around it. Ids are
// given in order of first appearance. Only block-boundary points can have a
// twin; interior points go through add_unique, which skips the hash grid (a
// hashed look-up per point costs 10x the rest of the generator on large
// meshes). D = 2 for the O-grid section, 3 for the sphere.
template <int D>
class NodeMerger {
 public:
  using Point = Eigen::Matrix<double, D, 1>;

  explicit NodeMerger(double tol) : tol_(tol), cell_(2 * tol) {}

  int add_unique(const Point& p) {
    points_.push_back(p);
    return static_cast<int>(points_.size()) - 1;
  }

  int add(const Point& p) {
    Key c;
    for (int d = 0; d < D; ++d) c[d] = cell_of(p[d]);
    int neighbours = 1;
    for (int d = 0; d < D; ++d) neighbours *= 3;
    for (int n = 0; n < neighbours; ++n) {
      Key k = c;
      for (int d = 0, r = n; d < D; ++d, r /= 3) k[d] += r % 3 - 1;
      const auto it = grid_.find(k);
      if (it == grid_.end()) continue;
      for (int id : it->second) {
        if ((points_[id] - p).norm() <= tol_) return id;
      }
    }
    const int id = static_cast<int>(points_.size());
    points_.push_back(p);
    grid_[c].push_back(id);
    return id;
  }

  const std::vector<Point>& points() const { return points_; }

 private:
  using Key = std::array<std::int64_t, D>;
  // The cell indices reach 1e9 nr, beyond 32 bits: hash every word fully
  // (the splitmix64 finaliser) rather than pack them into one 64-bit key.
  struct KeyHash {
    static std::uint64_t mix(std::uint64_t z) {
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      return z ^ (z >> 31);
    }
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 0;
      for (int d = D - 1; d >= 0; --d) h = mix(static_cast<std::uint64_t>(k[d]) ^ h);
      return static_cast<std::size_t>(h);
    }
  };

  std::int64_t cell_of(double x) const { return static_cast<std::int64_t>(std::floor(x / cell_)); }

  double tol_, cell_;
  std::vector<Point> points_;
  std::unordered_map<Key, std::vector<int>, KeyHash> grid_;
};

struct OGridCounts {
  int k;     // central block half-width in cells (the block has 2k x 2k)
  int m;     // ring cells, block side -> circle
  double s;  // central block half-width / R
};

inline OGridCounts ogrid_counts(int nr) {
  const int k = std::max(1, nr / 2);
  const int m = std::max(1, nr - k);
  const double s = std::clamp(0.9 * k / (k + m), 0.4, 0.45);
  return {k, m, s};
}

// Bulge of the central block's sides (file comment).
constexpr double kBulge = 0.4;

// Each hex into tets (box with element tet4, generate_grid.cpp).
void split_hexes_into_tets(Mesh& mesh);
// Each hex into 24 tets about its face and body centres (sphere tet4,
// generate_grid.cpp).
void split_hexes_with_centres(Mesh& mesh);

Mesh make_box(const MeshDef& def, ElementType type);        // generate_grid.cpp
Mesh make_rectangle(const MeshDef& def, ElementType type);  // generate_grid.cpp
Mesh make_disc(const MeshDef& def, ElementType type);       // generate_ogrid.cpp
Mesh make_cylinder(const MeshDef& def, ElementType type);   // generate_ogrid.cpp
Mesh make_sphere(const MeshDef& def, ElementType type);     // generate_sphere.cpp

}  // namespace impact::generators
