// orchard-controller end to end: a real process, a pseudo-terminal RTK receiver, a unix-CAN
// AgileX chassis double and LCM (a port of its own). The controller follows a path with a
// U-turn to the end; e-stop, feedback loss and SIGTERM behave as specified.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <lcm/lcm-cpp.hpp>
#include <orchard/control_request_t.hpp>
#include <orchard/controller_status_t.hpp>
#include <orchard/path_t.hpp>
#include <orchard/tracking_t.hpp>
#include <orchard_lcm/channels.hpp>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include "common/path.hpp"
#include "lcm_adapt/convert.hpp"
#include "tests/controller/chassis_double.hpp"
#include "tests/support/child.hpp"
#include "tests/support/lcm_wait.hpp"
#include "tests/support/test_dir.hpp"
#include "tests/support/test_key.hpp"

namespace orchard::testing {
namespace {

using namespace std::chrono_literals;
namespace ch = orchard::channels;

/// Straight 8 m east, a U-turn of radius 1.5 m to the left, 8 m back west.
common::Path u_turn_path() {
  std::vector<Eigen::Vector2d> pts;
  for (double x = 0.0; x < 8.0; x += 0.05) pts.emplace_back(x, 0.0);
  const double r = 1.5;
  for (double a = -M_PI / 2; a < M_PI / 2; a += 0.05 / r) {
    pts.emplace_back(8.0 + r * std::cos(a), r + r * std::sin(a));
  }
  for (double x = 8.0; x >= 0.0; x -= 0.05) pts.emplace_back(x, 2 * r);
  common::Path p = common::Path::from_points(pts, 1.0);
  for (auto& s : p.mutable_samples()) {
    if (s.y_m > 0.01 && s.y_m < 2 * r - 0.01) s.kind = common::SegmentKind::kHeadlandTurn;
  }
  return p;
}

/// How the controller is started: with the test's key (the default), with `key_args` instead
/// (e.g. an unusable key file, or --insecure), and whether the test signs what it sends.
struct Security {
  std::vector<std::string> key_args;  ///< empty: --key of the test's own key file
  bool sign = true;
};

/// The controller process plus an LCM listener.
class ControllerProcess {
 public:
  ControllerProcess(const World& world, int port, const test_support::TestDir& dir,
                    const Security& security = {})
      : key_(dir),
        sign_(security.sign),
        lcm_(test_support::lcm_url(port)),
        status_(lcm_, ch::kControllerStatus),
        tracking_(lcm_, ch::kTracking, [this](const orchard::tracking_t& m) { on_tracking(m); }) {
    for (const char* c : {ch::kGnssFix, ch::kRobotPose, ch::kDriveCmd, ch::kChassisState,
                          ch::kControllerStatus}) {
      lcm_.count_channel(c);
    }
    std::vector<std::string> argv{ORCHARD_CONTROLLER_EXE,
                                  "--config", std::string(ORCHARD_SOURCE_DIR) + "/config/controller.yaml",
                                  "--gnss-device", world.gnss_device(),
                                  "--can", "unix:" + world.bus_path(),
                                  "--lcm-url", lcm_.url(),
                                  "--rate", "50",
                                  "--set", "loop.lock_memory=false",
                                  "--set", "log_level=warn"};
    if (security.key_args.empty()) {
      argv.insert(argv.end(), {"--key", key_.path()});
    } else {
      argv.insert(argv.end(), security.key_args.begin(), security.key_args.end());
    }
    log_path_ = dir.file("controller.log");
    child_ = std::make_unique<test_support::Child>(argv, log_path_);
  }
  /// The last lines of the controller's log (why it did not come up).
  std::string log_tail() const {
    std::ifstream in(log_path_);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return text.size() > 1500 ? text.substr(text.size() - 1500) : text;
  }
  bool started() const { return child_->started(); }
  /// SIGTERM and the exit status (128 + 9 when it had to be killed after `timeout`).
  int terminate(std::chrono::milliseconds timeout = 3000ms) { return child_->stop(timeout); }
  void publish_path(const orchard::path_t& m) {
    lcm_.publish(ch::kPath, sign_ ? key_.sign(ch::kPath, m) : m);
  }
  /// Publishes the request (signed unless Security::sign is false) and returns what was sent.
  orchard::control_request_t request(int8_t cmd, int64_t path_id) {
    orchard::control_request_t r{};
    r.command = cmd;
    r.path_id = path_id;
    if (sign_) r = key_.sign(ch::kControlRequest, r);
    lcm_.publish(ch::kControlRequest, r);
    return r;
  }
  /// Publishes `r` exactly as given (a replay, or a stranger's message).
  void publish_request(const orchard::control_request_t& r) { lcm_.publish(ch::kControlRequest, r); }
  /// Waits until the status satisfies `pred` (true) or the timeout passes (false).
  bool wait_status(const std::function<bool(const orchard::controller_status_t&)>& pred,
                   std::chrono::milliseconds timeout) {
    return status_.wait(pred, timeout);
  }
  orchard::controller_status_t status() { return status_.value(); }
  /// Readiness: the first CONTROLLER_STATUS (devices open, loop and bridge running). How long
  /// a process takes to start on a loaded machine is not what these tests check.
  bool wait_ready(std::chrono::milliseconds timeout = 60s) { return status_.wait(timeout); }
  /// The latest status in a line, for failure messages.
  std::string describe() {
    const auto s = status_.get();
    if (!s) return "no CONTROLLER_STATUS; controller log: " + log_tail();
    return "state " + std::to_string(s->state) + " fault '" + s->fault_text + "', gnss ok " +
           std::to_string(s->gnss_sentences_ok) + ", can rx " + std::to_string(s->can_frames_rx);
  }
  double max_abs_lateral(common::SegmentKind kind) {
    std::lock_guard<std::mutex> lock(mu_);
    return max_lat_[static_cast<int>(kind)];
  }
  int64_t count(const std::string& channel) { return lcm_.count(channel); }
  int64_t tracking_count() { return tracking_.count(); }
  test_support::TestKey& key() { return key_; }

 private:
  void on_tracking(const orchard::tracking_t& m) {
    std::lock_guard<std::mutex> lock(mu_);
    if (m.v_cmd_mps > 0.0 && m.segment_kind >= 0 && m.segment_kind < 3) {
      double& mx = max_lat_[m.segment_kind];
      if (std::abs(m.lateral_error_m) > mx) {
        mx = std::abs(m.lateral_error_m);
        max_s_[m.segment_kind] = m.s_m;
      }
    }
  }

  test_support::TestKey key_;
  bool sign_;
  std::mutex mu_;  // before the subscriptions: their handlers take it
  double max_lat_[3] = {0, 0, 0};

 public:
  double max_s_[3] = {0, 0, 0};  ///< where the maximum happened [m]

 private:
  test_support::LcmListener lcm_;
  test_support::Latest<orchard::controller_status_t> status_;
  test_support::Latest<orchard::tracking_t> tracking_;
  std::unique_ptr<test_support::Child> child_;
  std::string log_path_;
};

/// An LCM port of this test process alone: ctest runs every test in a process of its own, and
/// offsets go up to 4, so processes are 5 ports apart (at 2 apart, pid p's offset 2 was pid
/// p+1's offset 0 when two tests ran at once under -j2). 8000-11999: below the kernel's
/// ephemeral range (32768-60999, where the old 20000-59999 mostly fell: a port some socket
/// already holds fails the controller's LCM bind, and the test waits 60 s for a status that
/// never comes) and clear of the other tests' ranges.
constexpr int kPortOffsets = 5;
int lcm_port(int offset) {
  return 8000 + (static_cast<int>(::getpid()) % 800) * kPortOffsets + offset;
}


using Status = orchard::controller_status_t;

/// Started and, once ready, reaches IDLE with GNSS and chassis feedback flowing within 10 s.
/// (When it does not, ctl.describe() says why, with the controller log's tail.)
bool wait_idle(ControllerProcess& ctl) {
  return ctl.started() && ctl.wait_ready() && ctl.wait_status([](const Status& s) {
    return s.state == Status::STATE_IDLE && s.gnss_sentences_ok > 20 && s.can_frames_rx > 20;
  }, 10s);
}

TEST(ControllerEndToEnd, FollowsUTurnPathToTheEnd) {
  const test_support::TestDir dir;
  World world(world_config(dir));
  ControllerProcess ctl(world, lcm_port(0), dir);
  // Up and idle before any PATH arrives, with GNSS and chassis feedback flowing.
  ASSERT_TRUE(wait_idle(ctl)) << ctl.describe();
  EXPECT_TRUE(world.command_mode());  // 0x421 CAN command mode was sent

  // Telemetry channels flow while idle: every cycle (50 Hz), status >= 2 Hz, chassis state.
  const auto c0 = [&](const char* c) { return ctl.count(c); };
  const int64_t g0 = c0(ch::kGnssFix), d0 = c0(ch::kDriveCmd), p0 = c0(ch::kRobotPose),
                s0 = c0(ch::kControllerStatus), k0 = c0(ch::kChassisState);
  std::this_thread::sleep_for(2s);
  EXPECT_GT(c0(ch::kGnssFix) - g0, 70);  // ~100 in 2 s at 50 Hz (loose for a busy host)
  EXPECT_GT(c0(ch::kDriveCmd) - d0, 70);
  EXPECT_GT(c0(ch::kRobotPose) - p0, 70);
  EXPECT_GE(c0(ch::kControllerStatus) - s0, 4);
  EXPECT_GT(c0(ch::kChassisState) - k0, 20);

  const common::Path path = u_turn_path();
  ctl.publish_path(lcm_adapt::to_message(path, 11, 0));
  std::this_thread::sleep_for(200ms);
  ctl.request(orchard::control_request_t::CMD_START, 11);
  ASSERT_TRUE(ctl.wait_status([](const Status& s) { return s.state == Status::STATE_FOLLOWING; }, 3s));
  const bool finished = ctl.wait_status(
      [](const Status& s) { return s.state != Status::STATE_FOLLOWING; }, 60s);
  ASSERT_TRUE(finished);
  EXPECT_EQ(ctl.status().state, int8_t{Status::STATE_FINISHED}) << ctl.status().fault_text;
  const common::Se2 end = world.pose();
  EXPECT_LT(std::hypot(end.x_m - path.samples().back().x_m, end.y_m - path.samples().back().y_m), 0.3);
  EXPECT_LT(ctl.max_abs_lateral(common::SegmentKind::kRow), 0.10) << "at s = " << ctl.max_s_[0];
  std::printf("e2e: max |lateral| row %.3f m (s %.1f), turn %.3f m (s %.1f), overruns %lld\n",
              ctl.max_abs_lateral(common::SegmentKind::kRow), ctl.max_s_[0],
              ctl.max_abs_lateral(common::SegmentKind::kHeadlandTurn), ctl.max_s_[1],
              static_cast<long long>(ctl.status().overruns));
  EXPECT_LT(ctl.max_abs_lateral(common::SegmentKind::kHeadlandTurn), 0.10);
  EXPECT_GT(ctl.tracking_count(), 500);
  EXPECT_EQ(ctl.terminate(), 0);
  EXPECT_EQ(world.last_cmd_v(), 0.0);
}

// A path stating another datum is refused with the reason in CONTROLLER_STATUS; a path whose
// datum is not stated (all zero: older planners and logs) is accepted and followed.
TEST(ControllerEndToEnd, PathOfAnotherDatumIsRefusedUnstatedIsFollowed) {
  const test_support::TestDir dir;
  World world(world_config(dir));
  ControllerProcess ctl(world, lcm_port(2), dir);
  ASSERT_TRUE(ctl.started());
  ASSERT_TRUE(ctl.wait_status([](const Status& s) {
    return s.state == Status::STATE_IDLE && s.gnss_sentences_ok > 20;
  }, 10s)) << "state " << int(ctl.status().state) << " " << ctl.status().fault_text;
  orchard::path_t foreign = lcm_adapt::to_message(u_turn_path(), 21, 0);
  foreign.datum.latitude_deg = 37.07520;  // site.yaml's is 37.07420: about 111 m south of this
  foreign.datum.longitude_deg = 117.91777;
  ctl.publish_path(foreign);
  ASSERT_TRUE(ctl.wait_status([](const Status& s) {
    return s.last_reject.find("is not ours") != std::string::npos;
  }, 3s)) << "last_reject: " << ctl.status().last_reject;
  EXPECT_NE(ctl.status().last_reject.find("PATH"), std::string::npos) << ctl.status().last_reject;
  EXPECT_NE(ctl.status().last_reject.find("110.9"), std::string::npos) << ctl.status().last_reject;
  ctl.request(orchard::control_request_t::CMD_START, 21);
  // The refused path is held as invalid: START faults (invalid path) and nothing moves.
  EXPECT_TRUE(ctl.wait_status([](const Status& s) { return s.state == Status::STATE_FAULT; }, 3s))
      << "state " << int(ctl.status().state);
  EXPECT_EQ(world.last_cmd_v(), 0.0);
  ctl.request(orchard::control_request_t::CMD_RESET_FAULT, 0);

  ctl.publish_path(lcm_adapt::to_message(u_turn_path(), 22, 0));  // datum all zero: not stated
  std::this_thread::sleep_for(300ms);
  ctl.request(orchard::control_request_t::CMD_START, 22);
  EXPECT_TRUE(ctl.wait_status([](const Status& s) {
    return s.state == Status::STATE_FOLLOWING && s.path_id == 22;
  }, 3s)) << "state " << int(ctl.status().state) << " " << ctl.status().fault_text;
  EXPECT_EQ(ctl.terminate(), 0);
}

/// A systemd notify socket stand-in: a thread collects the datagrams sd_notify sends (like
/// systemd, it keeps the queue empty so the sender never blocks).
class NotifySocket {
 public:
  explicit NotifySocket(const test_support::TestDir& dir) : path_(dir.file("notify.sock")) {
    ::unlink(path_.c_str());
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, path_.c_str(), sizeof(addr.sun_path) - 1);
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
    reader_ = std::thread([this] {
      char buf[512];
      while (!stop_) {
        pollfd p{fd_, POLLIN, 0};
        if (::poll(&p, 1, 20) <= 0) continue;
        const ssize_t n = ::recv(fd_, buf, sizeof(buf), 0);
        if (n <= 0) continue;
        std::lock_guard<std::mutex> lock(mu_);
        text_ += std::string(buf, static_cast<std::size_t>(n)) + "\n";
        if (std::string(buf, static_cast<std::size_t>(n)).find("WATCHDOG=1") != std::string::npos) {
          ++watchdogs_;
        }
      }
    });
  }
  ~NotifySocket() {
    stop_ = true;
    reader_.join();
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  const std::string& path() const { return path_; }
  std::string text() {
    std::lock_guard<std::mutex> lock(mu_);
    return text_;
  }
  int watchdogs() {
    std::lock_guard<std::mutex> lock(mu_);
    return watchdogs_;
  }

 private:
  std::string path_;
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  std::thread reader_;
  std::mutex mu_;
  std::string text_;
  int watchdogs_ = 0;
};

TEST(ControllerEndToEnd, EstopFeedbackLossAndSigterm) {
  const test_support::TestDir dir;
  World world(world_config(dir));
  NotifySocket notify(dir);  // as if started by systemd with WatchdogSec=1
  ::setenv("NOTIFY_SOCKET", notify.path().c_str(), 1);
  ::setenv("WATCHDOG_USEC", "1000000", 1);
  ControllerProcess ctl(world, lcm_port(1), dir);
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");
  ASSERT_TRUE(wait_idle(ctl)) << ctl.describe();
  EXPECT_NE(notify.text().find("READY=1"), std::string::npos) << notify.text();
  ctl.publish_path(lcm_adapt::to_message(u_turn_path(), 12, 0));
  std::this_thread::sleep_for(200ms);
  ctl.request(orchard::control_request_t::CMD_START, 12);
  ASSERT_TRUE(ctl.wait_status([](const Status& s) { return s.state == Status::STATE_FOLLOWING; }, 3s))
      << ctl.describe();
  std::this_thread::sleep_for(2s);
  EXPECT_GT(world.last_cmd_v(), 0.3);

  // The chassis reports its e-stop (vehicle state 1): ESTOP, zero commanded.
  world.estop = true;
  ASSERT_TRUE(ctl.wait_status([](const Status& s) { return s.state == Status::STATE_ESTOP; }, 2s));
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(world.last_cmd_v(), 0.0);
  EXPECT_TRUE(ctl.status().estop_active);
  ctl.request(orchard::control_request_t::CMD_RESET_ESTOP, 0);  // still pressed: stays
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(ctl.status().state, int8_t{Status::STATE_ESTOP});
  world.estop = false;
  std::this_thread::sleep_for(200ms);
  ctl.request(orchard::control_request_t::CMD_RESET_ESTOP, 0);
  ASSERT_TRUE(ctl.wait_status([](const Status& s) { return s.state == Status::STATE_IDLE; }, 2s));

  // Chassis feedback lost while following: FAULT with the reason, and a controlled stop.
  ctl.request(orchard::control_request_t::CMD_START, 12);
  ASSERT_TRUE(ctl.wait_status([](const Status& s) { return s.state == Status::STATE_FOLLOWING; }, 3s));
  std::this_thread::sleep_for(1500ms);
  world.feedback_cut = true;
  ASSERT_TRUE(ctl.wait_status([](const Status& s) { return s.state == Status::STATE_FAULT; }, 2s));
  EXPECT_EQ(ctl.status().fault_text, "chassis feedback lost");
  std::this_thread::sleep_for(1500ms);
  EXPECT_EQ(world.last_cmd_v(), 0.0);

  // GNSS gone after a reset: a START is refused into FAULT (gnss stale).
  world.feedback_cut = false;
  world.gnss_cut = true;
  std::this_thread::sleep_for(1000ms);  // beyond gnss_timeout_s (0.5 s)
  ctl.request(orchard::control_request_t::CMD_RESET_FAULT, 0);
  ASSERT_TRUE(ctl.wait_status([](const Status& s) { return s.state == Status::STATE_IDLE; }, 2s));
  ctl.request(orchard::control_request_t::CMD_START, 12);
  ASSERT_TRUE(ctl.wait_status([](const Status& s) { return s.state == Status::STATE_FAULT; }, 2s));
  EXPECT_EQ(ctl.status().fault_text, "gnss stale");

  const int64_t before = world.commands();
  EXPECT_EQ(ctl.terminate(), 0);
  EXPECT_GT(world.commands(), before);  // it kept commanding (zero) until it stopped
  EXPECT_EQ(world.last_cmd_v(), 0.0);
  EXPECT_NE(notify.text().find("STOPPING=1"), std::string::npos) << notify.text();
  EXPECT_GE(notify.watchdogs(), 10);  // about 2 a second (WATCHDOG_USEC 1 s) over ~12 s
}

int64_t rejects_on(const Status& s, const std::string& channel) {
  for (int i = 0; i < s.num_reject_channels; ++i) {
    if (s.reject_channel[i] == channel) return s.reject_count[i];
  }
  return 0;
}

// The "No authentication" finding: a stranger's START (unsigned, or signed with another
// key, or a stale or replayed copy of a genuine one) is refused and counted with its reason;
// only the key holder's fresh START drives.
TEST(ControllerSignatures, OnlyAFreshSignedStartDrives) {
  const test_support::TestDir dir;
  World world(world_config(dir));
  ControllerProcess ctl(world, lcm_port(2), dir);
  ASSERT_TRUE(wait_idle(ctl)) << ctl.describe();
  EXPECT_EQ(ctl.status().auth_mode, "signed");
  ctl.publish_path(lcm_adapt::to_message(u_turn_path(), 13, 0));
  std::this_thread::sleep_for(200ms);

  orchard::control_request_t stranger{};
  stranger.command = orchard::control_request_t::CMD_START;
  stranger.path_id = 13;
  ctl.publish_request(stranger);  // unsigned
  ASSERT_TRUE(ctl.wait_status([](const Status& s) { return s.auth_unsigned >= 1; }, 2s));
  Status s = ctl.status();
  EXPECT_EQ(s.state, int8_t{Status::STATE_IDLE});
  EXPECT_NE(s.request_refused.find("unsigned"), std::string::npos) << s.request_refused;
  EXPECT_EQ(s.auth_last_reject, "CONTROL_REQUEST: unsigned");
  EXPECT_GE(rejects_on(s, ch::kControlRequest), 1);

  const test_support::TestDir other_dir("other");
  test_support::TestKey other(other_dir);
  ctl.publish_request(other.sign(ch::kControlRequest, stranger));  // another key
  lcm_adapt::Signer late(ctl.key().key(), 9);
  orchard::control_request_t stale = stranger;
  late.sign_at(ch::kControlRequest, stale, lcm_adapt::signing_now_10us() - 500'000);  // 5 s old
  ctl.publish_request(stale);
  ASSERT_TRUE(ctl.wait_status([](const Status& st) {
    return st.auth_bad_mac >= 1 && st.auth_stale >= 1;
  }, 2s)) << ctl.status().auth_last_reject;
  EXPECT_EQ(ctl.status().state, int8_t{Status::STATE_IDLE});

  const orchard::control_request_t genuine = ctl.request(orchard::control_request_t::CMD_START, 13);
  ASSERT_TRUE(ctl.wait_status([](const Status& st) { return st.state == Status::STATE_FOLLOWING; }, 3s))
      << ctl.status().request_refused;
  EXPECT_EQ(ctl.status().request_refused, "");
  ctl.request(orchard::control_request_t::CMD_STOP, 0);
  ASSERT_TRUE(ctl.wait_status([](const Status& st) {
    return st.state != Status::STATE_FOLLOWING && st.state != Status::STATE_STOPPING;
  }, 5s)) << int(ctl.status().state);
  const int8_t stopped_state = ctl.status().state;
  ctl.publish_request(genuine);  // the captured START, sent again
  ASSERT_TRUE(ctl.wait_status([](const Status& st) { return st.auth_replayed >= 1; }, 2s));
  std::this_thread::sleep_for(300ms);
  s = ctl.status();
  EXPECT_EQ(s.state, stopped_state);
  EXPECT_NE(s.auth_last_reject.find("replayed"), std::string::npos) << s.auth_last_reject;
  EXPECT_GE(s.auth_accepted, 3);  // PATH, START, STOP
  std::printf("signatures: accepted %lld, unsigned %lld, bad mac %lld, stale %lld, replayed %lld\n",
              static_cast<long long>(s.auth_accepted), static_cast<long long>(s.auth_unsigned),
              static_cast<long long>(s.auth_bad_mac), static_cast<long long>(s.auth_stale),
              static_cast<long long>(s.auth_replayed));
  EXPECT_EQ(ctl.terminate(), 0);
}

// A key file the controller may not trust (mode 0644): it runs, publishes status, and refuses
// every PATH and START, saying why.
TEST(ControllerSignatures, WithoutAUsableKeyEveryCommandIsRefused) {
  const test_support::TestDir dir;
  World world(world_config(dir));
  const std::string loose = dir.file("loose.key");
  ASSERT_EQ(lcm_adapt::write_key_file(loose), "");
  ASSERT_EQ(::chmod(loose.c_str(), 0644), 0);
  ControllerProcess ctl(world, lcm_port(3), dir, Security{{"--key", loose}, true});
  ASSERT_TRUE(wait_idle(ctl)) << ctl.describe();
  const std::string mode = ctl.status().auth_mode;
  EXPECT_EQ(mode.rfind("refusing: key file " + loose, 0), 0u) << mode;
  EXPECT_NE(mode.find("mode 0644"), std::string::npos) << mode;
  ctl.publish_path(lcm_adapt::to_message(u_turn_path(), 14, 0));
  std::this_thread::sleep_for(200ms);
  ctl.request(orchard::control_request_t::CMD_START, 14);
  ASSERT_TRUE(ctl.wait_status([](const Status& s) { return s.auth_no_key >= 2; }, 2s));
  std::this_thread::sleep_for(300ms);
  const Status s = ctl.status();
  EXPECT_EQ(s.state, int8_t{Status::STATE_IDLE});
  EXPECT_NE(s.request_refused.find("no key"), std::string::npos) << s.request_refused;
  EXPECT_EQ(ctl.terminate(), 0);
}

// --insecure is the one opt-out: unsigned commands drive, and status says so.
TEST(ControllerSignatures, InsecureAcceptsUnsigned) {
  const test_support::TestDir dir;
  World world(world_config(dir));
  ControllerProcess ctl(world, lcm_port(4), dir, Security{{"--insecure"}, false});
  ASSERT_TRUE(wait_idle(ctl)) << ctl.describe();
  EXPECT_EQ(ctl.status().auth_mode, "insecure");
  ctl.publish_path(lcm_adapt::to_message(u_turn_path(), 15, 0));
  std::this_thread::sleep_for(200ms);
  ctl.request(orchard::control_request_t::CMD_START, 15);
  ASSERT_TRUE(ctl.wait_status([](const Status& s) { return s.state == Status::STATE_FOLLOWING; }, 3s))
      << ctl.status().request_refused;
  EXPECT_EQ(ctl.status().auth_unsigned, 0);
  EXPECT_EQ(ctl.terminate(), 0);
}

}  // namespace
}  // namespace orchard::testing
