#include "tools/eval/tracking_stats.hpp"

#include <algorithm>
#include <cmath>

namespace orchard::eval {
namespace {

struct Accumulator {
  SegmentStats stats;
  double sum_abs_lat = 0.0, sum_sq_lat = 0.0, sum_abs_head = 0.0;

  void add(const EvalPoint& p, double dt_s, double ds_m) {
    ++stats.samples;
    const double lat = std::abs(p.lateral_m), head = std::abs(p.heading_error_rad);
    sum_abs_lat += lat;
    sum_sq_lat += lat * lat;
    sum_abs_head += head;
    stats.max_abs_lateral_m = std::max(stats.max_abs_lateral_m, lat);
    stats.max_abs_heading_rad = std::max(stats.max_abs_heading_rad, head);
    stats.time_s += dt_s;
    stats.distance_m += ds_m;
  }
  SegmentStats finish() const {
    SegmentStats s = stats;
    if (s.samples > 0) {
      const double n = static_cast<double>(s.samples);
      s.mean_abs_lateral_m = sum_abs_lat / n;
      s.rms_lateral_m = std::sqrt(sum_sq_lat / n);
      s.mean_abs_heading_rad = sum_abs_head / n;
    }
    return s;
  }
};

// True when p lies before the first sample or past the last one along the path's end tangents.
bool beyond_ends(const common::Path& path, const common::PathProjection& pr,
                 const Eigen::Vector2d& p) {
  const auto& s = path.samples();
  const Eigen::Vector2d a0(s[0].x_m, s[0].y_m), a1(s[1].x_m, s[1].y_m);
  const Eigen::Vector2d b0(s[s.size() - 2].x_m, s[s.size() - 2].y_m);
  const Eigen::Vector2d b1(s.back().x_m, s.back().y_m);
  return (pr.segment_index == 0 && (p - a0).dot(a1 - a0) < 0.0) ||
         (pr.segment_index + 2 == s.size() && (p - b1).dot(b1 - b0) > 0.0);
}

}  // namespace

const SegmentStats& TrackingStats::of(common::SegmentKind kind) const {
  switch (kind) {
    case common::SegmentKind::kRow: return row;
    case common::SegmentKind::kHeadlandTurn: return turn;
    case common::SegmentKind::kTransit: return transit;
  }
  return overall;
}

TrackingStats evaluate_tracking(const common::Path& path,
                                std::span<const TrajectorySample> trajectory,
                                const TrackingStatsConfig& config) {
  TrackingStats out;
  out.path_length_m = path.length_m();
  if (path.size() < 2) {
    out.message = "path has fewer than 2 samples";
    return out;
  }
  if (trajectory.empty()) {
    out.message = "trajectory is empty";
    return out;
  }
  Accumulator row, turn, transit, all;
  std::optional<double> s_hint;
  const TrajectorySample* prev = nullptr;
  for (const TrajectorySample& q : trajectory) {
    const Eigen::Vector2d p(q.x_m, q.y_m);
    const double dt = prev ? q.t_s - prev->t_s : 0.0;
    const double ds = prev ? std::hypot(q.x_m - prev->x_m, q.y_m - prev->y_m) : 0.0;
    prev = &q;
    const double ahead_m = config.search_ahead_m + config.search_ahead_per_driven_m * ds;
    const common::PathProjection pr =
        s_hint ? path.project_near(p, *s_hint, config.search_back_m, ahead_m) : path.project(p);
    s_hint = pr.s_m;
    out.progress_m = std::max(out.progress_m, pr.s_m);
    if (std::abs(q.v_mps) < config.min_speed_mps) continue;
    if (config.skip_beyond_ends && beyond_ends(path, pr, p)) continue;
    const EvalPoint e{q.t_s, pr.s_m, pr.lateral_error_m, pr.heading_error_rad(q.yaw_rad), pr.kind};
    out.points.push_back(e);
    all.add(e, dt, ds);
    (e.kind == common::SegmentKind::kRow            ? row
     : e.kind == common::SegmentKind::kHeadlandTurn ? turn
                                                    : transit)
        .add(e, dt, ds);
  }
  out.row = row.finish();
  out.turn = turn.finish();
  out.transit = transit.finish();
  out.overall = all.finish();
  const common::PathSample& last = path.samples().back();
  out.end_distance_m = std::hypot(trajectory.back().x_m - last.x_m, trajectory.back().y_m - last.y_m);
  out.ok = out.overall.samples > 0;
  out.message = out.ok ? "evaluated " + std::to_string(out.overall.samples) + " samples"
                       : "no moving sample projects onto the path";
  return out;
}

}  // namespace orchard::eval
