#pragma once
/// The 2D navigation grid from keyframe scans and their poses: points in a height band above
/// the local ground are obstacles; free space comes from ray casting each keyframe into an
/// MRPT COccupancyGridMap2D (Bayesian log-odds fusion over keyframes). MRPT stays in the .cpp.

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/grid_map.hpp"

namespace orchard::mapping::grid {

struct GridConfig {
  double resolution_m = 0.1;             ///< cell size [m]
  double obstacle_min_height_m = 0.2;    ///< band above the local ground [m]
  double obstacle_max_height_m = 1.8;    ///< ... overhangs above are passable [m]
  double ground_cell_m = 1.0;            ///< local ground estimated per cell of this size [m]
  double ground_search_radius_m = 2.0;   ///< neighbours searched for the ground [m]
  /// Ground of a cell = min over neighbours n of (level(n) + ground_max_slope * distance):
  /// cells under the canopy take the ground next to them, slopes up to this are kept.
  double ground_max_slope = 0.2;
  /// Steepest mean grade between the robot and a cell: the ground under the sensor plus this
  /// slope times the distance bounds every cell's ground, so a cell that sees only an overhang
  /// (a tree crown beyond the rows) cannot take the overhang for ground.
  double ground_seed_slope = 0.12;
  double ground_percentile = 0.05;       ///< robust low level of a ground cell (0..1)
  int ground_min_points = 3;             ///< points a ground cell needs
  double sensor_height_m = 1.0;          ///< fallback ground: sensor z minus this [m]
  double max_ray_range_m = 30.0;         ///< free space is cast up to this range [m]
  double min_ray_range_m = 0.3;          ///< returns nearer than this are ignored [m]
  int ray_bins = 1440;                   ///< azimuth bins per keyframe for ray casting
  double update_certainty = 0.65;        ///< MRPT maxOccupancyUpdateCertainty (0.5..1)
  /// Log-odds of one obstacle hit in units of one free pass (MRPT's laser insertion uses 3):
  /// a cell stays an obstacle while hits * weight - passes exceeds the threshold, so a post
  /// that rays of later keyframes graze is not erased by them.
  double occupied_evidence_weight = 3.0;
  /// Each obstacle return also marks the cells whose square lies within this distance of it:
  /// a return lies on an obstacle's surface and the obstacle fills the cells around it [m].
  double obstacle_dilation_m = 0.0;
  double occupied_threshold = 0.65;      ///< P(occupied) above which a cell is an obstacle
  double free_threshold = 0.35;          ///< P(occupied) below which a cell is free
  double margin_m = 2.0;                 ///< grid margin around the data [m]
  /// Unknown cells with obstacles on both sides (along x or y) within this distance and no
  /// free cell between are obstacles too: the unseen inside of trunks, canopy, bins [m].
  double fill_enclosed_m = 0.6;
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// Counters of one build.
struct GridStats {
  int keyframes = 0;
  std::int64_t points = 0;
  std::int64_t obstacle_points = 0;
  std::int64_t ground_points = 0;
  std::int64_t skipped_points = 0;        ///< non-finite or outside the ray range
  std::int64_t rays = 0;
  std::int64_t ground_fallback_cells = 0; ///< ground taken from the sensor height
};

class NavigationGridBuilder {
 public:
  explicit NavigationGridBuilder(GridConfig cfg = {});
  ~NavigationGridBuilder();
  NavigationGridBuilder(const NavigationGridBuilder&) = delete;
  NavigationGridBuilder& operator=(const NavigationGridBuilder&) = delete;

  /// Fuses one keyframe: points in the sensor frame [m] and the sensor pose in the map.
  /// Non-finite points are skipped and counted; an empty keyframe changes nothing.
  void add_keyframe(const Eigen::Isometry3d& T_map_sensor,
                    std::span<const Eigen::Vector3f> points_sensor);

  /// The fused grid (-1 unknown, 0 free, 100 occupied); an empty grid before any keyframe.
  common::OccupancyGrid grid() const;
  /// The MRPT grid: a serialised COccupancyGridMap2D, gzip-compressed, in memory (mapping/io
  /// writes it). Throws std::runtime_error if no keyframe was added.
  std::vector<std::uint8_t> mrpt_gridmap_gz() const;
  const GridStats& stats() const { return stats_; }
  const GridConfig& config() const { return cfg_; }

 private:
  struct Impl;
  GridConfig cfg_;
  GridStats stats_;
  std::unique_ptr<Impl> impl_;
};

/// Obstacle agreement of a grid with a reference grid (cells >= occupied_value are obstacles).
struct GridComparison {
  double iou = 0.0;              ///< |A and B| / |A or B| over obstacle cells
  double precision = 0.0;        ///< |A and B| / |A|
  double recall = 0.0;           ///< |A and B| / |B|
  std::int64_t intersection = 0;
  std::int64_t union_cells = 0;
  std::int64_t estimate_occupied = 0;  ///< scored estimate obstacles
  std::int64_t truth_occupied = 0;
  std::int64_t estimate_outside = 0;   ///< estimate obstacles where the truth is silent
};

/// Compares on the truth grid's lattice: each estimate obstacle cell marks the truth cell under
/// its centre; estimate obstacles outside the truth grid or on unknown truth cells are not
/// scored (counted in estimate_outside);
/// `tolerance_cells` > 0 lets a cell match an obstacle within that many cells (Chebyshev).
GridComparison compare_obstacles(const common::OccupancyGrid& estimate,
                                 const common::OccupancyGrid& truth, int tolerance_cells = 0,
                                 int occupied_value = 65);

}  // namespace orchard::mapping::grid
