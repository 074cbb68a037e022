// The mission's LCM conversation against a planner and a controller played by the test
// (loopback, ports 7872..7882: one per test, as ctest runs them in parallel processes; under
// the machine-wide LCM test lock).
#include "tools/mission/mission_link.hpp"

#include <gtest/gtest.h>
#include <orchard/control_request_t.hpp>
#include <orchard/controller_status_t.hpp>
#include <orchard/path_request_t.hpp>
#include <orchard/plan_request_t.hpp>
#include <orchard/planner_status_t.hpp>
#include <orchard/robot_pose_t.hpp>
#include <orchard/sim_clock_t.hpp>
#include <orchard/tracking_t.hpp>
#include <orchard_lcm/channels.hpp>

#include <sys/stat.h>

#include <atomic>
#include <cstdio>
#include <lcm/lcm-cpp.hpp>
#include <thread>
#include <vector>

#include "common/path.hpp"
#include "lcm_adapt/decode.hpp"
#include "lcm_adapt/path_chunks.hpp"
#include "lcm_adapt/path_sender.hpp"
#include "tests/support/lcm_wait.hpp"
#include "tests/support/test_key.hpp"

namespace orchard::mission {
namespace {

using namespace std::chrono_literals;
namespace ch = orchard::channels;
using Status = orchard::controller_status_t;
std::string url(int test_index) { return test_support::lcm_url(7872 + test_index); }

common::Path straight_path(int n) {
  std::vector<common::PathSample> samples;
  for (int i = 0; i < n; ++i) {
    common::PathSample p;
    p.x_m = 0.5 * i;
    p.y_m = 1.0;
    p.yaw_rad = 0.0;
    p.curvature_radpm = 0.0;
    p.speed_mps = 1.0;
    p.s_m = 0.5 * i;
    p.kind = common::SegmentKind::kRow;
    samples.push_back(p);
  }
  return common::Path(std::move(samples));
}

/// orchard-planner as the mission sees it: answers PLAN_REQUEST with PLANNER_STATUS and then
/// the path as PATH_CHUNK messages (through lcm_adapt's PathSender, as the planner does), and
/// re-sends the chunks a PATH_REQUEST names.
struct FakePlanner {
  explicit FakePlanner(const std::string& url, bool send_path = true)
      : lcm(url),
        tx(url),
        sender(tx, {}),
        requests(lcm, ch::kPlanRequest, [this, send_path](const orchard::plan_request_t& r) {
          last = r;
          orchard::planner_status_t st{};
          st.utime = r.utime;
          st.request_id = r.request_id;
          st.path_id = 77;
          st.success = true;
          st.message = "3 lanes";
          st.length_m = 123.4;
          st.lanes_covered = 3;
          st.max_abs_curvature_radpm = 1.1;
          st.planning_time_s = 0.25;
          lcm.publish(ch::kPlannerStatus, st);
          if (send_path) sender.send(straight_path(5), 77, r.utime);
        }) {
    resend_sub = lcm.subscribe(ch::kPathRequest, &FakePlanner::on_path_request, this);
  }
  ~FakePlanner() { lcm.unsubscribe(resend_sub); }
  // Runs on the listener's thread, as the PLAN_REQUEST handler does: no lock needed for sender.
  void on_path_request(const lcm::ReceiveBuffer* rb, const std::string&,
                       const orchard::path_request_t*) {
    sender.on_request(rb->data, rb->data_size, lcm_adapt::Limits{});
  }
  test_support::LcmListener lcm;
  lcm::LCM tx;  ///< the sender's instance (publishing only)
  lcm_adapt::PathSender sender;
  orchard::plan_request_t last{};
  test_support::Latest<orchard::plan_request_t> requests;
  lcm::Subscription* resend_sub = nullptr;
};

TEST(MissionLink, PlanRequestGetsStatusAndPath) {
  FakePlanner planner(url(0));
  MissionLink link(url(0));
  PlanRequestSpec spec;
  spec.start_x_m = 1.5;
  spec.first_lane = 2;
  spec.last_lane = 4;
  spec.smooth = false;
  const PlanOutcome out = link.request_plan(spec, 5s);
  ASSERT_TRUE(out.success) << out.message;
  EXPECT_EQ(out.path_id, 77);
  EXPECT_EQ(out.message, "3 lanes");
  EXPECT_DOUBLE_EQ(out.length_m, 123.4);
  EXPECT_EQ(out.lanes_covered, 3);
  EXPECT_DOUBLE_EQ(out.planning_time_s, 0.25);
  EXPECT_EQ(out.samples, 5u);
  const auto req = planner.requests.value();
  EXPECT_EQ(req.mode, int8_t{orchard::plan_request_t::MODE_COVERAGE});
  EXPECT_DOUBLE_EQ(req.start_x_m, 1.5);
  EXPECT_EQ(req.first_lane, 2);
  EXPECT_EQ(req.last_lane, 4);
  EXPECT_FALSE(req.smooth);
  const auto pts = link.path_points();
  ASSERT_EQ(pts.size(), 5u);
  EXPECT_DOUBLE_EQ(pts[4].x(), 2.0);
  const std::optional<orchard::common::Path> path = link.path();
  ASSERT_TRUE(path.has_value());
  ASSERT_EQ(path->samples().size(), 5u);
  EXPECT_DOUBLE_EQ(path->samples()[4].x_m, 2.0);
}

TEST(MissionLink, SilentPlannerTimesOutWithAReason) {
  MissionLink link(url(1));
  const PlanOutcome out = link.request_plan({}, 1s);
  EXPECT_FALSE(out.success);
  EXPECT_EQ(out.message, "no PLANNER_STATUS answered the request within 1 s");
  // Ctrl-C while waiting for the planner ends the wait, not the 300 s timeout.
  int polls = 0;
  const PlanOutcome stopped = link.request_plan({}, 300s, [&] { return ++polls > 3; });
  EXPECT_FALSE(stopped.success);
  EXPECT_EQ(stopped.message, "stopped by the operator");
}

TEST(MissionLink, AnnouncedPathThatNeverComesIsAFailure) {
  FakePlanner planner(url(2), /*send_path=*/false);
  MissionLink link(url(2));
  const PlanOutcome out = link.request_plan({}, 2s);
  EXPECT_FALSE(out.success);
  EXPECT_EQ(out.message, "planner announced path 77 but no PATH arrived");
}

/// A planner on a lossy link: of path 78's three chunks the first send loses chunk 1; a
/// PATH_REQUEST gets the chunks it names.
struct LossyPlanner {
  explicit LossyPlanner(const std::string& url)
      : lcm(url),
        chunks(lcm_adapt::make_chunks(straight_path(2500), 78, 1, 1000)),
        requests(lcm, ch::kPlanRequest, [this](const orchard::plan_request_t& r) {
          orchard::planner_status_t st{};
          st.utime = r.utime;
          st.request_id = r.request_id;
          st.path_id = 78;
          st.success = true;
          lcm.publish(ch::kPlannerStatus, st);
          for (const auto& c : chunks) {
            if (c.chunk_index != 1) lcm.publish(ch::kPathChunk, c);
          }
        }),
        resends(lcm, ch::kPathRequest, [this](const orchard::path_request_t& r) {
          ++path_requests;
          if (r.path_id != 78) return;
          for (const int32_t i : r.missing) lcm.publish(ch::kPathChunk, chunks.at(static_cast<std::size_t>(i)));
        }) {}
  test_support::LcmListener lcm;
  std::vector<orchard::path_chunk_t> chunks;
  std::atomic<int> path_requests{0};
  test_support::Latest<orchard::plan_request_t> requests;
  test_support::Latest<orchard::path_request_t> resends;
};

// The planner stops re-publishing once the controller holds the path, so the mission asks for
// what it lost itself (it waited for the whole timeout, then failed, on the paper plot's path).
TEST(MissionLink, LostPathChunksAreAskedForOnPathRequest) {
  LossyPlanner planner(url(10));
  MissionLink link(url(10));
  const PlanOutcome out = link.request_plan({}, 10s);
  ASSERT_TRUE(out.success) << out.message;
  EXPECT_EQ(out.samples, 2500u);
  EXPECT_GE(out.path_requests, 1);
  EXPECT_GE(planner.path_requests.load(), 1);
  const auto pts = link.path_points();
  ASSERT_EQ(pts.size(), 2500u);
  EXPECT_DOUBLE_EQ(pts[1500].x(), 750.0);  // from the chunk that was lost
}

/// orchard-controller as the mission sees it: CMD_START for path 77 makes it follow, TRACKING
/// advances 1 m per message, and at `end_s` it reports `end_state`.
struct FakeController {
  FakeController(const std::string& url, int8_t end_state, double end_s)
      : lcm(url),
        requests(lcm, ch::kControlRequest, [this](const orchard::control_request_t& r) {
          if (r.command == orchard::control_request_t::CMD_START && r.path_id == 77) started = true;
          if (r.command == orchard::control_request_t::CMD_STOP) stopped = true;
        }) {
    thread = std::thread([this, end_state, end_s] {
      double s = 0.0;
      while (!quit) {
        Status st{};
        st.state = Status::STATE_IDLE;
        st.rate_hz = 50.0;
        st.cycles = 6000;
        st.jitter_p99_us = 42.5;
        st.compute_max_us = 310.0;
        if (started) {
          s += 1.0;
          st.state = s >= end_s ? end_state : Status::STATE_FOLLOWING;
          if (end_state == Status::STATE_FAULT && s >= end_s) st.fault_text = "gnss stale";
          orchard::tracking_t t{};
          t.s_m = s >= end_s && end_state == Status::STATE_FINISHED ? 0.0 : s;  // reset at the end
          t.lateral_error_m = 0.01;
          lcm.publish(ch::kTracking, t);
        }
        lcm.publish(ch::kControllerStatus, st);
        std::this_thread::sleep_for(50ms);
      }
    });
  }
  ~FakeController() {
    quit = true;
    thread.join();
  }
  test_support::LcmListener lcm;
  std::atomic<bool> started{false}, stopped{false}, quit{false};
  test_support::Latest<orchard::control_request_t> requests;
  std::thread thread;
};

TEST(MissionLink, DriveStartsThePathAndEndsAtFinished) {
  FakeController ctl(url(3), Status::STATE_FINISHED, 10.0);
  MissionLink link(url(3));
  ASSERT_TRUE(link.wait_controller_ready(5s));
  int reports = 0;
  const DriveOutcome out = link.drive(77, 20s, [&](const DriveProgress&) { ++reports; }, {});
  EXPECT_TRUE(out.finished) << out.reason;
  EXPECT_TRUE(ctl.started);
  EXPECT_EQ(out.last.state, int{Status::STATE_FINISHED});
  // Progress is the furthest arc length, not the reset one of the last TRACKING.
  EXPECT_GE(out.last.s_m, 9.0);
  EXPECT_GE(reports, 1);
  // The loop timing is the last CONTROLLER_STATUS's.
  const firmware::LoopStatsSummary timing = link.loop_timing();
  EXPECT_EQ(timing.rate_hz, 50.0);
  EXPECT_EQ(timing.cycles, 6000);
  EXPECT_EQ(timing.jitter_p99_us, 42.5);
  EXPECT_EQ(timing.compute_max_us, 310.0);
}

TEST(MissionLink, FaultEndsTheDriveWithItsText) {
  FakeController ctl(url(4), Status::STATE_FAULT, 5.0);
  MissionLink link(url(4));
  const DriveOutcome out = link.drive(77, 20s, {}, {});
  EXPECT_FALSE(out.finished);
  EXPECT_EQ(out.reason, "fault: gnss stale");
}

TEST(MissionLink, OperatorStopAndTimeout) {
  FakeController never(url(5), Status::STATE_FINISHED, 1e9);
  MissionLink link(url(5));
  int polls = 0;
  const DriveOutcome stopped = link.drive(77, 20s, {}, [&] { return ++polls > 5; });
  EXPECT_EQ(stopped.reason, "stopped by the operator");
  const DriveOutcome late = link.drive(77, 1s, {}, {});
  EXPECT_EQ(late.reason, "timed out after 1 s");
  link.stop_robot();
  for (int i = 0; i < 100 && !never.stopped; ++i) std::this_thread::sleep_for(10ms);
  EXPECT_TRUE(never.stopped);
}

TEST(MissionLink, TruthIsThinnedToFiveCentimetres) {
  test_support::LcmListener tx(url(6));
  MissionLink link(url(6));
  std::thread sender([&] {
    std::this_thread::sleep_for(100ms);
    for (int i = 0; i <= 100; ++i) {  // 1 cm steps along x over 1 m
      orchard::robot_pose_t p{};
      p.x_m = 0.01 * i;
      tx.publish(ch::kSimTruth, p);
      std::this_thread::sleep_for(2ms);
    }
  });
  // No controller here: the wait times out, handling the SIM_TRUTH messages meanwhile.
  EXPECT_FALSE(link.wait_controller_ready(2s));
  sender.join();
  const auto& t = link.truth_points();
  // 0, 0.05, ..., 1.00 m: 21, or a few fewer where rounding puts a step just under 5 cm.
  ASSERT_GE(t.size(), 17u);
  EXPECT_LE(t.size(), 21u);
  EXPECT_GE(t.back().x(), 0.95);
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_GE((t[i] - t[i - 1]).norm(), 0.05 - 1e-9);
}

// With the run's key every CONTROL_REQUEST and PLAN_REQUEST the mission sends verifies as link
// kLinkMission (each re-send with a fresh timestamp); an unusable key file is an error.
TEST(MissionLink, SignsItsRequestsWithTheRunKey) {
  const test_support::TestDir dir;
  test_support::TestKey key(dir);
  test_support::LcmListener lcm(url(7));
  lcm_adapt::Verifier verifier(key.key(), {});
  std::atomic<int> verified{0}, refused{0};
  const auto check = [&](const std::string& channel, auto m) {
    const bool ok = verifier.verify(channel, m, lcm_adapt::signing_now_10us()).ok() &&
                    m.sig.link_id == lcm_adapt::kLinkMission;
    ++(ok ? verified : refused);
  };
  test_support::Latest<orchard::control_request_t> stops(
      lcm, ch::kControlRequest, [&](const auto& r) { check(ch::kControlRequest, r); });
  test_support::Latest<orchard::plan_request_t> plans(
      lcm, ch::kPlanRequest, [&](const auto& r) { check(ch::kPlanRequest, r); });
  MissionLink link(url(7), key.path());
  link.stop_robot();
  link.stop_robot();
  (void)link.request_plan({}, 2s);  // nobody answers: re-sent each second
  for (int i = 0; i < 100 && verified < 4; ++i) std::this_thread::sleep_for(10ms);
  EXPECT_GE(verified.load(), 4);  // two STOPs, at least two PLAN_REQUESTs
  EXPECT_EQ(refused.load(), 0);
  ::chmod(key.path().c_str(), 0644);
  EXPECT_THROW(MissionLink(url(7), key.path()), std::runtime_error);
}

/// A simulator and an orchard-controller --sim-clock in one: SIM_CLOCK ticks of 20 ms every
/// `wall_per_tick` (simulated time runs 20 ms / wall_per_tick times faster than the wall, from
/// an epoch far from the wall clock's); CONTROLLER_STATUS every 0.25 s simulated, stamped on
/// that clock. CMD_START for path 77 (after `ignore_starts` of them were dropped) makes it
/// follow; it reports FINISHED `drive_s` simulated seconds later. Heartbeats and their stamps
/// are recorded.
struct FakeSimAndController {
  static constexpr int64_t kEpochUs = 1'500'000'000'000'000;  // 2017: not the wall clock
  FakeSimAndController(const std::string& url, std::chrono::microseconds wall_per_tick,
                       double drive_s, int ignore_starts = 0)
      : lcm(url),
        requests(lcm, ch::kControlRequest, [this, ignore_starts](const orchard::control_request_t& r) {
          if (r.command == orchard::control_request_t::CMD_START && r.path_id == 77) {
            if (++starts > ignore_starts && follow_from_us < 0) follow_from_us = now_us.load();
          }
          if (r.command == orchard::control_request_t::CMD_HEARTBEAT) {
            ++heartbeats;
            if (r.utime < kEpochUs || r.utime > now_us.load()) ++heartbeats_off_clock;
          }
        }) {
    thread = std::thread([this, wall_per_tick, drive_s] {
      orchard::sim_clock_t tick{};
      tick.period_s = 0.02;
      for (int64_t k = 1; !quit; ++k) {
        tick.tick = k;
        tick.utime = kEpochUs + k * 20'000;
        now_us = tick.utime;
        lcm.publish(ch::kSimClock, tick);
        if (k % 12 == 0) {  // 0.24 s
          Status st{};
          st.utime = tick.utime;
          const int64_t f = follow_from_us.load();
          st.state = f < 0 ? Status::STATE_IDLE
                           : (tick.utime - f >= static_cast<int64_t>(drive_s * 1e6) ? Status::STATE_FINISHED
                                                                                   : Status::STATE_FOLLOWING);
          lcm.publish(ch::kControllerStatus, st);
        }
        std::this_thread::sleep_for(wall_per_tick);
      }
    });
  }
  ~FakeSimAndController() {
    quit = true;
    thread.join();
  }
  double sim_s() const { return static_cast<double>(now_us.load() - kEpochUs) * 1e-6; }
  test_support::LcmListener lcm;
  std::atomic<int64_t> now_us{kEpochUs}, follow_from_us{-1};
  std::atomic<int> starts{0}, heartbeats{0}, heartbeats_off_clock{0};
  std::atomic<bool> quit{false};
  test_support::Latest<orchard::control_request_t> requests;
  std::thread thread;
};

// --fast: the drive is paced on SIM_CLOCK, not the wall. Simulated time runs ~10x the wall
// here, so a heartbeat every 0.2 s of wall time would give ~10 over the 20 s simulated drive;
// on the simulated clock it is ~100, each stamped with simulated time.
TEST(MissionLink, DriveOnTheSimClockIsPacedInSimulatedTime) {
  FakeSimAndController world(url(8), 2000us, 20.0);
  MissionLink link(url(8), "", /*sim_clock=*/true);
  const DriveOutcome out = link.drive(77, 120s, {}, {});
  ASSERT_TRUE(out.finished) << out.reason;
  EXPECT_EQ(out.starts_sent, 1);
  EXPECT_EQ(world.starts.load(), 1);
  // FOLLOWING and FINISHED are stamped on the controller's (simulated) clock, 0.24 s apart at
  // the status period: 20 s of simulated drive, whatever the wall took.
  EXPECT_NEAR(out.controller_drive_s(), 20.0, 0.3);
  EXPECT_GE(out.heartbeats_sent, 50);
  EXPECT_LE(out.heartbeats_sent, 101);
  EXPECT_GE(world.heartbeats.load(), 45);  // loopback multicast: a few may be lost
  EXPECT_EQ(world.heartbeats_off_clock.load(), 0);
  std::printf("sim-clock drive: %.1f s simulated on the controller's clock in %.1f s wall, %lld "
              "heartbeats sent, %d received\n",
              out.controller_drive_s(), out.last.elapsed_s,
              static_cast<long long>(out.heartbeats_sent), world.heartbeats.load());
  EXPECT_THROW(MissionLink("udpm://239.255.76.67:7881?ttl=1", "", true), std::invalid_argument);
}

// A lost START is sent again once a status stamped after it still says IDLE; the timeout is
// simulated seconds (at ~10x, 3 s of wall would be ~30 s simulated).
TEST(MissionLink, LostStartIsResentAndTheTimeoutIsSimulated) {
  {
    FakeSimAndController world(url(9), 2000us, 2.0, /*ignore_starts=*/1);
    MissionLink link(url(9), "", true);
    const DriveOutcome out = link.drive(77, 120s, {}, {});
    ASSERT_TRUE(out.finished) << out.reason;
    EXPECT_EQ(out.starts_sent, 2);
  }
  FakeSimAndController never(url(9), 2000us, 1e9, /*ignore_starts=*/1000000);
  MissionLink link(url(9), "", true);
  const double t0 = never.sim_s();
  const DriveOutcome late = link.drive(77, 3s, {}, {});
  const double ran = never.sim_s() - t0;
  EXPECT_EQ(late.reason, "timed out after 3 s");
  EXPECT_GE(ran, 3.0);
  EXPECT_LT(ran, 8.0) << "the drive's timeout ran on the wall clock";
  EXPECT_GE(late.starts_sent, 2);  // unanswered STARTs re-sent, at most one a simulated second
  EXPECT_LE(late.starts_sent, 4);
}

}  // namespace
}  // namespace orchard::mission
