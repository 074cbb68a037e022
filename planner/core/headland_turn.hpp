#pragma once
/// Headland turns between the end of one lane and the start of the next (travelling back):
/// the smooth U-turn (two G2 corners on a crossing perpendicular to the lanes) and the bulb
/// (omega) turn that swings out first when the lanes are closer than the U-turn needs.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "planner/core/cost_map.hpp"
#include "planner/core/smoothing.hpp"

namespace orchard::planner {

enum class TurnShape { kUTurn, kBulb, kSharp };
const char* to_string(TurnShape shape);

/// Lane exit and next lane entry: travel arrives at `exit_m` along `exit_dir` and leaves
/// `entry_m` along -exit_dir.
struct TurnEnds {
  Eigen::Vector2d exit_m{0.0, 0.0};
  Eigen::Vector2d entry_m{0.0, 0.0};
  Eigen::Vector2d exit_dir{1.0, 0.0};  ///< unit
};

struct TurnCandidate {
  TurnShape shape = TurnShape::kUTurn;
  std::vector<Waypoint> waypoints;  ///< exit .. entry, kinds headland_turn
  double length_m = 0.0;            ///< length of the smoothed turn [m]
};

/// Smallest lane spacing for which a smooth U-turn fits with R_min [m].
double u_turn_min_spacing_m(const SmoothingConfig& config);

/// The U-turn waypoints (exit, two crossing corners, entry), or nullopt if the lateral
/// distance is too small for R_min.
std::optional<TurnCandidate> make_u_turn(const TurnEnds& ends, const SmoothingConfig& config);

/// Bulb turns that fit R_min, shortest first (at most `max_candidates`).
std::vector<TurnCandidate> make_bulb_turns(const TurnEnds& ends, const SmoothingConfig& config,
                                           std::size_t max_candidates = 6);

/// The sharp comb turnaround: straight across from exit to entry.
TurnCandidate make_sharp_turn(const TurnEnds& ends);

/// Smooths the turn with a straight lead on both lanes and checks the footprint on the map;
/// fills length_m. Returns the reason it does not fit, or nullopt when it does.
std::optional<std::string> check_turn(const CostMap& map, const TurnEnds& ends,
                                      TurnCandidate& turn, const SmoothingConfig& config);

}  // namespace orchard::planner
