#pragma once
/// Child processes in process groups of their own: output to a log file, stdin from /dev/null,
/// all stopped (SIGTERM, then SIGKILL after a grace period, then SIGKILL to whatever the child
/// left in its group) when the ProcessGroup ends. The one process guard of the project: the
/// mission runner starts its children with it, and tests/support wraps it for the tests.
/// Children also die with the runner when it is killed outright (SIGKILL, OOM): each asks the
/// kernel for SIGTERM on its parent's death (PR_SET_PDEATHSIG), so nothing is left driving.
/// start() must be called from a thread that lives as long as the children (the main thread):
/// the signal follows the forking thread, not the process.

#include <sys/types.h>

#include <chrono>
#include <csignal>
#include <optional>
#include <string>
#include <vector>

namespace orchard::mission {

struct ChildSpec {
  std::string name;               ///< for messages, e.g. "orchard-controller"
  std::vector<std::string> argv;  ///< argv[0] is the executable path
  std::string log_path;           ///< stdout and stderr go here ("" = inherit)
  /// The child ignores SIGINT (a terminal Ctrl-C reaches the runner, which stops children in
  /// order). False for children stopped with SIGINT on purpose (lcm-logger, record.sh).
  bool ignore_sigint = true;
};

struct ChildExit {
  bool exited = false;   ///< false: still running
  int exit_code = -1;    ///< when exited normally
  int signal = 0;        ///< when killed by a signal
};

class ProcessGroup {
 public:
  ProcessGroup() = default;
  ~ProcessGroup();  ///< stops every child still running
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  /// Starts a child; throws std::runtime_error naming the executable when it cannot.
  pid_t start(const ChildSpec& spec);
  /// Non-blocking status of a child started here.
  ChildExit poll(pid_t pid);
  /// Waits up to `timeout` for the child to exit; nullopt on timeout.
  std::optional<ChildExit> wait(pid_t pid, std::chrono::milliseconds timeout);
  /// `first_signal` (SIGTERM) to the child's group, then SIGKILL after `grace`; then SIGKILL to
  /// anything the child left behind in its group. Returns how the child ended.
  ChildExit stop(pid_t pid, std::chrono::milliseconds grace = std::chrono::milliseconds(3000),
                 int first_signal = SIGTERM);
  /// Stops every child, newest first.
  void stop_all(std::chrono::milliseconds grace = std::chrono::milliseconds(3000));
  /// True when no process of the child's group exists any more.
  static bool group_gone(pid_t pid);
  /// Name of a child for messages.
  std::string name_of(pid_t pid) const;

 private:
  struct Child {
    pid_t pid;
    std::string name;
    std::optional<ChildExit> exit;
  };
  Child* find(pid_t pid);
  const Child* find(pid_t pid) const;
  std::vector<Child> children_;
};

/// Human-readable description of how a child ended ("exit 0", "signal 9", "running").
std::string describe(const ChildExit& e);

}  // namespace orchard::mission
