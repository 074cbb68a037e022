#include "planner/core/planner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "planner/core/line_of_sight.hpp"
#include "planner/core/polyline_repair.hpp"
#include "planner/core/reasons.hpp"

namespace orchard::planner {
namespace {

using common::SegmentKind;

// Point at arc length s along a polyline, and the index of the segment it lies on.
Eigen::Vector2d point_at(const std::vector<Eigen::Vector2d>& pts, double s, std::size_t& seg) {
  double acc = 0.0;
  for (seg = 0; seg + 1 < pts.size(); ++seg) {
    const double len = (pts[seg + 1] - pts[seg]).norm();
    if (acc + len >= s || seg + 2 == pts.size()) {
      const double t = len > 0.0 ? std::clamp((s - acc) / len, 0.0, 1.0) : 0.0;
      return pts[seg] + t * (pts[seg + 1] - pts[seg]);
    }
    acc += len;
  }
  seg = 0;
  return pts.front();
}

}  // namespace

void validate(const PlannerConfig& c) {
  if (!(c.smoothing.r_min_m > 0.0)) throw std::invalid_argument("PlannerConfig: smoothing.r_min_m must be positive");
  if (!(c.smoothing.ds_m > 0.0) || c.smoothing.ds_m > 1.0) throw std::invalid_argument("PlannerConfig: smoothing.ds_m must be in (0, 1] m");
  if (c.smoothing.corner_slack < 1.0) throw std::invalid_argument("PlannerConfig: smoothing.corner_slack must be >= 1");
  if (c.max_lane_skip < 1) throw std::invalid_argument("PlannerConfig: max_lane_skip must be >= 1");
  if (!(c.lead_m >= 0.0)) throw std::invalid_argument("PlannerConfig: lead_m must be >= 0");
  if (!(c.detour_margin_m > 0.0)) throw std::invalid_argument("PlannerConfig: detour_margin_m must be positive");
  if (!(c.max_lane_trim_m >= 0.0)) throw std::invalid_argument("PlannerConfig: max_lane_trim_m must be >= 0");
  if (c.astar.heuristic_weight < 1.0) throw std::invalid_argument("PlannerConfig: astar.heuristic_weight must be >= 1");
  if (c.astar.turn_penalty < 0.0) throw std::invalid_argument("PlannerConfig: astar.turn_penalty must be >= 0");
  validate(c.speed);
}

Planner::Planner(const common::OccupancyGrid& grid, const PlannerConfig& config)
    : config_(config), map_(grid, config.cost_map), astar_(config.astar) {
  validate(config_);
}

Planner::Route Planner::astar_route(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                    SegmentKind kind, const CostMap& map) {
  Route r;
  const auto a = map.grid().world_to_cell(from.x(), from.y());
  const auto b = map.grid().world_to_cell(to.x(), to.y());
  if (!a || !b) {
    r.reason = "point " + xy(a ? to : from) + " lies outside the map";
    return r;
  }
  const SearchGrid sg{map.width(), map.height(), map.blocked(), map.clearance_cost()};
  const GridPathResult g = astar_.plan(sg, *a, *b);
  expansions_ += g.expansions;
  if (!g.found) {
    r.reason = "A* from " + xy(from) + " to " + xy(to) + ": " + g.reason;
    return r;
  }
  std::vector<Eigen::Vector2d> pts = prune_line_of_sight(map, cells_to_points(map, g.cells));
  pts.front() = from;
  pts.back() = to;
  for (const auto& p : pts) r.waypoints.push_back({p, kind});
  r.ok = true;
  return r;
}

std::optional<std::string> Planner::smoothable(std::vector<Waypoint>& local) {
  const RepairResult rep = repair_for_smoothing(map_, local, config_.smoothing);
  if (!rep.ok) return rep.reason;
  const SmoothResult sm = smooth_polyline(rep.waypoints, config_.smoothing);
  if (!sm.ok) return sm.reason;
  const auto samples = sample_primitives(sm.primitives, 0.1);
  if (const auto hit = first_collision(map_, samples)) {
    return "the smoothed route touches an obstacle near " + xy({samples[*hit].x_m, samples[*hit].y_m});
  }
  local = rep.waypoints;
  return std::nullopt;
}

Planner::Route Planner::transit(const Pose2& start, const Eigen::Vector2d& entry,
                                const Eigen::Vector2d& entry_dir, const Eigen::Vector2d& after) {
  Route r;
  const Eigen::Vector2d s(start.x_m, start.y_m);
  if (auto why = why_not_free(map_, "start", s)) {
    r.reason = *why;
    return r;
  }
  const Eigen::Vector2d to_entry = entry - s;
  const bool aligned = to_entry.norm() < 0.05 ||
                       (to_entry.normalized().dot(entry_dir) > std::cos(M_PI / 180.0));
  if (aligned && segment_free(map_, s, entry)) {
    r.ok = true;
    r.waypoints.push_back({s, SegmentKind::kTransit, true});
    return r;
  }
  const Eigen::Vector2d heading(std::cos(start.yaw_rad), std::sin(start.yaw_rad));
  const Eigen::Vector2d s1 = s + config_.lead_m * heading;
  Eigen::Vector2d e0 = entry - config_.lead_m * entry_dir;
  if (!segment_free(map_, e0, entry)) e0 = entry;
  r.reason = "no transit";
  // First honour the start heading with a straight lead; if that cannot be smoothed, let
  // the route leave the start in any direction.
  for (int use_lead = 1; use_lead >= 0; --use_lead) {
    if (use_lead && !segment_free(map_, s, s1)) continue;
    Route a = astar_route(use_lead ? s1 : s, e0, SegmentKind::kTransit, map_);
    if (!a.ok) {
      r.reason = a.reason;
      continue;
    }
    std::vector<Waypoint> local{{s, SegmentKind::kTransit, true}};
    local.insert(local.end(), a.waypoints.begin() + (use_lead ? 0 : 1), a.waypoints.end());
    local.push_back({entry, SegmentKind::kRow, true});
    if ((after - entry).norm() > 1e-9) local.push_back({after, SegmentKind::kRow, true});
    if (const auto fail = smoothable(local)) {
      r.reason = "transit: " + *fail;
      continue;
    }
    while (!local.empty() && (local.back().p_m - entry).norm() > 1e-9) local.pop_back();
    local.pop_back();  // the entry itself belongs to what follows
    r.waypoints = std::move(local);
    r.ok = true;
    return r;
  }
  return r;
}

bool Planner::passage_past(const std::vector<Eigen::Vector2d>& lane, double depth_m, bool at_start,
                           double spacing_m) const {
  // Flood fill over the cells free for the inflated point robot, inside the strip between the
  // lane's neighbouring rows (half a spacing each side) from just past the clutter to 2 m
  // beyond the lane's end: does the lane connect to its headland past the clutter?
  const Eigen::Vector2d end = at_start ? lane.front() : lane.back();
  const Eigen::Vector2d dir = at_start ? (lane[1] - lane[0]).normalized()
                                       : (lane[lane.size() - 2] - lane.back()).normalized();  // into the lane
  const double inside_m = depth_m + 0.5;  // the seed's depth
  const double half = 0.5 * spacing_m;
  const common::OccupancyGrid& g = map_.grid();
  auto uv = [&](int cx, int cy) {
    const Eigen::Vector2d p(g.origin_x_m + (cx + 0.5) * g.resolution_m, g.origin_y_m + (cy + 0.5) * g.resolution_m);
    const Eigen::Vector2d d = p - end;
    return Eigen::Vector2d(d.dot(dir), dir.x() * d.y() - dir.y() * d.x());
  };
  auto inside = [&](int cx, int cy) {
    if (map_.is_blocked(cx, cy)) return false;
    const Eigen::Vector2d q = uv(cx, cy);
    return q.x() >= -2.0 && q.x() <= inside_m && std::abs(q.y()) <= half;
  };
  std::vector<Eigen::Vector2i> stack;
  std::vector<uint8_t> seen(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), 0);
  // Seeds: the free cells of the strip's cross-section at the seed's depth.
  for (double v = -half; v <= half; v += 0.5 * g.resolution_m) {
    const Eigen::Vector2d p = end + inside_m * dir + v * Eigen::Vector2d(-dir.y(), dir.x());
    const auto c = g.world_to_cell(p.x(), p.y());
    if (c && inside(c->x(), c->y()) && !seen[g.index(c->x(), c->y())]) {
      seen[g.index(c->x(), c->y())] = 1;
      stack.push_back(*c);
    }
  }
  while (!stack.empty()) {
    const Eigen::Vector2i c = stack.back();
    stack.pop_back();
    if (uv(c.x(), c.y()).x() <= 0.0) return true;  // out of the lane's end
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = c.x() + dx, ny = c.y() + dy;
        if (!g.in_bounds(nx, ny) || seen[g.index(nx, ny)] || !inside(nx, ny)) continue;
        seen[g.index(nx, ny)] = 1;
        stack.push_back({nx, ny});
      }
    }
  }
  return false;
}

Planner::Route Planner::lane_route(const std::vector<Eigen::Vector2d>& lane, double spacing_m,
                                   std::size_t& detours) {
  Route r;
  double total = 0.0;
  for (std::size_t i = 1; i < lane.size(); ++i) total += (lane[i] - lane[i - 1]).norm();
  r.lane_length_m = total;
  const double step = 0.5 * map_.resolution_m();
  // Blocked stretches along the lane, as arc-length intervals.
  std::vector<std::pair<double, double>> blocked;
  std::size_t seg = 0;
  for (double s = 0.0; s <= total; s += step) {
    const bool free = map_.is_free_m(point_at(lane, s, seg));
    // Stretches closer than two detour margins are one: a detour ending inside the next
    // stretch has nowhere to rejoin the lane (mapped clutter comes in clusters).
    if (!free && (blocked.empty() || s - blocked.back().second > 2.0 * config_.detour_margin_m + 2.0 * step)) blocked.push_back({s, s});
    if (!free) blocked.back().second = s;
  }
  // A detour must leave the lane a straight lead (3 R_min) after its start and rejoin it one
  // before its end: the headland turns are checked from straight lane ends, and a detour
  // meeting a lane end would meet the turn's corner at an angle nothing checked. A blocked
  // stretch closer than that to an end (clutter at the lane mouth: end posts, anchors) trims
  // the lane instead: it is entered or left where it is free, a detour margin from the
  // clutter, if that is within max_lane_trim_m of the end; the turn then joins the trimmed end.
  const double lead = 3.0 * config_.smoothing.r_min_m;
  double s_begin = 0.0, s_end = total;
  std::size_t first_gap = 0, last_gap = blocked.size();  // the stretches inside [s_begin, s_end]
  // Like a detour, the trimmed lane starts a straight lead past the clutter's margin, so the
  // turn that threads past the clutter has room to straighten.
  while (first_gap < last_gap && blocked[first_gap].first - config_.detour_margin_m < s_begin + lead) {
    const double trim = blocked[first_gap].second + config_.detour_margin_m + lead;
    if (trim > config_.max_lane_trim_m) break;
    if (!passage_past(lane, blocked[first_gap].second, true, spacing_m)) {
      r.reason = "lane blocked near " + xy(point_at(lane, blocked[first_gap].first, seg)) + ": no way past it out of the lane";
      return r;
    }
    s_begin = trim;
    ++first_gap;
  }
  while (last_gap > first_gap && blocked[last_gap - 1].second + config_.detour_margin_m + lead > s_end) {
    const double trim = blocked[last_gap - 1].first - config_.detour_margin_m - lead;
    if (total - trim > config_.max_lane_trim_m) break;
    if (!passage_past(lane, total - blocked[last_gap - 1].first, false, spacing_m)) {
      r.reason = "lane blocked near " + xy(point_at(lane, blocked[last_gap - 1].second, seg)) + ": no way past it out of the lane";
      return r;
    }
    s_end = trim;
    --last_gap;
  }
  if ((s_begin > 0.0 || s_end < total) && s_end - s_begin < 2.0 * lead) {
    r.reason = "lane blocked near " + xy(point_at(lane, blocked.empty() ? 0.0 : blocked.front().first, seg)) +
               ": less than " + std::to_string(2.0 * lead) + " m of it is free between its ends";
    return r;
  }
  r.begin_s_m = s_begin;
  r.end_s_m = s_end;
  double s_cursor = s_begin;
  std::size_t seg_cursor = 0;
  r.waypoints.push_back({point_at(lane, s_begin, seg_cursor), SegmentKind::kRow, s_begin > 0.0});
  for (std::size_t g = first_gap; g < last_gap; ++g) {
    const auto [sa, sb] = blocked[g];
    const double a = sa - config_.detour_margin_m, b = sb + config_.detour_margin_m;
    if (a < s_cursor || (s_cursor == s_begin && a < s_begin + lead) || b + lead > s_end) {
      r.reason = "lane blocked near " + xy(point_at(lane, sa, seg)) + " too close to its end to detour";
      if (s_begin > 0.0 || s_end < total) r.reason += " (after trimming the lane to its free part)";
      return r;
    }
    std::size_t seg_a = 0, seg_b = 0, seg_q = 0;
    const Eigen::Vector2d pa = point_at(lane, a, seg_a), pb = point_at(lane, b, seg_b);
    // The detour is checked from a fixed point on the straight lane before it to one after
    // it, so its corners never meet a corner outside the check.
    const double q = std::max(s_cursor, a - 3.0 * config_.smoothing.r_min_m);
    const Eigen::Vector2d pq = point_at(lane, q, seg_q);
    for (std::size_t k = seg_cursor + 1; k <= seg_q; ++k) r.waypoints.push_back({lane[k], SegmentKind::kRow});
    r.waypoints.push_back({pq, SegmentKind::kRow, true});
    for (std::size_t k = seg_q + 1; k <= seg_a; ++k) r.waypoints.push_back({lane[k], SegmentKind::kRow});
    Route d;
    d.reason = "no detour";
    std::vector<Waypoint> local;
    const double tail_s = std::min(s_end, b + 3.0 * config_.smoothing.r_min_m);
    std::size_t seg_tail = 0;
    for (std::size_t attempt = 0; attempt <= config_.replan_margins_m.size() && !d.ok; ++attempt) {
      const CostMap wider = attempt == 0 ? map_ : map_.with_margin(config_.replan_margins_m[attempt - 1]);
      d = astar_route(pa, pb, SegmentKind::kRow, wider);
      if (!d.ok) continue;
      // A detour passes the obstacle inside the lane. One that runs back out of the lane and
      // round through the headland reverses on the lane (the pure pursuit cannot follow it):
      // the lane is blocked across there.
      double detour_m = 0.0;
      for (std::size_t k = 1; k < d.waypoints.size(); ++k) detour_m += (d.waypoints[k].p_m - d.waypoints[k - 1].p_m).norm();
      if (detour_m > 2.0 * (pb - pa).norm() + 4.0) {
        d.ok = false;
        d.reason = "blocked across: the only way past is " + std::to_string(static_cast<int>(detour_m)) +
                   " m round, out of the lane";
        break;
      }
      local = {r.waypoints.back()};
      local.insert(local.end(), d.waypoints.begin(), d.waypoints.end());
      local.push_back({point_at(lane, tail_s, seg_tail), SegmentKind::kRow, true});
      if (const auto fail = smoothable(local)) {
        d.ok = false;
        d.reason = *fail;
      }
    }
    if (!d.ok) {
      r.reason = "obstacle in lane near " + xy(pa) + ": " + d.reason;
      return r;
    }
    r.waypoints.insert(r.waypoints.end(), local.begin() + 1, local.end());
    ++detours;
    s_cursor = tail_s;
    seg_cursor = seg_tail;
  }
  std::size_t seg_end = 0;
  const Eigen::Vector2d p_end = point_at(lane, s_end, seg_end);
  for (std::size_t k = seg_cursor + 1; k <= seg_end; ++k) {
    if ((lane[k] - p_end).norm() > 1e-9) r.waypoints.push_back({lane[k], SegmentKind::kRow});
  }
  r.waypoints.push_back({p_end, SegmentKind::kRow, s_end < total});
  r.ok = true;
  return r;
}

PlanResult Planner::finish(std::vector<Waypoint> polyline, bool smooth) {
  PlanResult out;
  out.polyline = simplify_polyline(polyline);
  SmoothResult sm = smooth ? smooth_polyline(out.polyline, config_.smoothing) : sharp_polyline(out.polyline);
  if (smooth && !sm.ok && out.polyline.size() >= 2) {
    // One corner the smoother cannot take must not sink the route: first repair the polyline
    // where it is too tight (vertices merged or dropped where the straight is free), else keep
    // each such corner sharp and smooth the rest; the sharp corners are reported.
    const std::string strict_reason = sm.reason;
    const RepairResult rep = repair_for_smoothing(map_, out.polyline, config_.smoothing);
    if (rep.ok) sm = smooth_polyline(rep.waypoints, config_.smoothing);
    if (rep.ok && sm.ok) {
      out.polyline = rep.waypoints;
      out.stats.smoothing_repair = "polyline repaired where " + strict_reason;
    } else {
      sm = smooth_polyline(out.polyline, config_.smoothing, CornerFallback::kSharp);
      out.stats.sharp_corners_m = sm.sharp_corners_m;
      out.stats.smoothing_repair = std::to_string(sm.sharp_corners_m.size()) + " corner(s) kept sharp (first: " + strict_reason + ")";
    }
  }
  if (!sm.ok) {
    out.reason = "smoothing failed: " + sm.reason;
    return out;
  }
  std::vector<common::PathSample> samples = sample_primitives(sm.primitives, config_.smoothing.ds_m);
  if (const auto hit = first_collision(map_, samples)) {
    const auto& p = samples[*hit];
    out.reason = std::string("the ") + (smooth ? "smoothed" : "comb") + " path touches an obstacle at " +
                 xy({p.x_m, p.y_m}) + " (" + common::to_string(p.kind) + ")";
    return out;
  }
  apply_speed_profile(samples, config_.speed);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    out.stats.max_abs_curvature_radpm = std::max(out.stats.max_abs_curvature_radpm, std::abs(samples[i].curvature_radpm));
    if (i > 0) {
      const double ds = samples[i].s_m - samples[i - 1].s_m;
      if (ds > 1e-9) {
        out.stats.max_abs_dcurvature_ds = std::max(out.stats.max_abs_dcurvature_ds,
            std::abs(samples[i].curvature_radpm - samples[i - 1].curvature_radpm) / ds);
      }
    }
  }
  if (smooth && out.stats.max_abs_curvature_radpm > 1.0 / config_.smoothing.r_min_m * (1.0 + 1e-3)) {
    out.reason = "internal: curvature " + std::to_string(out.stats.max_abs_curvature_radpm) + " exceeds 1/R_min";
    return out;
  }
  out.path = common::Path(std::move(samples));
  out.stats.length_m = out.path.length_m();
  out.stats.astar_expansions = expansions_;
  out.ok = true;
  return out;
}

PlanResult Planner::plan_goal(const GoalRequest& req) {
  expansions_ = 0;
  PlanResult out;
  const Eigen::Vector2d g(req.goal.x_m, req.goal.y_m);
  if (auto why = why_not_free(map_, "goal", g)) {
    out.reason = *why;
    return out;
  }
  const Eigen::Vector2d goal_dir(std::cos(req.goal.yaw_rad), std::sin(req.goal.yaw_rad));
  Route t = transit(req.start, g, goal_dir, g);
  if (!t.ok) {
    out.reason = t.reason;
    return out;
  }
  t.waypoints.push_back({g, SegmentKind::kTransit});
  out = finish(std::move(t.waypoints), req.smooth);
  return out;
}

}  // namespace orchard::planner
