#include "tools/mission/mission_link.hpp"

#include <algorithm>
#include <lcm/lcm-cpp.hpp>
#include <orchard/control_request_t.hpp>
#include <orchard/controller_status_t.hpp>
#include <orchard/path_request_t.hpp>
#include <orchard/plan_request_t.hpp>
#include <orchard/planner_status_t.hpp>
#include <orchard/robot_pose_t.hpp>
#include <orchard/tracking_t.hpp>
#include <orchard_lcm/channels.hpp>
#include <stdexcept>

#include "common/clock.hpp"
#include "lcm_adapt/convert.hpp"
#include "lcm_adapt/decode.hpp"
#include "lcm_adapt/path_chunks.hpp"
#include "lcm_adapt/reject_counters.hpp"
#include "lcm_adapt/signing.hpp"
#include "lcm_adapt/sim_time.hpp"

namespace orchard::mission {
namespace {
using Clock = std::chrono::steady_clock;

int64_t utime_now() { return common::WallClock().now_ns() / 1000; }
}  // namespace

struct MissionLink::Impl {
  lcm::LCM lcm;
  std::optional<planner_status_t> planner_status;
  std::optional<controller_status_t> controller_status;
  std::optional<tracking_t> tracking;
  std::optional<common::Path> path;   // the latest path assembled from PATH_CHUNK
  int64_t path_id = 0;
  std::vector<Eigen::Vector2d> truth;
  int64_t truth_utime = 0;  ///< newest SIM_TRUTH stamp [us]
  lcm_adapt::Limits limits;
  lcm_adapt::PathAssembler assembler{{}};
  lcm_adapt::RejectCounters rejects;
  std::unique_ptr<lcm_adapt::Signer> signer;  ///< nullptr: unsigned
  lcm_adapt::SimTime sim_time;  ///< the drive's clock: SIM_CLOCK when following it, else wall

  Impl(const std::string& url, const std::string& key_file, bool sim_clock) : lcm(url) {
    if (!lcm.good()) throw std::runtime_error("cannot open LCM at " + url);
    if (sim_clock) sim_time.follow(lcm, url);
    if (!key_file.empty()) {
      const lcm_adapt::KeyLoad key = lcm_adapt::load_key_file(key_file);
      if (!key.ok()) throw std::runtime_error(key.error);
      signer = std::make_unique<lcm_adapt::Signer>(*key.key, lcm_adapt::kLinkMission);
    }
    // Raw subscriptions: every packet is validated by lcm_adapt before use; refusals counted.
    lcm.subscribe(channels::kPlannerStatus, &Impl::on_planner, this);
    lcm.subscribe(channels::kControllerStatus, &Impl::on_controller, this);
    lcm.subscribe(channels::kTracking, &Impl::on_tracking, this);
    lcm.subscribe(channels::kPathChunk, &Impl::on_chunk, this);
    lcm.subscribe(channels::kSimTruth, &Impl::on_truth, this);
  }
  template <class T>
  bool keep(const lcm_adapt::Decoded<T>& d, const std::string& channel) {
    if (!d) rejects.count(channel, d.error);
    return d.ok();
  }
  void on_truth(const lcm::ReceiveBuffer* rb, const std::string& ch) {
    const auto m = lcm_adapt::decode_robot_pose(rb->data, rb->data_size, limits);
    if (!keep(m, ch)) return;
    truth_utime = std::max(truth_utime, m.value->utime);
    const Eigen::Vector2d p(m.value->x_m, m.value->y_m);
    if (truth.empty() || (truth.back() - p).norm() >= 0.05) truth.push_back(p);
  }
  void on_planner(const lcm::ReceiveBuffer* rb, const std::string& ch) {
    auto m = lcm_adapt::decode_planner_status(rb->data, rb->data_size, limits);
    if (keep(m, ch)) planner_status = std::move(*m.value);
  }
  void on_controller(const lcm::ReceiveBuffer* rb, const std::string& ch) {
    auto m = lcm_adapt::decode_controller_status(rb->data, rb->data_size, limits);
    if (keep(m, ch)) controller_status = std::move(*m.value);
  }
  void on_tracking(const lcm::ReceiveBuffer* rb, const std::string& ch) {
    auto m = lcm_adapt::decode_tracking(rb->data, rb->data_size, limits);
    if (keep(m, ch)) tracking = *m.value;
  }
  void on_chunk(const lcm::ReceiveBuffer* rb, const std::string& ch) {
    const auto c = lcm_adapt::decode_path_chunk(rb->data, rb->data_size, limits);
    if (!keep(c, ch)) return;
    if (assembler.assembling() && c.value->path_id != assembler.state().path_id &&
        assembler.idle_ns(common::SteadyClock().now_ns()) > 2'000'000'000) {
      assembler.drop();  // a stale partial path must not block the next one
    }
    const auto r = assembler.add(*c.value, common::SteadyClock().now_ns());
    if (r.outcome == lcm_adapt::PathAssembler::Outcome::kCompleted) {
      path = assembler.take();
      path_id = assembler.state().path_id;
    } else if (r.outcome == lcm_adapt::PathAssembler::Outcome::kInvalid ||
               r.outcome == lcm_adapt::PathAssembler::Outcome::kCorrupt) {
      rejects.count(ch, r.error);
    }
  }

  // Handles messages until `done()` or the deadline.
  bool spin_until(Clock::time_point deadline, const std::function<bool()>& done) {
    while (!done()) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      if (left.count() <= 0) return false;
      lcm.handleTimeout(static_cast<int>(std::min<int64_t>(left.count(), 100)));
    }
    return true;
  }
  // The drive's clock [us]: the newest SIM_CLOCK tick when following it (0 before the first),
  // else the wall clock.
  int64_t drive_utime() const { return sim_time.utime_us(); }
  void send(int8_t command, int64_t path_id) {
    control_request_t req{};
    req.utime = sim_time.following() && sim_time.ticks() > 0 ? sim_time.utime_us() : utime_now();
    req.command = command;
    req.path_id = path_id;
    if (signer) signer->sign(channels::kControlRequest, req);
    lcm.publish(channels::kControlRequest, &req);
  }
};

MissionLink::MissionLink(const std::string& lcm_url, const std::string& key_file, bool sim_clock)
    : impl_(std::make_unique<Impl>(lcm_url, key_file, sim_clock)) {}
MissionLink::~MissionLink() = default;

bool MissionLink::wait_controller_ready(std::chrono::seconds timeout) {
  return impl_->spin_until(Clock::now() + timeout,
                           [&] { return impl_->controller_status.has_value(); });
}

PlanOutcome MissionLink::request_plan(const PlanRequestSpec& spec, std::chrono::seconds timeout,
                                      const std::function<bool()>& stop) {
  plan_request_t req{};
  req.request_id = utime_now();
  req.mode = plan_request_t::MODE_COVERAGE;
  req.start_x_m = spec.start_x_m;
  req.start_y_m = spec.start_y_m;
  req.start_yaw_rad = spec.start_yaw_rad;
  req.first_lane = spec.first_lane;
  req.last_lane = spec.last_lane;
  req.smooth = spec.smooth;
  req.speed_mps = spec.speed_mps;
  PlanOutcome out;
  const auto deadline = Clock::now() + timeout;
  auto answered = [&] {
    return impl_->planner_status && impl_->planner_status->request_id == req.request_id;
  };
  auto stopped = [&] { return stop && stop(); };
  auto answered_or_stopped = [&] { return answered() || stopped(); };
  while (!answered() && !stopped() && Clock::now() < deadline) {
    req.utime = utime_now();
    if (impl_->signer) impl_->signer->sign(channels::kPlanRequest, req);  // fresh each re-send
    impl_->lcm.publish(channels::kPlanRequest, &req);
    impl_->spin_until(std::min(deadline, Clock::now() + std::chrono::seconds(1)), answered_or_stopped);
  }
  if (stopped()) {
    out.message = "stopped by the operator";
    return out;
  }
  if (!answered()) {
    out.message = "no PLANNER_STATUS answered the request within " +
                  std::to_string(timeout.count()) + " s";
    return out;
  }
  const planner_status_t st = *impl_->planner_status;
  out.success = st.success;
  out.message = st.message;
  out.path_id = st.path_id;
  out.length_m = st.length_m;
  out.lanes_covered = st.lanes_covered;
  out.max_abs_curvature_radpm = st.max_abs_curvature_radpm;
  out.planning_time_s = st.planning_time_s;
  out.lanes_requested = st.lanes_requested;
  out.turn_summary = st.turn_summary;
  for (int i = 0; i < st.num_skipped && i < static_cast<int>(st.skipped_lanes.size()) &&
                  i < static_cast<int>(st.skipped_reasons.size()); ++i) {
    out.skipped.emplace_back(st.skipped_lanes[i], st.skipped_reasons[i]);
  }
  if (!st.success) return out;
  // Chunks lost on the way (a large path on a loaded host) are asked for again on PATH_REQUEST,
  // as the controller does: the planner stops re-publishing once the controller holds the path.
  auto have_path = [&] { return impl_->path && impl_->path_id == st.path_id; };
  auto have_path_or_stopped = [&] { return have_path() || stopped(); };
  Impl& m = *impl_;
  while (!have_path() && !stopped() && Clock::now() < deadline) {
    m.spin_until(std::min(deadline, Clock::now() + std::chrono::milliseconds(500)), have_path_or_stopped);
    const int64_t now_ns = common::SteadyClock().now_ns();
    if (!have_path() && m.assembler.assembling() && m.assembler.state().path_id == st.path_id &&
        m.assembler.idle_ns(now_ns) >= 300'000'000) {
      const orchard::path_request_t pr = m.assembler.request(utime_now());
      m.lcm.publish(channels::kPathRequest, &pr);
      ++out.path_requests;
    }
  }
  if (!have_path() && stopped()) {
    out.success = false;
    out.message = "stopped by the operator";
    return out;
  }
  if (!have_path()) {
    out.success = false;
    out.message = "planner announced path " + std::to_string(st.path_id) + " but no PATH arrived";
    return out;
  }
  out.samples = impl_->path->size();
  return out;
}

DriveOutcome MissionLink::drive(int64_t path_id, std::chrono::seconds timeout,
                                const std::function<void(const DriveProgress&)>& progress,
                                const std::function<bool()>& stop) {
  DriveOutcome out;
  Impl& m = *impl_;
  const auto start = Clock::now();
  m.lcm.handleTimeout(100);
  // On SIM_CLOCK the drive's clock starts with the first tick (the simulator is up by now).
  while (m.sim_time.following() && m.sim_time.ticks() == 0 && Clock::now() < start + timeout) {
    if (stop && stop()) {
      out.reason = "stopped by the operator";
      return out;
    }
    m.lcm.handleTimeout(100);
  }
  if (m.sim_time.following() && m.sim_time.ticks() == 0) {
    out.reason = "no SIM_CLOCK tick within " + std::to_string(timeout.count()) + " s";
    return out;
  }
  const int64_t t0_us = m.drive_utime();
  const int64_t timeout_us = static_cast<int64_t>(timeout.count()) * 1'000'000;
  const int64_t sim_start_us = m.truth_utime;
  if (m.path) out.last.path_length_m = m.path->length_m();
  constexpr int64_t kStartAnswerUs = 300'000, kStartRetryUs = 1'000'000, kHeartbeatUs = 200'000;
  bool following_seen = false;
  int64_t last_start_us = -1, next_heartbeat_us = 0;
  auto next_report = start;
  while (m.drive_utime() - t0_us < timeout_us) {
    if (stop && stop()) {
      out.reason = "stopped by the operator";
      return out;
    }
    const int64_t now_us = m.drive_utime();
    const controller_status_t* st = m.controller_status ? &*m.controller_status : nullptr;
    if (!following_seen) {
      // START again only when the controller answered (a status stamped after it) without
      // following: the datagram was lost or START was refused (e.g. the path not yet whole).
      const bool unanswered = last_start_us >= 0 && st != nullptr &&
                              st->utime >= last_start_us + kStartAnswerUs &&
                              st->state != controller_status_t::STATE_FOLLOWING;
      const bool silent = last_start_us >= 0 && now_us - last_start_us >= 5 * kStartRetryUs;
      if (last_start_us < 0 || ((unanswered || silent) && now_us - last_start_us >= kStartRetryUs)) {
        m.send(control_request_t::CMD_START, path_id);
        last_start_us = now_us;
        ++out.starts_sent;
      }
    } else if (now_us >= next_heartbeat_us) {
      m.send(control_request_t::CMD_HEARTBEAT, path_id);
      next_heartbeat_us = now_us + kHeartbeatUs;
      ++out.heartbeats_sent;
    }
    // Returns at each message (SIM_CLOCK ticks, TRACKING): the loop follows simulated time.
    m.lcm.handleTimeout(following_seen || m.sim_time.following() ? 20 : 100);
    if (m.tracking) {
      // Progress is the furthest arc length reached (TRACKING resets s once FINISHED).
      out.last.s_m = std::max(out.last.s_m, m.tracking->s_m);
      out.last.lateral_error_m = m.tracking->lateral_error_m;
    }
    out.last.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
    if (sim_start_us > 0) out.last.sim_s = static_cast<double>(m.truth_utime - sim_start_us) * 1e-6;
    if (m.controller_status) {
      const controller_status_t& cs = *m.controller_status;
      out.last.state = cs.state;
      out.last.fault_text = cs.fault_text;
      if (cs.state == controller_status_t::STATE_FOLLOWING && !following_seen) {
        following_seen = true;
        out.following_utime = cs.utime;
        next_heartbeat_us = m.drive_utime();
      }
      if (following_seen && cs.state == controller_status_t::STATE_FINISHED) {
        out.finished = true;
        out.finished_utime = cs.utime;
        return out;
      }
      if (cs.state == controller_status_t::STATE_FAULT || cs.state == controller_status_t::STATE_ESTOP) {
        out.reason = std::string(cs.state == controller_status_t::STATE_FAULT ? "fault: " : "e-stop: ") +
                     cs.fault_text;
        return out;
      }
    }
    if (Clock::now() >= next_report) {
      if (progress) progress(out.last);
      next_report = Clock::now() + std::chrono::seconds(1);
    }
  }
  out.reason = "timed out after " + std::to_string(timeout.count()) + " s";
  return out;
}

void MissionLink::stop_robot() { impl_->send(control_request_t::CMD_STOP, 0); }

firmware::LoopStatsSummary MissionLink::loop_timing() const {
  if (!impl_->controller_status) return {};
  return lcm_adapt::loop_stats_of(*impl_->controller_status);
}

std::optional<common::Path> MissionLink::path() const { return impl_->path; }

std::vector<Eigen::Vector2d> MissionLink::path_points() const {
  std::vector<Eigen::Vector2d> out;
  if (!impl_->path) return out;
  for (const common::PathSample& s : impl_->path->samples()) out.emplace_back(s.x_m, s.y_m);
  return out;
}

const std::vector<Eigen::Vector2d>& MissionLink::truth_points() const { return impl_->truth; }

}  // namespace orchard::mission
