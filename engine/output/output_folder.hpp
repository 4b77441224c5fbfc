// A run owns its output folder (README "Outputs"): a lock that refuses a
// second run into the same folder while one goes, and the removal of what
// earlier runs of impact wrote there, so that old frames, other bodies'
// .pvd files or an old summary.json never sit beside the new run's data.
#pragma once

#include <string>

namespace impact {

// Holds DIR/.impact.lock (flock, exclusive) for its lifetime; the kernel
// releases it when the process ends, however it ends. Throws OutputError
// when another run holds it (the message names its pid and the lock file)
// or when the file cannot be made. The file is removed when released.
class OutputFolderLock {
 public:
  explicit OutputFolderLock(const std::string& dir);
  ~OutputFolderLock();
  OutputFolderLock(const OutputFolderLock&) = delete;
  OutputFolderLock& operator=(const OutputFolderLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

// Removes, in DIR, the regular files that a run of impact writes and only
// those: history.csv, summary.json, history.png, checkpoint.bin, NAME.pvd, and in
// DIR/frames NAME_NNNNNN.vtu (six digits), each also with .tmp (NAME a body
// name: letters, digits, '_', '-'). Anything else, symbolic links and
// folders included, is left alone. Throws OutputError when one cannot be
// removed.
void remove_stale_outputs(const std::string& dir);

}  // namespace impact
