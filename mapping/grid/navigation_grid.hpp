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
  /// Band above the local ground [m]. Its floor clears the ground's own spread (a low
  /// percentile over 1 m cells of rolling terrain, 1.5 cm range noise) and grass: the
  /// vineyard's tufts (radius <= 0.2 m, centred 0.2 radius up) top out at 0.24 m, while every
  /// obstacle that reaches the true grid's 0.2-1.8 m band (posts, trunks, bins, wheels standing
  /// on the ground, canopy from 0.6 m) also stands above 0.3 m.
  double obstacle_min_height_m = 0.3;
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
  /// The ground grows outward from the robot, cell by cell: a cell's low level is ground when
  /// it lies at most this grade [m/m] above a neighbour's ground (the terrain seen rising) ...
  double ground_step_slope = 0.2;
  /// ... plus this grade times the distance over which no ground was seen before it; a cell
  /// showing no ground keeps its neighbours' (not risen). So an overhang beyond hidden ground
  /// (a tree crown over the rows) is no ground. The vineyard's steepest grade: slope 0.004 plus
  /// roughness 0.04 m at 7 m wavelength (2 pi 0.04 / 7 = 0.036) [m/m].
  double ground_unseen_slope = 0.05;
  double ground_percentile = 0.05;       ///< robust low level of a ground cell (0..1)
  int ground_min_points = 3;             ///< points a ground cell needs
  double sensor_height_m = 1.0;          ///< fallback ground: sensor z minus this [m]
  double max_ray_range_m = 30.0;         ///< free space is cast up to this range [m]
  double min_ray_range_m = 0.3;          ///< returns nearer than this are ignored [m]
  int ray_bins = 1440;                   ///< azimuth bins per keyframe for ray casting
  double update_certainty = 0.65;        ///< MRPT maxOccupancyUpdateCertainty (0.5..1)
  /// Log-odds of one obstacle hit in units of one free pass (MRPT's laser insertion uses 3):
  /// a cell stays an obstacle while hits * weight - passes exceeds the threshold, so a post
  /// that rays of later keyframes graze is not erased by them. A pass in the 2D projection is
  /// weak evidence (the ray crossed the column at one height, or a corner of the cell), a
  /// return in the band strong: 6 keeps a cell hit once through 4 later passes.
  double occupied_evidence_weight = 6.0;
  /// Each obstacle return also marks the cells whose square lies within this distance of it:
  /// a return lies on an obstacle's surface and the obstacle fills the cells around it [m].
  double obstacle_dilation_m = 0.0;
  double occupied_threshold = 0.65;      ///< P(occupied) above which a cell is an obstacle
  double free_threshold = 0.35;          ///< P(occupied) below which a cell is free
  double margin_m = 2.0;                 ///< grid margin around the data [m]
  /// Unknown cells with obstacles on both sides (along x or y) within this distance and no
  /// free cell between are obstacles too: the unseen inside of trunks, canopy, bins [m].
  /// 0.8 closes insides up to 1.6 m across (a bin 1.2 x 1.0 m, a canopy <= 1 m), never a lane
  /// (3 m rows less <= 1 m of canopy).
  double fill_enclosed_m = 0.8;
  /// Unknown cells up to this far behind an obstacle return, along the ray that met it, are
  /// obstacles (0: off): the robot sees only the near face of a canopy (the outer rows'
  /// outsides never), whose inside the planner must keep out of anyway. The vineyard's canopy
  /// is canopy_width_m = 0.6 m across the row, its clusters' faces 0.1-0.5 m from the row
  /// line: 0.4 m reaches the far face from most near faces without passing it [m].
  double occlusion_fill_m = 0.4;
  /// ... only behind an occluder at least this wide across the ray (the run of neighbouring
  /// azimuth bins whose nearest obstacle lies within occlusion_fill_m of this one's): a canopy
  /// or a bin, not a post or trunk (<= 0.1 m wide in the vineyard), whose far side is open [m].
  double occlusion_min_width_m = 0.3;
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
  std::int64_t occlusion_rays = 0;        ///< rays whose occluder filled cells behind it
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
