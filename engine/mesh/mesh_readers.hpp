// Mesh files (SCENE.md `mesh.file`): Gmsh .msh 4.1 (ASCII and binary) and VTK
// unstructured grids (.vtu XML, .vtk legacy), read into a MeshFile: the nodes,
// the element blocks (one per element family and physical group / cell-data
// id) and the named node groups. select_mesh() then picks the Mesh of one body.
//
// VTK files: cells VTK_HEXAHEDRON, VTK_VOXEL (hex8), VTK_QUAD, VTK_PIXEL
// (quad4), VTK_TETRA, VTK_TRIANGLE; the block of a cell is the integer
// cell-data array "block", "gmsh:physical" or "CellEntityIds" (the first
// present), named by a field-data array NAME = [id, dim] (meshio's
// field_data) or else by the id as text; lower-dimensional cells carrying an
// id give node groups the same way. Without such an array: one unnamed block
// per family.
//
// Node order is VTK's everywhere (mesh.hpp); Gmsh's first-order hexahedron,
// quadrangle, tetrahedron and triangle have the same corner order as VTK's
// (Gmsh manual, "Node ordering"), so no permutation is applied.
//
// Every element is given a positive Jacobian at its centroid: a mirrored
// element (a 2D mesh drawn clockwise, a hex with its faces swapped) is fixed
// by reordering its nodes and listed in MeshBlock::reoriented so that the
// caller can say so; a degenerate one (zero Jacobian, a repeated node) is an
// error naming it. Reordering rather than rejecting: Gmsh orients a surface
// mesh by the surface's normal, so a plane surface whose curve loop runs
// clockwise gives clockwise quads, an everyday file and not a broken one.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "mesh/mesh.hpp"
#include "scene/scene_def.hpp"

namespace impact {

// Element families a file may hold (all four run; a hex8 mesh also runs as
// hex8_full).
enum class CellFamily { hex8, quad4, tet4, tri3 };

int cell_dimension(CellFamily f);  // 3 or 2
int nodes_per_cell(CellFamily f);
const char* cell_family_name(CellFamily f);  // "hex8", "quad4", "tet4", "tri3"

// Elements of one family and one group, in file order.
struct MeshBlock {
  std::string name;  // Gmsh: the physical name (its tag as text when unnamed); VTK: the
                     // field-data name of the id, else the id as text; "" = in no group
  int id = 0;        // physical tag / cell-data value; 0 with name "" = in no group
  CellFamily family = CellFamily::hex8;
  std::vector<int> connectivity;        // indices into MeshFile::nodes, VTK order, positive
  std::vector<std::int64_t> file_tags;  // per element: the Gmsh element tag or the VTK cell index
  std::vector<int> reoriented;          // elements (indices in this block) whose nodes were
                                        // reordered to make the Jacobian positive
  int element_count() const {
    return static_cast<int>(connectivity.size()) / nodes_per_cell(family);
  }
};

struct MeshFile {
  std::string path;
  int dimension = 3;  // of the elements: 3 (hex8, tet4) or 2 (quad4, tri3 in x-y, z = 0)
  std::vector<Vec3> nodes;
  std::vector<std::int64_t> node_tags;  // per node: the Gmsh node tag (increasing: nodes are
                                        // numbered in tag order) or the VTK point index
  std::vector<MeshBlock> blocks;        // sorted by (id, family)
  // Lower-dimensional groups: Gmsh physical groups of dimension < `dimension`
  // (faces, edges, points: the nodes of their elements), VTK lower-dimensional
  // cells carrying a block id. Sorted, unique node indices. Groups of
  // different dimensions with the same name are merged.
  std::map<std::string, std::vector<int>> node_groups;

  int element_count() const;
};

// Reads `path` by its extension: .msh (Gmsh 4.1), .vtu, .vtk. Throws
// SceneError "WHERE: PATH[:LINE]: what" naming `where` (the mesh.file key):
// missing or unreadable file, a truncated or malformed file, unsupported
// element types (with their counts), a 2D mesh off the plane z = 0,
// degenerate elements.
MeshFile read_mesh_file(const std::string& path, const SourceRef& where);

// The Mesh of one body: the elements of the blocks named in `blocks` (every
// block of that name; all blocks when the list is empty), which must all be of
// the family `type`. Nodes are those the elements use, renumbered in file
// order; node groups are restricted to them (groups left empty are dropped).
// Throws SceneError naming `where`: an unknown block name, blocks of another
// family than `type`, or a mixed file
// and no choice of blocks (the error lists the blocks per family).
Mesh select_mesh(const MeshFile& file, ElementType type, const std::vector<std::string>& blocks,
                 const SourceRef& where);

// "'bar' (hex8, 2 elements), 'anvil' (tet4, 6 elements)" for messages.
std::string describe_blocks(const MeshFile& file);

}  // namespace impact
