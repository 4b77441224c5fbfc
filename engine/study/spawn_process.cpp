#include "study/spawn_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace impact {
namespace {

ProcessExit from_status(int status) {
  ProcessExit e;
  e.exited = WIFEXITED(status);
  if (e.exited)
    e.status = WEXITSTATUS(status);
  else if (WIFSIGNALED(status))
    e.signal = WTERMSIG(status);
  return e;
}

}  // namespace

std::string ProcessExit::describe() const {
  if (!error.empty()) return error;
  if (exited) return "exited with status " + std::to_string(status);
  return "was killed by signal " + std::to_string(signal);
}

pid_t spawn_process(const std::vector<std::string>& args, const SpawnOptions& options,
                    std::string& error) {
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&actions);
  posix_spawnattr_init(&attr);
  if (!options.output_file.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, options.output_file.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  if (options.own_process_group) {
    posix_spawnattr_setpgroup(&attr, 0);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  }
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    error = "cannot start " + args.front() + ": " + std::strerror(rc);
    return -1;
  }
  return pid;
}

ProcessExit wait_process(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) {
      ProcessExit e;
      e.error = std::string("lost the child process: ") + std::strerror(errno);
      return e;
    }
  return from_status(status);
}

bool poll_process(pid_t pid, ProcessExit& exit) {
  int status = 0;
  const pid_t r = waitpid(pid, &status, WNOHANG);
  if (r == 0) return false;
  if (r < 0) {
    if (errno == EINTR) return false;
    exit = ProcessExit{};
    exit.error = std::string("lost the child process: ") + std::strerror(errno);
    return true;
  }
  exit = from_status(status);
  return true;
}

ProcessExit run_process(const std::vector<std::string>& args, const SpawnOptions& options) {
  std::string error;
  const pid_t pid = spawn_process(args, options, error);
  if (pid < 0) {
    ProcessExit e;
    e.error = error;
    return e;
  }
  return wait_process(pid);
}

}  // namespace impact
