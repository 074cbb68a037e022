#include "tools/mission/process_group.hpp"
#include "tests/support/test_dir.hpp"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <set>

#include <fstream>
#include <sstream>
#include <thread>

namespace orchard::mission {
namespace {

TEST(ProcessGroup, CapturesOutputAndExitCode) {
  const test_support::TestDir test_dir;
  ProcessGroup group;
  const std::string log = test_dir.file("echo.log");
  const pid_t pid = group.start({"sh", {"/bin/sh", "-c", "echo hello; exit 3"}, log});
  const auto e = group.wait(pid, std::chrono::milliseconds(5000));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->exit_code, 3);
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "hello\n");
}

TEST(ProcessGroup, StopTerminatesTheChildAndItsChildren) {
  ProcessGroup group;
  // A shell that ignores SIGTERM with a grandchild: needs the SIGKILL fallback on the group.
  const pid_t pid = group.start({"sh", {"/bin/sh", "-c", "trap '' TERM; sleep 60 & wait"}, ""});
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const ChildExit e = group.stop(pid, std::chrono::milliseconds(300));
  EXPECT_TRUE(e.exited);
  EXPECT_EQ(e.signal, SIGKILL);
  // The orphaned grandchild is reaped by init shortly after it dies.
  bool group_gone = false;
  for (int i = 0; i < 100 && !group_gone; ++i) {
    group_gone = kill(-pid, 0) != 0;
    if (!group_gone) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(group_gone) << "a process of the group survived";
}

// The probe: after SIGKILL of orchard-mission its children were re-parented to PID 1
// and the simulated robot kept driving. A runner process starts three long-lived children and
// is SIGKILLed; every child must end (by SIGTERM, so the controller can command zero) within
// two seconds. This test process is a subreaper, so the orphans come back to it to be reaped.
TEST(ProcessGroup, ChildrenDieWithAKilledRunner) {
  ASSERT_EQ(prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  int fds[2];
  ASSERT_EQ(pipe2(fds, O_CLOEXEC), 0);  // the children must not hold the write end
  const pid_t runner = fork();
  ASSERT_GE(runner, 0);
  if (runner == 0) {
    close(fds[0]);
    ProcessGroup group;
    for (int i = 0; i < 3; ++i) {
      const pid_t pid = group.start({"sleep", {"/bin/sleep", "60"}, ""});
      if (write(fds[1], &pid, sizeof pid) != sizeof pid) _exit(1);
    }
    close(fds[1]);
    pause();
    _exit(0);
  }
  close(fds[1]);
  std::set<pid_t> children;
  pid_t pid = 0;
  while (read(fds[0], &pid, sizeof pid) == sizeof pid) children.insert(pid);
  close(fds[0]);
  ASSERT_EQ(children.size(), 3u);
  for (pid_t c : children) EXPECT_EQ(kill(c, 0), 0) << "child " << c << " not running";
  ASSERT_EQ(kill(runner, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(runner, &status, 0), runner);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  std::set<pid_t> reaped;
  while (reaped.size() < children.size() && std::chrono::steady_clock::now() < deadline) {
    const pid_t r = waitpid(-1, &status, WNOHANG);
    if (r > 0) {
      EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "child " << r;
      reaped.insert(r);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  EXPECT_EQ(reaped, children) << "children survived the runner";
  for (pid_t c : children) {
    if (!reaped.count(c)) kill(c, SIGKILL);
  }
}

TEST(ProcessGroup, RefusesMissingExecutables) {
  ProcessGroup group;
  EXPECT_THROW(group.start({"nope", {"/nonexistent/bin"}, ""}), std::runtime_error);
  EXPECT_EQ(describe(ChildExit{}), "running");
}

}  // namespace
}  // namespace orchard::mission
