#include "tests/support/child.hpp"

#include <stdexcept>

namespace orchard::test_support {

int exit_status(const mission::ChildExit& e) {
  if (!e.exited) return -1;
  return e.signal != 0 ? 128 + e.signal : e.exit_code;
}

Child::Child(std::vector<std::string> argv, const std::string& log_path, bool ignore_sigint) {
  mission::ChildSpec spec;
  spec.name = argv.empty() ? std::string("(empty)") : argv.front();
  spec.argv = std::move(argv);
  spec.log_path = log_path;
  spec.ignore_sigint = ignore_sigint;
  try {
    pid_ = group_.start(spec);
  } catch (const std::exception&) {
    pid_ = -1;  // started() tells the test; the message is in what it asserts on
  }
}

bool Child::running() { return pid_ > 0 && !group_.poll(pid_).exited; }

int Child::stop(std::chrono::milliseconds grace, int first_signal) {
  if (pid_ <= 0) return -1;
  return exit_status(group_.stop(pid_, grace, first_signal));
}

int Child::wait(std::chrono::milliseconds timeout) {
  if (pid_ <= 0) return -1;
  const auto e = group_.wait(pid_, timeout);
  return e ? exit_status(*e) : -1;
}

bool Child::group_gone() const { return pid_ <= 0 || mission::ProcessGroup::group_gone(pid_); }

int run_command(std::vector<std::string> argv, const std::string& log_path,
                std::chrono::milliseconds timeout) {
  Child c(std::move(argv), log_path);
  if (!c.started()) return -1;
  const int status = c.wait(timeout);
  if (status < 0) c.stop(std::chrono::milliseconds(0), SIGKILL);
  return status;
}

}  // namespace orchard::test_support
