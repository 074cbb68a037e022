// orchard-mapper online as a separate process on its own LCM port: LIDAR_POINTS in (the real
// OS1-64 frame), SLAM_POSE, MAPPER_STATUS and the grid as GRID_CHUNK out. (A single GRID_MAP
// message of the grid was bigger than the receive buffer and was lost now and then.)
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>
#include <orchard/mapper_status_t.hpp>
#include <orchard/robot_pose_t.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>

#include "lcm_adapt/grid_chunks.hpp"
#include "mapping/io/lcm_convert.hpp"
#include "mapping/io/ouster_pcap_source.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using namespace orchard::mapping;
const std::string kDir = std::string(ORCHARD_TEST_DATA_DIR) + "/lidar/ouster/";

struct Received {
  int poses = 0, statuses = 0, grids = 0;
  orchard::mapper_status_t last_status{};
  orchard::lcm_adapt::GridAssembler assembler{orchard::lcm_adapt::Limits{}};
  std::optional<orchard::lcm_adapt::AssembledGrid> last_grid;
  void pose(const lcm::ReceiveBuffer*, const std::string&, const orchard::robot_pose_t* p) {
    poses += p->source == orchard::robot_pose_t::SOURCE_SLAM ? 1 : 0;
  }
  void status(const lcm::ReceiveBuffer*, const std::string&, const orchard::mapper_status_t* s) {
    ++statuses;
    last_status = *s;
  }
  void chunk(const lcm::ReceiveBuffer* rb, const std::string&) {
    const auto c = orchard::lcm_adapt::decode_grid_chunk(rb->data, rb->data_size, {});
    if (c && assembler.add(*c.value).outcome == orchard::lcm_adapt::GridAssembler::Outcome::kCompleted) {
      last_grid = assembler.take();
      ++grids;
    }
  }
};

TEST(OrchardMapperOnline, PublishesPoseStatusAndGrid) {
  if (!fs::exists(kDir + "OS-1-64_1024x10_fw20.pcap")) GTEST_SKIP() << "no Ouster capture";
  io::OusterPcapSource src(kDir + "OS-1-64_1024x10_fw20.pcap",
                           kDir + "OS-1-64_sensor_config_reduced.json");
  std::optional<io::LidarFrame> frame = src.next();
  ASSERT_TRUE(frame);
  const std::string url = "udpm://239.255.76.67:7743?ttl=0";
  lcm::LCM lcm(url);
  ASSERT_TRUE(lcm.good());
  Received rx;
  lcm.subscribe("SLAM_POSE", &Received::pose, &rx);
  lcm.subscribe("MAPPER_STATUS", &Received::status, &rx);
  lcm.subscribe("GRID_CHUNK", &Received::chunk, &rx);

  const std::string exe = std::string(ORCHARD_BINARY_DIR) + "/mapping/app/orchard-mapper";
  std::vector<std::string> args{exe, "online", "--lcm-url", url, "--max-frames", "3",
                                "--duration", "60", "--log-level", "warn"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ), 0);

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int sent = 0;
  int status = 0;
  bool exited = false;
  auto last_send = std::chrono::steady_clock::now() - std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline && !exited) {
    // Once the mapper listens, send the next sweep after each pose, or again after 1 s: the
    // loopback receive buffer may drop a large message.
    const bool due = sent <= rx.poses || std::chrono::steady_clock::now() - last_send > std::chrono::seconds(1);
    if (rx.statuses > 0 && due) {
      frame->utime_us = 1'000'000 + 100'000 * rx.poses;
      frame->index = rx.poses;
      const orchard::point_cloud_t msg = io::to_message(*frame);
      lcm.publish("LIDAR_POINTS", &msg);
      sent = rx.poses + 1;
      last_send = std::chrono::steady_clock::now();
    }
    lcm.handleTimeout(200);
    exited = waitpid(pid, &status, WNOHANG) == pid;
  }
  if (!exited) {
    kill(pid, SIGTERM);
    waitpid(pid, &status, 0);
  }
  while (lcm.handleTimeout(100) > 0) {
  }
  ASSERT_TRUE(exited) << "orchard-mapper online did not stop after 3 frames (sent " << sent
                      << ", statuses " << rx.statuses << ", poses " << rx.poses << ")";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_GE(rx.poses, 1);
  EXPECT_GE(rx.statuses, 1);
  ASSERT_GE(rx.grids, 1) << "no whole grid";
  // The map of three sweeps of a real sensor: some cells seen free, some occupied.
  const auto& cells = rx.last_grid->grid.cells;
  EXPECT_GT(std::count(cells.begin(), cells.end(), 0), 100);
  EXPECT_GT(std::count_if(cells.begin(), cells.end(), [](int8_t c) { return c > 50; }), 10);
  EXPECT_GE(rx.last_status.keyframes, 1);
}

}  // namespace
