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
#include "mesh/msh_cursor.hpp"
#include "mesh/reader_support.hpp"

namespace impact::readers {
namespace {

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

}  // namespace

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

}  // namespace impact::readers
