#pragma once
/// The global planner: cost map + A* + field lanes + headland turns + smoothing + speed
/// profile, producing the common::Path the controller follows.

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/grid_map.hpp"
#include "common/path.hpp"
#include "planner/core/astar.hpp"
#include "planner/core/cost_map.hpp"
#include "planner/core/field.hpp"
#include "planner/core/headland_turn.hpp"
#include "planner/core/smoothing.hpp"
#include "planner/core/speed_profile.hpp"

namespace orchard::planner {

enum class TurnPolicy { kAuto, kUTurn, kSkip, kBulb };

struct PlannerConfig {
  CostMapConfig cost_map;
  AStarConfig astar;
  FieldConfig field;
  SmoothingConfig smoothing;
  SpeedProfileConfig speed;
  TurnPolicy turn_policy = TurnPolicy::kAuto;
  int max_lane_skip = 4;                ///< largest skip tried when lanes are too close
  double lead_m = 1.5;                  ///< straight after the start and before a lane entry [m]
  double detour_margin_m = 1.0;         ///< detours leave the lane this far before an obstacle [m]
  /// A lane blocked too near an end to detour is entered / left where it is free, at most
  /// this far from that end (the rest is reported uncovered) [m]; 0: such a lane is skipped.
  double max_lane_trim_m = 8.0;
  std::vector<double> replan_margins_m = {0.3, 0.5};  ///< wider inflation tried on re-plan [m]
};

/// Throws std::invalid_argument naming the bad field.
void validate(const PlannerConfig& config);

struct Pose2 {
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
};

struct CoverageRequest {
  Pose2 start;
  int first_lane = -1;  ///< lanes [first, last]; -1: all
  int last_lane = -1;
  bool smooth = true;   ///< false: the plain comb path (straight lanes, sharp turns)
};

struct GoalRequest {
  Pose2 start;
  Pose2 goal;
  bool smooth = true;
};

/// A lane the coverage plan leaves out, and why.
struct LaneSkip {
  int lane = 0;
  std::string reason;
};

/// How much of a covered lane the route drives: a lane blocked near its end is entered or
/// left where it is free (within FieldConfig-independent PlannerConfig::max_lane_trim_m).
struct LaneCoverage {
  int lane = 0;
  double length_m = 0.0;     ///< the lane's length [m]
  double covered_m = 0.0;    ///< driven along the lane [m]
  double uncovered_m = 0.0;  ///< trimmed off its ends [m]
};

struct PlanStats {
  double length_m = 0.0;
  int lanes_covered = 0;
  int lanes_requested = 0;             ///< lanes in the requested range
  std::vector<LaneSkip> skipped;       ///< requested lanes not covered, in lane order
  double max_abs_curvature_radpm = 0.0;
  double max_abs_dcurvature_ds = 0.0;  ///< largest |dkappa/ds| between samples [1/m^2]
  std::string turn_mode;               ///< "u_turn", "skip<k>", "bulb", "sharp", "mixed", "" (goal)
  std::vector<std::string> turn_shapes;  ///< per turn: "u_turn", "bulb", "sharp", "detour"
  std::size_t astar_expansions = 0;
  std::size_t detours = 0;
  /// Corners of the route the smoother could not take, kept sharp (the path stops turning
  /// there: a reversal or too little straight); empty when every corner is smoothed.
  std::vector<Eigen::Vector2d> sharp_corners_m;
  std::string smoothing_repair;  ///< what was repaired to smooth the route ("" when nothing)
  std::vector<LaneCoverage> lane_coverage;  ///< per covered lane: covered and uncovered length
};

struct PlanResult {
  bool ok = false;
  std::string reason;             ///< what went wrong (empty on success)
  common::Path path;
  PlanStats stats;
  std::vector<int> lane_order;    ///< lane indices in travel order (the covered lanes)
  std::vector<Waypoint> polyline; ///< the (unsmoothed) route
};

class Planner {
 public:
  /// Builds the cost map; throws std::invalid_argument for an invalid grid or config.
  Planner(const common::OccupancyGrid& grid, const PlannerConfig& config);

  /// Comb-type full coverage of the field's lanes from the start pose. Degrades rather than
  /// fails: a turn that does not fit is replaced by another shape, a lane skip or an A*
  /// detour through the headland; lanes that still cannot be reached are left out and listed
  /// in stats.skipped with the reason. Fails only when no lane at all can be covered.
  PlanResult plan_coverage(const FieldLayout& field, const CoverageRequest& request);
  /// Point-to-point plan from start to goal.
  PlanResult plan_goal(const GoalRequest& request);

  const CostMap& cost_map() const { return map_; }
  const PlannerConfig& config() const { return config_; }

 private:
  struct Route {
    bool ok = false;
    std::string reason;
    std::vector<Waypoint> waypoints;
    // lane routes only: the driven part [begin, end] of the lane, as arc length along it
    double lane_length_m = 0.0;
    double begin_s_m = 0.0;
    double end_s_m = 0.0;
  };
  Route astar_route(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                    common::SegmentKind kind, const CostMap& map);
  /// Start pose to `entry` (arriving along entry_dir); `after` is the next point beyond the
  /// entry (the lane), or the entry itself for a goal. The entry is not in the result.
  Route transit(const Pose2& start, const Eigen::Vector2d& entry, const Eigen::Vector2d& entry_dir,
                const Eigen::Vector2d& after);
  /// Repairs a local polyline for smoothing, smooths it and checks the footprint.
  std::optional<std::string> smoothable(std::vector<Waypoint>& local);
  /// The lane's route: detours round obstacles inside it, its ends trimmed where clutter
  /// blocks them (row spacing `spacing_m` bounds the strip searched for a way past).
  Route lane_route(const std::vector<Eigen::Vector2d>& lane, double spacing_m, std::size_t& detours);
  /// Whether free cells join the lane, past clutter `depth_m` in from its start (at_start) or
  /// end, to that end's headland, within the strip between its neighbouring rows.
  bool passage_past(const std::vector<Eigen::Vector2d>& lane, double depth_m, bool at_start,
                    double spacing_m) const;
  /// A way from one lane's exit to the next lane's entry (exit .. entry), or why none fits.
  struct Connection {
    bool ok = false;
    std::string reason;
    std::string shape;  ///< "u_turn", "bulb", "sharp", "detour"
    std::vector<Waypoint> waypoints;
    double length_m = 0.0;
  };
  struct LaneVisit {
    int lane = 0;
    bool forward = true;
  };
  /// A candidate coverage: lanes in travel order, the turns between them, lanes left out.
  struct Sequence {
    std::vector<LaneVisit> visits;
    std::vector<Connection> turns;  ///< turns[i] joins visits[i] and visits[i + 1]
    std::vector<Waypoint> transit;  ///< start .. before the first lane
    std::vector<LaneSkip> skipped;
    double cost_m = 0.0;
    bool better_than(const Sequence& other) const;
  };
  struct TurnOption {
    int skip = 1;
    TurnPolicy policy = TurnPolicy::kUTurn;
  };
  /// The lanes of [first, last] that lie in the map; the others go to `skipped`.
  std::vector<int> lanes_in_map(const FieldLayout& field, int first, int last,
                                std::vector<LaneSkip>& skipped) const;
  /// Lane orders to try: adjacent lanes, a lane skip of k, bulb turns (config.turn_policy).
  std::vector<TurnOption> turn_options(const FieldLayout& field, const std::vector<int>& lanes,
                                       bool smooth) const;
  /// Turn shapes of `policy` checked on the map, then an A* detour through the headland.
  Connection connect(const TurnEnds& ends, TurnPolicy policy, bool smooth);
  Connection headland_detour(const TurnEnds& ends, bool smooth);
  /// Greedy coverage along `order` from lane order[0] (travelled forward if `forward0`): each
  /// next lane is the first pending one that can be joined; the rest are left out.
  Sequence build_sequence(const FieldLayout& field, std::vector<int> order, bool forward0,
                          TurnPolicy policy, const CoverageRequest& request);
  /// The lane's route in one direction (with detours round obstacles), cached per plan.
  const Route& lane_route_cached(const FieldLayout& field, int lane, bool forward);
  PlanResult assemble(const Sequence& seq, bool smooth);
  PlanResult finish(std::vector<Waypoint> polyline, bool smooth);

  PlannerConfig config_;
  CostMap map_;
  AStar astar_;
  std::size_t expansions_ = 0;
  std::map<std::pair<int, bool>, Route> lane_routes_;  ///< cache of lane_route per plan
  std::map<std::pair<int, bool>, std::size_t> lane_detours_;
};

/// Counts of each turn shape, e.g. "40 u_turn, 2 bulb, 1 detour" ("no turns" without any).
std::string turn_summary(const PlanStats& stats);

/// Lane order for a skip of k (k = 1: 0, 1, 2, ...; k = 2: 0, 2, 4, ..., 1, 3, ...).
std::vector<int> skip_order(int first, int last, int k);

}  // namespace orchard::planner
