#pragma once
/// The drives through the vineyard: the paper's inspection loop around two rows (Fig. 16: up
/// one lane, a headland U-turn, back down the lane two rows over, a U-turn back, closing the
/// loop) and a full coverage route (every lane, serpentine). A kinematic stand-in for the
/// vehicle plant drives the route at the configured speed (trapezoidal speed profile) and
/// follows the ground: the base's height, roll and pitch come from the terrain.

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

#include "common/path.hpp"
#include "tools/vineyard/world.hpp"

namespace orchard::vineyard {

enum class RouteKind { kInspectionLoop, kCoverage };
/// "inspection_loop" / "coverage"; throws std::invalid_argument otherwise.
RouteKind route_kind_from_string(const std::string& name);
const char* to_string(RouteKind kind);

struct DriveConfig {
  RouteKind route = RouteKind::kInspectionLoop;
  int first_lane = 2;           ///< lane index (lane k lies between rows k and k+1)
  int lanes_apart = 2;          ///< inspection loop: the return lane is this many lanes east
  /// coverage: drive every n-th lane from first_lane, and the last lane (the LiDAR sees the
  /// rows on both sides of a lane and the lanes beyond them: 2 halves the mapping drive)
  int coverage_lane_step = 1;
  double loop_overlap_m = 10.0; ///< inspection loop: distance driven past the start [m]
  double approach_m = 2.0;      ///< start this far south of the rows' south ends [m]
  double speed_mps = 1.0;
  double accel_mps2 = 0.5;
  double sample_step_m = 0.05;  ///< spacing of the route's samples [m]
  double rate_hz = 100.0;       ///< trajectory sampling rate [Hz]
  double max_duration_s = 0.0;  ///< 0: the whole route; else stop after this long [s]
  /// "plant": the simulator's tracked-vehicle plant (delay, lag, slip, roughness) steered
  /// along the route by pure pursuit; "kinematic": exactly on the route.
  std::string vehicle = "plant";
  std::string surface = "grass";  ///< plant surface preset (sim::surface_preset)
  double lookahead_m = 1.0;       ///< pure-pursuit look-ahead of the plant driver [m]
  uint64_t plant_seed = 3;
};

/// The planar route as a densely sampled path in the map frame.
common::Path make_route(const World& world, const DriveConfig& config);

struct TrajectorySample {
  double t_s = 0.0;
  Eigen::Vector3d p_map_m = Eigen::Vector3d::Zero();  ///< base origin (on the ground) [m]
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;
  double v_mps = 0.0, omega_radps = 0.0;
  double s_m = 0.0;  ///< arc length along the route [m]
};

/// True base poses at a fixed rate, with interpolation between samples.
class Trajectory {
 public:
  Trajectory() = default;
  Trajectory(std::vector<TrajectorySample> samples, double rate_hz);
  double duration_s() const { return samples_.empty() ? 0.0 : samples_.back().t_s; }
  double length_m() const { return samples_.empty() ? 0.0 : samples_.back().s_m; }
  const std::vector<TrajectorySample>& samples() const { return samples_; }
  /// Interpolated sample at t (clamped to [0, duration]).
  TrajectorySample at(double t_s) const;
  /// T_map_base at t.
  Eigen::Isometry3d T_map_base(double t_s) const;

 private:
  std::vector<TrajectorySample> samples_;
  double rate_hz_ = 100.0;
};

/// Drives the route with config.vehicle ("plant" or "kinematic").
Trajectory drive_route(const World& world, const common::Path& route, const DriveConfig& config);
/// Exactly along the route with a trapezoidal speed profile.
Trajectory drive_route_kinematic(const World& world, const common::Path& route,
                                 const DriveConfig& config);
/// The simulator's vehicle plant (orchard::sim::VehiclePlant) steered by pure pursuit.
Trajectory drive_route_plant(const World& world, const common::Path& route,
                             const DriveConfig& config);

/// Height, roll and pitch of a base standing on the terrain at (x, y) with heading yaw.
void place_on_terrain(const World& world, TrajectorySample& sample);

/// Rotation of a base with the given Euler angles (ZYX: yaw, pitch, roll).
Eigen::Matrix3d rotation_rpy(double roll_rad, double pitch_rad, double yaw_rad);

}  // namespace orchard::vineyard
