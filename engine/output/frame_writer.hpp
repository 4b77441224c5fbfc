// Writing what a run produces: VTK XML frames (.vtu, appended raw + LZ4,
// written to a temporary name then renamed), the .pvd collection, and plain
// helpers for history.csv and summary.json. The writer knows nothing of the
// model: it takes a FrameData that the engine fills.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace impact {

// A file of the outputs could not be created or written (a full disk, a
// folder that cannot be made): the run stops with exit status 4. The
// message names the file and the system's reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FrameArray {
  std::string name;
  int components = 1;         // 1, 3 or 6 (symmetric tensor, Voigt xx yy zz xy yz xz)
  std::vector<double> values; // components * (points or cells)
};

struct FrameData {
  std::vector<double> points;        // 3 per point
  int vtk_cell_type = 12;            // 12 = VTK_HEXAHEDRON, 9 = VTK_QUAD
  int nodes_per_cell = 8;
  std::vector<int> connectivity;     // nodes_per_cell per cell
  std::vector<FrameArray> point_data;
  std::vector<FrameArray> cell_data;
  // Field data: named strings for the whole frame (e.g. "body" -> its name).
  std::vector<std::pair<std::string, std::string>> field_strings;
};

// Writes `path` (a .vtu) via `path + ".tmp"` and an atomic rename.
// Throws OutputError when the file cannot be written, std::runtime_error
// for a malformed frame (the checks below).
//
// Checked before anything is written (the message names the path and the
// fault): points a multiple of 3; nodes_per_cell matching vtk_cell_type
// (1 vertex, 3 line, 5 triangle, 9 quad, 10 tetra, 12 hexahedron, 13 wedge,
// 14 pyramid); connectivity a multiple of nodes_per_cell; every node index
// in [0, points); every array named, with a unique name within its
// point/cell set, components >= 1 and values.size() == components x count.
// On any failure the .tmp is removed and an existing `path` is untouched.
// Arrays are written as Float64; a 6-component array gets the component
// names XX YY ZZ XY YZ XZ.
// The file: appended raw binary, LZ4, UInt64 headers, Int64 ids.
void write_vtu(const std::string& path, const FrameData& frame);

// Writes `path`, a .pvtu naming `pieces` (.vtu files relative to its
// folder, each written by write_vtu with the arrays of `layout`: their
// names and components; its values are not read). Throws OutputError.
void write_pvtu(const std::string& path, const std::vector<std::string>& pieces,
                const FrameData& layout);

struct PvdEntry {
  double time = 0.0;
  std::string file;  // relative to the .pvd's folder
  int part = 0;
};

// A .pvd collection: one entry per written frame. Rewritten (tmp + rename)
// after every frame so that a killed run leaves a valid collection.
class PvdCollection {
 public:
  explicit PvdCollection(std::string path) : path_(std::move(path)) {}
  // `file` relative to the .pvd's folder. Throws std::runtime_error if
  // `time` is not finite (ParaView cannot read "nan" or "inf").
  void add(double time, const std::string& file);
  // The same with a part index, for several datasets (bodies) at one time in
  // one collection; ParaView groups the parts of a time into a multiblock.
  void add(double time, const std::string& file, int part);
  // Writes the collection XML (entries in the order added, times in the
  // shortest form that round-trips exactly) via tmp + rename.
  void write() const;

  const std::string& path() const { return path_; }
  const std::vector<PvdEntry>& entries() const { return entries_; }

 private:
  std::string path_;
  std::vector<PvdEntry> entries_;
};

// Writes `content` to `path + ".tmp"`, then renames it onto `path` (atomic on
// POSIX: readers see the old file or the new one, never a part). Throws
// OutputError naming the path on failure, leaving no .tmp behind.
void atomic_write_text(const std::string& path, const std::string& content);

// Removes the temporary files that write_vtu, atomic_write_text or a
// checkpoint are writing now, if any: for a signal handler that ends the
// process at once (a second SIGINT), so that no .tmp survives.
// Async-signal-safe (unlink only).
void remove_pending_tmp() noexcept;

// Registers `tmp` as a temporary file being written, for
// remove_pending_tmp(), for its lifetime. Two can be registered at once
// (the step's thread and the frame thread); a third is not registered.
class PendingTmp {
 public:
  explicit PendingTmp(const std::string& tmp);
  ~PendingTmp();
  PendingTmp(const PendingTmp&) = delete;
  PendingTmp& operator=(const PendingTmp&) = delete;

 private:
  int slot_ = -1;
};

}  // namespace impact
