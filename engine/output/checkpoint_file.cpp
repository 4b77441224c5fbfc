#include "output/checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace impact {
namespace {

namespace fs = std::filesystem;

std::string errno_text() { return std::strerror(errno); }

}  // namespace

std::string checkpoint_path(const std::string& dir) {
  return (fs::path(dir) / "checkpoint.bin").string();
}

std::string checkpoint_path(const std::string& dir, int rank) {
  char name[32];
  std::snprintf(name, sizeof name, "checkpoint_%04d.bin", rank);
  return (fs::path(dir) / name).string();
}

CheckpointFileSink::CheckpointFileSink(std::string path)
    : path_(std::move(path)), tmp_(path_ + ".tmp") {
  pending_ = std::make_unique<PendingTmp>(tmp_);
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (!file_) throw OutputError(path_ + ": cannot open " + tmp_ + ": " + errno_text());
}

CheckpointFileSink::~CheckpointFileSink() {
  if (file_) {
    std::fclose(file_);
    ::unlink(tmp_.c_str());
  }
}

void CheckpointFileSink::write(const void* data, std::size_t bytes) {
  if (std::fwrite(data, 1, bytes, file_) != bytes)
    throw OutputError(path_ + ": cannot write " + tmp_ + ": " + errno_text());
}

void CheckpointFileSink::commit() {
  // The data on the disk before the name points at it (a crash after the
  // rename finds a whole file), then the folder's entry.
  if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0)
    throw OutputError(path_ + ": cannot write " + tmp_ + ": " + errno_text());
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) {
    const std::string why = errno_text();
    ::unlink(tmp_.c_str());
    throw OutputError(path_ + ": cannot write " + tmp_ + ": " + why);
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const std::string why = errno_text();
    ::unlink(tmp_.c_str());
    throw OutputError(path_ + ": cannot rename " + tmp_ + " onto it: " + why);
  }
  const std::string folder = fs::path(path_).parent_path().string();
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

CheckpointFileSource::CheckpointFileSource(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  if (!fs::is_regular_file(path_, ec))
    throw CheckpointError(path_ + ": no checkpoint there (a run writes one when the scene sets "
                                  "output.checkpoint_interval)");
  file_ = std::fopen(path_.c_str(), "rb");
  if (!file_) throw CheckpointError(path_ + ": cannot open: " + errno_text());
  remaining_ = fs::file_size(path_, ec);
  if (ec) throw CheckpointError(path_ + ": cannot read its size: " + ec.message());
}

CheckpointFileSource::~CheckpointFileSource() {
  if (file_) std::fclose(file_);
}

void CheckpointFileSource::read(void* data, std::size_t bytes) {
  if (bytes > remaining_ || std::fread(data, 1, bytes, file_) != bytes)
    fail("truncated (the file ends inside the state)");
  remaining_ -= bytes;
}

}  // namespace impact
