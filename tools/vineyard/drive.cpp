#include "tools/vineyard/drive.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "common/angles.hpp"

namespace orchard::vineyard {
namespace {

using common::PathSample;
using common::SegmentKind;

/// Appends exact straight and circular pieces, sampled every `step` metres.
class RouteBuilder {
 public:
  RouteBuilder(Eigen::Vector2d start, double yaw, double step, double speed)
      : p_(start), yaw_(yaw), step_(step), speed_(speed) {
    samples_.push_back(sample(0.0, SegmentKind::kTransit));
  }
  /// Straight ahead for `length` metres.
  void straight(double length, SegmentKind kind) {
    const Eigen::Vector2d dir(std::cos(yaw_), std::sin(yaw_));
    const Eigen::Vector2d p0 = p_;
    const int n = std::max(1, static_cast<int>(std::ceil(length / step_)));
    for (int i = 1; i <= n; ++i) {
      p_ = p0 + dir * (length * i / n);
      s_ += length / n;
      samples_.push_back(sample(0.0, kind));
    }
  }
  /// A circular arc of `radius`, turning by `angle` (left positive) [rad].
  void arc(double radius, double angle, SegmentKind kind) {
    const double sign = angle > 0 ? 1.0 : -1.0;
    const Eigen::Vector2d centre = p_ + sign * radius * Eigen::Vector2d(-std::sin(yaw_),
                                                                         std::cos(yaw_));
    const double yaw0 = yaw_;
    const double length = radius * std::abs(angle);
    const int n = std::max(2, static_cast<int>(std::ceil(length / step_)));
    for (int i = 1; i <= n; ++i) {
      yaw_ = yaw0 + angle * i / n;
      p_ = centre + sign * radius * Eigen::Vector2d(std::sin(yaw_), -std::cos(yaw_));
      s_ += length / n;
      samples_.push_back(sample(sign / radius, kind));
    }
  }
  common::Path finish() { return common::Path(std::move(samples_)); }
  const Eigen::Vector2d& position() const { return p_; }

 private:
  PathSample sample(double curvature, SegmentKind kind) const {
    return {p_.x(), p_.y(), common::wrap_angle(yaw_), curvature, speed_, s_, kind};
  }
  Eigen::Vector2d p_;
  double yaw_, step_, speed_, s_ = 0.0;
  std::vector<PathSample> samples_;
};

int lane_count(const World& w) { return static_cast<int>(w.rows.size()) + 1; }

common::Path inspection_loop(const World& w, const DriveConfig& c) {
  const int k0 = c.first_lane, k1 = c.first_lane + c.lanes_apart;
  if (c.lanes_apart < 1 || k0 < -1 || k1 > lane_count(w) - 2) {
    throw std::invalid_argument("drive: lanes " + std::to_string(k0) + " and " +
                                std::to_string(k1) + " are not both inside the field (lanes -1.." +
                                std::to_string(lane_count(w) - 2) + ")");
  }
  const double x0 = w.lane_x_m(k0), x1 = w.lane_x_m(k1);
  const double radius = 0.5 * (x1 - x0);
  if (radius + 0.5 > w.config.field.headland_m) {
    throw std::invalid_argument("drive: the U-turn (radius " + std::to_string(radius) +
                                " m) does not fit in the headland");
  }
  const double y0 = w.row_y0_m(), y1 = w.row_y1_m();
  const double half_pi = 0.5 * std::numbers::pi;
  RouteBuilder b({x0, y0 - c.approach_m}, half_pi, c.sample_step_m, c.speed_mps);
  b.straight(c.approach_m, SegmentKind::kTransit);
  b.straight(y1 - y0, SegmentKind::kRow);                       // up lane k0
  b.arc(radius, -std::numbers::pi, SegmentKind::kHeadlandTurn);  // clockwise U-turn east
  b.straight(y1 - y0, SegmentKind::kRow);                       // down lane k1
  b.arc(radius, -std::numbers::pi, SegmentKind::kHeadlandTurn);  // back west, heading north
  b.straight(std::min(c.loop_overlap_m, y1 - y0), SegmentKind::kRow);  // past the start
  return b.finish();
}

common::Path coverage(const World& w, const DriveConfig& c) {
  const double y0 = w.row_y0_m(), y1 = w.row_y1_m();
  const double half_pi = 0.5 * std::numbers::pi;
  const int first = std::max(-1, c.first_lane), last = lane_count(w) - 2;
  std::vector<int> lanes;  // every coverage_lane_step-th lane, and always the last one
  for (int k = first; k < last; k += std::max(1, c.coverage_lane_step)) lanes.push_back(k);
  lanes.push_back(last);
  RouteBuilder b({w.lane_x_m(first), y0 - c.approach_m}, half_pi, c.sample_step_m,
                 c.speed_mps);
  b.straight(c.approach_m, SegmentKind::kTransit);
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    b.straight(y1 - y0, SegmentKind::kRow);
    if (i + 1 == lanes.size()) break;
    const bool north_end = i % 2 == 0;
    const double radius = 0.5 * (w.lane_x_m(lanes[i + 1]) - w.lane_x_m(lanes[i]));
    b.arc(radius, north_end ? -std::numbers::pi : std::numbers::pi, SegmentKind::kHeadlandTurn);
  }
  b.straight(c.approach_m, SegmentKind::kTransit);
  return b.finish();
}

/// Arc length after t seconds of a trapezoidal profile over a route of `length`.
double distance_at(double t, double length, double v, double a) {
  const double t_acc = v / a, d_acc = 0.5 * v * t_acc;
  if (2 * d_acc > length) {  // triangular profile
    const double t_half = std::sqrt(length / a);
    if (t <= t_half) return 0.5 * a * t * t;
    const double tt = std::min(t, 2 * t_half) - t_half;
    return 0.5 * length + a * t_half * tt - 0.5 * a * tt * tt;
  }
  const double t_cruise = (length - 2 * d_acc) / v;
  if (t <= t_acc) return 0.5 * a * t * t;
  if (t <= t_acc + t_cruise) return d_acc + v * (t - t_acc);
  const double tt = std::min(t - t_acc - t_cruise, t_acc);
  return d_acc + v * t_cruise + v * tt - 0.5 * a * tt * tt;
}

}  // namespace

RouteKind route_kind_from_string(const std::string& name) {
  if (name == "inspection_loop") return RouteKind::kInspectionLoop;
  if (name == "coverage") return RouteKind::kCoverage;
  throw std::invalid_argument("unknown route '" + name + "' (inspection_loop or coverage)");
}
const char* to_string(RouteKind kind) {
  return kind == RouteKind::kCoverage ? "coverage" : "inspection_loop";
}

Eigen::Matrix3d rotation_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

common::Path make_route(const World& world, const DriveConfig& config) {
  if (!(config.speed_mps > 0 && config.accel_mps2 > 0 && config.sample_step_m > 0)) {
    throw std::invalid_argument("drive: speed_mps, accel_mps2 and sample_step_m must be > 0");
  }
  return config.route == RouteKind::kCoverage ? coverage(world, config)
                                              : inspection_loop(world, config);
}

Trajectory::Trajectory(std::vector<TrajectorySample> samples, double rate_hz)
    : samples_(std::move(samples)), rate_hz_(rate_hz) {}

TrajectorySample Trajectory::at(double t_s) const {
  if (samples_.empty()) return {};
  const double f = std::clamp(t_s * rate_hz_, 0.0, static_cast<double>(samples_.size() - 1));
  if (samples_.size() < 2) return samples_.front();
  const std::size_t i = std::min(static_cast<std::size_t>(f), samples_.size() - 2);
  const double a = f - static_cast<double>(i);
  const TrajectorySample& p = samples_[i];
  const TrajectorySample& q = samples_[i + 1];
  TrajectorySample out;
  out.t_s = t_s;
  out.p_map_m = p.p_map_m + a * (q.p_map_m - p.p_map_m);
  out.roll_rad = p.roll_rad + a * (q.roll_rad - p.roll_rad);
  out.pitch_rad = p.pitch_rad + a * (q.pitch_rad - p.pitch_rad);
  out.yaw_rad = common::wrap_angle(p.yaw_rad + a * common::angle_diff(q.yaw_rad, p.yaw_rad));
  out.v_mps = p.v_mps + a * (q.v_mps - p.v_mps);
  out.omega_radps = p.omega_radps + a * (q.omega_radps - p.omega_radps);
  out.s_m = p.s_m + a * (q.s_m - p.s_m);
  return out;
}

Eigen::Isometry3d Trajectory::T_map_base(double t_s) const {
  const TrajectorySample s = at(t_s);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotation_rpy(s.roll_rad, s.pitch_rad, s.yaw_rad);
  T.translation() = s.p_map_m;
  return T;
}

void place_on_terrain(const World& world, TrajectorySample& s) {
  // The chassis rests on the terrain: height at the centre, slopes across its footprint.
  const double half_track = 0.35, half_base = 0.45;  // terrain probes under the tracks [m]
  const double x = s.p_map_m.x(), y = s.p_map_m.y();
  const double cy = std::cos(s.yaw_rad), sy = std::sin(s.yaw_rad);
  const auto h = [&](double fx, double fy) {
    return world.ground.height(x + cy * fx - sy * fy, y + sy * fx + cy * fy);
  };
  s.pitch_rad = -std::atan2(h(half_base, 0) - h(-half_base, 0), 2 * half_base);
  s.roll_rad = std::atan2(h(0, half_track) - h(0, -half_track), 2 * half_track);
  s.p_map_m.z() = world.ground.height(x, y);
}

Trajectory drive_route(const World& world, const common::Path& route, const DriveConfig& c) {
  if (c.vehicle == "kinematic") return drive_route_kinematic(world, route, c);
  if (c.vehicle == "plant") return drive_route_plant(world, route, c);
  throw std::invalid_argument("drive.vehicle: expected 'plant' or 'kinematic', got '" +
                              c.vehicle + "'");
}

Trajectory drive_route_kinematic(const World& world, const common::Path& route,
                                 const DriveConfig& c) {
  const double length = route.length_m();
  const double v = c.speed_mps, a = c.accel_mps2;
  const double total_s = length / v + v / a;  // trapezoid duration
  const double duration = c.max_duration_s > 0 ? std::min(total_s, c.max_duration_s) : total_s;
  const int n = static_cast<int>(std::ceil(duration * c.rate_hz)) + 1;
  std::vector<TrajectorySample> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    TrajectorySample s;
    s.t_s = i / c.rate_hz;
    s.s_m = distance_at(s.t_s, length, v, a);
    const common::PathSample ps = route.at(s.s_m);
    const double dt = 1e-3, t_lo = std::max(0.0, s.t_s - dt);
    s.v_mps = (distance_at(s.t_s + dt, length, v, a) - distance_at(t_lo, length, v, a)) /
              (s.t_s + dt - t_lo);
    s.yaw_rad = ps.yaw_rad;
    s.omega_radps = s.v_mps * ps.curvature_radpm;
    s.p_map_m = {ps.x_m, ps.y_m, 0.0};
    place_on_terrain(world, s);
    out.push_back(s);
  }
  return Trajectory(std::move(out), c.rate_hz);
}

}  // namespace orchard::vineyard
