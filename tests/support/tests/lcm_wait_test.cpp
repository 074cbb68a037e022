// LCM waits over loopback multicast (port 7871, under the machine-wide LCM test lock).
#include "tests/support/lcm_wait.hpp"

#include <gtest/gtest.h>
#include <orchard/control_request_t.hpp>

#include <thread>

namespace orchard::test_support {
namespace {

using namespace std::chrono_literals;
const std::string kUrl = lcm_url(7871);

orchard::control_request_t request(int64_t id) {
  orchard::control_request_t r{};
  r.command = orchard::control_request_t::CMD_START;
  r.path_id = id;
  return r;
}

TEST(LcmWait, LatestWaitsForTheConditionAndCounts) {
  LcmListener rx(kUrl), tx(kUrl);
  ASSERT_TRUE(rx.good() && tx.good());
  rx.count_channel("TEST_SUPPORT_REQ");
  std::vector<int64_t> ids;
  Latest<orchard::control_request_t> latest(
      rx, "TEST_SUPPORT_REQ", [&ids](const orchard::control_request_t& m) { ids.push_back(m.path_id); });
  EXPECT_FALSE(latest.wait(50ms));  // nothing sent yet
  std::thread sender([&] {
    for (int64_t i = 1; i <= 5; ++i) {
      tx.publish("TEST_SUPPORT_REQ", request(i));
      std::this_thread::sleep_for(20ms);
    }
  });
  EXPECT_TRUE(latest.wait([](const auto& m) { return m.path_id == 5; }, 5s));
  sender.join();
  EXPECT_EQ(latest.value().path_id, 5);
  EXPECT_EQ(latest.count(), 5);
  EXPECT_EQ(rx.count("TEST_SUPPORT_REQ"), 5);
  EXPECT_EQ(rx.count("OTHER"), 0);
  const std::vector<int64_t> expected = {1, 2, 3, 4, 5};
  EXPECT_EQ(ids, expected);  // loopback keeps the order
}

TEST(LcmWait, TimesOutWhenTheConditionNeverHolds) {
  LcmListener rx(kUrl), tx(kUrl);
  Latest<orchard::control_request_t> latest(rx, "TEST_SUPPORT_REQ2");
  tx.publish("TEST_SUPPORT_REQ2", request(1));
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(latest.wait([](const auto& m) { return m.path_id == 2; }, 300ms));
  EXPECT_GE(std::chrono::steady_clock::now() - t0, 300ms);
  EXPECT_TRUE(latest.wait(2s));  // the one message did arrive
}

TEST(LcmWait, OneShotWaitForMessage) {
  LcmListener tx(kUrl);
  std::atomic<bool> stop{false};
  std::thread sender([&] {
    for (int64_t i = 0; !stop; ++i) {
      tx.publish("TEST_SUPPORT_REQ3", request(i));
      std::this_thread::sleep_for(10ms);
    }
  });
  const auto m = wait_for_message<orchard::control_request_t>(
      kUrl, "TEST_SUPPORT_REQ3", 5s, [](const auto& r) { return r.path_id >= 3; });
  const auto none =
      wait_for_message<orchard::control_request_t>(kUrl, "TEST_SUPPORT_SILENT", 100ms);
  stop = true;
  sender.join();
  ASSERT_TRUE(m.has_value());
  EXPECT_GE(m->path_id, 3);
  EXPECT_FALSE(none.has_value());
}

}  // namespace
}  // namespace orchard::test_support
