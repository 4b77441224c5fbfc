// Child processes started without a shell: posix_spawn with an argument
// vector, so that nothing in an argument (a path, a scene value) is ever
// read as a command. Used by the study (its runs are `impact run` child
// processes; its charts are drawn by /usr/bin/python3) and by
// `impact run --plot`.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace impact {

// Debian's interpreter: the python3 on PATH may be another one that cannot
// see python3-matplotlib.
inline constexpr const char* kSystemPython = "/usr/bin/python3";

struct SpawnOptions {
  // Not empty: the child's stdout and stderr go to this file (truncated).
  std::string output_file;
  // The child leads a process group of its own: a Ctrl-C at the terminal
  // reaches the parent only, which passes it on once (a second signal
  // would end an `impact run` at once, without its summary).
  bool own_process_group = false;
};

// Starts args[0] (a path, not searched on PATH) with `args` as its argv.
// Returns the child's pid, or -1 with `error` saying why.
pid_t spawn_process(const std::vector<std::string>& args, const SpawnOptions& options,
                    std::string& error);

// How a child ended.
struct ProcessExit {
  bool exited = false;  // true: `status` is its exit status; false: killed by `signal`
  int status = -1;
  int signal = 0;
  std::string error;  // waitpid failed (the child is lost): why
  bool ok() const { return error.empty() && exited && status == 0; }
  // "exited with status 2", "was killed by signal 9", or the waitpid error.
  std::string describe() const;
};

// Waits for `pid` (retrying on EINTR).
ProcessExit wait_process(pid_t pid);

// Without waiting: true and `exit` filled when `pid` has ended.
bool poll_process(pid_t pid, ProcessExit& exit);

// spawn_process then wait_process; `error` of the ProcessExit says when the
// child could not be started.
ProcessExit run_process(const std::vector<std::string>& args, const SpawnOptions& options = {});

}  // namespace impact
