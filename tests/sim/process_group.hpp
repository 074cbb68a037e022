#pragma once
/// A child process in a process group of its own, killed with its whole group when the guard
/// goes out of scope (tests must leave nothing running).

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace orchard::testing {

class ProcessGroup {
 public:
  /// Spawns argv[0] with stdout and stderr to `log_file`; started() tells whether it worked.
  ProcessGroup(const std::vector<std::string>& argv, const std::string& log_file);
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  /// True while the leader has not exited.
  bool running();
  /// SIGTERM to the group, then SIGKILL after `grace`; returns the leader's exit code
  /// (128 + signal when killed, -1 if never started). Idempotent.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(3000));
  /// True when no process of the group exists any more.
  bool group_gone() const;

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = -1;
};

}  // namespace orchard::testing
