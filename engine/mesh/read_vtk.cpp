// VTK unstructured grids: .vtu (XML) and .vtk (legacy), read with VTK's own
// readers (mesh_readers.hpp), in a child process (read_isolated below).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

// Built with AddressSanitizer or ThreadSanitizer (GCC's macros; clang's
// __has_feature)?
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define IMPACT_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define IMPACT_SANITIZED 1
#endif
#endif
#ifdef IMPACT_SANITIZED
#include <sanitizer/common_interface_defs.h>
#else
#define IMPACT_SANITIZED 0
#endif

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

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "mesh/reader_support.hpp"

namespace impact::readers {

// VTK's sequential SMP backend and a silent logger (vtk_child.cpp, C++17).
void prepare_vtk_child();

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

// The section lines of a legacy file, checked before VTK reads it: VTK
// 9.1's legacy reader trusts them and crashes (a null write in
// vtkDataReader::Read) on a CELLS section whose size is too small for its
// cell count, or a section given twice (found by tests/fuzz/fuzz_vtk). Each
// of POINTS, CELLS, CELL_TYPES, POINT_DATA, CELL_DATA at most once, their
// counts whole numbers >= 0; before format 5, CELLS n size with size >= 2 n
// (each cell lists its point count and at least one point); CELL_TYPES
// counts the cells of CELLS (format 5: its offsets less one).
template <class Fail>
void check_legacy_sections(const std::string& path, const Fail& fail) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int major = 0;
  long long cells = -1;
  std::map<std::string, int> seen;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n == 1) {
      const auto at = line.find("Version ");
      if (at != std::string::npos) major = std::atoi(line.c_str() + at + 8);
      continue;
    }
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key != "POINTS" && key != "CELLS" && key != "CELL_TYPES" && key != "POINT_DATA" &&
        key != "CELL_DATA")
      continue;
    const std::string at = "line " + std::to_string(n) + ": ";
    if (seen.count(key))
      fail(at + "a second " + key + " section (the first at line " + std::to_string(seen[key]) +
           ")");
    seen[key] = n;
    long long a = -1, b = -1;
    words >> a;
    if (!words || a < 0) fail(at + key + ": expected a count >= 0");
    if (key == "CELLS") {
      words >> b;
      if (!words || b < 0) fail(at + "CELLS: expected two counts >= 0");
      if (major < 5 && b < 2 * a)
        fail(at + "CELLS " + std::to_string(a) + " " + std::to_string(b) + ": a list of " +
             std::to_string(b) + " numbers cannot hold " + std::to_string(a) + " cells");
      cells = major < 5 ? a : std::max(0LL, a - 1);
    }
    if (key == "CELL_TYPES" && cells >= 0 && a != cells)
      fail(at + "CELL_TYPES " + std::to_string(a) + " for the " + std::to_string(cells) +
           " cells of CELLS");
  }
}

// What VTK read, as plain arrays: VTK reads in a child process (below) and
// sends this back through a pipe.
struct VtkGrid {
  std::string error;                            // not empty: why VTK could not read the file
  std::vector<double> points;                   // x, y, z per point
  std::vector<std::int32_t> types, dims;        // per cell: VTK type, dimension (-1: empty)
  std::vector<std::int64_t> offsets{0}, conn;   // the cells' points, CSR
  std::string id_array;                         // the block-id array used, if any
  std::vector<double> ids;                      // its value per cell
  std::vector<std::string> names;               // field-data block names ...
  std::vector<std::int32_t> name_id, name_dim;  // ... with their [id, dim]
};

// Reads the file with VTK's own reader into a VtkGrid, in this process.
VtkGrid read_with_vtk(const std::string& path, bool legacy) {
  VtkGrid g;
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
    if (!r->IsFileUnstructuredGrid()) {
      g.error = "not a legacy VTK unstructured grid (DATASET UNSTRUCTURED_GRID)";
      return g;
    }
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
    if (!r->CanReadFile(path.c_str())) {
      g.error = "not a VTK XML UnstructuredGrid file (or a truncated one)";
      return g;
    }
    r->SetFileName(path.c_str());
    r->Update();
    grid = r->GetOutput();
    keep = r;
  }
  if (!messages->errors.empty()) {
    g.error = "VTK cannot read it (truncated or corrupt file?): " + messages->errors.front();
    return g;
  }
  if (keep->GetErrorCode() != 0 || !grid) {
    g.error = "VTK cannot read it (truncated or corrupt file?)";
    return g;
  }
  const vtkIdType np = grid->GetNumberOfPoints();
  g.points.resize(3 * static_cast<std::size_t>(np));
  for (vtkIdType i = 0; i < np; ++i) grid->GetPoint(i, &g.points[3 * static_cast<std::size_t>(i)]);
  const vtkIdType nc = grid->GetNumberOfCells();
  vtkNew<vtkGenericCell> cell;
  vtkNew<vtkIdList> pts;
  for (vtkIdType i = 0; i < nc; ++i) {
    const int type = grid->GetCellType(i);
    g.types.push_back(type);
    int d = -1;
    if (type != VTK_EMPTY_CELL) {
      if (const auto m = vtk_cell(type)) {
        d = cell_dimension(m->family);
      } else {
        grid->GetCell(i, cell);
        d = cell->GetCellDimension();
      }
    }
    g.dims.push_back(d);
    grid->GetCellPoints(i, pts);
    for (vtkIdType k = 0; k < pts->GetNumberOfIds(); ++k) g.conn.push_back(pts->GetId(k));
    g.offsets.push_back(static_cast<std::int64_t>(g.conn.size()));
  }
  for (const char* name : kBlockArrays) {
    vtkAbstractArray* a = grid->GetCellData()->GetAbstractArray(name);
    if (!a) continue;
    vtkDataArray* ids = vtkDataArray::SafeDownCast(a);
    if (!ids || !is_integer_type(ids->GetDataType()) || ids->GetNumberOfComponents() != 1) {
      g.error = std::string("cell-data array '") + name + "' must be one integer per cell";
      return g;
    }
    if (ids->GetNumberOfTuples() != nc) {
      g.error = std::string("cell-data array '") + name + "' has " +
                std::to_string(ids->GetNumberOfTuples()) + " values for " + std::to_string(nc) +
                " cells";
      return g;
    }
    g.id_array = name;
    for (vtkIdType i = 0; i < nc; ++i) g.ids.push_back(ids->GetComponent(i, 0));
    break;
  }
  // Block names, meshio's field-data convention: an array NAME holding [id, dim].
  vtkFieldData* fd = grid->GetFieldData();
  for (int i = 0; fd && i < fd->GetNumberOfArrays(); ++i) {
    vtkDataArray* a = fd->GetArray(i);
    if (a && a->GetName() && is_integer_type(a->GetDataType()) &&
        a->GetNumberOfTuples() * a->GetNumberOfComponents() == 2) {
      g.names.emplace_back(a->GetName());
      g.name_id.push_back(static_cast<int>(a->GetComponent(0, 0)));
      g.name_dim.push_back(a->GetNumberOfComponents() == 2
                               ? static_cast<int>(a->GetComponent(0, 1))
                               : static_cast<int>(a->GetComponent(1, 0)));
    }
  }
  return g;
}

// The pipe's byte format: arrays as a count then their bytes.
template <class T>
void put(std::string& out, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  out.append(reinterpret_cast<const char*>(&n), sizeof n);
  out.append(reinterpret_cast<const char*>(v.data()), n * sizeof(T));
}
void put(std::string& out, const std::string& s) {
  put(out, std::vector<char>(s.begin(), s.end()));
}

class Unpacker {
 public:
  explicit Unpacker(const std::string& bytes) : p_(bytes.data()), end_(p_ + bytes.size()) {}
  template <class T>
  bool get(std::vector<T>& v) {
    std::uint64_t n = 0;
    if (static_cast<std::size_t>(end_ - p_) < sizeof n) return false;
    std::memcpy(&n, p_, sizeof n);
    p_ += sizeof n;
    if (n > static_cast<std::size_t>(end_ - p_) / sizeof(T)) return false;
    v.resize(n);
    if (n > 0) std::memcpy(v.data(), p_, n * sizeof(T));
    p_ += n * sizeof(T);
    return true;
  }
  bool get(std::string& s) {
    std::vector<char> v;
    if (!get(v)) return false;
    s.assign(v.begin(), v.end());
    return true;
  }
  bool done() const { return p_ == end_; }

 private:
  const char* p_;
  const char* end_;
};

std::string pack(const VtkGrid& g) {
  std::string out;
  put(out, g.error);
  put(out, g.points);
  put(out, g.types);
  put(out, g.dims);
  put(out, g.offsets);
  put(out, g.conn);
  put(out, g.id_array);
  put(out, g.ids);
  put(out, std::vector<std::uint64_t>{g.names.size()});
  for (const std::string& n : g.names) put(out, n);
  put(out, g.name_id);
  put(out, g.name_dim);
  return out;
}

bool unpack(const std::string& bytes, VtkGrid& g) {
  Unpacker in(bytes);
  std::vector<std::uint64_t> count;
  if (!(in.get(g.error) && in.get(g.points) && in.get(g.types) && in.get(g.dims) &&
        in.get(g.offsets) && in.get(g.conn) && in.get(g.id_array) && in.get(g.ids) &&
        in.get(count) && count.size() == 1 && count[0] <= bytes.size()))
    return false;
  g.names.resize(count[0]);
  for (std::string& n : g.names)
    if (!in.get(n)) return false;
  return in.get(g.name_id) && in.get(g.name_dim) && in.done() &&
         g.name_id.size() == g.names.size() && g.name_dim.size() == g.names.size();
}

// The child's memory: 256 times the file (a mesh's arrays compress a few
// times; a claim beyond that is a damaged header, as VTK's compressed block
// table of 13 GB in a 2 kB file that fuzz_vtu found), at least 2 GiB, at
// most the machine's memory. As address space (RLIMIT_AS), except under a
// sanitizer, whose shadow memory reserves terabytes of it: there as new
// private writable mappings (RLIMIT_DATA, Linux 4.7 on, counted from what
// the child holds already, the shadow included), which is where the
// sanitizer's allocator takes its memory from.
constexpr bool kSanitized = IMPACT_SANITIZED;

double data_bytes_held() {  // VmData of /proc/self/status, in bytes (0 if unknown)
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmData:") {
      double kib = 0;
      status >> kib;
      return kib * 1024;
    }
    status.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return 0;
}

void limit_child_memory(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  const double ram = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * ::sysconf(_SC_PAGESIZE);
  const double want = std::max(2.0 * (1 << 30), 256.0 * static_cast<double>(ec ? 0 : size));
  const double cap = ram > 0 ? std::min(want, ram) : want;
  const double limit = kSanitized ? data_bytes_held() + cap : cap;
  const rlimit r{static_cast<rlim_t>(limit), static_cast<rlim_t>(limit)};
  ::setrlimit(kSanitized ? RLIMIT_DATA : RLIMIT_AS, &r);
}

// The parent's crash handlers are not the child's: a crash inside VTK ends
// the child by its signal, which the parent reports. Under libFuzzer and the
// sanitizers the inherited handlers and the death callback would otherwise
// report the child's end as a crash of the fuzzer and keep the input as a
// finding (a file VTK cannot read is a bad input, exit 2, by design).
void drop_inherited_crash_handlers() {
  for (const int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL}) std::signal(sig, SIG_DFL);
#if IMPACT_SANITIZED
  __sanitizer_set_death_callback(nullptr);
#endif
}

// VTK 9.1's readers crash (null writes) or allocate without bound on some
// malformed files (found by tests/fuzz/fuzz_vtk and fuzz_vtu; README
// there): so VTK reads in a child process (fork), on VTK's sequential SMP
// backend (no TBB threads there), and sends what it read back through a
// pipe. A child that dies (a signal, memory) is a file VTK cannot read: a
// bad input, never a crash of impact.
VtkGrid read_isolated(const std::string& path, bool legacy, std::string& why) {
  int fds[2];
  if (::pipe(fds) != 0) {
    why = std::string("cannot make a pipe for the VTK reader: ") + std::strerror(errno);
    return {};
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    why = std::string("cannot start the VTK reader: ") + std::strerror(errno);
    return {};
  }
  if (pid == 0) {
    ::close(fds[0]);
    drop_inherited_crash_handlers();
    limit_child_memory(path);
    int code = 0;
    try {
      prepare_vtk_child();
      const std::string bytes = pack(read_with_vtk(path, legacy));
      for (std::size_t done = 0; done < bytes.size();) {
        const ssize_t n = ::write(fds[1], bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
          code = 3;
          break;
        }
        done += static_cast<std::size_t>(n);
      }
    } catch (...) {
      code = 4;  // bad_alloc: the file asks VTK for more memory than there is
    }
    ::_exit(code);  // no atexit handlers of the parent's (TBB, tests) in the child
  }
  ::close(fds[1]);
  std::string bytes;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    bytes.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  VtkGrid g;
  if (WIFSIGNALED(status))
    why = "VTK crashed reading it (signal " + std::to_string(WTERMSIG(status)) +
          "): a truncated or corrupt file";
  else if (!WIFEXITED(status) || WEXITSTATUS(status) == 4)
    why =
        "not enough memory to read it (VTK ran out of memory: it declares more than this "
        "machine can hold, or is corrupt)";
  else if (WEXITSTATUS(status) != 0 || !unpack(bytes, g))
    why = "VTK's reader stopped before it was done: a truncated or corrupt file";
  return g;
}

}  // namespace

MeshFile read_vtk(const std::string& path, bool legacy, const SourceRef& where) {
  const auto fail = [&](const std::string& what) { throw SceneError(where, path + ": " + what); };
  if (legacy) check_legacy_sections(path, fail);
  std::string why;
  const VtkGrid g = read_isolated(path, legacy, why);
  if (!why.empty()) fail(why);
  if (!g.error.empty()) fail(g.error);

  MeshFile file;
  file.path = path;
  const auto np = static_cast<std::int64_t>(g.points.size() / 3);
  file.nodes.resize(static_cast<std::size_t>(np));
  file.node_tags.resize(static_cast<std::size_t>(np));
  for (std::int64_t i = 0; i < np; ++i) {
    const double* p = &g.points[3 * static_cast<std::size_t>(i)];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      fail("point " + std::to_string(i) + " has a coordinate that is not finite");
    file.nodes[static_cast<std::size_t>(i)] = Vec3(p[0], p[1], p[2]);
    file.node_tags[static_cast<std::size_t>(i)] = i;
  }
  const bool ids = !g.id_array.empty();
  std::map<std::pair<int, int>, std::string> names;
  for (std::size_t k = 0; k < g.names.size(); ++k)
    names[{g.name_dim[k], g.name_id[k]}] = g.names[k];
  const auto block_name = [&](int d, int id) {
    const auto it = names.find({d, id});
    return it != names.end() ? it->second : std::to_string(id);
  };

  // Pass 1: the cells' dimension and the unsupported types of that dimension.
  const auto nc = static_cast<std::int64_t>(g.types.size());
  const std::vector<std::int32_t>& dims = g.dims;
  int dim = -1;
  for (std::int64_t i = 0; i < nc; ++i) dim = std::max(dim, dims[static_cast<std::size_t>(i)]);
  if (dim < 2)
    fail(dim < 0 ? "the file holds no cells"
                 : "the file holds no 2D or 3D cells (only lines or points)");
  file.dimension = dim;
  std::map<int, std::pair<std::int64_t, std::string>> unsupported;
  for (std::int64_t i = 0; i < nc; ++i) {
    const int type = g.types[static_cast<std::size_t>(i)];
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
  std::vector<int> nodes;
  for (std::int64_t i = 0; i < nc; ++i) {
    const auto ci = static_cast<std::size_t>(i);
    const int d = dims[ci];
    if (d < 0 || (d < dim && !ids)) continue;
    const std::int64_t first = g.offsets[ci], last = g.offsets[ci + 1];
    nodes.resize(static_cast<std::size_t>(last - first));
    for (std::int64_t k = first; k < last; ++k) {
      const std::int64_t p = g.conn[static_cast<std::size_t>(k)];
      if (p < 0 || p >= np)
        fail("cell " + std::to_string(i) + " uses point " + std::to_string(p) + ", out of range");
      nodes[static_cast<std::size_t>(k - first)] = static_cast<int>(p);
    }
    const double v = ids ? g.ids[ci] : 0.0;
    if (v < INT32_MIN || v > INT32_MAX)
      fail("cell " + std::to_string(i) + ": block id out of range");
    const int id = static_cast<int>(v);
    if (d == dim) {
      const VtkCellMap m = *vtk_cell(g.types[ci]);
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
