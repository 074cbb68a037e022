#pragma once
/// The global planner: cost map + A* + field lanes + headland turns + smoothing + speed
/// profile, producing the common::Path the controller follows.

#include <Eigen/Core>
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

struct PlanStats {
  double length_m = 0.0;
  int lanes_covered = 0;
  double max_abs_curvature_radpm = 0.0;
  double max_abs_dcurvature_ds = 0.0;  ///< largest |dkappa/ds| between samples [1/m^2]
  std::string turn_mode;               ///< "u_turn", "skip<k>", "bulb", "sharp", "" (goal)
  std::size_t astar_expansions = 0;
  std::size_t detours = 0;
};

struct PlanResult {
  bool ok = false;
  std::string reason;             ///< what went wrong (empty on success)
  common::Path path;
  PlanStats stats;
  std::vector<int> lane_order;    ///< lane indices in travel order
  std::vector<Waypoint> polyline; ///< the (unsmoothed) route
};

class Planner {
 public:
  /// Builds the cost map; throws std::invalid_argument for an invalid grid or config.
  Planner(const common::OccupancyGrid& grid, const PlannerConfig& config);

  /// Comb-type full coverage of the field's lanes from the start pose.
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
  };
  Route astar_route(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                    common::SegmentKind kind, const CostMap& map);
  /// Start pose to `entry` (arriving along entry_dir); `after` is the next point beyond the
  /// entry (the lane), or the entry itself for a goal. The entry is not in the result.
  Route transit(const Pose2& start, const Eigen::Vector2d& entry, const Eigen::Vector2d& entry_dir,
                const Eigen::Vector2d& after);
  /// Repairs a local polyline for smoothing, smooths it and checks the footprint.
  std::optional<std::string> smoothable(std::vector<Waypoint>& local);
  Route lane_route(const std::vector<Eigen::Vector2d>& lane, std::size_t& detours);
  /// One turn per transition of `order` (shape by `policy`; sharp when not smoothing), or
  /// the reason some transition does not fit.
  std::optional<std::string> turns_for_order(const FieldLayout& field, const std::vector<int>& order,
                                             bool forward0, TurnPolicy policy, bool smooth,
                                             std::vector<TurnCandidate>& turns);
  PlanResult finish(std::vector<Waypoint> polyline, bool smooth);

  PlannerConfig config_;
  CostMap map_;
  AStar astar_;
  std::size_t expansions_ = 0;
};

/// Lane order for a skip of k (k = 1: 0, 1, 2, ...; k = 2: 0, 2, 4, ..., 1, 3, ...).
std::vector<int> skip_order(int first, int last, int k);

}  // namespace orchard::planner
