#include "platform/process_group.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "platform/lockstep.h"

namespace uchile::platform {

ProcessGroup::~ProcessGroup() {
  for (auto& child : children_) {
    if (child.pid > 0) kill(child.pid, SIGKILL);
  }
  for (auto& child : children_) {
    if (child.pid > 0) waitpid(child.pid, nullptr, 0);
  }
}

void ProcessGroup::Spawn(const std::string& name, const std::vector<std::string>& argv,
                         const std::string& log_file) {
  std::vector<char*> args;
  for (const auto& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw LockstepError("cannot fork for " + name);
  if (pid == 0) {
    if (!log_file.empty()) {
      const int fd = open(log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
        close(fd);
      }
    }
    execv(args[0], args.data());
    std::fprintf(stderr, "cannot run %s\n", args[0]);
    _exit(127);
  }
  children_.push_back({name, pid});
}

void ProcessGroup::Check(bool allow_clean_exit) {
  for (auto& child : children_) {
    if (child.pid <= 0) continue;
    int status = 0;
    if (waitpid(child.pid, &status, WNOHANG) != child.pid) continue;
    const pid_t pid = child.pid;
    child.pid = -pid;
    if (allow_clean_exit && WIFEXITED(status) && WEXITSTATUS(status) == 0) continue;
    const std::string how = WIFSIGNALED(status) ? "was killed by signal " + std::to_string(WTERMSIG(status))
                                                : "exited with status " + std::to_string(WEXITSTATUS(status));
    throw LockstepError(child.name + " (pid " + std::to_string(pid) + ") " + how);
  }
}

void ProcessGroup::AwaitExit(int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (std::any_of(children_.begin(), children_.end(), [](const Child& c) { return c.pid > 0; })) {
    Check(/*allow_clean_exit=*/true);
    if (std::chrono::steady_clock::now() > deadline) {
      throw LockstepError("processes did not exit within " + std::to_string(timeout_ms) +
                          " ms of the end of the run");
    }
    usleep(2000);
  }
}

}  // namespace uchile::platform
