// Comb-type full coverage: lane order, headland turns, assembly (Planner::plan_coverage).
//
// Coverage degrades rather than fails. For each lane order tried (adjacent lanes, a lane skip
// of k, bulb turns) the route is built greedily: from the lane just driven, the next pending
// lane is joined by the first turn that fits (U-turn or bulb turns, checked on the map), else
// by an A* detour through the headland; a lane that cannot be joined is deferred (a local
// lane skip) and retried from later lanes. Lanes never joined are left out with the reason.
// The order covering most lanes, then the shortest, is the plan.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "planner/core/line_of_sight.hpp"
#include "planner/core/planner.hpp"
#include "planner/core/reasons.hpp"

namespace orchard::planner {
namespace {

using common::SegmentKind;

std::vector<Eigen::Vector2d> travel_points(const Lane& lane, bool forward) {
  std::vector<Eigen::Vector2d> p = lane.points_m;
  if (!forward) std::reverse(p.begin(), p.end());
  return p;
}

// The turn from the end of one lane's route to the start of the next one's: the lane ends,
// or where a lane blocked at its mouth is left / entered (Planner::lane_route trims it).
TurnEnds ends_between(const Lane& from, bool from_forward, const std::vector<Waypoint>& from_route,
                      const std::vector<Waypoint>& to_route) {
  const auto a = travel_points(from, from_forward);
  TurnEnds e;
  e.exit_m = from_route.back().p_m;
  e.exit_dir = (a[a.size() - 1] - a[a.size() - 2]).normalized();
  e.entry_m = to_route.front().p_m;
  return e;
}

// "u_turn" when every turn is one, "mixed" when shapes differ, "none" without turns.
std::string summarise_turns(const std::vector<std::string>& shapes, int skip, bool smooth) {
  if (!smooth) return "sharp";
  if (shapes.empty()) return "none";
  const bool same = std::all_of(shapes.begin(), shapes.end(), [&](const std::string& s) { return s == shapes.front(); });
  if (!same) return "mixed";
  return skip > 1 ? "skip" + std::to_string(skip) : shapes.front();
}

}  // namespace

std::vector<int> skip_order(int first, int last, int k) {
  std::vector<int> order;
  for (int r = 0; r < k; ++r) {
    for (int i = first + r; i <= last; i += k) order.push_back(i);
  }
  return order;
}

std::string turn_summary(const PlanStats& stats) {
  std::map<std::string, int> counts;
  std::vector<std::string> order;
  for (const auto& shape : stats.turn_shapes) {
    if (counts[shape]++ == 0) order.push_back(shape);
  }
  std::string out;
  for (const auto& shape : order) out += (out.empty() ? "" : ", ") + std::to_string(counts[shape]) + " " + shape;
  if (out.empty()) out = "no turns";
  int trimmed = 0;
  double uncovered = 0.0;
  for (const LaneCoverage& c : stats.lane_coverage) {
    if (c.uncovered_m > 1e-6) {
      ++trimmed;
      uncovered += c.uncovered_m;
    }
  }
  if (trimmed > 0) {
    std::ostringstream os;
    os.precision(1);
    os << std::fixed << "; " << trimmed << " lane" << (trimmed > 1 ? "s" : "") << " trimmed to their free part ("
       << uncovered << " m uncovered)";
    out += os.str();
  }
  if (!stats.sharp_corners_m.empty()) {
    out += "; " + std::to_string(stats.sharp_corners_m.size()) + " corner" + (stats.sharp_corners_m.size() > 1 ? "s" : "") +
           " kept sharp (first at " + xy(stats.sharp_corners_m.front()) + ")";
  }
  return out;
}

bool Planner::Sequence::better_than(const Sequence& other) const {
  if (visits.size() != other.visits.size()) return visits.size() > other.visits.size();
  return cost_m < other.cost_m;
}

std::vector<int> Planner::lanes_in_map(const FieldLayout& field, int first, int last,
                                       std::vector<LaneSkip>& skipped) const {
  std::vector<int> lanes;
  for (int i = first; i <= last; ++i) {
    const auto& pts = field.lanes[i].points_m;
    const auto out = std::find_if(pts.begin(), pts.end(), [&](const Eigen::Vector2d& p) { return !map_.grid().contains(p.x(), p.y()); });
    if (out == pts.end()) {
      lanes.push_back(i);
    } else {
      skipped.push_back({i, "reaches " + xy(*out) + " outside the map: the rows do not fit the map"});
    }
  }
  return lanes;
}

std::vector<Planner::TurnOption> Planner::turn_options(const FieldLayout& field,
                                                       const std::vector<int>& lanes,
                                                       bool smooth) const {
  if (!smooth) return {{1, TurnPolicy::kUTurn}};
  std::vector<TurnOption> options;
  double spacing = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < lanes.size(); ++i) {
    spacing = std::min(spacing, std::abs(field.lanes[lanes[i + 1]].offset_m - field.lanes[lanes[i]].offset_m));
  }
  const double need = u_turn_min_spacing_m(config_.smoothing);
  const int k = lanes.size() < 2 ? 1 : std::max(1, static_cast<int>(std::ceil(need / spacing - 1e-9)));
  const int n = static_cast<int>(lanes.size());
  const TurnPolicy p = config_.turn_policy;
  if (p == TurnPolicy::kUTurn || (p == TurnPolicy::kAuto && k == 1) || n == 1) options.push_back({1, TurnPolicy::kAuto});
  if ((p == TurnPolicy::kSkip || p == TurnPolicy::kAuto) && k > 1 && k <= config_.max_lane_skip && k < n) options.push_back({k, TurnPolicy::kUTurn});
  if (p == TurnPolicy::kBulb || (p == TurnPolicy::kAuto && k > 1)) options.push_back({1, TurnPolicy::kBulb});
  if (options.empty()) options.push_back({1, TurnPolicy::kAuto});
  return options;
}

Planner::Connection Planner::headland_detour(const TurnEnds& ends, bool smooth) {
  Connection c;
  c.shape = "detour";
  const Eigen::Vector2d entry_dir = -ends.exit_dir;
  if (!smooth) {
    const Route r = astar_route(ends.exit_m, ends.entry_m, SegmentKind::kHeadlandTurn, map_);
    if (!r.ok) {
      c.reason = r.reason;
      return c;
    }
    c.waypoints = r.waypoints;
  } else {
    const Pose2 exit{ends.exit_m.x(), ends.exit_m.y(), std::atan2(ends.exit_dir.y(), ends.exit_dir.x())};
    const Eigen::Vector2d after = ends.entry_m + (config_.lead_m + 3.0 * config_.smoothing.r_min_m) * entry_dir;
    const Route r = transit(exit, ends.entry_m, entry_dir, after);
    if (!r.ok) {
      c.reason = r.reason;
      return c;
    }
    c.waypoints = r.waypoints;
    c.waypoints.push_back({ends.entry_m, SegmentKind::kHeadlandTurn, true});
  }
  for (auto& w : c.waypoints) w.kind = SegmentKind::kHeadlandTurn;
  for (std::size_t i = 1; i < c.waypoints.size(); ++i) c.length_m += (c.waypoints[i].p_m - c.waypoints[i - 1].p_m).norm();
  c.ok = true;
  return c;
}

Planner::Connection Planner::connect(const TurnEnds& ends, TurnPolicy policy, bool smooth) {
  const SmoothingConfig& sc = config_.smoothing;
  std::vector<TurnCandidate> candidates;
  if (!smooth) {
    candidates.push_back(make_sharp_turn(ends));
  } else {
    if (policy != TurnPolicy::kBulb) {
      if (auto u = make_u_turn(ends, sc)) candidates.push_back(std::move(*u));
    }
    if (policy == TurnPolicy::kBulb || policy == TurnPolicy::kAuto) {
      for (auto& b : make_bulb_turns(ends, sc)) candidates.push_back(std::move(b));
    }
  }
  std::string why = "no turn shape fits R_min " + std::to_string(sc.r_min_m) + " m";
  for (TurnCandidate& t : candidates) {
    if (const auto fail = check_turn(map_, ends, t, sc)) {
      why = *fail;
      continue;
    }
    return {true, "", to_string(t.shape), std::move(t.waypoints), t.length_m};
  }
  Connection d = headland_detour(ends, smooth);
  if (d.ok && smooth) {
    // Checked like a turn shape: from a fixed point down the lane it leaves to one down the
    // lane it joins, so the corners at the lane ends must fit R_min too (an A* route straight
    // across the headland leaves two right angles only the lane spacing apart).
    const Eigen::Vector2d t = ends.exit_dir.normalized();
    const double lead = 3.0 * sc.r_min_m;
    std::vector<Waypoint> local{{ends.exit_m - lead * t, SegmentKind::kRow, true}};
    local.insert(local.end(), d.waypoints.begin(), d.waypoints.end());
    local.push_back({ends.entry_m - lead * t, SegmentKind::kRow, true});
    if (const auto fail = smoothable(local)) {
      d.ok = false;
      d.reason = "not smoothable: " + *fail;
    } else {
      d.waypoints.assign(local.begin() + 1, local.end() - 1);
    }
  }
  if (!d.ok) d.reason = why + "; A* detour through the headland: " + d.reason;
  return d;
}

const Planner::Route& Planner::lane_route_cached(const FieldLayout& field, int lane, bool forward) {
  const auto key = std::make_pair(lane, forward);
  auto it = lane_routes_.find(key);
  if (it == lane_routes_.end()) {
    std::size_t detours = 0;
    it = lane_routes_.emplace(key, lane_route(travel_points(field.lanes[lane], forward), field.spacing_m, detours)).first;
    lane_detours_[key] = detours;
  }
  return it->second;
}

Planner::Sequence Planner::build_sequence(const FieldLayout& field, std::vector<int> pending,
                                          bool forward0, TurnPolicy policy,
                                          const CoverageRequest& req) {
  Sequence seq;
  std::map<int, std::string> why;  // the latest reason each pending lane could not be joined
  const Eigen::Vector2d s(req.start.x_m, req.start.y_m);
  // The first lane: the first pending lane that is drivable and reachable from the start.
  for (std::size_t j = 0; j < pending.size() && seq.visits.empty(); ++j) {
    const int lane = pending[j];
    const Route& r = lane_route_cached(field, lane, forward0);
    if (!r.ok) {
      why[lane] = "lane blocked: " + r.reason;
      continue;
    }
    const auto pts = travel_points(field.lanes[lane], forward0);
    const Eigen::Vector2d dir0 = (pts[1] - pts[0]).normalized();
    const Eigen::Vector2d entry = r.waypoints.front().p_m;
    const double after = std::min((r.waypoints[1].p_m - entry).norm(), config_.lead_m + 3.0 * config_.smoothing.r_min_m);
    const Route t = transit(req.start, entry, dir0, entry + after * dir0);
    if (!t.ok) {
      why[lane] = "transit from the start: " + t.reason;
      continue;
    }
    seq.transit = t.waypoints;
    seq.cost_m = (entry - s).norm();
    seq.visits.push_back({lane, forward0});
    pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(j));
  }
  // Paper P5 (comb-type full coverage): every lane driven once, each in the direction opposite
  // to the one before (!cur.forward), lanes joined by headland turns. Next: the first pending
  // lane in order that a turn reaches, trying turns to at most max_lane_skip + 1 drivable
  // lanes before giving up on the rest.
  while (!seq.visits.empty() && !pending.empty()) {
    const LaneVisit cur = seq.visits.back();
    bool joined = false;
    int tried = 0;
    for (std::size_t j = 0; j < pending.size() && tried <= config_.max_lane_skip && !joined; ++j) {
      const int lane = pending[j];
      const Route& r = lane_route_cached(field, lane, !cur.forward);
      if (!r.ok) {
        why[lane] = "lane blocked: " + r.reason;
        continue;
      }
      ++tried;
      const Route& from = lane_routes_.at({cur.lane, cur.forward});
      Connection c = connect(ends_between(field.lanes[cur.lane], cur.forward, from.waypoints, r.waypoints), policy, req.smooth);
      if (!c.ok) {
        why[lane] = "turn from lane " + std::to_string(cur.lane) + ": " + c.reason;
        continue;
      }
      seq.cost_m += c.length_m;
      seq.turns.push_back(std::move(c));
      seq.visits.push_back({lane, !cur.forward});
      pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(j));
      joined = true;
    }
    if (!joined) break;
  }
  for (int lane : pending) {
    seq.skipped.push_back({lane, why.count(lane) ? why[lane] : "not reached from lane " + std::to_string(seq.visits.empty() ? -1 : seq.visits.back().lane)});
  }
  return seq;
}

PlanResult Planner::assemble(const Sequence& seq, bool smooth) {
  std::vector<Waypoint> poly = seq.transit;
  std::size_t detours = 0;
  std::vector<LaneCoverage> lanes;
  for (std::size_t i = 0; i < seq.visits.size(); ++i) {
    const auto key = std::make_pair(seq.visits[i].lane, seq.visits[i].forward);
    const Route& lane = lane_routes_.at(key);
    detours += lane_detours_.at(key);
    lanes.push_back({seq.visits[i].lane, lane.lane_length_m, lane.end_s_m - lane.begin_s_m,
                     lane.lane_length_m - (lane.end_s_m - lane.begin_s_m)});
    poly.insert(poly.end(), lane.waypoints.begin(), lane.waypoints.end());
    if (i < seq.turns.size()) {
      poly.back().kind = SegmentKind::kHeadlandTurn;
      poly.insert(poly.end(), seq.turns[i].waypoints.begin() + 1, seq.turns[i].waypoints.end() - 1);
    }
  }
  PlanResult out = finish(std::move(poly), smooth);
  out.stats.detours = detours;
  out.stats.lane_coverage = std::move(lanes);
  for (const LaneVisit& v : seq.visits) out.lane_order.push_back(v.lane);
  out.stats.lanes_covered = static_cast<int>(seq.visits.size());
  for (const Connection& c : seq.turns) out.stats.turn_shapes.push_back(c.shape);
  return out;
}

PlanResult Planner::plan_coverage(const FieldLayout& field, const CoverageRequest& req) {
  expansions_ = 0;
  lane_routes_.clear();
  lane_detours_.clear();
  PlanResult out;
  const int n = static_cast<int>(field.lanes.size());
  const int first = req.first_lane < 0 ? 0 : req.first_lane;
  const int last = req.last_lane < 0 ? n - 1 : req.last_lane;
  if (n == 0 || first > last || last >= n) {
    out.reason = "lane range [" + std::to_string(first) + ", " + std::to_string(last) + "] is not within the field's " + std::to_string(n) + " lanes";
    return out;
  }
  const Eigen::Vector2d s(req.start.x_m, req.start.y_m);
  if (auto why = why_not_free(map_, "start", s)) {
    out.reason = *why;
    return out;
  }
  std::vector<LaneSkip> outside;
  const std::vector<int> lanes = lanes_in_map(field, first, last, outside);
  Sequence best;
  int best_skip = 1;
  for (const TurnOption& opt : turn_options(field, lanes, req.smooth)) {
    std::vector<int> base;
    for (int i : skip_order(0, static_cast<int>(lanes.size()) - 1, opt.skip)) base.push_back(lanes[i]);
    if (base.empty()) break;
    // Orientations (order reversed or not, first lane forward or not), nearest entry first;
    // the first that covers every lane is this option's plan, else the best of them.
    struct Orientation {
      std::vector<int> order;
      bool fwd;
      double approach_m;
    };
    std::vector<Orientation> orients;
    for (int reversed = 0; reversed < 2; ++reversed) {
      std::vector<int> order = base;
      if (reversed) std::reverse(order.begin(), order.end());
      for (int fwd = 0; fwd < 2; ++fwd) {
        orients.push_back({order, fwd == 1, (travel_points(field.lanes[order[0]], fwd == 1).front() - s).norm()});
      }
    }
    std::stable_sort(orients.begin(), orients.end(), [](const Orientation& a, const Orientation& b) { return a.approach_m < b.approach_m; });
    for (const Orientation& o : orients) {
      Sequence seq = build_sequence(field, o.order, o.fwd, opt.policy, req);
      if (seq.better_than(best) || (best.visits.empty() && best.skipped.empty())) {
        best = std::move(seq);
        best_skip = opt.skip;
      }
      if (best.skipped.empty() && !best.visits.empty()) break;
    }
  }
  std::vector<LaneSkip> skipped = outside;
  skipped.insert(skipped.end(), best.skipped.begin(), best.skipped.end());
  std::sort(skipped.begin(), skipped.end(), [](const LaneSkip& a, const LaneSkip& b) { return a.lane < b.lane; });
  if (best.visits.empty()) {
    out.reason = "no lane can be covered";
    for (const LaneSkip& k : skipped) out.reason += "; lane " + std::to_string(k.lane) + ": " + k.reason;
    out.stats.skipped = skipped;
    return out;
  }
  out = assemble(best, req.smooth);
  out.stats.lanes_requested = last - first + 1;
  out.stats.skipped = std::move(skipped);
  out.stats.turn_mode = summarise_turns(out.stats.turn_shapes, best_skip, req.smooth);
  return out;
}

}  // namespace orchard::planner
