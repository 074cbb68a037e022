#include "planner/app/service.hpp"

#include <lcm/lcm-cpp.hpp>
#include <spdlog/spdlog.h>

#include <cerrno>
#include <chrono>
#include <orchard_lcm/channels.hpp>

#include "lcm_adapt/convert.hpp"
#include "lcm_adapt/path_sender.hpp"
#include "planner/app/map_datum.hpp"
#include "lcm_adapt/sim_time.hpp"
#include "planner/core/row_detection.hpp"

namespace orchard::planner::app {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

PlannerService::PlannerService(AppConfig config, std::vector<Row> rows)
    : config_(std::move(config)), fixed_rows_(std::move(rows)) {}

std::optional<std::string> PlannerService::set_map(const common::OccupancyGrid& received) {
  MapDatumResult in_site = reconcile_map_datum(received, config_.datum, config_.map_datum, "map");
  if (!in_site.grid) return in_site.message;
  const common::OccupancyGrid& grid = *in_site.grid;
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
    if (!in_site.message.empty()) field_report_ += "; " + in_site.message;
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return std::nullopt;
}

std::optional<std::string> PlannerService::on_grid(const orchard::grid_map_t& msg) {
  const auto grid = lcm_adapt::to_core(msg, limits_);
  if (!grid) {
    rejects_.count(orchard::channels::kGridMap, grid.error);
    return grid.error;
  }
  return set_map(*grid.value);
}

void PlannerService::set_security(const ServiceSecurity& s) {
  if (s.insecure) {
    verifier_.reset();
  } else {
    verifier_ = lcm_adapt::verifier_for(s);  // as the controller's bridge builds its own
  }
}

orchard::planner_status_t PlannerService::refusal(const orchard::plan_request_t& req,
                                                  const std::string& why, int64_t utime) const {
  orchard::planner_status_t st{};
  st.utime = utime;
  st.request_id = req.request_id;
  st.have_map = have_map();
  st.message = "PLAN_REQUEST refused: " + why;
  rejects_.fill(st);
  return st;
}

std::optional<std::string> PlannerService::on_grid_bytes(const void* buf, std::size_t len,
                                                         const std::string& channel) {
  auto msg = lcm_adapt::decode_grid_map_msg(buf, len, limits_);
  if (!msg) {
    rejects_.count(channel, msg.error);
    return msg.error;
  }
  orchard::grid_map_t m = std::move(*msg.value);
  if (auto why = authenticate(channel, m)) return "refused: " + *why;
  const auto grid = lcm_adapt::to_core(m, limits_);
  if (!grid) {
    rejects_.count(channel, grid.error);
    return grid.error;
  }
  return set_map(*grid.value);
}

PlannerService::ChunkOutcome PlannerService::on_grid_chunk_bytes(const void* buf, std::size_t len,
                                                                 const std::string& channel) {
  ChunkOutcome out;
  auto chunk = lcm_adapt::decode_grid_chunk(buf, len, limits_);
  if (!chunk) {
    rejects_.count(channel, chunk.error);
    out.error = chunk.error;
    return out;
  }
  if (auto why = authenticate(channel, *chunk.value)) {  // counted by authenticate
    out.error = std::move(why);
    return out;
  }
  const auto r = grid_chunks_.add(*chunk.value);
  using O = lcm_adapt::GridAssembler::Outcome;
  if (r.outcome == O::kInvalid || r.outcome == O::kCorrupt) {
    rejects_.count(channel, r.error);
    out.error = r.error;
  } else if (r.outcome == O::kCompleted) {
    lcm_adapt::AssembledGrid assembled = *grid_chunks_.take();
    assembled.grid.datum = lcm_adapt::to_core(assembled.datum);  // checked by set_map
    out.error = set_map(assembled.grid);
    out.installed = !out.error;
  }
  return out;
}

PlannerService::Reply PlannerService::on_request(const orchard::plan_request_t& req, int64_t utime) {
  Reply reply;
  reply.status = orchard::planner_status_t{};  // LCM types leave scalars uninitialised
  auto& st = reply.status;
  st.utime = utime;
  st.request_id = req.request_id;
  st.have_map = have_map();
  rejects_.fill(st);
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
  if (!r.stats.smoothing_repair.empty()) st.message += "; smoothing: " + r.stats.smoothing_repair;
  for (const LaneCoverage& c : r.stats.lane_coverage) {
    if (c.uncovered_m > 1e-6) {
      spdlog::info("lane {}: covered {:.2f} of {:.2f} m ({:.2f} m uncovered at its blocked ends)", c.lane,
                   c.covered_m, c.length_m, c.uncovered_m);
    }
  }
  for (const Eigen::Vector2d& p : r.stats.sharp_corners_m) spdlog::info("corner kept sharp at ({:.2f}, {:.2f})", p.x(), p.y());
  reply.path = r.path;
  latest_ = std::move(r.path);
  latest_path_id_ = st.path_id;
  answered_ = std::make_pair(req.request_id, reply);
  return reply;
}

int run_service(PlannerService& service, const std::string& lcm_url, double republish_period_s,
                const std::atomic<bool>& stop, bool sim_clock, const ServiceSecurity& security) {
  lcm::LCM lcm(lcm_url);
  if (!lcm.good()) {
    spdlog::error("cannot open LCM at '{}'", lcm_url);
    return 2;
  }
  lcm_adapt::SimTime time;  // the wall clock, or SIM_CLOCK (--sim-clock)
  if (sim_clock) time.follow(lcm, lcm_url);
  service.set_security(security);
  std::optional<lcm_adapt::Signer> signer;
  if (security.insecure) {
    spdlog::warn("*** --insecure: GRID_MAP and PLAN_REQUEST are NOT authenticated and paths go "
                 "out unsigned. Bench/simulation only. ***");
  } else if (security.key) {
    signer.emplace(*security.key, lcm_adapt::kLinkPlanner);
  } else {
    spdlog::error("signatures: {}: refusing every GRID_MAP and PLAN_REQUEST", security.key_error);
  }
  lcm_adapt::PathSenderConfig sender_cfg;
  sender_cfg.datum = service.datum();  // every path names the frame it is in
  lcm_adapt::PathSender sender(lcm, sender_cfg, signer ? &*signer : nullptr);
  struct Handler {
    PlannerService& service;
    lcm::LCM& lcm;
    lcm_adapt::PathSender& sender;
    const lcm_adapt::SimTime& time;
    void refused(const std::string& channel, const std::string& why) {
      if (service.reject(channel, why)) {
        spdlog::warn("{} rejected ({} so far): {}", channel, service.rejects().on(channel), why);
      }
    }
    void grid(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
      const int64_t before = service.rejects().on(channel);
      if (const auto err = service.on_grid_bytes(rbuf->data, rbuf->data_size, channel)) {
        const int64_t n = service.rejects().on(channel);
        if (n == before || (n - 1) % 100 == 0) spdlog::warn("{} refused ({} so far): {}", channel, n, *err);
      } else {
        spdlog::info("new map; {}", service.field_report());
      }
    }
    void chunk(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
      const auto r = service.on_grid_chunk_bytes(rbuf->data, rbuf->data_size, channel);
      if (r.installed) spdlog::info("new map ({}); {}", channel, service.field_report());
      if (r.error) refused(channel, *r.error);
    }
    void request(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
      auto msg = lcm_adapt::decode_plan_request(rbuf->data, rbuf->data_size, service.limits());
      if (!msg) return refused(channel, msg.error);
      const int64_t now = time.utime_us();  // signatures are checked on the wall clock
      if (const auto why = service.authenticate(channel, *msg.value)) {
        const int64_t n = service.rejects().on(channel);
        if (n == 1 || (n - 1) % 100 == 0) spdlog::warn("{} refused ({} so far): {}", channel, n, *why);
        const orchard::planner_status_t st = service.refusal(*msg.value, *why, now);
        lcm.publish(orchard::channels::kPlannerStatus, &st);
        return;
      }
      const Reply reply = service.on_request(*msg.value, now);
      // Status first: a client waiting for the status then reads the chunks that follow.
      lcm.publish(orchard::channels::kPlannerStatus, &reply.status);
      if (reply.path) {
        held = held && reply.status.path_id == sender.path_id();
        sender.send(*reply.path, reply.status.path_id, now);
      }
      spdlog::info("request {}: {}", msg.value->request_id, reply.status.message);
    }
    // A controller holding the latest path whole ends its periodic re-publication: a
    // whole-field path is megabytes, and re-sent every period it floods every socket on the
    // bus (the recorder then loses SIM_TRUTH). Lost chunks are asked for on PATH_REQUEST.
    bool held = false;
    void controller(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
      const auto st = lcm_adapt::decode_controller_status(rbuf->data, rbuf->data_size, service.limits());
      if (!st) return refused(channel, st.error);
      if (!held && st.value->rx_path_complete && st.value->rx_path_id == sender.path_id() &&
          sender.path_id() != 0) {
        held = true;
        spdlog::info("path {} held by the controller: re-publication stops", sender.path_id());
      }
    }
    void resend(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
      const auto n = sender.on_request(rbuf->data, rbuf->data_size, service.limits());
      if (!n) return refused(channel, n.error);
      if (*n.value > 0) spdlog::info("{}: re-sent {} chunks of path {}", channel, *n.value, sender.path_id());
    }
    using Reply = PlannerService::Reply;
  } handler{service, lcm, sender, time};
  lcm.subscribe(orchard::channels::kGridMap, &Handler::grid, &handler);
  lcm.subscribe(orchard::channels::kGridChunk, &Handler::chunk, &handler);
  lcm.subscribe(orchard::channels::kPlanRequest, &Handler::request, &handler);
  lcm.subscribe(orchard::channels::kPathRequest, &Handler::resend, &handler);
  lcm.subscribe(orchard::channels::kControllerStatus, &Handler::controller, &handler);
  spdlog::info("serving on {} (map: {}{})", lcm_url, service.have_map() ? "loaded" : "waiting for GRID_CHUNK",
               sim_clock ? "; stamps on SIM_CLOCK" : "");
  auto last_publish = std::chrono::steady_clock::now();
  while (!stop.load()) {
    if (lcm.handleTimeout(100) < 0) {
      if (stop.load() || errno == EINTR) continue;  // a stop signal interrupted the wait
      spdlog::error("LCM handle failed");
      return 3;
    }
    if (republish_period_s > 0.0 && sender.chunk_count() > 0 && !handler.held &&
        seconds_since(last_publish) >= republish_period_s) {
      sender.republish();
      last_publish = std::chrono::steady_clock::now();
    }
  }
  return 0;
}

}  // namespace orchard::planner::app
