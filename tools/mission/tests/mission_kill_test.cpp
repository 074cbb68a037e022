// orchard-mission killed with SIGKILL in the middle of the drive (issue 15): it cannot stop
// its children in order, so each child must end by itself (PR_SET_PDEATHSIG), the controller
// must command zero on the way out, no process of the mission may be left, and the report
// folder must not claim a complete mission (it stays OUT.partial).
#include <gtest/gtest.h>
#include <orchard/chassis_state_t.hpp>
#include <orchard/controller_status_t.hpp>
#include <orchard/drive_cmd_t.hpp>
#include <orchard_lcm/channels.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/child.hpp"
#include "tests/support/lcm_wait.hpp"
#include "tests/support/test_dir.hpp"

namespace {

namespace fs = std::filesystem;
namespace ch = orchard::channels;
using Clock = std::chrono::steady_clock;

// Processes whose command line mentions `needle` (the mission's children all name paths in
// the test's own directory).
std::vector<std::string> processes_mentioning(const std::string& needle) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "cmdline", std::ios::binary);
    std::string cmd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (char& c : cmd) c = c == '\0' ? ' ' : c;
    if (cmd.find(needle) != std::string::npos && std::to_string(getpid()) != pid) {
      out.push_back(pid + ": " + cmd.substr(0, 160));
    }
  }
  return out;
}

struct Watch {
  std::mutex mu;
  int8_t state = -1;
  std::optional<orchard::drive_cmd_t> last_cmd;
  std::optional<orchard::chassis_state_t> last_chassis;
  double max_chassis_v = 0.0;
  void status(const lcm::ReceiveBuffer*, const std::string&, const orchard::controller_status_t* m) {
    std::lock_guard<std::mutex> l(mu);
    state = m->state;
  }
  void cmd(const lcm::ReceiveBuffer*, const std::string&, const orchard::drive_cmd_t* m) {
    std::lock_guard<std::mutex> l(mu);
    last_cmd = *m;
  }
  void chassis(const lcm::ReceiveBuffer*, const std::string&, const orchard::chassis_state_t* m) {
    std::lock_guard<std::mutex> l(mu);
    last_chassis = *m;
    max_chassis_v = std::max(max_chassis_v, m->v_mps);
  }
};

TEST(OrchardMission, SigkillMidDriveLeavesNoProcessAndTheRobotCommandedToZero) {
  orchard::test_support::TestDir dir("mission_kill");
  const int port = 21000 + getpid() % 20000;
  orchard::test_support::LcmListener bus(orchard::test_support::lcm_url(port));
  ASSERT_TRUE(bus.good());
  Watch w;
  bus.subscribe(ch::kControllerStatus, &Watch::status, &w);
  bus.subscribe(ch::kDriveCmd, &Watch::cmd, &w);
  bus.subscribe(ch::kChassisState, &Watch::chassis, &w);

  const std::string out = (dir.path() / "report").string();
  orchard::test_support::Child mission(
      {std::string(ORCHARD_BINARY_DIR) + "/tools/mission/orchard-mission", "--source",
       ORCHARD_SOURCE_DIR, "--build", ORCHARD_BINARY_DIR, "--max-scans", "250", "--lanes", "2",
       "--out", out, "--lcm-port", std::to_string(port), "--controller-set",
       "safety.gnss_timeout_s=1.0", "--controller-set", "safety.heading_timeout_s=1.0"},
      (dir.path() / "mission.out").string());
  ASSERT_TRUE(mission.started());

  // Until the robot is following its path and moving.
  const auto until = Clock::now() + std::chrono::minutes(8);
  bool moving = false;
  while (!moving && Clock::now() < until && mission.running()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::lock_guard<std::mutex> l(w.mu);
    moving = w.state == orchard::controller_status_t::STATE_FOLLOWING && w.max_chassis_v > 0.3;
  }
  ASSERT_TRUE(moving) << "the mission never started driving; see " << dir.path() / "mission.out";
  std::this_thread::sleep_for(std::chrono::seconds(2));

  ASSERT_EQ(kill(mission.pid(), SIGKILL), 0);
  EXPECT_EQ(mission.wait(std::chrono::seconds(5)), 128 + SIGKILL);

  // Every child ends by itself within a few seconds.
  std::vector<std::string> left = processes_mentioning(dir.path().string());
  for (const auto end = Clock::now() + std::chrono::seconds(15); !left.empty() && Clock::now() < end;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    left = processes_mentioning(dir.path().string());
  }
  std::string listing;
  for (const auto& p : left) listing += "\n  " + p;
  EXPECT_TRUE(left.empty()) << "left running after the mission was killed:" << listing;

  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  std::lock_guard<std::mutex> l(w.mu);
  ASSERT_TRUE(w.last_cmd);
  // The controller's last word to the chassis: stop.
  EXPECT_EQ(w.last_cmd->v_mps, 0.0);
  EXPECT_EQ(w.last_cmd->omega_radps, 0.0);
  if (w.last_chassis) {
    std::printf("last chassis speed %.3f m/s (max %.3f m/s while driving)\n", w.last_chassis->v_mps,
                w.max_chassis_v);
  }
  // Not a complete mission: no report folder under the final name, the partial one kept.
  EXPECT_FALSE(fs::exists(out + "/report.md"));
  EXPECT_TRUE(fs::exists(out + ".partial/work/logs"));
}

}  // namespace
