#pragma once
/// Rigid registration: the paper's SVD alignment (Eqs. 5-14), ICP built on it, and the
/// NDT-then-ICP scan-to-map matcher (PCL inside, Eigen outside).

#include "mapping/core/types.hpp"

#include <memory>
#include <string>

namespace orchard::mapping {

/// Closed-form rigid transform between paired points (x_i = R p_i + t).
struct SvdAlignment {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  bool ok = false;                 ///< false when the pairs do not fix all six DoF
  std::string failure;             ///< "too_few_points", "degenerate" ...
  double rms_m = 0.0;              ///< residual RMS after alignment [m]
};

/// Eqs. (5)-(14): centroids u_x, u_p; W = sum (x_i - u_x)(p_i - u_p)^T = U S V^T; R = U V^T
/// (reflection fixed with diag(1,1,det(U V^T))); t = u_x - R u_p. Collinear or coincident
/// inputs (second singular value ~ 0) are reported as degenerate.
SvdAlignment align_svd(const PointCloud& source, const PointCloud& target);

/// A target cloud with a nearest-neighbour index (nanoflann KD-tree over the stored vector, no
/// copy), built once, queried many times; queries are const and thread-safe.
class PointIndex {
 public:
  explicit PointIndex(PointCloud points);
  ~PointIndex();
  PointIndex(PointIndex&&) noexcept;
  PointIndex& operator=(PointIndex&&) noexcept;
  /// Index of the nearest point and its squared distance; -1 when empty or beyond max_dist.
  int nearest(const Eigen::Vector3f& q, float max_dist_m, float* dist2_m2) const;
  /// Up to k (at most 64) nearest neighbours, nearest first (indices into points()).
  int knn(const Eigen::Vector3f& q, int k, int* indices, float* dist2_m2) const;
  const PointCloud& points() const { return points_; }
  bool empty() const { return points_.empty(); }

 private:
  struct Impl;
  PointCloud points_;
  std::unique_ptr<Impl> impl_;
};

struct IcpConfig {
  int max_iterations = 30;
  double max_correspondence_m = 1.0;     ///< pairs further apart are ignored [m]
  double inlier_distance_m = 0.3;        ///< pairs nearer than this count as inliers [m]
  double converged_translation_m = 1e-4; ///< stop when the update is smaller [m]
  double converged_rotation_rad = 1e-4;  ///< ... and [rad]
};

struct RegistrationResult {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  bool converged = false;
  int iterations = 0;
  double fitness_m2 = 0.0;     ///< mean squared distance of pairs within max_correspondence
  double inlier_ratio = 0.0;   ///< share of source points with a pair within inlier_distance
  std::string failure;         ///< empty when converged
};

/// Point-to-point ICP, each step solved by align_svd.
RegistrationResult icp_svd(const PointCloud& source, const PointIndex& target,
                           const Eigen::Isometry3d& T_target_source_guess, const IcpConfig& cfg);

/// Defaults are for per-scan matching against a local map from a good odometry guess (fast);
/// raise the iterations and set a coarse pass for large initial errors.
struct NdtIcpConfig {
  bool use_ndt = true;                 ///< coarse NDT before ICP (the paper's NDT-ICP)
  bool skip_ndt_with_good_guess = true;  ///< align(..., guess_is_good = true) skips NDT
  int icp_iterations_with_good_guess = 3;  ///< ... and caps the ICP iterations at this
  double ndt_coarse_resolution_m = 0.0;  ///< first NDT pass voxel side (0 = single pass) [m]
  double ndt_resolution_m = 1.0;       ///< (second) NDT pass voxel side [m]
  double ndt_step_size_m = 0.1;        ///< More-Thuente maximum step [m]
  double ndt_epsilon = 1e-3;           ///< stop when the step is shorter (PCL compares the step)
  int ndt_max_iterations = 10;
  double source_voxel_m = 1.0;         ///< source downsampling for NDT [m]
  double icp_source_voxel_m = 0.6;     ///< source downsampling for ICP [m]
  IcpConfig icp{5, 1.0, 0.3, 1e-3, 1e-3};  ///< refinement (point-to-point, SVD steps)
  /// Final point-to-plane Gauss-Newton polish (removes point-to-point ICP's bias on sparse
  /// LiDAR rings); 0 iterations disables it.
  int plane_refine_iterations = 4;
  double plane_refine_voxel_m = 0.6;   ///< source downsampling for the polish [m]
};

/// Scan-to-map matcher: PCL NormalDistributionsTransform then icp_svd. Set the target once per
/// local-map change, align many scans against it. NDT's target is built on the first align()
/// that needs NDT, so align() is not safe to call from several threads at once.
class NdtIcpMatcher {
 public:
  explicit NdtIcpMatcher(NdtIcpConfig cfg = {});
  ~NdtIcpMatcher();
  NdtIcpMatcher(NdtIcpMatcher&&) noexcept;
  NdtIcpMatcher& operator=(NdtIcpMatcher&&) noexcept;
  /// Replaces the target (map frame) [m].
  void set_target(const PointCloud& target_map);
  bool has_target() const;
  /// Aligns `source` (its own frame) to the target from the guess T_target_source. With
  /// `guess_is_good` (odometry agreed with the motion model) the NDT pass is skipped: ICP and
  /// the plane polish converge from a good guess alone.
  RegistrationResult align(const PointCloud& source, const Eigen::Isometry3d& guess,
                           bool guess_is_good = false) const;
  const NdtIcpConfig& config() const { return cfg_; }

 private:
  struct Impl;
  NdtIcpConfig cfg_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orchard::mapping
