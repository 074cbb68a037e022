#include "common/stop_signals.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>

namespace {

std::atomic<int> g_last_signal{0};
void record(int sig) { g_last_signal.store(sig); }

struct sigaction current(int sig) {
  struct sigaction now {};
  sigaction(sig, nullptr, &now);
  return now;
}

}  // namespace

// The kernel's view of the dispositions (sigaction queried back), and the handler really runs
// on SIGINT and SIGTERM raised in this process; SIGPIPE raised is ignored (the test survives).
TEST(StopSignals, IntAndTermCallTheHandlerPipeIsIgnored) {
  const struct sigaction before_int = current(SIGINT), before_term = current(SIGTERM),
                         before_pipe = current(SIGPIPE);
  orchard::common::install_stop_signals(record);
  EXPECT_EQ(current(SIGINT).sa_handler, record);
  EXPECT_EQ(current(SIGTERM).sa_handler, record);
  EXPECT_EQ(current(SIGINT).sa_flags & SA_RESTART, 0);
  EXPECT_EQ(current(SIGPIPE).sa_handler, SIG_IGN);
  ASSERT_EQ(raise(SIGTERM), 0);
  EXPECT_EQ(g_last_signal.load(), SIGTERM);
  ASSERT_EQ(raise(SIGINT), 0);
  EXPECT_EQ(g_last_signal.load(), SIGINT);
  ASSERT_EQ(raise(SIGPIPE), 0);
  EXPECT_EQ(g_last_signal.load(), SIGINT);
  sigaction(SIGINT, &before_int, nullptr);
  sigaction(SIGTERM, &before_term, nullptr);
  sigaction(SIGPIPE, &before_pipe, nullptr);
}
