// VTK XML frames, the .pvd collection, and the small text helpers.
//
// VTK notes (see /work/shared/DEPENDENCIES.md): vtkSMPTools.h is never
// included (it does not compile under C++20 with GCC 12); the writer uses
// appended raw data + LZ4, the fast setting.
#include "output/frame_writer.hpp"

#include <array>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace impact {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("write_vtu(" + path + "): " + what);
}

// Nodes per cell of the fixed-size cell types the engine can produce.
int nodes_of_cell_type(int type) {
  switch (type) {
    case 1: return 1;    // VTK_VERTEX
    case 3: return 2;    // VTK_LINE
    case 5: return 3;    // VTK_TRIANGLE
    case 9: return 4;    // VTK_QUAD
    case 10: return 4;   // VTK_TETRA
    case 12: return 8;   // VTK_HEXAHEDRON
    case 13: return 6;   // VTK_WEDGE
    case 14: return 5;   // VTK_PYRAMID
    default: return -1;
  }
}

void check_arrays(const std::string& path, const std::vector<FrameArray>& arrays,
                  std::size_t count, const char* kind) {
  std::set<std::string> names;
  for (const FrameArray& a : arrays) {
    const std::string label = std::string(kind) + " array '" + a.name + "'";
    if (a.name.empty()) fail(path, std::string(kind) + " array with an empty name");
    if (!names.insert(a.name).second) fail(path, label + " given twice");
    if (a.components < 1) {
      fail(path, label + " has " + std::to_string(a.components) + " components");
    }
    const std::size_t expected = static_cast<std::size_t>(a.components) * count;
    if (a.values.size() != expected) {
      fail(path, label + " has " + std::to_string(a.values.size()) + " values, expected " +
                     std::to_string(a.components) + " x " + std::to_string(count) + " = " +
                     std::to_string(expected));
    }
  }
}

void check_frame(const std::string& path, const FrameData& f) {
  if (f.points.size() % 3 != 0) {
    fail(path, "points has " + std::to_string(f.points.size()) +
                   " values, not a multiple of 3");
  }
  const std::size_t n_points = f.points.size() / 3;
  if (n_points > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    fail(path, "too many points (" + std::to_string(n_points) + ")");
  }
  const int expected_nodes = nodes_of_cell_type(f.vtk_cell_type);
  if (expected_nodes < 0) {
    fail(path, "unsupported vtk_cell_type " + std::to_string(f.vtk_cell_type));
  }
  if (f.nodes_per_cell != expected_nodes) {
    fail(path, "nodes_per_cell = " + std::to_string(f.nodes_per_cell) + " but vtk_cell_type " +
                   std::to_string(f.vtk_cell_type) + " has " + std::to_string(expected_nodes) +
                   " nodes");
  }
  const auto npc = static_cast<std::size_t>(f.nodes_per_cell);
  if (f.connectivity.size() % npc != 0) {
    fail(path, "connectivity has " + std::to_string(f.connectivity.size()) +
                   " entries, not a multiple of nodes_per_cell = " + std::to_string(npc));
  }
  const std::size_t n_cells = f.connectivity.size() / npc;
  const auto limit = static_cast<unsigned>(n_points);
  for (std::size_t i = 0; i < f.connectivity.size(); ++i) {
    // One unsigned compare catches negative indices as well.
    if (static_cast<unsigned>(f.connectivity[i]) >= limit) {
      fail(path, "cell " + std::to_string(i / npc) + " refers to node " +
                     std::to_string(f.connectivity[i]) + ", out of range [0, " +
                     std::to_string(n_points) + ")");
    }
  }
  check_arrays(path, f.point_data, n_points, "point");
  check_arrays(path, f.cell_data, n_cells, "cell");
}

// A vtkDoubleArray over the caller's values, without a copy. The grid that
// holds it lives only inside write_vtu and the writer only reads it, so
// handing VTK a pointer to const data (save = 1: VTK never frees it) is safe.
vtkNew<vtkDoubleArray> wrap(const std::vector<double>& values, int components,
                            const char* name) {
  vtkNew<vtkDoubleArray> array;
  array->SetNumberOfComponents(components);
  if (name != nullptr) array->SetName(name);
  if (!values.empty()) {
    array->SetArray(const_cast<double*>(values.data()), static_cast<vtkIdType>(values.size()),
                    /*save=*/1);
  }
  return array;
}

vtkNew<vtkDoubleArray> make_array(const FrameArray& a) {
  vtkNew<vtkDoubleArray> array = wrap(a.values, a.components, a.name.c_str());
  if (a.components == 6) {
    static constexpr std::array<const char*, 6> kTensor{"XX", "YY", "ZZ", "XY", "YZ", "XZ"};
    for (int c = 0; c < 6; ++c) array->SetComponentName(c, kTensor[static_cast<std::size_t>(c)]);
  }
  return array;
}

// Collects the messages of VTK errors raised by one object instead of
// letting VTK print them to stderr. A message reads
// "ERROR: In FILE, line N\nCLASS (0x...): TEXT\n"; only TEXT is kept.
void on_vtk_error(vtkObject*, unsigned long, void* client, void* call) {
  auto* out = static_cast<std::string*>(client);
  if (call == nullptr) return;
  std::string msg = static_cast<const char*>(call);
  if (const auto nl = msg.find('\n'); nl != std::string::npos && msg.starts_with("ERROR: In ")) {
    msg.erase(0, nl + 1);
  }
  if (const auto sep = msg.find("): "); sep != std::string::npos && msg.find(" (0x") < sep) {
    msg.erase(0, sep + 3);
  }
  while (!msg.empty() && (msg.back() == '\n' || msg.back() == '\r')) msg.pop_back();
  if (!out->empty()) out->append("; ");
  out->append(msg);
}

// vtkErrorCode's own strings live in VTK::CommonMisc, which impact_io does
// not link. Below FirstVTKErrorCode the writers store errno.
std::string error_code_text(unsigned long code) {
  if (code < vtkErrorCode::FirstVTKErrorCode) return std::strerror(static_cast<int>(code));
  switch (code) {
    case vtkErrorCode::CannotOpenFileError: return "cannot open the file";
    case vtkErrorCode::OutOfDiskSpaceError: return "out of disk space";
    case vtkErrorCode::NoFileNameError: return "no file name";
    default: return "VTK error code " + std::to_string(code);
  }
}

// The temporary files being written, for remove_pending_tmp(): one slot for
// the thread that runs the step (history, checkpoints, summary) and one for
// the frame thread (OutputWriter writes frames on a thread of their own).
// A path is copied into its slot's buffer before the slot's flag is raised,
// so that a signal handler reads a whole path; a path longer than the
// buffer is not registered (its .tmp could then survive a second signal).
struct TmpSlot {
  char path[4096];
  std::atomic<bool> busy{false};     // claimed by a PendingTmp
  std::atomic<bool> pending{false};  // path holds a whole path
};
TmpSlot g_tmp_slots[2];
static_assert(std::atomic<bool>::is_always_lock_free, "read from a signal handler");

void remove_quietly(const std::string& p) {
  std::error_code ec;
  fs::remove(p, ec);
}

void rename_or_throw(const std::string& tmp, const std::string& path, const char* who) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    remove_quietly(tmp);
    throw OutputError(std::string(who) + "(" + path + "): cannot rename " + tmp +
                      " onto it: " + ec.message());
  }
}

std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void xml_attribute_escape(std::string& out, const std::string& text) {
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
}

}  // namespace

void write_vtu(const std::string& path, const FrameData& frame) {
  check_frame(path, frame);
  const auto npc = static_cast<std::size_t>(frame.nodes_per_cell);
  const std::size_t n_cells = frame.connectivity.size() / npc;

  vtkNew<vtkUnstructuredGrid> grid;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  {
    vtkNew<vtkDoubleArray> coords = wrap(frame.points, 3, nullptr);
    points->SetData(coords);
  }
  grid->SetPoints(points);

  {
    vtkNew<vtkIdTypeArray> offsets;
    offsets->SetNumberOfValues(static_cast<vtkIdType>(n_cells + 1));
    vtkIdType* o = offsets->GetPointer(0);
    for (std::size_t c = 0; c <= n_cells; ++c) o[c] = static_cast<vtkIdType>(c * npc);

    vtkNew<vtkIdTypeArray> connectivity;
    connectivity->SetNumberOfValues(static_cast<vtkIdType>(frame.connectivity.size()));
    if (!frame.connectivity.empty()) {
      vtkIdType* ids = connectivity->GetPointer(0);
      const int* src = frame.connectivity.data();
      for (std::size_t i = 0; i < frame.connectivity.size(); ++i) ids[i] = src[i];
    }

    vtkNew<vtkCellArray> cells;
    cells->SetData(offsets, connectivity);
    grid->SetCells(frame.vtk_cell_type, cells);
  }

  for (const FrameArray& a : frame.point_data) grid->GetPointData()->AddArray(make_array(a));
  for (const FrameArray& a : frame.cell_data) grid->GetCellData()->AddArray(make_array(a));
  for (const auto& [name, value] : frame.field_strings) {
    vtkNew<vtkStringArray> sa;
    sa->SetName(name.c_str());
    sa->InsertNextValue(value);
    grid->GetFieldData()->AddArray(sa);
  }

  const std::string tmp = path + ".tmp";
  const PendingTmp pending(tmp);
  std::string vtk_errors;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(on_vtk_error);
  observer->SetClientData(&vtk_errors);

  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->AddObserver(vtkCommand::ErrorEvent, observer);
  // The executive repeats a failure as "Algorithm ... returned failure for
  // request ..." with a dump of the request: silenced, the writer's own
  // message says what went wrong.
  std::string executive_errors;
  vtkNew<vtkCallbackCommand> executive_observer;
  executive_observer->SetCallback(on_vtk_error);
  executive_observer->SetClientData(&executive_errors);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executive_observer);
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToLZ4();
  writer->SetHeaderTypeToUInt64();
  writer->SetIdTypeToInt64();
  const int ok = writer->Write();
  const unsigned long code = writer->GetErrorCode();
  if (ok != 1 || code != vtkErrorCode::NoError || !vtk_errors.empty()) {
    remove_quietly(tmp);
    std::string what = "cannot write " + tmp;
    if (!vtk_errors.empty()) {
      what += ": " + vtk_errors;
    } else if (code != vtkErrorCode::NoError) {
      what += ": " + error_code_text(code);
    }
    throw OutputError("write_vtu(" + path + "): " + what);
  }
  rename_or_throw(tmp, path, "write_vtu");
}

PendingTmp::PendingTmp(const std::string& tmp) {
  if (tmp.size() >= sizeof g_tmp_slots[0].path) return;
  for (TmpSlot& s : g_tmp_slots) {
    bool expected = false;
    if (!s.busy.compare_exchange_strong(expected, true)) continue;
    std::memcpy(s.path, tmp.c_str(), tmp.size() + 1);
    s.pending.store(true);
    slot_ = static_cast<int>(&s - g_tmp_slots);
    return;
  }
}

PendingTmp::~PendingTmp() {
  if (slot_ < 0) return;
  g_tmp_slots[slot_].pending.store(false);
  g_tmp_slots[slot_].busy.store(false);
}

void remove_pending_tmp() noexcept {
  for (TmpSlot& s : g_tmp_slots)
    if (s.pending.load()) ::unlink(s.path);
}

void PvdCollection::add(double time, const std::string& file) { add(time, file, 0); }

void PvdCollection::add(double time, const std::string& file, int part) {
  if (!std::isfinite(time)) {
    throw std::runtime_error("PvdCollection(" + path_ + "): time " + shortest(time) + " for " +
                             file + " is not finite");
  }
  entries_.push_back(PvdEntry{time, file, part});
}

void PvdCollection::write() const {
  std::string xml;
  xml.reserve(128 + entries_.size() * 96);
  xml += "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  xml += "  <Collection>\n";
  for (const PvdEntry& e : entries_) {
    xml += "    <DataSet timestep=\"";
    xml += shortest(e.time);
    xml += "\" group=\"\" part=\"";
    xml += std::to_string(e.part);
    xml += "\" file=\"";
    xml_attribute_escape(xml, e.file);
    xml += "\"/>\n";
  }
  xml += "  </Collection>\n";
  xml += "</VTKFile>\n";
  atomic_write_text(path_, xml);
}

void write_pvtu(const std::string& path, const std::vector<std::string>& pieces,
                const FrameData& layout) {
  // VTK's parallel unstructured grid (VTK file formats, "Parallel File
  // Formats"): the arrays' names and types, then the pieces by file.
  std::string xml;
  xml += "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n";
  xml += "  <PUnstructuredGrid GhostLevel=\"0\">\n";
  auto arrays = [&](const char* tag, const std::vector<FrameArray>& list) {
    xml += std::string("    <") + tag + ">\n";
    for (const FrameArray& a : list) {
      xml += "      <PDataArray type=\"Float64\" Name=\"";
      xml_attribute_escape(xml, a.name);
      xml += "\" NumberOfComponents=\"" + std::to_string(a.components) + "\"/>\n";
    }
    xml += std::string("    </") + tag + ">\n";
  };
  arrays("PPointData", layout.point_data);
  arrays("PCellData", layout.cell_data);
  xml += "    <PPoints>\n      <PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n"
         "    </PPoints>\n";
  for (const std::string& p : pieces) {
    xml += "    <Piece Source=\"";
    xml_attribute_escape(xml, p);
    xml += "\"/>\n";
  }
  xml += "  </PUnstructuredGrid>\n</VTKFile>\n";
  atomic_write_text(path, xml);
}

void atomic_write_text(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  const PendingTmp pending(tmp);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw OutputError("atomic_write_text(" + path + "): cannot open " + tmp + ": " +
                        std::strerror(errno));
    }
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      const int err = errno;
      remove_quietly(tmp);
      throw OutputError("atomic_write_text(" + path + "): cannot write " + tmp + ": " +
                        std::strerror(err));
    }
  }
  rename_or_throw(tmp, path, "atomic_write_text");
}

}  // namespace impact
