// Every orchard message round-trips through LCM: encode/decode, memq://, and udpm on loopback
// with a unique port per test so parallel tests never hear each other.
#include <gtest/gtest.h>
#include <unistd.h>

#include <lcm/lcm-cpp.hpp>
#include <vector>

#include "sample_messages.hpp"

namespace orchard {
namespace {

template <class Msg>
std::vector<uint8_t> encode(const Msg& m) {
  std::vector<uint8_t> buf(m.getEncodedSize());
  EXPECT_EQ(m.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return buf;
}

template <class Msg>
class RoundTrip : public ::testing::Test {};

using AllMessages =
    ::testing::Types<gnss_fix_t, chassis_state_t, drive_cmd_t, robot_pose_t, path_t, tracking_t,
                     controller_status_t, control_request_t, plan_request_t, planner_status_t,
                     grid_map_t, point_cloud_t, mapper_status_t, sim_clock_t,
                     sim_clock_ack_t, path_chunk_t, path_request_t>;
TYPED_TEST_SUITE(RoundTrip, AllMessages);

template <class Msg>
struct Receiver {
  int count = 0;
  std::vector<uint8_t> bytes;
  void on(const lcm::ReceiveBuffer*, const std::string&, const Msg* m) {
    ++count;
    bytes = encode(*m);
  }
};

template <class Msg>
void publish_and_receive(const std::string& url) {
  lcm::LCM lcm(url);
  ASSERT_TRUE(lcm.good()) << url;
  Receiver<Msg> rx;
  lcm.subscribe("ROUNDTRIP", &Receiver<Msg>::on, &rx);
  const Msg sent = test::sample(Msg{});
  const auto expected = encode(sent);
  for (int attempt = 0; attempt < 20 && rx.count == 0; ++attempt) {
    ASSERT_EQ(lcm.publish("ROUNDTRIP", &sent), 0);
    lcm.handleTimeout(100);
  }
  ASSERT_EQ(rx.count, 1) << url;
  EXPECT_EQ(rx.bytes, expected) << url;
}

TYPED_TEST(RoundTrip, EncodeDecodeIsLossless) {
  const TypeParam sent = test::sample(TypeParam{});
  const auto buf = encode(sent);
  TypeParam got;
  ASSERT_EQ(got.decode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  EXPECT_EQ(encode(got), buf);
  EXPECT_EQ(got.utime, sent.utime);
  // A truncated buffer is refused, not misread.
  EXPECT_LT(got.decode(buf.data(), 0, static_cast<int>(buf.size()) - 1), 0);
}

TYPED_TEST(RoundTrip, Memq) { publish_and_receive<TypeParam>("memq://"); }

TYPED_TEST(RoundTrip, UdpmLoopback) {
  // Port from the PID and the type's fingerprint: unique across parallel ctest processes.
  const int port = 20000 + static_cast<int>((getpid() * 31 +
                   static_cast<uint64_t>(TypeParam::getHash())) % 20000);
  publish_and_receive<TypeParam>("udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0");
}

}  // namespace
}  // namespace orchard
