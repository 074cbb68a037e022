#include "tests/support/child.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "tests/support/test_dir.hpp"

namespace orchard::test_support {
namespace {

using namespace std::chrono_literals;

TEST(Child, ExitCodeAndOutput) {
  const TestDir d;
  Child c({"/bin/sh", "-c", "echo out; echo err >&2; exit 4"}, d.file("log"));
  ASSERT_TRUE(c.started());
  EXPECT_EQ(c.wait(5s), 4);
  EXPECT_EQ(read_text(d / "log"), "out\nerr\n");
  EXPECT_FALSE(c.running());
}

TEST(Child, StdinIsEmpty) {
  const TestDir d;
  // `cat` ends at once on /dev/null; on an inherited terminal it would block.
  EXPECT_EQ(run_command({"/bin/cat"}, d.file("log"), 5s), 0);
  EXPECT_EQ(read_text(d / "log"), "");
}

TEST(Child, GoingOutOfScopeStopsTheWholeGroup) {
  const TestDir d;
  pid_t pid = -1;
  {
    // A leader ignoring SIGTERM with a grandchild: only the group SIGKILL ends both.
    Child c({"/bin/sh", "-c", "trap '' TERM; sleep 60 & wait"}, d.file("log"));
    ASSERT_TRUE(c.started());
    pid = c.pid();
    std::this_thread::sleep_for(200ms);
    EXPECT_TRUE(c.running());
  }
  bool gone = false;
  for (int i = 0; i < 200 && !gone; ++i) {
    gone = mission::ProcessGroup::group_gone(pid);
    if (!gone) std::this_thread::sleep_for(20ms);
  }
  EXPECT_TRUE(gone) << "a process of group " << pid << " survived";
}

TEST(Child, StopKillsWhatTheLeaderLeftBehind) {
  const TestDir d;
  // The leader exits at SIGTERM, its background child (ignoring TERM) stays in the group.
  Child c({"/bin/sh", "-c", "(trap '' TERM; sleep 60) & trap 'exit 0' TERM; wait"}, d.file("log"));
  ASSERT_TRUE(c.started());
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(c.stop(2s), 0);
  bool gone = false;
  for (int i = 0; i < 200 && !gone; ++i) {
    gone = c.group_gone();
    if (!gone) std::this_thread::sleep_for(20ms);
  }
  EXPECT_TRUE(gone);
}

TEST(Child, SigintReachesAChildThatAsksForIt) {
  const TestDir d;
  Child keeps({"/bin/sh", "-c", "trap 'exit 7' INT; sleep 60 & wait"}, d.file("a"), false);
  Child ignores({"/bin/sh", "-c", "sleep 60 & wait"}, d.file("b"));
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(keeps.stop(3s, SIGINT), 7);
  // The default child ignores SIGINT: only the SIGKILL after the grace ends it.
  EXPECT_EQ(ignores.stop(300ms, SIGINT), 128 + SIGKILL);
}

TEST(Child, MissingExecutableDoesNotStart) {
  const TestDir d;
  Child c({"/nonexistent/orchard-exe"}, d.file("log"));
  EXPECT_FALSE(c.started());
  EXPECT_EQ(c.stop(), -1);
  EXPECT_EQ(run_command({"/nonexistent/orchard-exe"}, d.file("log"), 1s), -1);
}

TEST(Child, RunCommandKillsAtTheTimeout) {
  const TestDir d;
  EXPECT_EQ(run_command({"/bin/sleep", "60"}, d.file("log"), 200ms), -1);
}

}  // namespace
}  // namespace orchard::test_support
