#include "firmware_host/app/sim_clock_link.hpp"

#include <gtest/gtest.h>

namespace orchard::firmware {
namespace {

TEST(SimClockRefusal, OnlyTrafficThatStaysOnTheHost) {
  EXPECT_FALSE(sim_clock_refusal("udpm://239.255.76.67:7667?ttl=0").has_value());
  EXPECT_FALSE(sim_clock_refusal("udpm://239.255.76.67:7701?ttl=0&recv_buf_size=4000000").has_value());
  EXPECT_FALSE(sim_clock_refusal("udpm://239.255.76.67:7701?recv_buf_size=4000000&ttl=0").has_value());
  EXPECT_FALSE(sim_clock_refusal("memq://").has_value());
  // A URL that can reach other machines (the robot's network) is refused, with the reason.
  const auto ttl1 = sim_clock_refusal("udpm://239.255.76.67:7667?ttl=1");
  ASSERT_TRUE(ttl1.has_value());
  EXPECT_NE(ttl1->find("ttl=0"), std::string::npos) << *ttl1;
  EXPECT_TRUE(sim_clock_refusal("udpm://239.255.76.67:7667").has_value());
  EXPECT_TRUE(sim_clock_refusal("udpm://239.255.76.67:7667?ttl=10").has_value());
  EXPECT_TRUE(sim_clock_refusal("tcpq://10.0.0.2:7700").has_value());
  EXPECT_TRUE(sim_clock_refusal("").has_value());
}

}  // namespace
}  // namespace orchard::firmware
