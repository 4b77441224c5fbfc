// Mesh files: Gmsh .msh 4.1 (ASCII, binary) and VTK .vtu / .vtk (mesh_readers.hpp).
//
// Gmsh: a hand reader of MSH 4.1 (Gmsh manual, "MSH file format", version
// 4.1), not libgmsh. Debian's libgmsh-dev (4.8.4) would read the files, but
// it is the whole of Gmsh (OpenCASCADE, FLTK, OpenGL: ~20 more packages on
// every machine and in CI), keeps one process-wide model behind
// gmsh::initialize()/finalize(), and reports bad files through its own logger
// rather than as errors with a line; the subset needed here (five sections,
// linear elements) is small enough to read and check directly, with the line
// (ASCII) or byte offset (binary) of every malformed value.
//
// The layout read (4.1; binary files hold the same fields, `int` as 4 bytes,
// `size_t` as the header's data-size, doubles as 8 bytes, little-endian;
// $MeshFormat's header and $PhysicalNames are ASCII in both):
//   $MeshFormat   version(4.1) file-type(0|1) data-size [binary: int 1]
//   $PhysicalNames count, then per group: dim(int) tag(int) "name"
//   $Entities     nPoints nCurves nSurfaces nVolumes (size_t), then per point
//                 tag(int) x y z nPhys(size_t) phys(int)..., per curve /
//                 surface / volume tag(int) minX..maxZ (6 doubles) nPhys(size_t)
//                 phys(int)... nBound(size_t) bound(int)...
//   $Nodes        nBlocks nNodes minTag maxTag (size_t), then per block
//                 dim(int) entity(int) parametric(int) n(size_t), n node tags
//                 (size_t), then n times x y z [u [v [w]] if parametric, dim of them]
//   $Elements     nBlocks nElements minTag maxTag (size_t), then per block
//                 dim(int) entity(int) type(int) n(size_t), n times
//                 tag(size_t) and the type's node tags (size_t)
// Other sections ($Periodic, $NodeData, $GhostElements, ...) are skipped to
// their $End line; $PartitionedEntities is refused (its entity tags would
// change the meaning of those in $Nodes / $Elements).
//
// Physical groups: an element's groups are those of its entity ($Entities).
// Elements of the mesh's dimension (the highest one present) are the cells;
// they form one block per (physical group, family), and an entity in two
// physical groups of the cells' dimension is refused (its elements would be
// in two bodies' blocks at once). Lower-dimensional physical groups become
// node groups (the nodes of their elements). Nodes are numbered in increasing
// Gmsh tag, so sparse and shuffled tags give the same compact numbering.
#include "mesh/mesh_readers.hpp"

#include <vtkCellData.h>
#include <vtkCellTypes.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <Eigen/Geometry>  // cross()
#include <Eigen/LU>        // determinant()
#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

namespace impact {

int cell_dimension(CellFamily f) { return f == CellFamily::hex8 || f == CellFamily::tet4 ? 3 : 2; }

int nodes_per_cell(CellFamily f) {
  switch (f) {
    case CellFamily::hex8:
      return 8;
    case CellFamily::quad4:
      return 4;
    case CellFamily::tet4:
      return 4;
    case CellFamily::tri3:
      return 3;
  }
  return 0;
}

const char* cell_family_name(CellFamily f) {
  switch (f) {
    case CellFamily::hex8:
      return "hex8";
    case CellFamily::quad4:
      return "quad4";
    case CellFamily::tet4:
      return "tet4";
    case CellFamily::tri3:
      return "tri3";
  }
  return "?";
}

int MeshFile::element_count() const {
  int n = 0;
  for (const MeshBlock& b : blocks) n += b.element_count();
  return n;
}

namespace {

static_assert(std::endian::native == std::endian::little,
              "the binary .msh reader copies little-endian values as they are");

constexpr const char* kSupported = "supported: hex8, quad4, tet4, tri3";

// --- shared by both formats ---------------------------------------------------

// Blocks being filled, keyed by (id, family) so that the result is sorted.
struct BlockSet {
  std::map<std::pair<int, int>, MeshBlock> blocks;

  void add(int id, const std::string& name, CellFamily family, std::int64_t file_tag,
           const int* nodes) {
    MeshBlock& b = blocks[{id, static_cast<int>(family)}];
    if (b.connectivity.empty()) {
      b.name = name;
      b.id = id;
      b.family = family;
    }
    b.connectivity.insert(b.connectivity.end(), nodes, nodes + nodes_per_cell(family));
    b.file_tags.push_back(file_tag);
  }
};

void add_to_group(std::map<std::string, std::vector<int>>& groups, const std::string& name,
                  const std::vector<int>& nodes) {
  std::vector<int>& g = groups[name];
  g.insert(g.end(), nodes.begin(), nodes.end());
}

void sort_groups(std::map<std::string, std::vector<int>>& groups) {
  for (auto& [name, g] : groups) {
    std::sort(g.begin(), g.end());
    g.erase(std::unique(g.begin(), g.end()), g.end());
  }
}

// "24 elements of Gmsh type 6 (6-node prism) and 3 ... are not supported"
std::string unsupported_message(const std::map<int, std::pair<std::int64_t, std::string>>& found,
                                const std::string& noun, const std::string& kind) {
  std::string s;
  int i = 0;
  for (const auto& [type, count_name] : found) {
    if (i > 0) s += i + 1 == static_cast<int>(found.size()) ? " and " : ", ";
    s += std::to_string(count_name.first) + " " + noun + (count_name.first == 1 ? "" : "s") +
         " of " + kind + " type " + std::to_string(type) + " (" + count_name.second + ")";
    ++i;
  }
  return s + (found.size() == 1 && found.begin()->second.first == 1 ? " is" : " are") +
         " not supported; " + kSupported;
}

// det(dx/dxi) at the element's centroid (the reference element's centre),
// in the VTK node order; for quad4 and tri3 in the x-y plane.
double centroid_det(CellFamily f, const int* c, const std::vector<Vec3>& x) {
  switch (f) {
    case CellFamily::hex8: {
      // Trilinear map at xi = 0: dx/dxi_k = 1/8 sum_a s_ak x_a, s_a the corner signs.
      static constexpr int s[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                      {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
      Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
      for (int a = 0; a < 8; ++a)
        for (int k = 0; k < 3; ++k) J.col(k) += 0.125 * s[a][k] * x[c[a]];
      return J.determinant();
    }
    case CellFamily::quad4: {
      static constexpr int s[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
      for (int a = 0; a < 4; ++a)
        for (int k = 0; k < 2; ++k) J.col(k) += 0.25 * s[a][k] * x[c[a]].head<2>();
      return J.determinant();
    }
    case CellFamily::tet4:
      return (x[c[1]] - x[c[0]]).cross(x[c[2]] - x[c[0]]).dot(x[c[3]] - x[c[0]]);
    case CellFamily::tri3: {
      const Vec3 a = x[c[1]] - x[c[0]], b = x[c[2]] - x[c[0]];
      return a.x() * b.y() - a.y() * b.x();
    }
  }
  return 0;
}

// The node order of the element's mirror image: its Jacobian changes sign.
// hex8: bottom and top faces swapped; quad4: the other way round; tet4, tri3:
// nodes 1 and 2 swapped.
void mirror(CellFamily f, int* c) {
  switch (f) {
    case CellFamily::hex8:
      for (int a = 0; a < 4; ++a) std::swap(c[a], c[a + 4]);
      break;
    case CellFamily::quad4:
      std::swap(c[1], c[3]);
      break;
    case CellFamily::tet4:
    case CellFamily::tri3:
      std::swap(c[1], c[2]);
      break;
  }
}

// Bounding-box sizes of n points.
Vec3 extent(const Vec3* x, std::size_t n) {
  Vec3 lo = x[0], hi = x[0];
  for (std::size_t i = 1; i < n; ++i) {
    lo = lo.cwiseMin(x[i]);
    hi = hi.cwiseMax(x[i]);
  }
  return hi - lo;
}

// The checks and fixes shared by both formats, once the blocks are built:
// 2D meshes in the plane z = 0 (snapped to exactly 0), no repeated node in an
// element, no zero Jacobian at a centroid, mirrored elements reordered.
// `node_noun` and `cell_noun` name the file's numbering in messages
// ("Gmsh node" / "Gmsh element", "VTK point" / "VTK cell").
void check_and_orient(MeshFile& file, const SourceRef& where, const std::string& node_noun,
                      const std::string& cell_noun) {
  const std::string& path = file.path;
  if (file.dimension == 2 && !file.nodes.empty()) {
    // Tolerance relative to the mesh's in-plane size: a z of 1e-9 of it is
    // round-off in a CAD export; anything larger is a mesh not in the x-y plane.
    const Vec3 sizes = extent(file.nodes.data(), file.nodes.size());
    const double size = std::max({sizes.x(), sizes.y(), 1e-300});
    const double tol = 1e-9 * size;
    for (std::size_t i = 0; i < file.nodes.size(); ++i) {
      Vec3& p = file.nodes[i];
      if (std::abs(p.z()) > tol) {
        std::ostringstream s;
        s << path << ": " << node_noun << " " << file.node_tags[i] << " has z = " << p.z()
          << ": a 2D mesh (quad4, tri3) must lie in the x-y plane, z = 0 (tolerance " << tol << ")";
        throw SceneError(where, s.str());
      }
      p.z() = 0.0;  // also turns -0.0 into +0.0
    }
  }
  for (MeshBlock& b : file.blocks) {
    const int npe = nodes_per_cell(b.family);
    const int dim = cell_dimension(b.family);
    for (int e = 0; e < b.element_count(); ++e) {
      int* c = &b.connectivity[static_cast<std::size_t>(npe) * e];
      const auto name = [&] { return cell_noun + " " + std::to_string(b.file_tags[e]); };
      for (int i = 0; i < npe; ++i)
        for (int j = i + 1; j < npe; ++j)
          if (c[i] == c[j])
            throw SceneError(where, path + ": " + name() + " (" + cell_family_name(b.family) +
                                        ") uses " + node_noun + " " +
                                        std::to_string(file.node_tags[c[i]]) +
                                        " twice: collapsed elements are not supported");
      Vec3 lo = file.nodes[c[0]], hi = lo;
      for (int i = 1; i < npe; ++i) {
        lo = lo.cwiseMin(file.nodes[c[i]]);
        hi = hi.cwiseMax(file.nodes[c[i]]);
      }
      const double h = (hi - lo).maxCoeff();
      const double det = centroid_det(b.family, c, file.nodes);
      // Degenerate: |det J| below 1e-10 of the element's size^dim (a unit
      // cube has det J = 1/8; a sliver of relative thickness 1e-10 is flat).
      if (!(std::abs(det) > 1e-10 * std::pow(h, dim)))
        throw SceneError(where, path + ": " + name() + " (" + cell_family_name(b.family) +
                                    ") is degenerate: zero Jacobian at its centroid");
      if (det < 0) {
        mirror(b.family, c);
        b.reoriented.push_back(e);
      }
    }
  }
}

// --- Gmsh ---------------------------------------------------------------------

struct GmshType {
  int dim;
  int nodes;
  const char* name;
  std::optional<CellFamily> family;
};

// Gmsh element types (Gmsh manual, "MSH file format": elm-type), the ones a
// file may hold; the node count is what the reader needs to step over them.
std::optional<GmshType> gmsh_type(int t) {
  using F = CellFamily;
  switch (t) {
    case 1:
      return GmshType{1, 2, "2-node line", {}};
    case 2:
      return GmshType{2, 3, "3-node triangle", F::tri3};
    case 3:
      return GmshType{2, 4, "4-node quadrangle", F::quad4};
    case 4:
      return GmshType{3, 4, "4-node tetrahedron", F::tet4};
    case 5:
      return GmshType{3, 8, "8-node hexahedron", F::hex8};
    case 6:
      return GmshType{3, 6, "6-node prism", {}};
    case 7:
      return GmshType{3, 5, "5-node pyramid", {}};
    case 8:
      return GmshType{1, 3, "3-node line, 2nd order", {}};
    case 9:
      return GmshType{2, 6, "6-node triangle, 2nd order", {}};
    case 10:
      return GmshType{2, 9, "9-node quadrangle, 2nd order", {}};
    case 11:
      return GmshType{3, 10, "10-node tetrahedron, 2nd order", {}};
    case 12:
      return GmshType{3, 27, "27-node hexahedron, 2nd order", {}};
    case 13:
      return GmshType{3, 18, "18-node prism, 2nd order", {}};
    case 14:
      return GmshType{3, 14, "14-node pyramid, 2nd order", {}};
    case 15:
      return GmshType{0, 1, "1-node point", {}};
    case 16:
      return GmshType{2, 8, "8-node quadrangle, 2nd order", {}};
    case 17:
      return GmshType{3, 20, "20-node hexahedron, 2nd order", {}};
    case 18:
      return GmshType{3, 15, "15-node prism, 2nd order", {}};
    case 19:
      return GmshType{3, 13, "13-node pyramid, 2nd order", {}};
    case 20:
      return GmshType{2, 9, "9-node triangle, 3rd order", {}};
    case 21:
      return GmshType{2, 10, "10-node triangle, 3rd order", {}};
    case 22:
      return GmshType{2, 12, "12-node triangle, 4th order", {}};
    case 23:
      return GmshType{2, 15, "15-node triangle, 4th order", {}};
    case 24:
      return GmshType{2, 15, "15-node triangle, 5th order", {}};
    case 25:
      return GmshType{2, 21, "21-node triangle, 5th order", {}};
    case 26:
      return GmshType{1, 4, "4-node line, 3rd order", {}};
    case 27:
      return GmshType{1, 5, "5-node line, 4th order", {}};
    case 28:
      return GmshType{1, 6, "6-node line, 5th order", {}};
    case 29:
      return GmshType{3, 20, "20-node tetrahedron, 3rd order", {}};
    case 30:
      return GmshType{3, 35, "35-node tetrahedron, 4th order", {}};
    case 31:
      return GmshType{3, 56, "56-node tetrahedron, 5th order", {}};
    case 92:
      return GmshType{3, 64, "64-node hexahedron, 3rd order", {}};
    case 93:
      return GmshType{3, 125, "125-node hexahedron, 4th order", {}};
    default:
      return std::nullopt;
  }
}

// Reads the fields of a .msh file, ASCII tokens or binary values, with the
// line (ASCII) or byte offset (binary) of the first bad one in the error.
class MshCursor {
 public:
  MshCursor(const std::string& data, const std::string& path, const SourceRef& where)
      : d_(data), path_(path), where_(where) {}

  bool binary = false;  // fields are binary (set inside the sections of a binary file)
  int size_bytes = 8;   // binary size_t

  [[noreturn]] void fail(const std::string& what) const {
    std::string at;
    if (binary) {
      at = path_ + " (byte " + std::to_string(pos_) + ")";
    } else {
      const auto line =
          std::count(d_.begin(), d_.begin() + static_cast<std::ptrdiff_t>(pos_), '\n');
      at = path_ + ":" + std::to_string(line + 1);
    }
    throw SceneError(where_, at + ": " + what);
  }

  [[noreturn]] void fail_end(const char* what) const {
    fail(std::string("unexpected end of file, expected ") + what + " (truncated file?)");
  }

  bool at_end() {
    skip_space();
    return pos_ >= d_.size();
  }

  // The next whitespace-separated token (ASCII parts of the file).
  std::string_view token(const char* what) {
    skip_space();
    if (pos_ >= d_.size()) fail_end(what);
    const std::size_t start = pos_;
    while (pos_ < d_.size() && !is_space(d_[pos_])) ++pos_;
    return std::string_view(d_).substr(start, pos_ - start);
  }

  // An `int` field (tags, dimensions, types).
  int integer(const char* what) {
    if (binary) return get<std::int32_t>(what);
    const std::int64_t v = ascii_integer(what);
    if (v < INT32_MIN || v > INT32_MAX) fail(std::string(what) + " out of range");
    return static_cast<int>(v);
  }

  // A `size_t` field (counts, node and element tags).
  std::int64_t size(const char* what) {
    std::int64_t v;
    if (binary) {
      if (size_bytes == 4) {
        v = get<std::uint32_t>(what);
      } else {
        const auto u = get<std::uint64_t>(what);
        if (u > static_cast<std::uint64_t>(INT64_MAX)) fail(std::string(what) + " out of range");
        v = static_cast<std::int64_t>(u);
      }
    } else {
      v = ascii_integer(what);
      if (v < 0) fail(std::string(what) + " must not be negative");
    }
    return v;
  }

  double real(const char* what) {
    double v;
    if (binary) {
      v = get<double>(what);
    } else {
      const std::string_view t = token(what);
      // from_chars takes no leading '+'
      const std::string_view n = !t.empty() && t.front() == '+' ? t.substr(1) : t;
      const auto r = std::from_chars(n.data(), n.data() + n.size(), v);
      if (r.ec != std::errc() || r.ptr != n.data() + n.size()) {
        pos_ -= t.size();
        fail(std::string("expected ") + what + " (a number), got '" + printable(t) + "'");
      }
    }
    if (!std::isfinite(v)) fail(std::string(what) + " is not finite");
    return v;
  }

  // A double-quoted name on the current line ($PhysicalNames).
  std::string quoted(const char* what) {
    skip_space();
    if (pos_ >= d_.size()) fail_end(what);
    if (d_[pos_] != '"') fail(std::string("expected ") + what + " in double quotes");
    const std::size_t close = d_.find_first_of("\"\n", pos_ + 1);
    if (close == std::string::npos || d_[close] != '"')
      fail(std::string(what) + " has no closing quote");
    std::string s = d_.substr(pos_ + 1, close - pos_ - 1);
    pos_ = close + 1;
    return s;
  }

  // After a section's name: its binary data starts after exactly one line end
  // (skipping blanks there could eat data bytes 0x09, 0x0a, 0x0d, 0x20).
  void start_binary_data() {
    if (pos_ < d_.size() && d_[pos_] == '\r') ++pos_;
    if (pos_ >= d_.size()) fail_end("the section's data");
    if (d_[pos_] != '\n') fail("expected a line end after the section name");
    ++pos_;
    binary = true;
  }

  void expect_end(const std::string& section) {
    binary = false;
    const std::string end = "$End" + section;
    skip_space();
    if (d_.compare(pos_, end.size(), end) != 0) {
      const std::string_view got = token(end.c_str());
      fail("expected " + end + ", got '" + printable(got) + "' (wrong counts in $" + section +
           ", or a truncated file?)");
    }
    pos_ += end.size();
  }

  void skip_section(const std::string& section) {
    const std::string end = "$End" + section;
    const std::size_t at = d_.find(end, pos_);
    if (at == std::string::npos)
      fail("section $" + section + " has no " + end + " (truncated file?)");
    pos_ = at + end.size();
  }

  // `count` items of at least `ascii_bytes` / `binary_bytes` each must fit in
  // what is left of the file: a corrupt count fails here, before any allocation.
  void check_count(std::int64_t count, std::int64_t ascii_bytes, std::int64_t binary_bytes,
                   const char* what) const {
    const auto left = static_cast<std::int64_t>(d_.size() - std::min(pos_, d_.size()));
    const std::int64_t each = binary ? binary_bytes : ascii_bytes;
    if (count > left / std::max<std::int64_t>(each, 1))
      fail(std::to_string(count) + " " + what +
           " cannot fit in the rest of the file (truncated file?)");
  }

  // A token for a message: at most 40 characters, bytes that are not
  // printable ASCII (binary data read as text) shown as '?'.
  static std::string printable(std::string_view t) {
    std::string s(t.substr(0, 40));
    for (char& ch : s)
      if (!std::isprint(static_cast<unsigned char>(ch))) ch = '?';
    return s;
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip_space() {
    while (pos_ < d_.size() && is_space(d_[pos_])) ++pos_;
  }

  std::int64_t ascii_integer(const char* what) {
    const std::string_view t = token(what);
    std::int64_t v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) {
      pos_ -= t.size();
      fail(std::string("expected ") + what + " (an integer), got '" + printable(t) + "'");
    }
    return v;
  }

  template <class T>
  T get(const char* what) {
    if (d_.size() - std::min(pos_, d_.size()) < sizeof(T)) fail_end(what);
    T v;
    std::memcpy(&v, d_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }

  const std::string& d_;
  const std::string& path_;
  const SourceRef& where_;
  std::size_t pos_ = 0;
};

struct GmshElementBlock {
  int dim = 0, entity = 0, type = 0;
  std::vector<std::int64_t> tags;   // element tags
  std::vector<std::int64_t> nodes;  // node tags, type's count per element
};

struct GmshContents {
  std::map<std::pair<int, int>, std::string> physical_names;         // (dim, tag) -> name
  std::map<std::pair<int, int>, std::vector<int>> entity_physicals;  // (dim, entity) -> tags
  std::vector<std::pair<std::int64_t, Vec3>> nodes;                  // (tag, position), file order
  std::vector<GmshElementBlock> elements;
  bool has_format = false, has_nodes = false, has_elements = false;
};

// Returns whether the file is binary.
bool read_mesh_format(MshCursor& c) {
  const std::string version(c.token("the format version"));
  if (version != "4.1")
    c.fail("Gmsh MSH version " + version + " is not supported: save the mesh as MSH 4.1 " +
           "(gmsh -format msh41, or Mesh.MshFileVersion = 4.1)");
  const int file_type = c.integer("the file type");
  const int data_size = c.integer("the data size");
  if (file_type != 0 && file_type != 1) c.fail("file type must be 0 (ASCII) or 1 (binary)");
  if (data_size != 4 && data_size != 8) c.fail("data size must be 4 or 8");
  c.size_bytes = data_size;
  if (file_type == 1) {
    c.start_binary_data();
    if (c.integer("the binary one") != 1)
      c.fail("the binary file is not little-endian (or is corrupt): its test integer is not 1");
  }
  c.expect_end("MeshFormat");
  return file_type == 1;
}

void read_physical_names(MshCursor& c, GmshContents& g) {
  const int n = c.integer("the number of physical names");
  c.check_count(n, 6, 6, "physical names");
  for (int i = 0; i < n; ++i) {
    const int dim = c.integer("a physical group's dimension");
    const int tag = c.integer("a physical tag");
    g.physical_names[{dim, tag}] = c.quoted("a physical name");
  }
}

void read_entities(MshCursor& c, GmshContents& g) {
  std::array<std::int64_t, 4> count{};
  for (auto& n : count) n = c.size("an entity count");
  for (int dim = 0; dim < 4; ++dim) {
    c.check_count(count[dim], 8, 28, "entities");
    for (std::int64_t i = 0; i < count[dim]; ++i) {
      const int tag = c.integer("an entity tag");
      for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) c.real("an entity coordinate");
      const std::int64_t np = c.size("a number of physical tags");
      c.check_count(np, 2, 4, "physical tags");
      std::vector<int> phys;
      for (std::int64_t k = 0; k < np; ++k) phys.push_back(c.integer("a physical tag"));
      if (dim > 0) {
        const std::int64_t nb = c.size("a number of bounding entities");
        c.check_count(nb, 2, 4, "bounding entities");
        for (std::int64_t k = 0; k < nb; ++k) c.integer("a bounding entity tag");
      }
      g.entity_physicals[{dim, tag}] = std::move(phys);
    }
  }
}

void read_nodes(MshCursor& c, GmshContents& g) {
  if (g.has_nodes) c.fail("a second $Nodes section");
  g.has_nodes = true;
  const std::int64_t blocks = c.size("the number of node blocks");
  const std::int64_t total = c.size("the number of nodes");
  c.size("the minimum node tag");
  c.size("the maximum node tag");
  c.check_count(total, 8, c.size_bytes + 24, "nodes");
  g.nodes.reserve(static_cast<std::size_t>(total));
  for (std::int64_t b = 0; b < blocks; ++b) {
    const int dim = c.integer("a node block's entity dimension");
    c.integer("a node block's entity tag");
    const int parametric = c.integer("a node block's parametric flag");
    const std::int64_t n = c.size("a node block's node count");
    if (dim < 0 || dim > 3) c.fail("entity dimension " + std::to_string(dim) + " is not 0-3");
    c.check_count(n, 8, c.size_bytes + 24, "nodes");
    const std::size_t first = g.nodes.size();
    for (std::int64_t i = 0; i < n; ++i) g.nodes.emplace_back(c.size("a node tag"), Vec3::Zero());
    const int extra = parametric ? dim : 0;  // u, v, w after x y z
    for (std::int64_t i = 0; i < n; ++i) {
      Vec3& x = g.nodes[first + static_cast<std::size_t>(i)].second;
      for (int k = 0; k < 3; ++k) x[k] = c.real("a node coordinate");
      for (int k = 0; k < extra; ++k) c.real("a parametric coordinate");
    }
  }
  if (static_cast<std::int64_t>(g.nodes.size()) != total)
    c.fail("$Nodes announces " + std::to_string(total) + " nodes but its blocks hold " +
           std::to_string(g.nodes.size()));
}

void read_elements(MshCursor& c, GmshContents& g) {
  if (g.has_elements) c.fail("a second $Elements section");
  g.has_elements = true;
  const std::int64_t blocks = c.size("the number of element blocks");
  const std::int64_t total = c.size("the number of elements");
  c.size("the minimum element tag");
  c.size("the maximum element tag");
  c.check_count(blocks, 8, 12 + c.size_bytes, "element blocks");
  std::int64_t seen = 0;
  for (std::int64_t b = 0; b < blocks; ++b) {
    GmshElementBlock blk;
    blk.dim = c.integer("an element block's entity dimension");
    blk.entity = c.integer("an element block's entity tag");
    blk.type = c.integer("an element type");
    const std::int64_t n = c.size("an element block's element count");
    const auto type = gmsh_type(blk.type);
    if (!type)
      c.fail("Gmsh element type " + std::to_string(blk.type) + " is unknown; " + kSupported);
    c.check_count(n, 2 * (1 + type->nodes), c.size_bytes * (1 + type->nodes), "elements");
    blk.tags.reserve(static_cast<std::size_t>(n));
    blk.nodes.reserve(static_cast<std::size_t>(n * type->nodes));
    for (std::int64_t i = 0; i < n; ++i) {
      blk.tags.push_back(c.size("an element tag"));
      for (int k = 0; k < type->nodes; ++k) blk.nodes.push_back(c.size("an element's node tag"));
    }
    seen += n;
    g.elements.push_back(std::move(blk));
  }
  if (seen != total)
    c.fail("$Elements announces " + std::to_string(total) + " elements but its blocks hold " +
           std::to_string(seen));
}

GmshContents parse_msh(const std::string& data, const std::string& path, const SourceRef& where) {
  MshCursor c(data, path, where);
  GmshContents g;
  bool first = true, binary = false;
  while (!c.at_end()) {
    c.binary = false;  // section names are ASCII
    const std::string_view tok = c.token("a section");
    if (tok.size() < 2 || tok.front() != '$')
      c.fail("expected a section ($Name), got '" + MshCursor::printable(tok) + "'");
    const std::string name(tok.substr(1));
    if (first && name != "MeshFormat")
      c.fail("not a Gmsh .msh file: it does not start with $MeshFormat");
    first = false;
    const auto data_section = [&] {
      if (binary) c.start_binary_data();
    };
    if (name == "MeshFormat") {
      if (g.has_format) c.fail("a second $MeshFormat section");
      g.has_format = true;
      binary = read_mesh_format(c);
      continue;  // read_mesh_format() read its $End
    }
    if (name == "PhysicalNames") {
      read_physical_names(c, g);  // ASCII in binary files too
    } else if (name == "Entities") {
      data_section();
      read_entities(c, g);
    } else if (name == "PartitionedEntities") {
      c.fail("partitioned Gmsh meshes are not supported: save the mesh unpartitioned");
    } else if (name == "Nodes") {
      data_section();
      read_nodes(c, g);
    } else if (name == "Elements") {
      data_section();
      read_elements(c, g);
    } else {
      c.skip_section(name);  // $Periodic, $NodeData, $GhostElements, ...: not needed
      continue;
    }
    c.expect_end(name);
  }
  if (first) c.fail("the file is empty");
  if (!g.has_nodes) c.fail("no $Nodes section");
  if (!g.has_elements) c.fail("no $Elements section");
  return g;
}

// Node tag -> index in the tag-sorted node list.
class NodeIndex {
 public:
  explicit NodeIndex(const std::vector<std::int64_t>& sorted_tags) : tags_(sorted_tags) {
    // A direct table when the tags are dense enough (the usual case), else a search.
    const std::int64_t max = tags_.empty() ? 0 : tags_.back();
    if (max <= 4 * static_cast<std::int64_t>(tags_.size()) + 1024) {
      table_.assign(static_cast<std::size_t>(max) + 1, -1);
      for (std::size_t i = 0; i < tags_.size(); ++i)
        table_[static_cast<std::size_t>(tags_[i])] = static_cast<int>(i);
    }
  }
  int find(std::int64_t tag) const {
    if (!table_.empty())
      return tag >= 0 && tag < static_cast<std::int64_t>(table_.size())
                 ? table_[static_cast<std::size_t>(tag)]
                 : -1;
    const auto it = std::lower_bound(tags_.begin(), tags_.end(), tag);
    return it != tags_.end() && *it == tag ? static_cast<int>(it - tags_.begin()) : -1;
  }

 private:
  const std::vector<std::int64_t>& tags_;
  std::vector<int> table_;
};

MeshFile read_msh(const std::string& path, const std::string& data, const SourceRef& where) {
  GmshContents g = parse_msh(data, path, where);
  MeshFile file;
  file.path = path;
  const auto fail = [&](const std::string& what) { throw SceneError(where, path + ": " + what); };

  // Nodes in increasing tag order: compact and independent of block order.
  std::stable_sort(g.nodes.begin(), g.nodes.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  file.nodes.reserve(g.nodes.size());
  file.node_tags.reserve(g.nodes.size());
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    if (i > 0 && g.nodes[i].first == g.nodes[i - 1].first)
      fail("node tag " + std::to_string(g.nodes[i].first) + " is defined twice in $Nodes");
    file.node_tags.push_back(g.nodes[i].first);
    file.nodes.push_back(g.nodes[i].second);
  }
  const NodeIndex index(file.node_tags);

  // The cells' dimension: the highest of the elements present.
  int dim = -1;
  for (const GmshElementBlock& b : g.elements)
    if (!b.tags.empty()) dim = std::max(dim, gmsh_type(b.type)->dim);
  if (dim < 2)
    fail(dim < 0 ? "the file holds no elements"
                 : "the file holds no 2D or 3D elements (only lines or points)");
  file.dimension = dim;

  std::map<int, std::pair<std::int64_t, std::string>> unsupported;  // type -> (count, name)
  for (const GmshElementBlock& b : g.elements) {
    const GmshType t = *gmsh_type(b.type);
    if (t.dim == dim && !t.family && !b.tags.empty()) {
      auto& u = unsupported[b.type];
      u.first += static_cast<std::int64_t>(b.tags.size());
      u.second = t.name;
    }
  }
  if (!unsupported.empty()) fail(unsupported_message(unsupported, "element", "Gmsh"));

  const auto physicals = [&](int edim, int entity) -> const std::vector<int>& {
    static const std::vector<int> none;
    const auto it = g.entity_physicals.find({edim, entity});
    return it == g.entity_physicals.end() ? none : it->second;
  };
  const auto group_name = [&](int pdim, int tag) {
    const auto it = g.physical_names.find({pdim, tag});
    return it != g.physical_names.end() ? it->second : std::to_string(tag);
  };

  BlockSet blocks;
  std::vector<int> nodes;
  for (const GmshElementBlock& b : g.elements) {
    const GmshType t = *gmsh_type(b.type);
    const auto n = b.tags.size();
    nodes.resize(static_cast<std::size_t>(t.nodes) * n);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      nodes[i] = index.find(b.nodes[i]);
      if (nodes[i] < 0)
        fail("Gmsh element " + std::to_string(b.tags[i / static_cast<std::size_t>(t.nodes)]) +
             " uses node " + std::to_string(b.nodes[i]) + ", which $Nodes does not define");
    }
    const std::vector<int>& phys = physicals(b.dim, b.entity);
    if (t.dim == dim) {
      if (phys.size() > 1)
        fail("entity " + std::to_string(b.entity) + " (dimension " + std::to_string(b.dim) +
             ") is in " + std::to_string(phys.size()) + " physical groups ('" +
             group_name(b.dim, phys[0]) + "', '" + group_name(b.dim, phys[1]) +
             "'): each element must be in one block");
      const int id = phys.empty() ? 0 : phys[0];
      const std::string name = phys.empty() ? "" : group_name(b.dim, id);
      for (std::size_t e = 0; e < n; ++e)
        blocks.add(id, name, *t.family, b.tags[e], &nodes[e * static_cast<std::size_t>(t.nodes)]);
    } else {
      for (int tag : phys) add_to_group(file.node_groups, group_name(b.dim, tag), nodes);
    }
  }
  for (auto& [key, b] : blocks.blocks) file.blocks.push_back(std::move(b));
  sort_groups(file.node_groups);
  check_and_orient(file, where, "Gmsh node", "Gmsh element");
  return file;
}

// --- VTK ----------------------------------------------------------------------

// Collects the errors and warnings a VTK reader reports, instead of VTK
// printing them, so that they become one SceneError.
class VtkMessages : public vtkCommand {
 public:
  static VtkMessages* New() { return new VtkMessages; }
  void Execute(vtkObject*, unsigned long event, void* data) override {
    if (!data) return;
    // "ERROR: In FILE, line N\nCLASS (ADDRESS): TEXT": keep TEXT.
    std::string s(static_cast<const char*>(data));
    const auto nl = s.find('\n');
    const auto colon = s.find("): ", nl == std::string::npos ? 0 : nl);
    if (colon != std::string::npos) s = s.substr(colon + 3);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    (event == vtkCommand::ErrorEvent ? errors : warnings).push_back(s);
  }
  std::vector<std::string> errors, warnings;
};

bool is_integer_type(int t) {
  switch (t) {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_ID_TYPE:
      return true;
    default:
      return false;
  }
}

// A VTK cell type read as a family, and the VTK-to-family node order
// (VTK_VOXEL and VTK_PIXEL number their corners lexicographically).
struct VtkCellMap {
  CellFamily family;
  std::array<int, 8> order;
};

std::optional<VtkCellMap> vtk_cell(int type) {
  using F = CellFamily;
  switch (type) {
    case VTK_HEXAHEDRON:
      return VtkCellMap{F::hex8, {0, 1, 2, 3, 4, 5, 6, 7}};
    case VTK_VOXEL:
      return VtkCellMap{F::hex8, {0, 1, 3, 2, 4, 5, 7, 6}};
    case VTK_QUAD:
      return VtkCellMap{F::quad4, {0, 1, 2, 3}};
    case VTK_PIXEL:
      return VtkCellMap{F::quad4, {0, 1, 3, 2}};
    case VTK_TETRA:
      return VtkCellMap{F::tet4, {0, 1, 2, 3}};
    case VTK_TRIANGLE:
      return VtkCellMap{F::tri3, {0, 1, 2}};
    default:
      return std::nullopt;
  }
}

// The cell-data arrays that carry a block id, first found wins: ours, Gmsh's
// (and meshio's) physical tag, FEniCS / DOLFINx's.
constexpr const char* kBlockArrays[] = {"block", "gmsh:physical", "CellEntityIds"};

MeshFile read_vtk(const std::string& path, bool legacy, const SourceRef& where) {
  const auto fail = [&](const std::string& what) { throw SceneError(where, path + ": " + what); };
  // Every object that may report: the reader, its executive and (XML) its
  // parser; with an observer VTK passes the message to it instead of printing.
  vtkNew<VtkMessages> messages;
  const auto observe = [&](vtkAlgorithm* r) {
    r->AddObserver(vtkCommand::ErrorEvent, messages);
    r->AddObserver(vtkCommand::WarningEvent, messages);
    r->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, messages);
    r->GetExecutive()->AddObserver(vtkCommand::WarningEvent, messages);
  };
  vtkUnstructuredGrid* grid = nullptr;
  vtkSmartPointer<vtkAlgorithm> keep;  // owns the reader, and so the grid
  if (legacy) {
    auto r = vtkSmartPointer<vtkUnstructuredGridReader>::New();
    observe(r);
    r->SetFileName(path.c_str());
    if (!r->IsFileUnstructuredGrid())
      fail("not a legacy VTK unstructured grid (DATASET UNSTRUCTURED_GRID)");
    r->ReadAllScalarsOn();
    r->ReadAllFieldsOn();
    r->Update();
    grid = r->GetOutput();
    keep = r;
  } else {
    auto r = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    observe(r);
    r->SetReaderErrorObserver(messages);
    r->SetParserErrorObserver(messages);
    if (!r->CanReadFile(path.c_str()))
      fail("not a VTK XML UnstructuredGrid file (or a truncated one)");
    r->SetFileName(path.c_str());
    r->Update();
    grid = r->GetOutput();
    keep = r;
  }
  if (!messages->errors.empty())
    fail("VTK cannot read it (truncated or corrupt file?): " + messages->errors.front());
  if (keep->GetErrorCode() != 0 || !grid) fail("VTK cannot read it (truncated or corrupt file?)");

  MeshFile file;
  file.path = path;
  const vtkIdType np = grid->GetNumberOfPoints();
  file.nodes.resize(static_cast<std::size_t>(np));
  file.node_tags.resize(static_cast<std::size_t>(np));
  for (vtkIdType i = 0; i < np; ++i) {
    double p[3];
    grid->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      fail("point " + std::to_string(i) + " has a coordinate that is not finite");
    file.nodes[static_cast<std::size_t>(i)] = Vec3(p[0], p[1], p[2]);
    file.node_tags[static_cast<std::size_t>(i)] = i;
  }

  vtkDataArray* ids = nullptr;
  for (const char* name : kBlockArrays) {
    vtkAbstractArray* a = grid->GetCellData()->GetAbstractArray(name);
    if (!a) continue;
    ids = vtkDataArray::SafeDownCast(a);
    if (!ids || !is_integer_type(ids->GetDataType()) || ids->GetNumberOfComponents() != 1)
      fail(std::string("cell-data array '") + name + "' must be one integer per cell");
    if (ids->GetNumberOfTuples() != grid->GetNumberOfCells())
      fail(std::string("cell-data array '") + name + "' has " +
           std::to_string(ids->GetNumberOfTuples()) + " values for " +
           std::to_string(grid->GetNumberOfCells()) + " cells");
    break;
  }
  // Block names, meshio's field-data convention: an array NAME holding [id, dim].
  std::map<std::pair<int, int>, std::string> names;
  vtkFieldData* fd = grid->GetFieldData();
  for (int i = 0; fd && i < fd->GetNumberOfArrays(); ++i) {
    vtkDataArray* a = fd->GetArray(i);
    if (a && a->GetName() && is_integer_type(a->GetDataType()) &&
        a->GetNumberOfTuples() * a->GetNumberOfComponents() == 2) {
      const int id = static_cast<int>(a->GetComponent(0, 0));
      const int d = a->GetNumberOfComponents() == 2 ? static_cast<int>(a->GetComponent(0, 1))
                                                    : static_cast<int>(a->GetComponent(1, 0));
      names[{d, id}] = a->GetName();
    }
  }
  const auto block_name = [&](int d, int id) {
    const auto it = names.find({d, id});
    return it != names.end() ? it->second : std::to_string(id);
  };

  // Pass 1: the cells' dimension and the unsupported types of that dimension.
  const vtkIdType nc = grid->GetNumberOfCells();
  std::vector<int> dims(static_cast<std::size_t>(nc), -1);
  vtkNew<vtkGenericCell> cell;
  int dim = -1;
  for (vtkIdType i = 0; i < nc; ++i) {
    const int type = grid->GetCellType(i);
    if (type == VTK_EMPTY_CELL) continue;
    if (const auto m = vtk_cell(type)) {
      dims[static_cast<std::size_t>(i)] = cell_dimension(m->family);
    } else {
      grid->GetCell(i, cell);
      dims[static_cast<std::size_t>(i)] = cell->GetCellDimension();
    }
    dim = std::max(dim, dims[static_cast<std::size_t>(i)]);
  }
  if (dim < 2)
    fail(dim < 0 ? "the file holds no cells"
                 : "the file holds no 2D or 3D cells (only lines or points)");
  file.dimension = dim;
  std::map<int, std::pair<std::int64_t, std::string>> unsupported;
  for (vtkIdType i = 0; i < nc; ++i) {
    const int type = grid->GetCellType(i);
    if (dims[static_cast<std::size_t>(i)] == dim && !vtk_cell(type)) {
      auto& u = unsupported[type];
      ++u.first;
      const char* cls = vtkCellTypes::GetClassNameFromTypeId(type);
      u.second = cls ? cls : "unknown";
    }
  }
  if (!unsupported.empty()) fail(unsupported_message(unsupported, "cell", "VTK"));

  // Pass 2: cells into blocks; lower-dimensional cells with an id into node groups.
  BlockSet blocks;
  vtkNew<vtkIdList> pts;
  std::vector<int> nodes;
  for (vtkIdType i = 0; i < nc; ++i) {
    const int d = dims[static_cast<std::size_t>(i)];
    if (d < 0 || (d < dim && !ids)) continue;
    grid->GetCellPoints(i, pts);
    nodes.resize(static_cast<std::size_t>(pts->GetNumberOfIds()));
    for (vtkIdType k = 0; k < pts->GetNumberOfIds(); ++k) {
      const vtkIdType p = pts->GetId(k);
      if (p < 0 || p >= np)
        fail("cell " + std::to_string(i) + " uses point " + std::to_string(p) + ", out of range");
      nodes[static_cast<std::size_t>(k)] = static_cast<int>(p);
    }
    const double v = ids ? ids->GetComponent(i, 0) : 0.0;
    if (v < INT32_MIN || v > INT32_MAX)
      fail("cell " + std::to_string(i) + ": block id out of range");
    const int id = static_cast<int>(v);
    if (d == dim) {
      const VtkCellMap m = *vtk_cell(grid->GetCellType(i));
      const int npe = nodes_per_cell(m.family);
      if (static_cast<int>(nodes.size()) != npe)
        fail("cell " + std::to_string(i) + " has " + std::to_string(nodes.size()) +
             " points, not " + std::to_string(npe));
      std::array<int, 8> c{};
      for (int k = 0; k < npe; ++k) c[k] = nodes[static_cast<std::size_t>(m.order[k])];
      blocks.add(id, ids ? block_name(d, id) : "", m.family, i, c.data());
    } else {
      add_to_group(file.node_groups, block_name(d, id), nodes);
    }
  }
  for (auto& [key, b] : blocks.blocks) file.blocks.push_back(std::move(b));
  sort_groups(file.node_groups);
  check_and_orient(file, where, "VTK point", "VTK cell");
  return file;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

std::string block_label(const MeshBlock& b) {
  return (b.name.empty() ? std::string("(no group)") : "'" + b.name + "'") + " (" +
         cell_family_name(b.family) + ", " + std::to_string(b.element_count()) + " element" +
         (b.element_count() == 1 ? "" : "s") + ")";
}

}  // namespace

MeshFile read_mesh_file(const std::string& path, const SourceRef& where) {
  const std::string ext = lower_extension(path);
  if (ext != ".msh" && ext != ".vtu" && ext != ".vtk")
    throw SceneError(where, path + ": unknown mesh file type '" + ext +
                                "'; expected .msh (Gmsh 4.1), .vtu (VTK XML) or .vtk (VTK legacy)");
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw SceneError(where, path + ": no such file");
  if (std::filesystem::is_directory(path, ec))
    throw SceneError(where, path + ": is a directory, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(where, path + ": cannot open the file");
  if (ext != ".msh") return read_vtk(path, ext == ".vtk", where);
  std::string data;
  in.seekg(0, std::ios::end);
  const std::streamoff bytes = in.tellg();
  in.seekg(0, std::ios::beg);
  if (bytes < 0) throw SceneError(where, path + ": cannot read the file");
  data.resize(static_cast<std::size_t>(bytes));
  if (!in.read(data.data(), bytes)) throw SceneError(where, path + ": cannot read the file");
  return read_msh(path, data, where);
}

std::string describe_blocks(const MeshFile& file) {
  std::string s;
  for (const MeshBlock& b : file.blocks) s += (s.empty() ? "" : ", ") + block_label(b);
  return s.empty() ? "none" : s;
}

Mesh select_mesh(const MeshFile& file, ElementType type, const std::vector<std::string>& blocks,
                 const SourceRef& where) {
  const auto fail = [&](const std::string& what) {
    throw SceneError(where, file.path + ": " + what);
  };
  const CellFamily want = type == ElementType::hex8    ? CellFamily::hex8
                          : type == ElementType::quad4 ? CellFamily::quad4
                          : type == ElementType::tet4  ? CellFamily::tet4
                                                       : CellFamily::tri3;

  std::vector<const MeshBlock*> chosen;
  if (blocks.empty()) {
    for (const MeshBlock& b : file.blocks) chosen.push_back(&b);
  } else {
    std::set<const MeshBlock*> seen;
    for (const std::string& name : blocks) {
      bool found = false;
      for (const MeshBlock& b : file.blocks)
        if (b.name == name) {
          found = true;
          if (seen.insert(&b).second) chosen.push_back(&b);
        }
      if (!found) fail("no block named '" + name + "'; the file has " + describe_blocks(file));
    }
  }
  if (chosen.empty()) fail("the file holds no elements");

  std::set<CellFamily> families;
  for (const MeshBlock* b : chosen) families.insert(b->family);
  if (families.size() > 1) {
    std::string list;
    for (const MeshBlock* b : chosen) list += (list.empty() ? "" : ", ") + block_label(*b);
    fail(std::string(blocks.empty() ? "the file" : "the blocks chosen") +
         " mix element families: " + list + "; a body has one family (" + element_name(type) +
         " here): choose its blocks");
  }
  if (*families.begin() != want) {
    const CellFamily has = *families.begin();
    fail(std::string(blocks.empty() ? "the file holds " : "the blocks chosen hold ") +
         cell_family_name(has) + " elements but the body's element is " +
         element_name(type) + "; the file has " + describe_blocks(file));
  }

  // Nodes the elements use, in file order.
  Mesh mesh;
  mesh.type = type;
  std::vector<int> new_index(file.nodes.size(), -1);
  for (const MeshBlock* b : chosen)
    for (int n : b->connectivity) new_index[static_cast<std::size_t>(n)] = 0;
  for (std::size_t i = 0; i < new_index.size(); ++i)
    if (new_index[i] == 0) {
      new_index[i] = mesh.node_count();
      mesh.nodes.push_back(file.nodes[i]);
    }
  for (const MeshBlock* b : chosen)
    for (int n : b->connectivity)
      mesh.connectivity.push_back(new_index[static_cast<std::size_t>(n)]);
  for (const auto& [name, group] : file.node_groups) {
    std::vector<int> g;
    for (int n : group)
      if (new_index[static_cast<std::size_t>(n)] >= 0)
        g.push_back(new_index[static_cast<std::size_t>(n)]);
    if (!g.empty()) mesh.node_groups[name] = std::move(g);  // increasing: new_index is monotone
  }
  return mesh;
}

}  // namespace impact
