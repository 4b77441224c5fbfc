// Mesh files (mesh_readers.hpp): the dispatch by extension, block selection
// and the cell tables; the formats in read_gmsh.cpp and read_vtk.cpp.
#include "mesh/mesh_readers.hpp"

#include "mesh/reader_support.hpp"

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

using namespace readers;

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
  // A device or a pipe named x.msh would be read without end (/dev/zero) or
  // block (a FIFO): a mesh is a regular file.
  if (!std::filesystem::is_regular_file(path, ec))
    throw SceneError(
        where, path + ": not a regular file (a device, a pipe or a socket); a mesh is a file");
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
         cell_family_name(has) + " elements but the body's element is " + element_name(type) +
         "; the file has " + describe_blocks(file));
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
