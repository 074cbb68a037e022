#include "common/path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/angles.hpp"
#include "common/enum_names.hpp"

namespace orchard::common {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Signed curvature of the circle through three points (Menger curvature) [1/m].
double three_point_curvature(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                             const Eigen::Vector2d& c) {
  const double ab = (b - a).norm(), bc = (c - b).norm(), ca = (a - c).norm();
  const double denom = ab * bc * ca;
  if (denom < 1e-12) return 0.0;
  return 2.0 * cross(b - a, c - b) / denom;
}

}  // namespace

const char* to_string(SegmentKind kind) {
  switch (kind) {
    case SegmentKind::kRow: return "row";
    case SegmentKind::kHeadlandTurn: return "headland_turn";
    case SegmentKind::kTransit: return "transit";
  }
  return "unknown";
}

std::optional<SegmentKind> segment_kind_from_string(const std::string& name) {
  return value_named(name, {SegmentKind::kRow, SegmentKind::kHeadlandTurn, SegmentKind::kTransit});
}

double PathProjection::heading_error_rad(double robot_yaw_rad) const {
  return angle_diff(robot_yaw_rad, path_yaw_rad);
}

Path::Path(std::vector<PathSample> samples) : samples_(std::move(samples)) {}

Path Path::from_points(std::span<const Eigen::Vector2d> points_m, double speed_mps,
                       SegmentKind kind) {
  std::vector<PathSample> out(points_m.size());
  const std::size_t n = points_m.size();
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) s += (points_m[i] - points_m[i - 1]).norm();
    const Eigen::Vector2d d = points_m[std::min(i + 1, n - 1)] - points_m[i > 0 ? i - 1 : 0];
    PathSample& ps = out[i];
    ps.x_m = points_m[i].x();
    ps.y_m = points_m[i].y();
    ps.yaw_rad = (n > 1) ? std::atan2(d.y(), d.x()) : 0.0;
    ps.curvature_radpm = (i > 0 && i + 1 < n)
                             ? three_point_curvature(points_m[i - 1], points_m[i], points_m[i + 1])
                             : 0.0;
    ps.speed_mps = speed_mps;
    ps.s_m = s;
    ps.kind = kind;
  }
  if (n >= 3) {  // ends take the curvature of their neighbour
    out.front().curvature_radpm = out[1].curvature_radpm;
    out.back().curvature_radpm = out[n - 2].curvature_radpm;
  }
  return Path(std::move(out));
}

PathProjection Path::project(const Eigen::Vector2d& p_m) const {
  return project_range(p_m, 0, samples_.size() - 1);
}

PathProjection Path::project_near(const Eigen::Vector2d& p_m, double s_hint_m, double back_m,
                                  double ahead_m) const {
  const std::size_t first = index_at(s_hint_m - back_m);
  const std::size_t last = std::min(index_at(s_hint_m + ahead_m) + 1, samples_.size() - 1);
  return project_range(p_m, first, std::max(last, first + 1));
}

PathProjection Path::project_range(const Eigen::Vector2d& p_m, std::size_t first,
                                   std::size_t last) const {
  PathProjection best;
  double best_d2 = std::numeric_limits<double>::infinity();
  double best_sign = 1.0;
  for (std::size_t i = first; i < last; ++i) {
    const PathSample& a = samples_[i];
    const PathSample& b = samples_[i + 1];
    const Eigen::Vector2d pa(a.x_m, a.y_m), pb(b.x_m, b.y_m);
    const Eigen::Vector2d ab = pb - pa;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p_m - pa).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d c = pa + t * ab;
    const double d2 = (p_m - c).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best.segment_index = i;
      best.t = t;
      best.closest_m = c;
      best_sign = cross(ab, p_m - pa) >= 0.0 ? 1.0 : -1.0;
    }
  }
  const PathSample& a = samples_[best.segment_index];
  const PathSample& b = samples_[best.segment_index + 1];
  best.s_m = a.s_m + best.t * (b.s_m - a.s_m);
  best.lateral_error_m = best_sign * std::sqrt(best_d2);
  best.path_yaw_rad = wrap_angle(a.yaw_rad + best.t * angle_diff(b.yaw_rad, a.yaw_rad));
  best.curvature_radpm = a.curvature_radpm + best.t * (b.curvature_radpm - a.curvature_radpm);
  best.kind = best.t < 0.5 ? a.kind : b.kind;
  return best;
}

std::size_t Path::index_at(double s_m) const {
  if (samples_.size() < 2 || s_m <= samples_.front().s_m) return 0;
  auto it = std::upper_bound(samples_.begin(), samples_.end(), s_m,
                             [](double s, const PathSample& ps) { return s < ps.s_m; });
  const auto idx = static_cast<std::size_t>(it - samples_.begin());
  return std::min(idx == 0 ? 0 : idx - 1, samples_.size() - 2);
}

PathSample Path::at(double s_m) const {
  if (samples_.size() < 2) return samples_.empty() ? PathSample{} : samples_.front();
  const double s = std::clamp(s_m, samples_.front().s_m, samples_.back().s_m);
  const std::size_t i = index_at(s);
  const PathSample& a = samples_[i];
  const PathSample& b = samples_[i + 1];
  const double ds = b.s_m - a.s_m;
  const double t = ds > 0.0 ? std::clamp((s - a.s_m) / ds, 0.0, 1.0) : 0.0;
  PathSample out;
  out.x_m = a.x_m + t * (b.x_m - a.x_m);
  out.y_m = a.y_m + t * (b.y_m - a.y_m);
  out.yaw_rad = wrap_angle(a.yaw_rad + t * angle_diff(b.yaw_rad, a.yaw_rad));
  out.curvature_radpm = a.curvature_radpm + t * (b.curvature_radpm - a.curvature_radpm);
  out.speed_mps = a.speed_mps + t * (b.speed_mps - a.speed_mps);
  out.s_m = s;
  out.kind = t < 0.5 ? a.kind : b.kind;
  return out;
}

std::vector<SegmentSpan> Path::segments() const {
  std::vector<SegmentSpan> spans;
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    if (spans.empty() || spans.back().kind != samples_[i].kind) {
      spans.push_back({samples_[i].kind, i, i, samples_[i].s_m, samples_[i].s_m});
    }
    spans.back().last = i;
    spans.back().s_end_m = samples_[i].s_m;
  }
  return spans;
}

std::optional<std::string> validate_path(const Path& path, const PathLimits& limits) {
  if (path.size() < 2) return "path has fewer than 2 samples";
  if (path.size() > limits.max_samples) {
    return "path has " + std::to_string(path.size()) + " samples, more than the limit " +
           std::to_string(limits.max_samples);
  }
  for (std::size_t i = 0; i < path.size(); ++i) {
    const PathSample& p = path[i];
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m) || !std::isfinite(p.yaw_rad) ||
        !std::isfinite(p.curvature_radpm) || !std::isfinite(p.speed_mps) ||
        !std::isfinite(p.s_m)) {
      return "sample " + std::to_string(i) + " is not finite";
    }
    if (p.speed_mps < 0.0 || p.speed_mps > limits.max_speed_mps) {
      return "sample " + std::to_string(i) + " speed " + std::to_string(p.speed_mps) +
             " m/s outside [0, " + std::to_string(limits.max_speed_mps) + "]";
    }
    if (i == 0) continue;
    const PathSample& q = path[i - 1];
    const double step = std::hypot(p.x_m - q.x_m, p.y_m - q.y_m);
    if (step > limits.max_step_m) {
      return "jump of " + std::to_string(step) + " m between samples " + std::to_string(i - 1) +
             " and " + std::to_string(i);
    }
    if (p.s_m < q.s_m) return "arc length decreases at sample " + std::to_string(i);
  }
  if (path.length_m() <= 0.0) return "path has zero length";
  return std::nullopt;
}

}  // namespace orchard::common
