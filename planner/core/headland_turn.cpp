#include "planner/core/headland_turn.hpp"

#include <algorithm>
#include <cmath>

namespace orchard::planner {
namespace {

using common::SegmentKind;

Waypoint turn_wp(const Eigen::Vector2d& p) { return {p, SegmentKind::kHeadlandTurn}; }

double min_tangent(double deflection, const SmoothingConfig& c) { return corner_tangent_m(deflection, c); }

// Tangent lengths tabulated over deflection (the bulb search asks thousands of times).
class TangentTable {
 public:
  explicit TangentTable(const SmoothingConfig& c) {
    for (int i = 0; i <= kN; ++i) d_[i] = min_tangent(kMax * i / kN, c);
  }
  double operator()(double deflection) const {
    if (std::abs(deflection) > kMax) return 1e9;
    const double f = std::abs(deflection) / kMax * kN;
    const int i = std::min(kN - 1, static_cast<int>(f));
    // Tangent length grows with deflection: take the larger neighbour (conservative).
    return f > i ? d_[i + 1] : d_[i];
  }

 private:
  static constexpr int kN = 360;
  static constexpr double kMax = 3.0;
  double d_[kN + 1];
};

// Geometry shared by both turn shapes: the lateral unit m from exit towards entry, the lateral
// distance, and a common depth level so that uneven lane ends still get a square crossing.
struct Frame {
  Eigen::Vector2d t, m;
  double lateral = 0.0;
  double level = 0.0;  // max depth of the two ends along t
};

Frame frame_of(const TurnEnds& e) {
  Frame f;
  f.t = e.exit_dir.normalized();
  const Eigen::Vector2d across = (e.entry_m - e.exit_m) - (e.entry_m - e.exit_m).dot(f.t) * f.t;
  f.lateral = across.norm();
  f.m = f.lateral > 1e-9 ? Eigen::Vector2d(across / f.lateral) : Eigen::Vector2d(-f.t.y(), f.t.x());
  f.level = std::max(e.exit_m.dot(f.t), e.entry_m.dot(f.t));
  return f;
}

Eigen::Vector2d at_depth(const Eigen::Vector2d& p, const Frame& f, double depth) {
  return p + (f.level + depth - p.dot(f.t)) * f.t;
}

double polyline_length(const std::vector<Waypoint>& w) {
  double l = 0.0;
  for (std::size_t i = 1; i < w.size(); ++i) l += (w[i].p_m - w[i - 1].p_m).norm();
  return l;
}

}  // namespace

const char* to_string(TurnShape shape) {
  switch (shape) {
    case TurnShape::kUTurn: return "u_turn";
    case TurnShape::kBulb: return "bulb";
    default: return "sharp";
  }
}

double u_turn_min_spacing_m(const SmoothingConfig& config) {
  return 2.0 * min_tangent(M_PI / 2.0, config);
}

std::optional<TurnCandidate> make_u_turn(const TurnEnds& ends, const SmoothingConfig& config) {
  const Frame f = frame_of(ends);
  const double d90 = min_tangent(M_PI / 2.0, config);
  if (f.lateral + 1e-9 < 2.0 * d90) return std::nullopt;
  TurnCandidate c;
  c.shape = TurnShape::kUTurn;
  c.waypoints = {turn_wp(ends.exit_m), turn_wp(at_depth(ends.exit_m, f, d90)),
                 turn_wp(at_depth(ends.entry_m, f, d90)), turn_wp(ends.entry_m)};
  c.length_m = polyline_length(c.waypoints);
  return c;
}

std::vector<TurnCandidate> make_bulb_turns(const TurnEnds& ends, const SmoothingConfig& config,
                                           std::size_t max_candidates) {
  const Frame f = frame_of(ends);
  const double r = config.r_min_m;
  const TangentTable table(config);
  std::vector<TurnCandidate> out;
  // Swing out by e, reach depth h: corners at the lane ends (alpha), then two of 90 + alpha.
  for (double e = 0.05 * r; e <= 3.0 * r; e += 0.05 * r) {
    for (double h = 0.1 * r; h <= 5.0 * r; h += 0.05 * r) {
      const double alpha = std::atan2(e, h);
      const double da = table(alpha);
      const double db = table(M_PI / 2.0 + alpha);
      if (std::hypot(h, e) < da + db || f.lateral + 2.0 * e < 2.0 * db) continue;
      const Eigen::Vector2d p1 = at_depth(ends.exit_m, f, da);
      const Eigen::Vector2d q1 = at_depth(ends.entry_m, f, da);
      TurnCandidate c;
      c.shape = TurnShape::kBulb;
      c.waypoints = {turn_wp(ends.exit_m), turn_wp(p1), turn_wp(p1 + h * f.t - e * f.m),
                     turn_wp(q1 + h * f.t + e * f.m), turn_wp(q1), turn_wp(ends.entry_m)};
      c.length_m = polyline_length(c.waypoints);
      out.push_back(std::move(c));
      break;  // for this e, the smallest h that fits is the shortest
    }
  }
  std::sort(out.begin(), out.end(), [](const TurnCandidate& a, const TurnCandidate& b) {
    return a.length_m < b.length_m;
  });
  if (out.size() > max_candidates) out.resize(max_candidates);
  return out;
}

TurnCandidate make_sharp_turn(const TurnEnds& ends) {
  TurnCandidate c;
  c.shape = TurnShape::kSharp;
  c.waypoints = {turn_wp(ends.exit_m), turn_wp(ends.entry_m)};
  c.length_m = (ends.entry_m - ends.exit_m).norm();
  return c;
}

std::optional<std::string> check_turn(const CostMap& map, const TurnEnds& ends,
                                      TurnCandidate& turn, const SmoothingConfig& config) {
  const Eigen::Vector2d t = ends.exit_dir.normalized();
  const double lead = 3.0 * config.r_min_m;
  std::vector<Waypoint> local{{ends.exit_m - lead * t, SegmentKind::kRow}};
  local.insert(local.end(), turn.waypoints.begin(), turn.waypoints.end());
  // The segment leaving the entry runs down the next lane: row, so the turn's length is the
  // turn's alone (not the lead).
  local.back().kind = SegmentKind::kRow;
  local.push_back({ends.entry_m - lead * t, SegmentKind::kRow});
  const SmoothResult s = turn.shape == TurnShape::kSharp ? sharp_polyline(local)
                                                        : smooth_polyline(local, config);
  if (!s.ok) return s.reason;
  const auto samples = sample_primitives(s.primitives, std::max(config.ds_m, 0.1));
  double len = 0.0;
  for (const auto& p : s.primitives) len += p.kind == SegmentKind::kHeadlandTurn ? p.length_m : 0.0;
  turn.length_m = len;
  if (const auto hit = first_collision(map, samples)) {
    const auto& p = samples[*hit];
    return std::string(to_string(turn.shape)) + " turn hits an obstacle near (" +
           std::to_string(p.x_m) + ", " + std::to_string(p.y_m) + ")";
  }
  return std::nullopt;
}

}  // namespace orchard::planner
