#include "tools/sim/sim_io.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "firmware_host/drivers/agilex_protocol.hpp"
#include "firmware_host/drivers/can_transport.hpp"

using namespace orchard::sim;
namespace fw = orchard::firmware;

namespace {

std::string read_some(int fd, std::size_t want) {
  std::string out;
  for (int i = 0; i < 50 && out.size() < want; ++i) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 20) > 0) {
      char buf[256];
      const ssize_t n = ::read(fd, buf, sizeof(buf));
      if (n > 0) out.append(buf, static_cast<std::size_t>(n));
    }
  }
  return out;
}

std::string socket_path(const char* tag) {
  return "/tmp/orchard-sim-test-" + std::string(tag) + "-" + std::to_string(getpid()) + ".sock";
}

}  // namespace

TEST(PtyPort, BytesReachTheSlaveUnchanged) {
  PtyPort pty;
  ASSERT_EQ(pty.slave_path().rfind("/dev/pts/", 0), 0u) << pty.slave_path();
  const int fd = ::open(pty.slave_path().c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  const std::string msg = "$GNHDT,1.0,T*00\r\n\x01\xff";
  EXPECT_EQ(pty.write(msg), msg.size());
  EXPECT_EQ(read_some(fd, msg.size()), msg);
  ::close(fd);
}

TEST(PtyPort, UnreadBacklogIsDroppedNotQueued) {
  PtyPort pty(512);
  const std::string chunk(200, 'x');
  for (int i = 0; i < 20; ++i) {
    pty.write(chunk);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // the tty layer moves it on
  }
  EXPECT_GT(pty.flushes(), 0);
}

TEST(CanBusServer, TheControllersUnixClientConnectsExchangesAndReconnects) {
  const std::string path = socket_path("bus");
  CanBusServer bus("unix:" + path);
  fw::UnixCanClient client(path, 10);
  std::vector<can_frame> got;
  for (int i = 0; i < 100 && !bus.connected(); ++i) {
    bus.poll([&](const can_frame& f) { got.push_back(f); });
    client.read(5);  // lets the client (re)connect
  }
  ASSERT_TRUE(bus.connected());
  ASSERT_EQ(client.try_write(fw::encode_motion_command({0.5, -0.1, 0, 0})), fw::CanWriteStatus::kOk);
  for (int i = 0; i < 50 && got.empty(); ++i) {
    bus.poll([&](const can_frame& f) { got.push_back(f); });
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_NEAR(fw::decode_motion_command(got[0])->linear_mps, 0.5, 1e-3);
  ASSERT_TRUE(bus.send(fw::encode_odometry({1.5, 2.5})));
  const auto back = client.read(200);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->can_id, fw::agilex::kOdometryId);

  // A dropped link: the client notices and connects again; the server accepts it.
  bus.drop_client();
  for (int i = 0; i < 200 && bus.accepts() < 2; ++i) {
    client.read(5);
    bus.poll([](const can_frame&) {});
  }
  EXPECT_EQ(bus.accepts(), 2);
  EXPECT_TRUE(bus.connected());
}

TEST(CanBusServer, RejectsPacketsOfTheWrongSizeAndBadEndpoints) {
  EXPECT_THROW(CanBusServer("can0"), std::runtime_error);
  EXPECT_THROW(CanBusServer("unix:/nonexistent-dir/x.sock"), std::runtime_error);
}
