// The checkpoint file (README "Restart"): DIR/checkpoint.bin, the latest
// one only. Written to checkpoint.bin.tmp, flushed to the disk (fsync) and
// renamed over the previous one, so that a run killed while writing keeps
// the previous checkpoint whole; read back through a ByteSource that checks
// every read against the file's size.
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include "model/checkpoint_io.hpp"
#include "output/frame_writer.hpp"

namespace impact {

// The checkpoint's name in an output folder.
std::string checkpoint_path(const std::string& dir);
// On MPI ranks (issue 17): rank `rank`'s, DIR/checkpoint_RRRR.bin.
std::string checkpoint_path(const std::string& dir, int rank);

// Writes `path` through the temporary name; commit() flushes, syncs and
// renames. Throws OutputError naming the path on any failure (a full disk),
// leaving no .tmp behind. Destroyed without commit(): the .tmp is removed.
class CheckpointFileSink : public ByteSink {
 public:
  explicit CheckpointFileSink(std::string path);
  ~CheckpointFileSink() override;
  void write(const void* data, std::size_t bytes) override;
  void commit();

 private:
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
  std::unique_ptr<PendingTmp> pending_;
};

// Reads `path`; throws CheckpointError when it cannot be opened.
class CheckpointFileSource : public ByteSource {
 public:
  explicit CheckpointFileSource(std::string path);
  ~CheckpointFileSource() override;
  void read(void* data, std::size_t bytes) override;
  std::uint64_t remaining() const override { return remaining_; }
  const std::string& name() const override { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint64_t remaining_ = 0;
};

}  // namespace impact
