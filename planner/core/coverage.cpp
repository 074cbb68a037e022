// Comb-type full coverage: lane order, headland turns, assembly (Planner::plan_coverage).
#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/core/line_of_sight.hpp"
#include "planner/core/planner.hpp"

namespace orchard::planner {
namespace {

using common::SegmentKind;

std::vector<Eigen::Vector2d> travel_points(const Lane& lane, bool forward) {
  std::vector<Eigen::Vector2d> p = lane.points_m;
  if (!forward) std::reverse(p.begin(), p.end());
  return p;
}

TurnEnds ends_between(const Lane& from, bool from_forward, const Lane& to, bool to_forward) {
  const auto a = travel_points(from, from_forward);
  const auto b = travel_points(to, to_forward);
  TurnEnds e;
  e.exit_m = a.back();
  e.exit_dir = (a[a.size() - 1] - a[a.size() - 2]).normalized();
  e.entry_m = b.front();
  return e;
}

struct Option {
  int skip = 1;
  TurnPolicy policy = TurnPolicy::kUTurn;
};

}  // namespace

std::vector<int> skip_order(int first, int last, int k) {
  std::vector<int> order;
  for (int r = 0; r < k; ++r) {
    for (int i = first + r; i <= last; i += k) order.push_back(i);
  }
  return order;
}

std::optional<std::string> Planner::turns_for_order(const FieldLayout& field,
                                                    const std::vector<int>& order, bool forward0,
                                                    TurnPolicy policy, bool smooth,
                                                    std::vector<TurnCandidate>& turns) {
  turns.clear();
  const SmoothingConfig& sc = config_.smoothing;
  for (std::size_t i = 0; i + 1 < order.size(); ++i) {
    const bool fwd = forward0 != (i % 2 == 1);
    const TurnEnds ends = ends_between(field.lanes[order[i]], fwd, field.lanes[order[i + 1]], !fwd);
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
    bool found = false;
    for (TurnCandidate& c : candidates) {
      const auto fail = check_turn(map_, ends, c, sc);
      if (!fail) {
        turns.push_back(std::move(c));
        found = true;
        break;
      }
      why = *fail;
    }
    if (!found) {
      return "turn from lane " + std::to_string(order[i]) + " to lane " + std::to_string(order[i + 1]) + ": " + why;
    }
  }
  return std::nullopt;
}

PlanResult Planner::plan_coverage(const FieldLayout& field, const CoverageRequest& req) {
  expansions_ = 0;
  PlanResult out;
  const int n = static_cast<int>(field.lanes.size());
  const int first = req.first_lane < 0 ? 0 : req.first_lane;
  const int last = req.last_lane < 0 ? n - 1 : req.last_lane;
  if (n == 0 || first > last || last >= n) {
    out.reason = "lane range [" + std::to_string(first) + ", " + std::to_string(last) + "] is not within the field's " + std::to_string(n) + " lanes";
    return out;
  }
  for (int i = first; i <= last; ++i) {
    for (const auto& p : field.lanes[i].points_m) {
      if (!map_.grid().contains(p.x(), p.y())) {
        out.reason = "lane " + std::to_string(i) + " reaches (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ") outside the map: the rows do not fit the map";
        return out;
      }
    }
  }
  // Turn options: adjacent lanes when a smooth U-turn fits, else skip lanes or bulb turns.
  std::vector<Option> options;
  if (!req.smooth) {
    options.push_back({1, TurnPolicy::kUTurn});
  } else {
    double spacing = std::numeric_limits<double>::infinity();
    for (int i = first; i < last; ++i) spacing = std::min(spacing, std::abs(field.lanes[i + 1].offset_m - field.lanes[i].offset_m));
    const double need = u_turn_min_spacing_m(config_.smoothing);
    const int k = std::max(1, static_cast<int>(std::ceil(need / spacing - 1e-9)));
    const TurnPolicy p = config_.turn_policy;
    if (p == TurnPolicy::kUTurn || (p == TurnPolicy::kAuto && k == 1) || last == first) options.push_back({1, TurnPolicy::kAuto});
    if ((p == TurnPolicy::kSkip || p == TurnPolicy::kAuto) && k > 1 && k <= config_.max_lane_skip && k <= last - first) options.push_back({k, TurnPolicy::kUTurn});
    if (p == TurnPolicy::kBulb || (p == TurnPolicy::kAuto && k > 1)) options.push_back({1, TurnPolicy::kBulb});
    if (options.empty()) options.push_back({1, TurnPolicy::kAuto});
  }
  const Eigen::Vector2d s(req.start.x_m, req.start.y_m);
  double best_cost = std::numeric_limits<double>::infinity();
  std::vector<int> best_order;
  std::vector<TurnCandidate> best_turns;
  bool best_fwd = true;
  std::string best_mode, last_reason = "no lane order";
  for (const Option& opt : options) {
    const std::vector<int> base = skip_order(first, last, opt.skip);
    // Orientations (order reversed or not, first lane forward or not), nearest entry first;
    // the first one whose turns all fit is this option's plan.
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
        const double d = (travel_points(field.lanes[order[0]], fwd == 1).front() - s).norm();
        orients.push_back({order, fwd == 1, d});
      }
    }
    std::sort(orients.begin(), orients.end(), [](const Orientation& a, const Orientation& b) { return a.approach_m < b.approach_m; });
    for (const Orientation& o : orients) {
      std::vector<TurnCandidate> turns;
      const auto fail = turns_for_order(field, o.order, o.fwd, opt.policy, req.smooth, turns);
      if (fail) {
        last_reason = *fail;
        continue;
      }
      double cost = o.approach_m;
      for (const auto& t : turns) cost += t.length_m;
      if (cost < best_cost) {
        best_cost = cost;
        best_order = o.order;
        best_turns = std::move(turns);
        best_fwd = o.fwd;
        if (!req.smooth) best_mode = "sharp";
        else if (opt.skip > 1) best_mode = "skip" + std::to_string(opt.skip);
        else best_mode = best_turns.empty() ? "none" : to_string(best_turns.front().shape);
        for (const auto& t : best_turns) {
          if (opt.skip == 1 && req.smooth && to_string(t.shape) != best_mode) best_mode = "mixed";
        }
      }
      break;
    }
  }
  if (best_order.empty()) {
    out.reason = last_reason;
    return out;
  }
  const auto first_pts = travel_points(field.lanes[best_order[0]], best_fwd);
  const Eigen::Vector2d dir0 = (first_pts[1] - first_pts[0]).normalized();
  const double after = std::min((first_pts[1] - first_pts[0]).norm(), config_.lead_m + 3.0 * config_.smoothing.r_min_m);
  Route t = transit(req.start, first_pts.front(), dir0, first_pts.front() + after * dir0);
  if (!t.ok) {
    out.reason = "transit to the first lane: " + t.reason;
    return out;
  }
  std::vector<Waypoint> poly = t.waypoints;
  std::size_t detours = 0;
  for (std::size_t i = 0; i < best_order.size(); ++i) {
    const bool fwd = best_fwd != (i % 2 == 1);
    Route lane = lane_route(travel_points(field.lanes[best_order[i]], fwd), detours);
    if (!lane.ok) {
      out.reason = "lane " + std::to_string(best_order[i]) + ": " + lane.reason;
      return out;
    }
    poly.insert(poly.end(), lane.waypoints.begin(), lane.waypoints.end());
    if (i < best_turns.size()) {
      poly.back().kind = SegmentKind::kHeadlandTurn;
      poly.insert(poly.end(), best_turns[i].waypoints.begin() + 1, best_turns[i].waypoints.end() - 1);
    }
  }
  out = finish(std::move(poly), req.smooth);
  out.lane_order = best_order;
  out.stats.lanes_covered = static_cast<int>(best_order.size());
  out.stats.turn_mode = best_mode;
  out.stats.detours = detours;
  return out;
}

}  // namespace orchard::planner
