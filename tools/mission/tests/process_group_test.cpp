#include "tools/mission/process_group.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>
#include <sstream>
#include <thread>

namespace orchard::mission {
namespace {

TEST(ProcessGroup, CapturesOutputAndExitCode) {
  ProcessGroup group;
  const std::string log = testing::TempDir() + "/pg_echo.log";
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

TEST(ProcessGroup, RefusesMissingExecutables) {
  ProcessGroup group;
  EXPECT_THROW(group.start({"nope", {"/nonexistent/bin"}, ""}), std::runtime_error);
  EXPECT_EQ(describe(ChildExit{}), "running");
}

}  // namespace
}  // namespace orchard::mission
