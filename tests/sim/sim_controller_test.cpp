// orchard-sim and orchard-controller as separate processes: NMEA over a pseudo-terminal, AgileX
// frames over a unix CAN endpoint, LCM on loopback (a port per test). The robot follows a path
// to the end and stops; an e-stop mid-path stops it; RTK loss gives a controlled stop; chassis
// link loss gives a fault; nothing is left running afterwards.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <orchard/control_request_t.hpp>
#include <orchard/controller_status_t.hpp>
#include <orchard/path_t.hpp>
#include <orchard/robot_pose_t.hpp>
#include <orchard_lcm/channels.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "lcm_adapt/convert.hpp"
#include "tests/support/child.hpp"
#include "tests/support/lcm_wait.hpp"
#include "tests/support/test_dir.hpp"
#include "tests/support/test_key.hpp"
#include "tests/support/wait.hpp"
#include "tools/eval/tracking_stats.hpp"
#include "tools/sim/test_paths.hpp"

namespace orchard::testing {
namespace {

using namespace std::chrono_literals;
using Status = orchard::controller_status_t;
namespace ch = orchard::channels;

common::Path two_rows() {
  sim::TwoRowConfig c;
  c.row_length_m = 8.0;
  return sim::make_smooth_path(c);
}

/// Simulator + controller + an LCM listener; everything torn down in the destructor.
class Rig {
 public:
  Rig(const std::string& tag, int port, const std::vector<std::string>& events)
      : dir_(tag),
        key_(dir_),
        lcm_(test_support::lcm_url(port)),
        status_(lcm_, ch::kControllerStatus, [this](const Status& s) { on_status(s); }),
        truth_sub_(lcm_, ch::kSimTruth, [this](const orchard::robot_pose_t& m) { on_truth(m); }) {
    const std::string src = ORCHARD_SOURCE_DIR, bus = "unix:" + dir_.file("can.sock");
    std::vector<std::string> sim_args = {ORCHARD_SIM_EXE, "--config", src + "/config/sim.yaml",
                                         "--can", bus, "--pty-link", dir_.file("pty"),
                                         "--lcm-url", lcm_.url(), "--duration", "200", "--log-level", "warn"};
    for (const auto& e : events) {
      sim_args.push_back("--event");
      sim_args.push_back(e);
    }
    sim_ = std::make_unique<test_support::Child>(sim_args, dir_.file("sim.log"));
    // The simulator writes the pty's path (atomically) once it has opened it.
    test_support::wait_until([&] { return std::filesystem::exists(dir_ / "pty") || !sim_->running(); }, 60s);
    std::string pty;
    std::ifstream(dir_ / "pty") >> pty;
    if (pty.empty()) return;
    ctl_ = std::make_unique<test_support::Child>(
        std::vector<std::string>{ORCHARD_CONTROLLER_EXE, "--config", src + "/config/controller.yaml",
                                 "--gnss-device", pty, "--can", bus, "--lcm-url", lcm_.url(), "--rate", "50",
                                 "--set", "loop.lock_memory=false",
                                 // info: start() waits for its "PATH 7 accepted" line.
                                 "--set", "log_level=info", "--key", key_.path(),
                                 // The machine is shared by parallel builds: a starved process
                                 // must not look like a sensor fault. The default timeouts are
                                 // tested deterministically in tools/sim closed_loop_test.
                                 "--set", "safety.gnss_timeout_s=0.8",
                                 "--set", "safety.heading_timeout_s=1.0",
                                 "--set", "safety.chassis_timeout_s=1.0"},
        dir_.file("controller.log"));
  }
  ~Rig() {
    if (ctl_) ctl_->stop();
    if (sim_) sim_->stop();
  }
  bool started() const { return sim_ && sim_->started() && ctl_ && ctl_->started(); }
  /// Both process groups stopped and gone; the exit codes of the controller and simulator.
  std::pair<int, int> shut_down() {
    const int c = ctl_->stop(), s = sim_->stop();
    EXPECT_TRUE(ctl_->group_gone());
    EXPECT_TRUE(sim_->group_gone());
    return {c, s};
  }
  std::string logs() const {
    std::string out;
    for (const char* f : {"sim.log", "controller.log"}) {
      out += std::string("--- ") + f + "\n" + test_support::read_text(dir_ / f);
    }
    return out;
  }

  /// Waits until IDLE with GNSS and chassis flowing, publishes the path, waits until the
  /// controller has accepted it (a START before that faults: no path) and starts it.
  bool start(const common::Path& path) {
    if (!wait_status([](const Status& s) {
          return s.state == Status::STATE_IDLE && s.gnss_sentences_ok > 20 && s.can_frames_rx > 20;
        }, 30s)) {
      return false;
    }
    lcm_.publish(ch::kPath, key_.sign(ch::kPath, lcm_adapt::to_message(path, 7, 0)));
    if (!test_support::wait_for_log_text(*ctl_, dir_ / "controller.log", "PATH 7 accepted", 30s)) {
      return false;
    }
    request(orchard::control_request_t::CMD_START);
    return wait_status([](const Status& s) { return s.state == Status::STATE_FOLLOWING; }, 10s);
  }
  void request(int8_t cmd) {
    orchard::control_request_t r{};
    r.command = cmd;
    lcm_.publish(ch::kControlRequest, key_.sign(ch::kControlRequest, r));
  }
  bool wait_status(const std::function<bool(const Status&)>& pred, std::chrono::milliseconds timeout) {
    return status_.wait(pred, timeout);
  }
  Status status() { return status_.value(); }
  std::vector<eval::TrajectorySample> truth() {
    std::lock_guard<std::mutex> lock(mu_);
    return truth_;
  }
  /// Simulated time at which `state` was first reported [s]; -1 never.
  double state_time(int state) {
    std::lock_guard<std::mutex> lock(mu_);
    const auto it = state_time_.find(state);
    return it == state_time_.end() ? -1.0 : it->second;
  }
  /// Simulated time of the latest truth sample [s] (the simulator publishes from t = 0).
  double sim_time() {
    std::lock_guard<std::mutex> lock(mu_);
    return truth_.empty() ? 0.0 : truth_.back().t_s;
  }
  /// Waits until the truth heard reaches simulated time `t_s`: the test's timings are on the
  /// simulator's clock, which a loaded machine slows against the wall clock.
  bool wait_sim_time(double t_s, std::chrono::milliseconds timeout = 60s) {
    return test_support::wait_until([&] { return sim_time() >= t_s; }, timeout);
  }

 private:
  void on_status(const Status& s) {
    std::lock_guard<std::mutex> lock(mu_);
    if (!truth_.empty() && !state_time_.count(s.state)) state_time_[s.state] = truth_.back().t_s;
  }
  void on_truth(const orchard::robot_pose_t& m) {
    std::lock_guard<std::mutex> lock(mu_);
    if (truth_.empty()) first_utime_ = m.utime;
    truth_.push_back({static_cast<double>(m.utime - first_utime_) * 1e-6, m.x_m, m.y_m, m.yaw_rad, m.v_mps});
  }

  test_support::TestDir dir_;
  test_support::TestKey key_;
  std::mutex mu_;  // before the subscriptions: their handlers take it
  std::vector<eval::TrajectorySample> truth_;
  int64_t first_utime_ = 0;
  std::map<int, double> state_time_;  ///< simulated time a state was first reported [s]
  test_support::LcmListener lcm_;
  test_support::Latest<Status> status_;
  test_support::Latest<orchard::robot_pose_t> truth_sub_;
  std::unique_ptr<test_support::Child> sim_, ctl_;
};

/// A port of this test's own: unique per test in a run, and apart for runs in parallel.
/// ORCHARD_SIMIT_PORT (e.g. to record a run with lcm-logger) fixes the base instead.
int lcm_port(int test_index) {
  if (const char* base = std::getenv("ORCHARD_SIMIT_PORT")) return std::atoi(base) + test_index;
  return 7600 + static_cast<int>(::getpid() % 40) * 5 + test_index;
}

double speed_at(const std::vector<eval::TrajectorySample>& tr, double t) {
  for (const auto& s : tr) {
    if (s.t_s >= t) return s.v_mps;
  }
  return tr.empty() ? 0.0 : tr.back().v_mps;
}

double max_speed_before(const std::vector<eval::TrajectorySample>& tr, double t) {
  double v = 0.0;
  for (const auto& s : tr) {
    if (s.t_s < t) v = std::max(v, s.v_mps);
  }
  return v;
}

}  // namespace

TEST(SimController, FollowsThePathToTheEndAndStops) {
  Rig rig("follow", lcm_port(0), {});
  ASSERT_TRUE(rig.started());
  const common::Path path = two_rows();
  ASSERT_TRUE(rig.start(path)) << rig.logs();
  ASSERT_TRUE(rig.wait_status([](const Status& s) { return s.state != Status::STATE_FOLLOWING; }, 60s));
  EXPECT_EQ(rig.status().state, int8_t{Status::STATE_FINISHED}) << rig.status().fault_text;
  // Stays stopped for 1 s of simulated time after FINISHED.
  ASSERT_TRUE(rig.wait_sim_time(rig.state_time(Status::STATE_FINISHED) + 1.0)) << rig.logs();
  const auto tr = rig.truth();
  ASSERT_FALSE(tr.empty());
  EXPECT_NEAR(tr.back().v_mps, 0.0, 0.02);  // stopped, and stays stopped
  const eval::TrackingStats st = eval::evaluate_tracking(path, tr);
  ASSERT_TRUE(st.ok) << st.message;
  EXPECT_LT(st.end_distance_m, 0.25);
  EXPECT_GT(st.progress_m, path.length_m() - 0.25);
  std::printf("cross-process: row %.4f / %.4f m, U-turn %.4f / %.4f m, overall max %.4f m\n",
              st.row.mean_abs_lateral_m, st.row.max_abs_lateral_m, st.turn.mean_abs_lateral_m,
              st.turn.max_abs_lateral_m, st.overall.max_abs_lateral_m);
  EXPECT_LT(st.row.mean_abs_lateral_m, 0.05);
  EXPECT_LT(st.overall.max_abs_lateral_m, 0.3);
  const auto [ctl_exit, sim_exit] = rig.shut_down();
  EXPECT_EQ(ctl_exit, 0);
  EXPECT_EQ(sim_exit, 0);
}

TEST(SimController, EstopMidPathStopsTheRobot) {
  Rig rig("estop", lcm_port(1), {"estop@9+3"});
  ASSERT_TRUE(rig.started());
  ASSERT_TRUE(rig.start(two_rows())) << rig.logs();
  ASSERT_TRUE(rig.wait_status([](const Status& s) { return s.state == Status::STATE_ESTOP; }, 15s))
      << "state " << int(rig.status().state) << "\n" << rig.logs();
  EXPECT_TRUE(rig.status().estop_active);
  ASSERT_TRUE(rig.wait_sim_time(9.5)) << rig.logs();  // the truth past 9.3 s is in
  const auto tr = rig.truth();
  EXPECT_GT(max_speed_before(tr, 9.0), 0.5);  // it was driving
  EXPECT_LT(std::abs(speed_at(tr, 9.3)), 0.02);  // and stopped at once
  // Released at 12 s: a reset brings it back to IDLE, standing.
  ASSERT_TRUE(rig.wait_sim_time(12.3)) << rig.logs();
  rig.request(orchard::control_request_t::CMD_RESET_ESTOP);
  EXPECT_TRUE(rig.wait_status([](const Status& s) { return s.state == Status::STATE_IDLE; }, 3s));
  EXPECT_LT(std::abs(rig.truth().back().v_mps), 0.02);
  rig.shut_down();
}

/// Drives the two rows until the scripted fault: FAULT, with `cause` in its text.
void drive_into_fault(Rig& rig, const std::string& cause) {
  ASSERT_TRUE(rig.started());
  ASSERT_TRUE(rig.start(two_rows())) << rig.logs();
  ASSERT_TRUE(rig.wait_status([](const Status& s) { return s.state == Status::STATE_FAULT; }, 15s))
      << rig.logs();
  EXPECT_NE(rig.status().fault_text.find(cause), std::string::npos) << rig.status().fault_text;
}

TEST(SimController, RtkLossGivesAControlledStop) {
  Rig rig("rtk", lcm_port(2), {"rtk_silence@9+60"});
  ASSERT_NO_FATAL_FAILURE(drive_into_fault(rig, "gnss"));
  const double t_fault = rig.state_time(Status::STATE_FAULT);
  ASSERT_TRUE(rig.wait_sim_time(t_fault + 3.0)) << rig.logs();  // the truth past t_fault + 2.5 s
  const auto tr = rig.truth();
  EXPECT_GT(t_fault, 9.0);
  EXPECT_GT(max_speed_before(tr, 9.0), 0.5);
  // Controlled: still rolling just after the fault (a ramp, not a brake), then stopped.
  EXPECT_GT(std::abs(speed_at(tr, t_fault + 0.2)), 0.1) << "fault at " << t_fault;
  EXPECT_LT(std::abs(speed_at(tr, t_fault + 2.5)), 0.02) << "fault at " << t_fault;
  rig.shut_down();
}

TEST(SimController, ChassisLinkLossGivesAFault) {
  Rig rig("link", lcm_port(3), {"chassis_link_loss@9+30"});
  ASSERT_NO_FATAL_FAILURE(drive_into_fault(rig, "chassis"));
  // 2.5 s of simulated time after the fault: the chassis's 500 ms timeout and its stop.
  ASSERT_TRUE(rig.wait_sim_time(rig.state_time(Status::STATE_FAULT) + 2.5)) << rig.logs();
  const auto tr = rig.truth();
  EXPECT_GT(max_speed_before(tr, 9.0), 0.5);
  EXPECT_LT(std::abs(tr.back().v_mps), 0.02);  // the chassis's own 500 ms timeout stopped it
  rig.shut_down();
}

}  // namespace orchard::testing
