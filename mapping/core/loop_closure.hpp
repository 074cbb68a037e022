#pragma once
/// Loop closure (pipeline step 6): candidates by keyframe distance (KD-tree) and, in the
/// improved mode, by descriptor cosine similarity (Eq. 4); verification by SVD-ICP with fitness
/// and inlier gates; constraints to the candidate and its previous frames.

#include "mapping/core/descriptor.hpp"
#include "mapping/core/ground_tilt.hpp"
#include "mapping/core/registration.hpp"

#include <map>
#include <string>
#include <vector>

namespace orchard::mapping {

/// A keyframe as the loop detector and the grid builder see it.
struct Keyframe {
  int id = 0;                          ///< index in the keyframe list
  double stamp_s = 0.0;                ///< scan time [s]
  Eigen::Isometry3d T_map_lidar = Eigen::Isometry3d::Identity();  ///< current estimate
  PointCloud points_lidar;             ///< deskewed, filtered, voxelised scan (LiDAR frame) [m]
  PlaceDescriptor descriptor;
  GroundSamples ground;                ///< its full scan's ground heights (tilt check), or empty
};

enum class LoopMode {
  kPlain,     ///< LeGO-LOAM: nearest keyframe within the radius, ICP only
  kImproved,  ///< the paper: distance candidates ranked and gated by descriptor cosine
};

struct LoopClosureConfig {
  LoopMode mode = LoopMode::kImproved;
  double search_radius_m = 7.0;        ///< candidate keyframes within this distance [m]
  double min_time_gap_s = 30.0;        ///< ... and at least this much older [s]
  double min_similarity = 0.6;         ///< improved mode: cosine gate (Eq. 4)
  int max_candidates = 3;              ///< improved mode: best candidates tried in turn
  int submap_half_width = 3;           ///< target = candidate +- this many keyframes
  int previous_frames = 3;             ///< extra constraints to candidate-1..-n
  double max_fitness_m2 = 0.05;        ///< ICP fitness gate [m^2]
  double min_inlier_ratio = 0.5;       ///< ICP inlier gate
  /// Plausibility gate: the loop may move the current keyframe (against the graph estimate) by
  /// at most max(min_correction_m, correction_per_m * path length since the candidate). Rows
  /// of posts and trunks repeat along the row, so ICP can lock one spacing off.
  double min_correction_m = 0.3;       ///< [m]
  double correction_per_m = 0.02;      ///< [m per m travelled]
  double submap_voxel_m = 0.3;         ///< target downsampling [m]
  double source_voxel_m = 0.3;         ///< source downsampling [m]
  IcpConfig icp{50, 1.0, 0.2, 1e-4, 1e-4};
};

struct LoopConstraint {
  int from = 0;             ///< the current keyframe
  int to = 0;               ///< the older keyframe
  Eigen::Isometry3d T_to_from = Eigen::Isometry3d::Identity();
  double fitness_m2 = 0.0;
  double similarity = 0.0;  ///< descriptor cosine (improved mode), else 0
  /// How far the loop moves the current keyframe against the graph's estimate: the
  /// translation [m] and rotation angle [rad] of (estimated T_to_from)^-1 * T_to_from.
  double correction_m = 0.0;
  double correction_rad = 0.0;
};

struct LoopStats {
  int queries = 0;                          ///< keyframes searched
  int candidates = 0;                       ///< candidates verified by ICP or gated
  int accepted = 0;                         ///< loops accepted (each may add several edges)
  std::map<std::string, int> rejected;      ///< reason -> count
};

class LoopDetector {
 public:
  explicit LoopDetector(LoopClosureConfig cfg = {});
  /// Searches loops for keyframes.back() against the older ones; returns the constraints of
  /// the accepted loop (empty if none).
  std::vector<LoopConstraint> detect(const std::vector<Keyframe>& keyframes);
  const LoopStats& stats() const { return stats_; }
  const LoopClosureConfig& config() const { return cfg_; }

 private:
  LoopClosureConfig cfg_;
  LoopStats stats_;
};

}  // namespace orchard::mapping
