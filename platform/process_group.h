#pragma once
// ProcessGroup: the robot processes a clock started (the simulator, the match
// runner, the lockstep driver). Each child is named, so a death can be
// reported as "blue1/engine (pid 4242) was killed by signal 9"; all are
// killed and reaped when the group goes, so nothing outlives a run.

#include <sys/types.h>

#include <string>
#include <vector>

namespace uchile::platform {

class ProcessGroup {
 public:
  ProcessGroup() = default;
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  /// Starts argv[0] with argv; `name` is how errors call it. With `log_file`,
  /// the child's stdout and stderr go there instead of this process's.
  /// Throws LockstepError on failure.
  void Spawn(const std::string& name, const std::vector<std::string>& argv, const std::string& log_file = "");
  /// Throws LockstepError naming the first child that has exited; with
  /// `allow_clean_exit` a child that exited with status 0 is fine.
  void Check(bool allow_clean_exit = false);
  /// Waits up to `timeout_ms` for every child to exit with status 0.
  void AwaitExit(int timeout_ms);
  bool empty() const { return children_.empty(); }

 private:
  struct Child {
    std::string name;
    pid_t pid;  // negative once reaped
  };
  std::vector<Child> children_;
};

}  // namespace uchile::platform
