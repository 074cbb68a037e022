#include "firmware_host/drivers/can_transport.hpp"

#include <gtest/gtest.h>
#include <linux/can/error.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>
#include <thread>

#include "firmware_host/drivers/agilex_protocol.hpp"

namespace orchard::firmware {
namespace {

std::string temp_socket_path(const char* tag) {
  return "/tmp/orchard_can_test_" + std::to_string(::getpid()) + "_" + tag + ".sock";
}

/// The simulator side of the unix:PATH contract: bind + listen on SOCK_SEQPACKET.
int listen_at(const std::string& path) {
  ::unlink(path.c_str());
  const int fd = ::socket(AF_UNIX, SOCK_SEQPACKET, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, path.c_str(), sizeof(addr.sun_path) - 1);
  EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
  EXPECT_EQ(::listen(fd, 4), 0);
  return fd;
}

/// Reads until a frame arrives or `tries` timeouts pass (the client connects from read()).
std::optional<can_frame> read_some(CanTransport& t, int tries = 30) {
  for (int i = 0; i < tries; ++i) {
    if (auto f = t.read(50)) return f;
  }
  return std::nullopt;
}

/// A transport on one end of a socketpair(AF_UNIX, SOCK_SEQPACKET); the test is the chassis
/// on peer().
class CanTransportPair : public ::testing::Test {
 protected:
  struct Pair {
    int fd[2] = {-1, -1};
    Pair() {
      if (::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fd) != 0) fd[0] = fd[1] = -1;
    }
  };
  void SetUp() override { ASSERT_GE(pair_.fd[1], 0) << "socketpair: " << std::strerror(errno); }
  ~CanTransportPair() override {
    if (pair_.fd[1] >= 0) ::close(pair_.fd[1]);
  }
  int peer() const { return pair_.fd[1]; }

  Pair pair_;
  FdCanTransport t{pair_.fd[0], "pair"};
};

TEST_F(CanTransportPair, SocketpairCarriesFramesBothWays) {
  const can_frame cmd = encode_motion_command({0.5, 0.1, 0, 0});
  ASSERT_EQ(t.try_write(cmd), CanWriteStatus::kOk);
  can_frame got{};
  ASSERT_EQ(::recv(peer(), &got, sizeof(got), 0), static_cast<ssize_t>(sizeof(got)));
  EXPECT_EQ(std::memcmp(&got, &cmd, sizeof(cmd)), 0);

  const can_frame fb = encode_system_state({0, 1, 24.0, 0, 3});
  ASSERT_EQ(::send(peer(), &fb, sizeof(fb), 0), static_cast<ssize_t>(sizeof(fb)));
  const auto r = t.read(500);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->can_id, 0x211u);
  EXPECT_EQ(t.counters().frames_tx, 1);
  EXPECT_EQ(t.counters().frames_rx, 1);
}

TEST_F(CanTransportPair, RejectsWrongSizeAndBadDlc) {
  const char junk[5] = {1, 2, 3, 4, 5};
  ASSERT_EQ(::send(peer(), junk, sizeof(junk), 0), 5);
  EXPECT_FALSE(t.read(500).has_value());
  can_frame bad = encode_motion_state({});
  bad.can_dlc = 12;
  ASSERT_EQ(::send(peer(), &bad, sizeof(bad), 0), static_cast<ssize_t>(sizeof(bad)));
  EXPECT_FALSE(t.read(500).has_value());
  can_frame err{};
  err.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  err.can_dlc = 8;
  ASSERT_EQ(::send(peer(), &err, sizeof(err), 0), static_cast<ssize_t>(sizeof(err)));
  EXPECT_FALSE(t.read(500).has_value());
  EXPECT_EQ(t.counters().rx_rejected, 2);
  EXPECT_EQ(t.counters().error_frames, 1);
  EXPECT_EQ(t.counters().bus_off, 1);
  EXPECT_EQ(t.counters().frames_rx, 0);
}

TEST_F(CanTransportPair, WriteNeverBlocksWhenPeerStopsReading) {
  const can_frame cmd = encode_motion_command({});
  bool saw_would_block = false;
  for (int i = 0; i < 100000 && !saw_would_block; ++i) {
    saw_would_block = t.try_write(cmd) == CanWriteStatus::kWouldBlock;
  }
  EXPECT_TRUE(saw_would_block);
  EXPECT_GT(t.counters().tx_errors, 0);
}

TEST(CanTransport, UnixClientWaitsForBusThenReconnects) {
  const std::string path = temp_socket_path("reconnect");
  ::unlink(path.c_str());
  UnixCanClient client(path, 20);
  EXPECT_FALSE(client.connected());
  EXPECT_EQ(client.try_write(encode_motion_command({})), CanWriteStatus::kNotConnected);

  for (int round = 0; round < 2; ++round) {
    const int listener = listen_at(path);
    EXPECT_FALSE(read_some(client, 3).has_value());  // connects during these reads
    ASSERT_TRUE(client.connected()) << "round " << round;
    const int peer = ::accept(listener, nullptr, nullptr);
    ASSERT_GE(peer, 0);
    ASSERT_EQ(client.try_write(encode_motion_command({1.0, 0, 0, 0})), CanWriteStatus::kOk);
    can_frame got{};
    ASSERT_EQ(::recv(peer, &got, sizeof(got), 0), static_cast<ssize_t>(sizeof(got)));
    EXPECT_EQ(decode_motion_command(got)->linear_mps, 1.0);
    const can_frame fb = encode_odometry({1.5, 2.5});
    ASSERT_EQ(::send(peer, &fb, sizeof(fb), 0), static_cast<ssize_t>(sizeof(fb)));
    const auto r = read_some(client);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->can_id, 0x311u);
    // The bus goes away: the client notices and reconnects in the next round.
    ::close(peer);
    ::close(listener);
    ::unlink(path.c_str());
    EXPECT_FALSE(read_some(client, 3).has_value());
    EXPECT_FALSE(client.connected());
  }
  EXPECT_EQ(client.counters().reconnects, 2);
}

TEST(CanTransport, EndpointParsing) {
  EXPECT_THROW(open_can_endpoint(""), std::invalid_argument);
  EXPECT_THROW(open_can_endpoint("unix:"), std::invalid_argument);
  // No CAN in this kernel (or no such interface): a clear runtime_error, never a crash.
  EXPECT_THROW(open_can_endpoint("nosuchcan7"), std::runtime_error);
  auto t = open_can_endpoint("unix:/tmp/orchard_no_such_bus.sock");
  EXPECT_EQ(t->describe(), "unix:/tmp/orchard_no_such_bus.sock");
}

TEST(CanTransport, RealVcanWhenPresent) {
  int fd = -1;
  try {
    fd = open_socketcan("vcan0");
  } catch (const std::exception& e) {
    GTEST_SKIP() << "no vcan0: " << e.what();
  }
  FdCanTransport a(fd, "vcan0");
  FdCanTransport b(open_socketcan("vcan0"), "vcan0");
  ASSERT_EQ(a.try_write(encode_motion_command({0.2, 0, 0, 0})), CanWriteStatus::kOk);
  const auto r = b.read(500);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->can_id, 0x111u);
}

}  // namespace
}  // namespace orchard::firmware
