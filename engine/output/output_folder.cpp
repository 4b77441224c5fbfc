#include "output/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string_view>
#include <system_error>

#include "output/frame_writer.hpp"

namespace impact {
namespace {

namespace fs = std::filesystem;

bool is_body_name(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

bool ends_with(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

// `name` without a trailing ".tmp" (a file being written when a run died).
std::string_view final_name(std::string_view name) {
  return ends_with(name, ".tmp") ? name.substr(0, name.size() - 4) : name;
}

bool is_top_output(std::string_view name) {
  const std::string_view n = final_name(name);
  if (n == "history.csv" || n == "summary.json" || n == "history.png" || n == "checkpoint.bin")
    return true;
  // checkpoint_RRRR.bin: a rank's, on MPI ranks (issue 17).
  if (n.size() == 19 && n.substr(0, 11) == "checkpoint_" && ends_with(n, ".bin") &&
      std::all_of(n.begin() + 11, n.begin() + 15, [](char c) { return c >= '0' && c <= '9'; }))
    return true;
  return ends_with(n, ".pvd") && is_body_name(n.substr(0, n.size() - 4));
}

bool all_digits(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// NAME_NNNNNN.vtu; on MPI ranks (issue 17) NAME_NNNNNN.pvtu and its
// pieces NAME_NNNNNN_RRRR.vtu.
bool is_frame(std::string_view name) {
  std::string_view n = final_name(name);
  if (ends_with(n, ".pvtu")) {
    n.remove_suffix(5);
  } else if (ends_with(n, ".vtu")) {
    n.remove_suffix(4);
    if (n.size() > 5 && n[n.size() - 5] == '_' && all_digits(n.substr(n.size() - 4)) &&
        n.size() >= 13 && n[n.size() - 12] == '_' && all_digits(n.substr(n.size() - 11, 6)))
      n.remove_suffix(5);  // a piece: the frame it is of
  } else {
    return false;
  }
  if (n.size() < 8 || n[n.size() - 7] != '_') return false;
  const std::string_view digits = n.substr(n.size() - 6);
  return std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
         is_body_name(n.substr(0, n.size() - 7));
}

void remove_matching(const fs::path& folder, bool (*matches)(std::string_view)) {
  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  if (ec) throw OutputError("cannot list " + folder.string() + ": " + ec.message());
  for (const fs::directory_entry& e : it) {
    if (!e.is_regular_file(ec) || e.is_symlink(ec)) continue;
    if (!matches(e.path().filename().string())) continue;
    if (!fs::remove(e.path(), ec) && ec)
      throw OutputError("cannot remove " + e.path().string() +
                        ", an output of an earlier run: " + ec.message());
  }
}

}  // namespace

OutputFolderLock::OutputFolderLock(const std::string& dir)
    : path_((fs::path(dir) / ".impact.lock").string()) {
  // A run that releases the lock removes the file: a run that opened it just
  // before finds, once it holds the lock, that the path is no longer its
  // file, and tries again on the new one.
  for (int attempt = 0; attempt < 100; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw OutputError("cannot create the lock " + path_ + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      char pid[32] = {};
      const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
      ::close(fd_);
      fd_ = -1;
      if (err == EWOULDBLOCK)
        throw OutputError(dir + " is in use by another impact run (pid " +
                          (n > 0 ? std::string(pid, static_cast<std::size_t>(n)) : "unknown") +
                          ", lock " + path_ + "): give another --out or output.dir");
      throw OutputError("cannot lock " + path_ + ": " + std::strerror(err));
    }
    struct stat held {
    }, named{};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
      // The pid is only for the message of a refused run: a failure to
      // write it is not an error.
      const std::string pid = std::to_string(::getpid());
      if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, pid.data(), pid.size(), 0);
      return;
    }
    ::close(fd_);
    fd_ = -1;
  }
  throw OutputError("cannot lock " + path_ + ": it keeps being replaced");
}

OutputFolderLock::~OutputFolderLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
}

void remove_stale_outputs(const std::string& dir) {
  remove_matching(fs::path(dir), is_top_output);
  remove_matching(fs::path(dir) / "frames", is_frame);
}

}  // namespace impact
