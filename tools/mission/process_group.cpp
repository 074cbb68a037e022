#include "tools/mission/process_group.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace orchard::mission {
namespace {

ChildExit from_status(int status) {
  ChildExit e;
  e.exited = true;
  if (WIFEXITED(status)) e.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) e.signal = WTERMSIG(status);
  return e;
}

}  // namespace

std::string describe(const ChildExit& e) {
  if (!e.exited) return "running";
  if (e.signal != 0) return "signal " + std::to_string(e.signal);
  return "exit " + std::to_string(e.exit_code);
}

ProcessGroup::~ProcessGroup() { stop_all(std::chrono::milliseconds(2000)); }

pid_t ProcessGroup::start(const ChildSpec& spec) {
  if (spec.argv.empty()) throw std::invalid_argument(spec.name + ": empty command line");
  if (access(spec.argv[0].c_str(), X_OK) != 0) {
    throw std::runtime_error(spec.name + ": " + spec.argv[0] + " is not executable: " +
                             std::strerror(errno));
  }
  std::vector<char*> args;
  for (const std::string& a : spec.argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int log_fd = -1;
  if (!spec.log_path.empty()) {
    log_fd = open(spec.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log_fd < 0) {
      throw std::runtime_error(spec.name + ": cannot open log " + spec.log_path + ": " +
                               std::strerror(errno));
    }
  }
  const pid_t parent = getpid();
  const int null_fd = open("/dev/null", O_RDONLY | O_CLOEXEC);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(spec.name + ": fork failed: " + std::strerror(errno));
  if (pid == 0) {
    // Die with the runner, even when it is SIGKILLed and cannot stop us: the kernel sends
    // SIGTERM when the forking thread ends (the controller then commands zero and exits, the
    // simulator stops). If the runner died between fork() and prctl(), we were re-parented
    // already and the signal will never come: leave now.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(128 + SIGTERM);
    setpgid(0, 0);  // own group: a terminal Ctrl-C reaches the runner, which stops us in order
    if (spec.ignore_sigint) signal(SIGINT, SIG_IGN);
    if (null_fd >= 0) dup2(null_fd, STDIN_FILENO);
    if (log_fd >= 0) {
      dup2(log_fd, STDOUT_FILENO);
      dup2(log_fd, STDERR_FILENO);
    }
    execv(args[0], args.data());
    _exit(127);
  }
  setpgid(pid, pid);
  if (log_fd >= 0) close(log_fd);
  if (null_fd >= 0) close(null_fd);
  children_.push_back({pid, spec.name, std::nullopt});
  return pid;
}

ProcessGroup::Child* ProcessGroup::find(pid_t pid) {
  for (Child& c : children_) {
    if (c.pid == pid) return &c;
  }
  return nullptr;
}

const ProcessGroup::Child* ProcessGroup::find(pid_t pid) const {
  for (const Child& c : children_) {
    if (c.pid == pid) return &c;
  }
  return nullptr;
}

std::string ProcessGroup::name_of(pid_t pid) const {
  const Child* c = find(pid);
  return c ? c->name : "pid " + std::to_string(pid);
}

ChildExit ProcessGroup::poll(pid_t pid) {
  Child* c = find(pid);
  if (!c) throw std::invalid_argument("pid " + std::to_string(pid) + " is not a child");
  if (c->exit) return *c->exit;
  int status = 0;
  const pid_t r = waitpid(pid, &status, WNOHANG);
  if (r == pid) c->exit = from_status(status);
  return c->exit.value_or(ChildExit{});
}

std::optional<ChildExit> ProcessGroup::wait(pid_t pid, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  do {
    const ChildExit e = poll(pid);
    if (e.exited) return e;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  } while (std::chrono::steady_clock::now() < end);
  return std::nullopt;
}

ChildExit ProcessGroup::stop(pid_t pid, std::chrono::milliseconds grace, int first_signal) {
  ChildExit e = poll(pid);
  if (!e.exited) {
    kill(-pid, first_signal);
    if (auto done = wait(pid, grace)) {
      e = *done;
    } else {
      kill(-pid, SIGKILL);
      e = wait(pid, std::chrono::milliseconds(2000)).value_or(ChildExit{});
    }
  }
  // The group id stays reserved while any member lives, so this reaches only its leftovers.
  if (!group_gone(pid)) kill(-pid, SIGKILL);
  return e;
}

bool ProcessGroup::group_gone(pid_t pid) { return kill(-pid, 0) != 0 && errno == ESRCH; }

void ProcessGroup::stop_all(std::chrono::milliseconds grace) {
  for (auto it = children_.rbegin(); it != children_.rend(); ++it) stop(it->pid, grace);
}

}  // namespace orchard::mission
