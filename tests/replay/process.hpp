#pragma once
/// A child process for cross-process tests: posix_spawn with stdout/stderr to files, stopped
/// by its own pid (signal, then SIGKILL after a grace period) and always reaped.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace orchard::testing {

class ChildProcess {
 public:
  /// Starts argv[0] with `args`; output goes to `log_path` (stdout and stderr).
  ChildProcess(std::vector<std::string> args, const std::string& log_path);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  /// Sends `sig`, waits up to `grace` for the exit, then SIGKILL. Returns the exit status
  /// (128 + signal when killed by one), -1 if it was not running.
  int stop(int sig, std::chrono::milliseconds grace = std::chrono::milliseconds(3000));
  /// Waits for the exit (up to `timeout`); exit status, or -1 on timeout.
  int wait(std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
};

/// Runs a command to completion (at most `timeout`), output to `log_path`; exit status.
int run_command(std::vector<std::string> args, const std::string& log_path,
                std::chrono::milliseconds timeout);

/// The whole text of a file ("" if absent).
std::string read_text(const std::string& path);

}  // namespace orchard::testing
