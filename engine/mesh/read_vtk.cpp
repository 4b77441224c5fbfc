// VTK unstructured grids: .vtu (XML) and .vtk (legacy), read with VTK's own
// readers (mesh_readers.hpp).
#include <vtkCellData.h>
#include <vtkCellTypes.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "mesh/reader_support.hpp"

namespace impact::readers {
namespace {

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

// VTK's output window, replaced while a file is read: messages that VTK
// prints without an object to observe (vtkGenericWarningMacro: "Error
// reading ascii data", an array's failed allocation) went to stderr as raw
// coloured log lines beside our message (issue 14, defect 12). They are
// kept, and the first one joins the SceneError when the read fails.
class SilentOutputWindow : public vtkOutputWindow {
 public:
  static SilentOutputWindow* New() { return new SilentOutputWindow; }
  void DisplayText(const char* text) override { keep(text); }
  void DisplayErrorText(const char* text) override { keep(text); }
  void DisplayWarningText(const char* text) override { keep(text); }
  void DisplayGenericWarningText(const char* text) override { keep(text); }
  void DisplayDebugText(const char*) override {}
  std::vector<std::string> texts;

 private:
  void keep(const char* text) {
    if (!text) return;
    std::string s(text);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    texts.push_back(s);
  }
};

// Installs a SilentOutputWindow for its lifetime and puts the previous one back.
class QuietVtk {
 public:
  // VTK 9 also logs the generic warnings through vtkLogger to stderr: off
  // while the file is read.
  QuietVtk()
      : previous_(vtkOutputWindow::GetInstance()),
        verbosity_(vtkLogger::GetCurrentVerbosityCutoff()) {
    vtkOutputWindow::SetInstance(window_);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  ~QuietVtk() {
    vtkOutputWindow::SetInstance(previous_);
    vtkLogger::SetStderrVerbosity(verbosity_);
  }
  QuietVtk(const QuietVtk&) = delete;
  QuietVtk& operator=(const QuietVtk&) = delete;
  const std::vector<std::string>& texts() const { return window_->texts; }

 private:
  vtkSmartPointer<vtkOutputWindow> previous_;
  vtkLogger::Verbosity verbosity_;
  vtkNew<SilentOutputWindow> window_;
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

}  // namespace

MeshFile read_vtk(const std::string& path, bool legacy, const SourceRef& where) {
  const QuietVtk quiet;
  const auto fail = [&](const std::string& what) {
    // What VTK said on its own, if anything (the last line of its message).
    std::string said;
    if (!quiet.texts().empty()) {
      // "Generic Warning: In FILE, line N\nTEXT" or "CLASS (ADDRESS): TEXT": the TEXT.
      said = quiet.texts().front();
      const auto nl = said.rfind('\n');
      if (nl != std::string::npos) said = said.substr(nl + 1);
      const auto colon = said.find("): ");
      if (colon != std::string::npos) said = said.substr(colon + 3);
      said = " (VTK: " + said + ")";
    }
    throw SceneError(where, path + ": " + what + said);
  };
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

}  // namespace impact::readers
