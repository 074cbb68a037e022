#pragma once
/// Feature odometry (pipeline step 4): scan-to-scan point-to-line (Eq. 2) and point-to-plane
/// (Eq. 3) residuals solved jointly by Gauss-Newton; motion deskew by per-point time.

#include "mapping/core/features.hpp"
#include "mapping/core/registration.hpp"

#include <memory>

namespace orchard::mapping {

struct OdometryConfig {
  int max_iterations = 12;              ///< Gauss-Newton iterations in all
  int reassociate_every = 3;            ///< new line / plane fits every n iterations
  int knn = 5;                          ///< neighbours for the line / plane fit (3..32)
  double max_neighbour_dist_m = 1.0;    ///< farthest neighbour accepted for a fit [m]
  double max_plane_fit_error_m = 0.2;   ///< plane fit rejected above this [m]
  double line_eigen_ratio = 3.0;        ///< largest / second eigenvalue for a line
  double huber_delta_m = 0.1;           ///< robust kernel width [m]
  double converged_update = 1e-5;       ///< stop when |dx| is below this
  int min_matches = 20;                 ///< fewer residuals: failure
};

struct OdometryResult {
  Eigen::Isometry3d T_prev_curr = Eigen::Isometry3d::Identity();  ///< motion since last scan
  bool converged = false;
  int iterations = 0;
  int edge_matches = 0;
  int plane_matches = 0;
  double rms_residual_m = 0.0;
  std::string failure;                  ///< empty when usable
};

/// Edge and planar feature clouds with KD-trees (the target of a feature match).
class FeatureMap {
 public:
  FeatureMap(PointCloud edges, PointCloud planes);
  ~FeatureMap();
  FeatureMap(FeatureMap&&) noexcept;
  FeatureMap& operator=(FeatureMap&&) noexcept;
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Gauss-Newton over point-to-line and point-to-plane residuals of `edges`/`planes` (source
/// frame) against `target`, starting from T_target_source_guess.
OdometryResult match_features(const PointCloud& edges, const PointCloud& planes,
                              const FeatureMap& target,
                              const Eigen::Isometry3d& T_target_source_guess,
                              const OdometryConfig& cfg);

/// Scan-to-scan odometry: keeps the previous scan's less_sharp / less_flat as target.
class FeatureOdometry {
 public:
  explicit FeatureOdometry(OdometryConfig cfg = {});
  ~FeatureOdometry();
  /// First call initialises and returns identity (converged, no matches).
  OdometryResult process(const FeatureSet& features, const Eigen::Isometry3d& T_prev_curr_guess);

 private:
  OdometryConfig cfg_;
  std::unique_ptr<FeatureMap> previous_;
};

/// Moves each point (measured time_s[i] after the sweep start) to the sensor pose at the start,
/// the sensor having moved by T_start_end over period_s at constant velocity. Returns the input
/// when the sizes differ (no times).
PointCloud deskew_points(const PointCloud& points, const std::vector<float>& time_s,
                         const Eigen::Isometry3d& T_start_end, double period_s);

/// The fraction `s` of a motion at constant velocity (the deskew model): rotation slerped from
/// identity by s, translation scaled by s.
Eigen::Isometry3d scale_motion(const Eigen::Isometry3d& T, double s);

/// Moves every point to the sensor pose at the start of the sweep, assuming constant velocity:
/// the sensor moved by T_start_end over `period_s`; point i was measured at time_s[i]. Returns
/// the input unchanged when the scan has no per-point times.
Scan deskew(const Scan& scan, const Eigen::Isometry3d& T_start_end, double period_s);

}  // namespace orchard::mapping
