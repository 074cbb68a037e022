#pragma once
/// The planning cost map: obstacles from an occupancy grid, inflated by the robot's half-width
/// plus a margin through an exact Euclidean distance transform, and a clearance cost that
/// decays with distance from obstacles. Also checks the robot's rectangular footprint.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/grid_map.hpp"

namespace orchard::planner {

struct CostMapConfig {
  int occupied_threshold = 50;       ///< cells >= this are obstacles (0..100)
  bool unknown_is_obstacle = true;   ///< unknown (-1) cells block
  double robot_half_width_m = 0.35;  ///< half the footprint width [m]
  double robot_length_m = 1.0;       ///< footprint length along the robot x axis [m]
  double inflation_margin_m = 0.15;  ///< extra clearance beyond the half-width [m]
  double clearance_weight = 1.0;     ///< clearance cost at the inflation boundary (unitless)
  double clearance_decay_m = 0.8;    ///< e-folding distance of the clearance cost [m]
};

/// Euclidean distance from every cell centre to the nearest marked cell centre, in cells
/// (Felzenszwalb & Huttenlocher's linear-time transform). Marked cells have 0.
std::vector<float> distance_transform(int width, int height, const std::vector<uint8_t>& marked);

class CostMap {
 public:
  /// Builds the cost map; throws std::invalid_argument for an invalid grid or config.
  CostMap(const common::OccupancyGrid& grid, const CostMapConfig& config);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution_m() const { return resolution_m_; }
  const common::OccupancyGrid& grid() const { return grid_; }
  const CostMapConfig& config() const { return config_; }

  /// 1 where the inflated obstacles block a point robot (row-major, x fastest).
  const std::vector<uint8_t>& blocked() const { return blocked_; }
  /// Clearance cost per cell (0 far from obstacles, weight at the inflation boundary).
  const std::vector<float>& clearance_cost() const { return clearance_cost_; }
  bool in_bounds(int cx, int cy) const { return grid_.in_bounds(cx, cy); }
  bool is_blocked(int cx, int cy) const {
    return !in_bounds(cx, cy) || blocked_[grid_.index(cx, cy)] != 0;
  }
  /// Distance from the cell centre to the nearest obstacle cell's centre [m].
  double obstacle_distance_m(int cx, int cy) const {
    return distance_cells_[grid_.index(cx, cy)] * resolution_m_;
  }
  /// True when a point robot at the map point is outside the inflated obstacles.
  bool is_free_m(const Eigen::Vector2d& p_m) const;
  /// Distance from a map point to the nearest obstacle cell's edge [m] (0 outside the map).
  double clearance_m(const Eigen::Vector2d& p_m) const;
  /// True when the rectangular footprint at pose (x, y, yaw) overlaps no obstacle cell and
  /// stays inside the map (discs on the distance transform first, exact cell test near
  /// obstacles).
  bool footprint_free(double x_m, double y_m, double yaw_rad) const;

  /// Rebuilds inflation with a different margin (re-planning around a tight spot).
  CostMap with_margin(double inflation_margin_m) const;

 private:
  void build();
  bool footprint_cells_free(const Eigen::Vector2d& centre, const Eigen::Vector2d& axis) const;

  common::OccupancyGrid grid_;
  CostMapConfig config_;
  int width_ = 0, height_ = 0;
  double resolution_m_ = 0.1;
  std::vector<uint8_t> obstacle_;
  std::vector<uint8_t> blocked_;
  std::vector<float> distance_cells_;
  std::vector<float> clearance_cost_;
  int footprint_discs_ = 1;
  double footprint_disc_radius_m_ = 0.0;
  double footprint_disc_spacing_m_ = 0.0;
};

}  // namespace orchard::planner
