#include "tools/foxglove/lcm_to_foxglove.hpp"

#include <orchard/chassis_state_t.hpp>
#include <orchard/control_request_t.hpp>
#include <orchard/controller_status_t.hpp>
#include <orchard/drive_cmd_t.hpp>
#include <orchard/gnss_fix_t.hpp>
#include <orchard/grid_chunk_t.hpp>
#include <orchard/grid_map_t.hpp>
#include <orchard/mapper_status_t.hpp>
#include <orchard/path_chunk_t.hpp>
#include <orchard/path_t.hpp>
#include <orchard/plan_request_t.hpp>
#include <orchard/planner_status_t.hpp>
#include <orchard/point_cloud_t.hpp>
#include <orchard/robot_pose_t.hpp>
#include <orchard/tracking_t.hpp>
#include <orchard_lcm/channels.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "lcm_adapt/convert.hpp"
#include "lcm_adapt/decode_as.hpp"
#include "lcm_adapt/grid_chunks.hpp"
#include "lcm_adapt/path_chunks.hpp"

namespace orchard::foxglove {
namespace {

using nlohmann::json;
namespace ch = orchard::channels;
static_assert(std::endian::native == std::endian::little,
              "packed Foxglove fields are little-endian; this writer copies host floats");

json stamp(uint64_t ns) { return {{"sec", ns / 1'000'000'000u}, {"nsec", ns % 1'000'000'000u}}; }
json vec3(double x, double y, double z) { return {{"x", x}, {"y", y}, {"z", z}}; }
json quat(double x, double y, double z, double w) {
  return {{"x", x}, {"y", y}, {"z", z}, {"w", w}};
}
json yaw_quat(double yaw_rad) {
  return quat(0, 0, std::sin(0.5 * yaw_rad), std::cos(0.5 * yaw_rad));
}
json pose(const json& position, const json& orientation) {
  return {{"position", position}, {"orientation", orientation}};
}
json identity_pose() { return pose(vec3(0, 0, 0), quat(0, 0, 0, 1)); }
json rgba(double r, double g, double b, double a = 1.0) {
  return {{"r", r}, {"g", g}, {"b", b}, {"a", a}};
}
json field(const char* name, uint32_t offset, int type) {
  return {{"name", name}, {"offset", offset}, {"type", type}};
}
constexpr int kInt8 = 2, kUint16 = 3, kFloat32 = 7;

/// A SceneEntity with every primitive list present (Foxglove's JSON reader expects them).
json entity(uint64_t ns, const std::string& id) {
  return {{"timestamp", stamp(ns)}, {"frame_id", "map"}, {"id", id},
          {"lifetime", {{"sec", 0}, {"nsec", 0}}}, {"frame_locked", false},
          {"metadata", json::array()}, {"arrows", json::array()}, {"cubes", json::array()},
          {"spheres", json::array()}, {"cylinders", json::array()}, {"lines", json::array()},
          {"triangles", json::array()}, {"texts", json::array()}, {"models", json::array()}};
}

// The project's own messages: every field under its LCM name ----------------------------------
json to_json(const orchard::tracking_t& m) {
  return {{"utime", m.utime}, {"cycle", m.cycle}, {"path_id", m.path_id}, {"s_m", m.s_m},
          {"lateral_error_m", m.lateral_error_m}, {"heading_error_rad", m.heading_error_rad},
          {"lookahead_m", m.lookahead_m}, {"lookahead_x_m", m.lookahead_x_m},
          {"lookahead_y_m", m.lookahead_y_m}, {"curvature_cmd_radpm", m.curvature_cmd_radpm},
          {"integral_m_s", m.integral_m_s}, {"v_cmd_mps", m.v_cmd_mps},
          {"omega_cmd_radps", m.omega_cmd_radps}, {"segment_kind", m.segment_kind},
          {"x_m", m.x_m}, {"y_m", m.y_m}, {"yaw_rad", m.yaw_rad}};
}
json to_json(const orchard::controller_status_t& m) {
  return {{"utime", m.utime}, {"state", m.state}, {"fault_text", m.fault_text},
          {"path_id", m.path_id}, {"cycles", m.cycles}, {"overruns", m.overruns},
          {"rate_hz", m.rate_hz}, {"jitter_p50_us", m.jitter_p50_us},
          {"jitter_p99_us", m.jitter_p99_us}, {"jitter_max_us", m.jitter_max_us},
          {"compute_p50_us", m.compute_p50_us}, {"compute_p99_us", m.compute_p99_us},
          {"compute_max_us", m.compute_max_us}, {"gnss_sentences_ok", m.gnss_sentences_ok},
          {"gnss_sentences_bad", m.gnss_sentences_bad}, {"can_frames_tx", m.can_frames_tx},
          {"can_tx_errors", m.can_tx_errors}, {"can_frames_rx", m.can_frames_rx},
          {"estop_active", m.estop_active != 0}};
}
json to_json(const orchard::drive_cmd_t& m) {
  return {{"utime", m.utime}, {"cycle", m.cycle}, {"v_mps", m.v_mps},
          {"omega_radps", m.omega_radps}, {"enabled", m.enabled != 0}, {"reason", m.reason}};
}
json to_json(const orchard::chassis_state_t& m) {
  return {{"utime", m.utime}, {"v_mps", m.v_mps}, {"omega_radps", m.omega_radps},
          {"odom_left_m", m.odom_left_m}, {"odom_right_m", m.odom_right_m},
          {"battery_v", m.battery_v}, {"vehicle_state", m.vehicle_state},
          {"control_mode", m.control_mode}, {"error_bits", m.error_bits},
          {"frames_received", m.frames_received}, {"frames_rejected", m.frames_rejected}};
}
json to_json(const orchard::planner_status_t& m) {
  return {{"utime", m.utime}, {"request_id", m.request_id}, {"path_id", m.path_id},
          {"success", m.success != 0}, {"message", m.message}, {"length_m", m.length_m},
          {"lanes_covered", m.lanes_covered},
          {"max_abs_curvature_radpm", m.max_abs_curvature_radpm},
          {"planning_time_s", m.planning_time_s}, {"have_map", m.have_map != 0}};
}
json to_json(const orchard::mapper_status_t& m) {
  return {{"utime", m.utime}, {"frames", m.frames}, {"frames_skipped", m.frames_skipped},
          {"keyframes", m.keyframes}, {"loops_accepted", m.loops_accepted},
          {"loops_rejected", m.loops_rejected}, {"frame_time_p50_ms", m.frame_time_p50_ms},
          {"frame_time_p99_ms", m.frame_time_p99_ms}, {"distance_m", m.distance_m},
          {"georeferenced", m.georeferenced != 0}, {"message", m.message}};
}
json to_json(const orchard::plan_request_t& m) {
  return {{"utime", m.utime}, {"request_id", m.request_id}, {"mode", m.mode},
          {"start_x_m", m.start_x_m}, {"start_y_m", m.start_y_m},
          {"start_yaw_rad", m.start_yaw_rad}, {"goal_x_m", m.goal_x_m}, {"goal_y_m", m.goal_y_m},
          {"goal_yaw_rad", m.goal_yaw_rad}, {"first_lane", m.first_lane},
          {"last_lane", m.last_lane}, {"smooth", m.smooth != 0}, {"speed_mps", m.speed_mps}};
}
json to_json(const orchard::control_request_t& m) {
  return {{"utime", m.utime}, {"command", m.command}, {"path_id", m.path_id}};
}
json to_json(const orchard::gnss_fix_t& m) {
  return {{"utime", m.utime}, {"gnss_utime", m.gnss_utime}, {"latitude_deg", m.latitude_deg},
          {"longitude_deg", m.longitude_deg}, {"height_m", m.height_m}, {"east_m", m.east_m},
          {"north_m", m.north_m}, {"up_m", m.up_m}, {"fix_quality", m.fix_quality},
          {"satellites", m.satellites}, {"hdop", m.hdop},
          {"age_of_corrections_s", m.age_of_corrections_s}, {"gst_valid", m.gst_valid != 0},
          {"std_east_m", m.std_east_m}, {"std_north_m", m.std_north_m},
          {"std_up_m", m.std_up_m}, {"heading_valid", m.heading_valid != 0},
          {"heading_true_deg", m.heading_true_deg}, {"yaw_enu_rad", m.yaw_enu_rad},
          {"velocity_valid", m.velocity_valid != 0}, {"speed_mps", m.speed_mps},
          {"course_true_deg", m.course_true_deg}};
}

template <class T>
Schema own_schema(const char* type) {
  return schema_from_sample(std::string("orchard.") + type, to_json(T{}));
}

// Foxglove well-known messages ------------------------------------------------------------------
json location_fix(uint64_t ns, const orchard::gnss_fix_t& m) {
  json cov = json::array();
  for (int i = 0; i < 9; ++i) cov.push_back(0.0);
  if (m.gst_valid) {
    cov[0] = double{m.std_east_m} * m.std_east_m;
    cov[4] = double{m.std_north_m} * m.std_north_m;
    cov[8] = double{m.std_up_m} * m.std_up_m;
  }
  return {{"timestamp", stamp(ns)}, {"frame_id", "gnss"}, {"latitude", m.latitude_deg},
          {"longitude", m.longitude_deg}, {"altitude", m.height_m},
          {"position_covariance", cov}, {"position_covariance_type", m.gst_valid ? 2 : 0}};
}

json point_cloud(uint64_t ns, const orchard::point_cloud_t& m) {
  constexpr uint32_t kStride = 18;  // x y z intensity (float32), ring (uint16)
  const auto n = static_cast<std::size_t>(std::max(0, m.num_points));
  std::vector<uint8_t> data(n * kStride);
  for (std::size_t i = 0; i < n; ++i) {
    uint8_t* p = data.data() + i * kStride;
    std::memcpy(p + 0, &m.x[i], 4);
    std::memcpy(p + 4, &m.y[i], 4);
    std::memcpy(p + 8, &m.z[i], 4);
    std::memcpy(p + 12, &m.intensity[i], 4);
    std::memcpy(p + 16, &m.ring[i], 2);
  }
  const bool placed = m.pose_valid != 0;
  const json p = placed ? pose(vec3(m.pose_xyz_m[0], m.pose_xyz_m[1], m.pose_xyz_m[2]),
                               quat(m.pose_quat_wxyz[1], m.pose_quat_wxyz[2],
                                    m.pose_quat_wxyz[3], m.pose_quat_wxyz[0]))
                        : identity_pose();
  return {{"timestamp", stamp(ns)},
          {"frame_id", placed ? std::string("map") : m.sensor},
          {"pose", p},
          {"point_stride", kStride},
          {"fields", json::array({field("x", 0, kFloat32), field("y", 4, kFloat32),
                                  field("z", 8, kFloat32), field("intensity", 12, kFloat32),
                                  field("ring", 16, kUint16)})},
          {"data", base64(data.data(), data.size())}};
}

json grid(uint64_t ns, const orchard::grid_map_t& m) {
  return {{"timestamp", stamp(ns)},
          {"frame_id", m.frame.empty() ? std::string("map") : m.frame},
          {"pose", pose(vec3(m.origin_x_m, m.origin_y_m, 0), quat(0, 0, 0, 1))},
          {"column_count", m.width},
          {"cell_size", {{"x", m.resolution_m}, {"y", m.resolution_m}}},
          {"row_stride", m.width},
          {"cell_stride", 1},
          {"fields", json::array({field("occupancy", 0, kInt8)})},
          {"data", base64(reinterpret_cast<const uint8_t*>(m.cells.data()), m.cells.size())}};
}

json pose_in_frame(uint64_t ns, const orchard::robot_pose_t& m) {
  return {{"timestamp", stamp(ns)}, {"frame_id", "map"},
          {"pose", pose(vec3(m.x_m, m.y_m, m.z_m), yaw_quat(m.yaw_rad))}};
}

json frame_transform(uint64_t ns, const orchard::robot_pose_t& m, const char* child) {
  return {{"timestamp", stamp(ns)}, {"parent_frame_id", "map"}, {"child_frame_id", child},
          {"translation", vec3(m.x_m, m.y_m, m.z_m)}, {"rotation", yaw_quat(m.yaw_rad)}};
}

json segment_color(int8_t kind) {
  if (kind == orchard::path_t::SEGMENT_HEADLAND_TURN) return rgba(0.95, 0.55, 0.1);
  if (kind == orchard::path_t::SEGMENT_TRANSIT) return rgba(0.6, 0.6, 0.6);
  return rgba(0.15, 0.4, 0.95);
}

json line_strip(const json& points, const json& colors, double width_m) {
  return {{"type", 0}, {"pose", identity_pose()}, {"thickness", width_m},
          {"scale_invariant", false}, {"points", points}, {"color", rgba(1, 1, 1)},
          {"colors", colors}, {"indices", json::array()}};
}

json path_scene(uint64_t ns, const orchard::path_t& m, double width_m) {
  json points = json::array(), colors = json::array();
  for (int i = 0; i < m.num_samples; ++i) {
    points.push_back(vec3(m.x_m[i], m.y_m[i], 0.0));
    colors.push_back(segment_color(m.segment_kind[i]));
  }
  json e = entity(ns, "path");
  e["lines"].push_back(line_strip(points, colors, width_m));
  e["metadata"].push_back({{"key", "path_id"}, {"value", std::to_string(m.path_id)}});
  return {{"deletions", json::array()}, {"entities", json::array({e})}};
}

/// Stamp of the data: the sender's utime when it agrees with the receive time within a
/// second (same wall clock), else the receive time (sender on a simulated or unset clock).
uint64_t data_stamp_ns(int64_t utime, int64_t log_time_us) {
  const bool usable = utime > 0 && std::llabs(utime - log_time_us) < 1'000'000;
  return static_cast<uint64_t>(std::max<int64_t>(0, usable ? utime : log_time_us)) * 1000u;
}

template <class T>
bool decode(std::span<const uint8_t> data, T& msg, std::string& error,
            const lcm_adapt::Limits& limits = {}) {
  // lcm_adapt's validated decode (the one reader of outside bytes).
  auto d = lcm_adapt::decode_as<T>(data.data(), data.size(), limits);
  if (!d) {
    error = "does not decode as " + std::string(T::getTypeName()) + ": " + d.error;
    return false;
  }
  msg = std::move(*d.value);
  return true;
}

}  // namespace

struct LcmToFoxglove::Assemblers {
  lcm_adapt::Limits limits;
  lcm_adapt::GridAssembler grid{limits};
  lcm_adapt::PathAssembler path{{limits, 5.0}};
  int64_t shown_path_id = 0;  ///< the path last emitted (its re-publications are duplicates)
  ChunkStats stats;
};

LcmToFoxglove::~LcmToFoxglove() = default;
LcmToFoxglove::LcmToFoxglove(LcmToFoxglove&&) noexcept = default;
LcmToFoxglove& LcmToFoxglove::operator=(LcmToFoxglove&&) noexcept = default;

const std::vector<std::pair<std::string, std::string>>& LcmToFoxglove::assembled_channels() {
  static const std::vector<std::pair<std::string, std::string>> kAssembled{
      {ch::kGridChunk, ch::kGridMap}, {ch::kPathChunk, ch::kPath}};
  return kAssembled;
}

const ChunkStats& LcmToFoxglove::chunk_stats() const { return assemblers_->stats; }

LcmToFoxglove::LcmToFoxglove(ConverterConfig config)
    : config_(config), assemblers_(std::make_unique<Assemblers>()) {
  topics_ = {
      {ch::kLidarPoints, point_cloud_schema(), ch::kLidarPoints},
      {ch::kGridMap, grid_schema(), ch::kGridMap},
      {ch::kGnssFix, location_fix_schema(), ch::kGnssFix},
      {std::string(ch::kGnssFix) + "/status", own_schema<orchard::gnss_fix_t>("gnss_fix_t"),
       ch::kGnssFix},
      {ch::kRobotPose, pose_in_frame_schema(), ch::kRobotPose},
      {ch::kSlamPose, pose_in_frame_schema(), ch::kSlamPose},
      {ch::kSimTruth, pose_in_frame_schema(), ch::kSimTruth},
      {"/tf", frame_transform_schema(), ""},
      {ch::kPath, scene_update_schema(), ch::kPath},
      {ch::kTracking, own_schema<orchard::tracking_t>("tracking_t"), ch::kTracking},
      {std::string(ch::kTracking) + "/markers", scene_update_schema(), ch::kTracking},
      {ch::kControllerStatus, own_schema<orchard::controller_status_t>("controller_status_t"),
       ch::kControllerStatus},
      {ch::kDriveCmd, own_schema<orchard::drive_cmd_t>("drive_cmd_t"), ch::kDriveCmd},
      {ch::kChassisState, own_schema<orchard::chassis_state_t>("chassis_state_t"),
       ch::kChassisState},
      {ch::kPlannerStatus, own_schema<orchard::planner_status_t>("planner_status_t"),
       ch::kPlannerStatus},
      {ch::kMapperStatus, own_schema<orchard::mapper_status_t>("mapper_status_t"),
       ch::kMapperStatus},
      {ch::kPlanRequest, own_schema<orchard::plan_request_t>("plan_request_t"),
       ch::kPlanRequest},
      {ch::kControlRequest, own_schema<orchard::control_request_t>("control_request_t"),
       ch::kControlRequest},
  };
}

std::size_t LcmToFoxglove::index_of(std::string_view topic) const {
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    if (topics_[i].topic == topic) return i;
  }
  throw std::logic_error("LcmToFoxglove: no topic " + std::string(topic));
}

std::optional<std::size_t> LcmToFoxglove::primary_topic(std::string_view channel) const {
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    if (topics_[i].topic == channel) return i;
  }
  return std::nullopt;
}

ConvertResult LcmToFoxglove::convert(std::string_view channel, std::span<const uint8_t> data,
                                     int64_t log_time_us) {
  if (channel == ch::kGridChunk || channel == ch::kPathChunk) {
    ConvertResult r;
    r.known_channel = true;
    if (channel == ch::kGridChunk) {
      convert_grid_chunk(data, log_time_us, r);
    } else {
      convert_path_chunk(data, log_time_us, r);
    }
    r.ok = r.error.empty();
    if (!r.ok) ++assemblers_->stats.refused;
    return r;
  }
  if (!primary_topic(channel) || channel == "/tf") return {};
  ConvertResult r = convert_known(channel, data, log_time_us);
  r.known_channel = true;
  return r;
}

namespace {

void push(ConvertResult& r, std::size_t topic_index, const json& j, uint64_t ns) {
  // Strings from outside (fault text, planner messages) may not be UTF-8: replace, not throw.
  r.messages.push_back({topic_index, j.dump(-1, ' ', false, json::error_handler_t::replace), ns});
}

/// Counts an assembler's answer to one chunk (GridAssembler or PathAssembler: the same
/// outcomes, PATH_CHUNK also kForeign) into the stats and the result's error; true when the
/// chunk completed its grid or path, which is then take()n.
template <class AssemblerResult>
bool chunk_completed(const AssemblerResult& res, ChunkStats& stats, ConvertResult& r) {
  using O = decltype(res.outcome);
  if (res.outcome == O::kDuplicate) ++stats.duplicates;
  if constexpr (requires { O::kForeign; }) {
    if (res.outcome == O::kForeign) ++stats.foreign;
  }
  if (res.outcome == O::kInvalid || res.outcome == O::kCorrupt) r.error = res.error;
  return res.outcome == O::kCompleted;
}

}  // namespace

void LcmToFoxglove::convert_tracking(std::span<const uint8_t> data, int64_t log_time_us,
                                     ConvertResult& r) {
  orchard::tracking_t m{};  // value-initialised: a failed decode leaves no field indeterminate
  if (!decode(data, m, r.error)) return;
  const std::string channel(ch::kTracking);
  const uint64_t ns = data_stamp_ns(m.utime, log_time_us);
  push(r, index_of(channel), to_json(m), ns);
  if (track_.empty()) track_segment_start_us_ = log_time_us;
  track_.push_back({m.x_m, m.y_m, m.lateral_error_m});
  if (static_cast<double>(log_time_us - track_segment_start_us_) * 1e-6 < config_.track_segment_s) {
    return;
  }
  json points = json::array(), colors = json::array();
  for (const TrackPoint& p : track_) {
    const double u =
        std::clamp(std::abs(p.lateral_error_m) / config_.lateral_error_full_scale_m, 0.0, 1.0);
    points.push_back(vec3(p.x_m, p.y_m, 0.02));
    colors.push_back(rgba(u, 0.8 * (1.0 - u), 0.1));  // green (on the path) to red
  }
  json seg = entity(ns, "track-" + std::to_string(track_segment_count_++));
  seg["lines"].push_back(line_strip(points, colors, 0.05));
  json look = entity(ns, "lookahead");
  look["spheres"].push_back({{"pose", pose(vec3(m.lookahead_x_m, m.lookahead_y_m, 0.1),
                                           quat(0, 0, 0, 1))},
                             {"size", vec3(0.15, 0.15, 0.15)},
                             {"color", rgba(1.0, 0.9, 0.0)}});
  push(r, index_of(channel + "/markers"),
       {{"deletions", json::array()}, {"entities", json::array({seg, look})}}, ns);
  const TrackPoint last = track_.back();
  track_.assign(1, last);  // the next segment starts where this one ended
  track_segment_start_us_ = log_time_us;
}

void LcmToFoxglove::convert_grid_chunk(std::span<const uint8_t> data, int64_t log_time_us,
                                       ConvertResult& r) {
  Assemblers& a = *assemblers_;
  orchard::grid_chunk_t c{};
  if (!decode(data, c, r.error, a.limits)) return;
  ++a.stats.grid_chunks;
  if (!chunk_completed(a.grid.add(c), a.stats, r)) return;
  const std::optional<lcm_adapt::AssembledGrid> g = a.grid.take();
  if (!g) return;
  ++a.stats.grids_assembled;
  const orchard::grid_map_t m = lcm_adapt::to_message(g->grid, g->utime_us);
  const uint64_t ns = data_stamp_ns(g->utime_us, log_time_us);
  push(r, index_of(ch::kGridMap), grid(ns, m), ns);
}

void LcmToFoxglove::convert_path_chunk(std::span<const uint8_t> data, int64_t log_time_us,
                                       ConvertResult& r) {
  Assemblers& a = *assemblers_;
  orchard::path_chunk_t c{};
  if (!decode(data, c, r.error, a.limits)) return;
  ++a.stats.path_chunks;
  if (c.path_id == a.shown_path_id) {  // a re-publication of the path on show
    ++a.stats.duplicates;
    return;
  }
  const int64_t now_ns = log_time_us * 1000;
  // A partial path whose chunks stopped coming must not block the next one (as the mission).
  if (a.path.assembling() && c.path_id != a.path.state().path_id && a.path.stalled(now_ns)) {
    a.path.drop();
  }
  if (!chunk_completed(a.path.add(c, now_ns), a.stats, r)) return;
  const std::optional<common::Path> p = a.path.take();
  if (!p) return;
  ++a.stats.paths_assembled;
  a.shown_path_id = a.path.state().path_id;
  const orchard::path_t m = lcm_adapt::to_message(*p, a.shown_path_id, c.utime);
  const uint64_t ns = data_stamp_ns(c.utime, log_time_us);
  push(r, index_of(ch::kPath), path_scene(ns, m, config_.path_line_width_m), ns);
}

ConvertResult LcmToFoxglove::convert_known(std::string_view channel,
                                           std::span<const uint8_t> data, int64_t log_time_us) {
  ConvertResult r;
  auto add = [&](std::string_view topic, const json& j, uint64_t ns) {
    push(r, index_of(topic), j, ns);
  };
  // Decodes a T and hands it to `show` with its data time (the message's own stamp).
  auto stamped = [&]<class T>(T msg, auto show) {
    if (!decode(data, msg, r.error)) return;
    show(data_stamp_ns(msg.utime, log_time_us), msg);
  };
  auto simple = [&]<class T>(T msg) {
    stamped(msg, [&](uint64_t ns, const T& m) { add(channel, to_json(m), ns); });
  };
  if (channel == ch::kLidarPoints) {
    stamped(orchard::point_cloud_t{}, [&](uint64_t ns, const orchard::point_cloud_t& m) {
      add(channel, point_cloud(ns, m), ns);
    });
  } else if (channel == ch::kGridMap) {
    stamped(orchard::grid_map_t{}, [&](uint64_t ns, const orchard::grid_map_t& m) {
      if (m.width < 0 || m.height < 0 ||
          int64_t{m.width} * m.height != static_cast<int64_t>(m.cells.size())) {
        r.error = "grid_map_t: " + std::to_string(m.width) + " x " + std::to_string(m.height) +
                  " cells but " + std::to_string(m.cells.size()) + " values";
      } else {
        add(channel, grid(ns, m), ns);
      }
    });
  } else if (channel == ch::kGnssFix) {
    stamped(orchard::gnss_fix_t{}, [&](uint64_t ns, const orchard::gnss_fix_t& m) {
      add(channel, location_fix(ns, m), ns);
      add(std::string(channel) + "/status", to_json(m), ns);
    });
  } else if (channel == ch::kRobotPose || channel == ch::kSlamPose || channel == ch::kSimTruth) {
    const char* child = channel == ch::kRobotPose ? "base_link"
                        : channel == ch::kSlamPose ? "base_slam"
                                                   : "base_truth";
    stamped(orchard::robot_pose_t{}, [&](uint64_t ns, const orchard::robot_pose_t& m) {
      add(channel, pose_in_frame(ns, m), ns);
      add("/tf", frame_transform(ns, m, child), ns);
    });
  } else if (channel == ch::kPath) {
    stamped(orchard::path_t{}, [&](uint64_t ns, const orchard::path_t& m) {
      add(channel, path_scene(ns, m, config_.path_line_width_m), ns);
    });
  } else if (channel == ch::kTracking) {
    convert_tracking(data, log_time_us, r);
  } else if (channel == ch::kControllerStatus) {
    simple(orchard::controller_status_t{});
  } else if (channel == ch::kDriveCmd) {
    simple(orchard::drive_cmd_t{});
  } else if (channel == ch::kChassisState) {
    simple(orchard::chassis_state_t{});
  } else if (channel == ch::kPlannerStatus) {
    simple(orchard::planner_status_t{});
  } else if (channel == ch::kMapperStatus) {
    simple(orchard::mapper_status_t{});
  } else if (channel == ch::kPlanRequest) {
    simple(orchard::plan_request_t{});
  } else if (channel == ch::kControlRequest) {
    simple(orchard::control_request_t{});
  }
  r.ok = r.error.empty();
  return r;
}

}  // namespace orchard::foxglove
