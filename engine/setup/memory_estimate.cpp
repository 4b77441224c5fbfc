// memory_estimate.hpp: the model's bytes and the machine's memory.
#include "setup/memory_estimate.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "mesh/mesh_size.hpp"
#include "model/step_types.hpp"
#include "setup/setup_parts.hpp"

namespace impact {

double element_bytes(ElementType type, int points, bool stiffness_hourglass) {
  // The measured figures of memory_estimate.hpp, less what 2026-12-21 took
  // out (4-byte corner ids, 4 bytes a corner; the hourglass state only for
  // the stiffness form, 12 doubles a hex8, 2 a quad4).
  const double hg = stiffness_hourglass && points == 1 ? 8.0 * hourglass_state_size(type) : 0.0;
  switch (type) {
    case ElementType::hex8:
      return (points == 8 ? 2370 - 32 : 930 - 32 - 96) + hg;
    case ElementType::tet4:
      return 500 - 16;
    case ElementType::quad4:
      return 470 - 16 - 16 + hg;
    case ElementType::tri3:
      return 390 - 12;
  }
  return 930;
}

double model_bytes(const Model& m) {
  double bytes = kNodeBytes * m.state.size();
  for (const ElementBatch& b : m.batches) {
    bytes += b.size() * element_bytes(b.type, b.points, !b.hg_force.empty());
    // Erosion's arrays (ElementBatch::alive, damage, damage_strain).
    bytes += static_cast<double>(b.alive.size() + sizeof(double) * (b.damage.size() + b.damage_strain.size()));
  }
  for (const ContactPair& p : m.contacts)
    bytes += sizeof(ContactPoint) *
             (m.bodies[p.a].node_count +
              (p.kind == ContactPair::Kind::bodies && p.b != p.a ? m.bodies[p.b].node_count : 0));
  return bytes;
}

double machine_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  double bytes = pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0;
  // A container's limit ("max" when there is none).
  std::ifstream in("/sys/fs/cgroup/memory.max");
  double limit = 0;
  if (in >> limit && limit > 0) bytes = bytes > 0 ? std::min(bytes, limit) : limit;
  return bytes;
}

std::string memory_text(double bytes) {
  char b[48];
  if (bytes >= 1024.0 * 1024 * 1024 * 1024)
    std::snprintf(b, sizeof b, "%.3g TiB", bytes / (1024.0 * 1024 * 1024 * 1024));
  else if (bytes >= 1024.0 * 1024 * 1024)
    std::snprintf(b, sizeof b, "%.3g GiB", bytes / (1024.0 * 1024 * 1024));
  else
    std::snprintf(b, sizeof b, "%.3g MiB", bytes / (1024.0 * 1024));
  return b;
}

namespace {

struct BodyEstimate {
  double nodes = 0, elements = 0, bytes = 0;
  std::string what;  // "85184000 hex8 elements, 85970000 nodes"
};

std::string count_text(double v) {
  char b[48];
  std::snprintf(b, sizeof b, v < 1e15 ? "%.0f" : "%.3g", v);
  return b;
}

}  // namespace

void check_model_memory(const SceneDef& def, const std::vector<Mesh>& meshes) {
  std::vector<BodyEstimate> est(def.bodies.size());
  double total = 0;
  for (std::size_t i = 0; i < def.bodies.size(); ++i) {
    const BodyDef& bd = def.bodies[i];
    if (bd.type == "surface" || !bd.shape.kind.empty()) continue;
    if (bd.element == "rod") {
      // A rod: its nodes' arrays plus the rod node's and element's (~600 bytes).
      BodyEstimate& e = est[i];
      e.nodes = i < meshes.size() ? meshes[i].node_count()
                : bd.mesh.rod_shape == MeshDef::RodShape::points
                    ? static_cast<double>(bd.mesh.points.size())
                    : bd.mesh.cells[0] + 1.0;
      e.elements = e.nodes;
      e.bytes = (kNodeBytes + 600.0) * e.nodes;
      e.what = count_text(e.elements) + " rod elements";
      total += e.bytes;
      continue;
    }
    const ElementType type = element_type(bd);
    const int npe = nodes_per_element(type), points = bd.element == "hex8_full" ? 8 : 1;
    BodyEstimate& e = est[i];
    if (i < meshes.size()) {
      e.nodes = meshes[i].node_count();
      e.elements = meshes[i].element_count();
    } else if (bd.mesh.file.empty()) {
      const MeshSize s = generated_size(bd.mesh, type);
      e.nodes = s.nodes;
      e.elements = s.elements;
    } else if (const auto s = declared_size(bd.mesh.file)) {
      e.nodes = s->nodes;
      e.elements = s->elements;
    } else {
      continue;  // a .msh: its reader checks its counts against its size
    }
    e.bytes = kNodeBytes * e.nodes +
              element_bytes(type, points, bd.hourglass.model == HourglassDef::Model::stiffness) *
                  e.elements;
    // A file's reader holds a second copy (MeshFile: points, tags, blocks).
    if (!bd.mesh.file.empty()) e.bytes += 32 * e.nodes + (4.0 * npe + 8) * e.elements;
    e.what = count_text(e.elements) + " " + bd.element +
             (e.elements == 1 ? " element" : " elements") + " and " + count_text(e.nodes) +
             (e.nodes == 1 ? " node" : " nodes");
    total += e.bytes;
  }
  // A pair reserves a contact per node of its bodies (model_bytes above).
  for (const ContactDef& c : def.contacts)
    for (std::size_t i = 0; i < def.bodies.size(); ++i)
      if (def.bodies[i].name == c.a || (def.bodies[i].name == c.b && c.b != c.a))
        total += sizeof(ContactPoint) * est[i].nodes;
  const double memory = machine_memory_bytes();
  if (memory <= 0 || total <= memory) return;
  std::size_t largest = 0;
  for (std::size_t i = 1; i < est.size(); ++i)
    if (est[i].bytes > est[largest].bytes) largest = i;
  const BodyDef& bd = def.bodies[largest];
  throw SceneError(bd.mesh.where, (bd.mesh.file.empty() ? std::string() : bd.mesh.file + ": ") +
                                      "the model needs about " + memory_text(total) +
                                      " (this body: " + est[largest].what + ", " +
                                      memory_text(est[largest].bytes) +
                                      "), more than this machine's memory (" + memory_text(memory) +
                                      ")" + (bd.mesh.file.empty() ? "; give fewer cells" : ""));
}

}  // namespace impact
