#include "planner/app/service.hpp"

#include <lcm/lcm-cpp.hpp>
#include <spdlog/spdlog.h>

#include <cerrno>
#include <chrono>
#include <orchard_lcm/channels.hpp>

#include "planner/app/lcm_convert.hpp"
#include "planner/core/row_detection.hpp"

namespace orchard::planner::app {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

PlannerService::PlannerService(AppConfig config, std::vector<Row> rows)
    : config_(std::move(config)), fixed_rows_(std::move(rows)) {}

std::optional<std::string> PlannerService::set_map(const common::OccupancyGrid& grid) {
  try {
    auto planner = std::make_unique<Planner>(grid, config_.planner);
    std::vector<Row> rows = fixed_rows_;
    field_report_ = "rows from the field file";
    if (rows.empty()) {
      const RowDetectionResult det = detect_rows(grid, config_.rows);
      if (!det.ok) return "row detection: " + det.reason;
      rows = det.rows;
      field_report_ = "detected " + std::to_string(rows.size()) + " rows, spacing " +
                      std::to_string(det.spacing_m) + " m (sd " + std::to_string(det.spacing_stddev_m) +
                      "), fit rms " + std::to_string(det.fit_rms_m) + " m";
    }
    field_ = make_field_layout(rows, config_.planner.field);
    planner_ = std::move(planner);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return std::nullopt;
}

std::optional<std::string> PlannerService::on_grid(const orchard::grid_map_t& msg) {
  std::string error;
  const auto grid = to_core(msg, error);
  if (!grid) {
    ++rejected_;
    return error;
  }
  return set_map(*grid);
}

PlannerService::Reply PlannerService::on_request(const orchard::plan_request_t& req, int64_t utime) {
  Reply reply;
  reply.status = orchard::planner_status_t{};  // LCM types leave scalars uninitialised
  auto& st = reply.status;
  st.utime = utime;
  st.request_id = req.request_id;
  st.have_map = have_map();
  if (!planner_) {
    st.message = "no map yet (waiting for GRID_MAP)";
    return reply;
  }
  if (answered_ && answered_->first == req.request_id && req.request_id != 0) {
    Reply again = answered_->second;
    again.status.utime = utime;
    return again;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Pose2 start{req.start_x_m, req.start_y_m, req.start_yaw_rad};
  PlanResult r;
  if (req.mode == orchard::plan_request_t::MODE_COVERAGE) {
    r = planner_->plan_coverage(*field_, {.start = start, .first_lane = req.first_lane,
                                          .last_lane = req.last_lane, .smooth = req.smooth != 0});
  } else if (req.mode == orchard::plan_request_t::MODE_GOAL) {
    r = planner_->plan_goal({.start = start, .goal = {req.goal_x_m, req.goal_y_m, req.goal_yaw_rad},
                             .smooth = req.smooth != 0});
  } else {
    st.message = "unknown mode " + std::to_string(req.mode);
    return reply;
  }
  st.planning_time_s = seconds_since(t0);
  st.lanes_requested = r.stats.lanes_requested;
  st.num_skipped = static_cast<int32_t>(r.stats.skipped.size());
  for (const LaneSkip& k : r.stats.skipped) {
    st.skipped_lanes.push_back(k.lane);
    st.skipped_reasons.push_back(k.reason);
  }
  if (!r.ok) {
    st.message = r.reason;
    return reply;
  }
  if (req.speed_mps > 0.0) {  // a cruise-speed override scales the profile's caps
    PlannerConfig c = config_.planner;
    const double f = req.speed_mps / c.speed.cruise_speed_mps;
    c.speed.cruise_speed_mps = req.speed_mps;
    c.speed.turn_speed_mps *= f;
    c.speed.transit_speed_mps *= f;
    apply_speed_profile(r.path.mutable_samples(), c.speed);
  }
  st.success = true;
  st.path_id = next_path_id_++;
  st.length_m = r.stats.length_m;
  st.lanes_covered = r.stats.lanes_covered;
  st.max_abs_curvature_radpm = r.stats.max_abs_curvature_radpm;
  st.turn_summary = turn_summary(r.stats);
  st.message = "ok: " + std::to_string(r.path.size()) + " samples, turns " + r.stats.turn_mode;
  if (!r.stats.skipped.empty()) {
    st.message += ", " + std::to_string(r.stats.skipped.size()) + " of " + std::to_string(r.stats.lanes_requested) + " lanes skipped";
  }
  reply.path = to_lcm(r.path, st.path_id, utime);
  latest_ = reply.path;
  answered_ = std::make_pair(req.request_id, reply);
  return reply;
}

int run_service(PlannerService& service, const std::string& lcm_url, double republish_period_s,
                const std::atomic<bool>& stop) {
  lcm::LCM lcm(lcm_url);
  if (!lcm.good()) {
    spdlog::error("cannot open LCM at '{}'", lcm_url);
    return 2;
  }
  struct Handler {
    PlannerService& service;
    lcm::LCM& lcm;
    void grid(const lcm::ReceiveBuffer*, const std::string&, const orchard::grid_map_t* msg) {
      if (const auto err = service.on_grid(*msg)) {
        spdlog::warn("GRID_MAP rejected: {}", *err);
      } else {
        spdlog::info("new map {}x{} at {} m; {}", msg->width, msg->height, msg->resolution_m, service.field_report());
      }
    }
    void request(const lcm::ReceiveBuffer*, const std::string&, const orchard::plan_request_t* msg) {
      const int64_t now = std::chrono::duration_cast<std::chrono::microseconds>(
                              std::chrono::system_clock::now().time_since_epoch()).count();
      const Reply reply = service.on_request(*msg, now);
      if (reply.path) lcm.publish(orchard::channels::kPath, &*reply.path);
      lcm.publish(orchard::channels::kPlannerStatus, &reply.status);
      spdlog::info("request {}: {}", msg->request_id, reply.status.message);
    }
    using Reply = PlannerService::Reply;
  } handler{service, lcm};
  lcm.subscribe(orchard::channels::kGridMap, &Handler::grid, &handler);
  lcm.subscribe(orchard::channels::kPlanRequest, &Handler::request, &handler);
  spdlog::info("serving on {} (map: {})", lcm_url, service.have_map() ? "loaded" : "waiting for GRID_MAP");
  auto last_publish = std::chrono::steady_clock::now();
  while (!stop.load()) {
    if (lcm.handleTimeout(100) < 0) {
      if (stop.load() || errno == EINTR) continue;  // a stop signal interrupted the wait
      spdlog::error("LCM handle failed");
      return 3;
    }
    if (republish_period_s > 0.0 && service.latest_path() && seconds_since(last_publish) >= republish_period_s) {
      lcm.publish(orchard::channels::kPath, &*service.latest_path());
      last_publish = std::chrono::steady_clock::now();
    }
  }
  return 0;
}

}  // namespace orchard::planner::app
