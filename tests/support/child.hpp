#pragma once
/// One child process for a test, in a process group of its own: the mission's ProcessGroup
/// (tools/mission/process_group.hpp, the project's one process guard) holding a single child.
/// Going out of scope stops it and everything it started, so a test leaves nothing running.

#include <sys/types.h>

#include <chrono>
#include <csignal>
#include <string>
#include <vector>

#include "tools/mission/process_group.hpp"

namespace orchard::test_support {

class Child {
 public:
  /// Starts argv[0] (a path) with stdout and stderr to `log_path`; started() says whether it
  /// could. `ignore_sigint` false for children stopped with SIGINT (record.sh, lcm-logger).
  Child(std::vector<std::string> argv, const std::string& log_path, bool ignore_sigint = true);
  ~Child() = default;  ///< the ProcessGroup stops the child and its group

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  /// True while the child has not exited.
  bool running();
  /// `first_signal` to the group, SIGKILL after `grace`, SIGKILL to leftovers. The exit code
  /// (128 + signal when killed), -1 if it never started. Idempotent.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(3000),
           int first_signal = SIGTERM);
  /// Waits up to `timeout` for the exit: the exit code (128 + signal), -1 on timeout.
  int wait(std::chrono::milliseconds timeout);
  /// True when no process of the child's group exists any more.
  bool group_gone() const;

 private:
  mission::ProcessGroup group_;
  pid_t pid_ = -1;
};

/// Exit code as a shell reports it: the code, 128 + signal, -1 while running.
int exit_status(const mission::ChildExit& e);

/// Runs a command to completion (at most `timeout`, then killed), output to `log_path`; its
/// exit status (-1 when it could not start or timed out).
int run_command(std::vector<std::string> argv, const std::string& log_path,
                std::chrono::milliseconds timeout);

}  // namespace orchard::test_support
