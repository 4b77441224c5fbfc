// mesh_size.hpp: generator counts (the formulas of generate_grid.cpp,
// generate_ogrid.cpp, generate_sphere.cpp) and the counts a VTK file declares.
#include "mesh/mesh_size.hpp"

#include <cctype>
#include <charconv>
#include <fstream>

#include "mesh/generator_support.hpp"

namespace impact {

MeshSize generated_size(const MeshDef& def, ElementType type) {
  const double nx = def.cells[0], ny = def.cells[1], nz = def.cells[2];
  if (def.generate == "box") {
    // tet4: each hex into 6 tets on the same nodes (split_hexes_into_tets).
    return {(nx + 1) * (ny + 1) * (nz + 1), nx * ny * nz * (type == ElementType::tet4 ? 6 : 1)};
  }
  if (def.generate == "rectangle")
    return {(nx + 1) * (ny + 1), nx * ny * (type == ElementType::tri3 ? 2 : 1)};
  const generators::OGridCounts c = generators::ogrid_counts(std::max(def.radial, 1));
  const double k = c.k, m = c.m;
  // The O-grid section: (2k + 1)^2 block nodes and 4 (2k) m ring nodes;
  // (2k)^2 block cells and 4 (2k) m ring cells.
  const double section_nodes = (2 * k + 1) * (2 * k + 1) + 8 * k * m;
  const double section_cells = 4 * k * k + 8 * k * m;
  if (def.generate == "disc") return {section_nodes, section_cells};
  if (def.generate == "cylinder")
    return {section_nodes * (def.axial + 1.0), section_cells * def.axial};
  if (def.generate == "sphere") {
    const double nodes = (2 * k + 1) * (2 * k + 1) * (2 * k + 1) + m * (24 * k * k + 2);
    const double cells = 8 * k * k * k + 24 * k * k * m;
    // tet4: 24 tets per hex, about its body centre and its six face centres
    // (an inner face's shared by two hexes: at most 3 per hex, plus the
    // 24 k^2 faces on the sphere).
    if (type == ElementType::tet4) return {nodes + 4 * cells + 24 * k * k, 24 * cells};
    return {nodes, cells};
  }
  return {};
}

namespace {

// The number that follows `at` in `s` (after blanks and one opening quote), 0 if none.
double number_after(const std::string& s, std::size_t at) {
  while (at < s.size() &&
         (s[at] == ' ' || s[at] == '\t' || s[at] == '=' || s[at] == '"' || s[at] == '\''))
    ++at;
  double v = 0;
  std::size_t end = at;
  while (end < s.size() && (std::isdigit(static_cast<unsigned char>(s[end])) || s[end] == '.' ||
                            s[end] == 'e' || s[end] == 'E' || s[end] == '+'))
    ++end;
  const auto [ptr, ec] = std::from_chars(s.data() + at, s.data() + end, v);
  return ec == std::errc() && ptr != s.data() + at ? v : 0;
}

// Sums the numbers after every `key` in `s`; `line_start`: only where the
// key begins a line (legacy VTK keywords). True if one was found.
bool add_counts(const std::string& s, const std::string& key, bool line_start, double& sum) {
  bool found = false;
  for (std::size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + 1)) {
    if (line_start && at > 0 && s[at - 1] != '\n') continue;
    sum += number_after(s, at + key.size());
    found = true;
    if (line_start) break;  // legacy: one POINTS and one CELLS section
  }
  return found;
}

}  // namespace

// Plain searches rather than std::regex, whose recursive matcher can run out
// of stack on 64 KiB of binary data.
std::optional<MeshSize> declared_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  MeshSize size;
  // .vtu: <Piece NumberOfPoints="N" NumberOfCells="M"> (either order), one
  // per piece; .vtk: "POINTS n type" and "CELLS n size" lines.
  bool found = add_counts(head, "NumberOfPoints", false, size.nodes);
  found = add_counts(head, "NumberOfCells", false, size.elements) || found;
  found = add_counts(head, "POINTS ", true, size.nodes) || found;
  found = add_counts(head, "CELLS ", true, size.elements) || found;
  if (!found) return std::nullopt;
  return size;
}

}  // namespace impact
