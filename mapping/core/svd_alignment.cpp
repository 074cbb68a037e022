#include "mapping/core/registration.hpp"

#include <Eigen/SVD>

#include <cmath>

namespace orchard::mapping {
namespace {
/// Second singular value below this share of the first: the points lie on a line (or a point)
/// and the rotation about that line is not observable.
constexpr double kDegenerateRatio = 1e-6;
}  // namespace

SvdAlignment align_svd(const PointCloud& source, const PointCloud& target) {
  SvdAlignment out;
  if (source.size() != target.size()) {
    out.failure = "size_mismatch";
    return out;
  }
  const size_t n = source.size();
  if (n < 3) {
    out.failure = "too_few_points";
    return out;
  }
  // Eqs. (5)-(6): centroids u_x (target) and u_p (source).
  Eigen::Vector3d u_x = Eigen::Vector3d::Zero();
  Eigen::Vector3d u_p = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    u_x += target[i].cast<double>();
    u_p += source[i].cast<double>();
  }
  u_x /= static_cast<double>(n);
  u_p /= static_cast<double>(n);
  // Eqs. (7)-(10): W = sum (x_i - u_x)(p_i - u_p)^T.
  Eigen::Matrix3d W = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < n; ++i)
    W += (target[i].cast<double>() - u_x) * (source[i].cast<double>() - u_p).transpose();
  // Eqs. (11)-(13): W = U S V^T, R = U V^T with the reflection removed.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(W, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d s = svd.singularValues();
  if (!(s(0) > 0.0) || s(1) <= kDegenerateRatio * s(0)) {
    out.failure = "degenerate";
    return out;
  }
  const Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d V = svd.matrixV();
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (U * V.transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  const Eigen::Matrix3d R = U * D * V.transpose();
  // Eq. (14): t = u_x - R u_p.
  out.T_target_source.linear() = R;
  out.T_target_source.translation() = u_x - R * u_p;
  double sq = 0.0;
  for (size_t i = 0; i < n; ++i)
    sq += (out.T_target_source * source[i].cast<double>() - target[i].cast<double>()).squaredNorm();
  out.rms_m = std::sqrt(sq / static_cast<double>(n));
  out.ok = true;
  return out;
}

RegistrationResult icp_svd(const PointCloud& source, const PointIndex& target,
                           const Eigen::Isometry3d& guess, const IcpConfig& cfg) {
  RegistrationResult res;
  res.T_target_source = guess;
  if (source.size() < 3 || target.points().size() < 3) {
    res.failure = "too_few_points";
    return res;
  }
  PointCloud src_pairs, tgt_pairs;
  src_pairs.reserve(source.size());
  tgt_pairs.reserve(source.size());
  const auto max_d = static_cast<float>(cfg.max_correspondence_m);
  double last_dt = 0.0, last_dr = 0.0;
  for (res.iterations = 1; res.iterations <= cfg.max_iterations; ++res.iterations) {
    src_pairs.clear();
    tgt_pairs.clear();
    const Eigen::Matrix3f R = res.T_target_source.linear().cast<float>();
    const Eigen::Vector3f t = res.T_target_source.translation().cast<float>();
    for (const auto& p : source) {
      const Eigen::Vector3f q = R * p + t;
      float d2;
      const int j = target.nearest(q, max_d, &d2);
      if (j < 0) continue;
      src_pairs.push_back(q);
      tgt_pairs.push_back(target.points()[static_cast<size_t>(j)]);
    }
    const SvdAlignment step = align_svd(src_pairs, tgt_pairs);
    if (!step.ok) {
      res.failure = "svd_" + step.failure;
      return res;
    }
    res.T_target_source = step.T_target_source * res.T_target_source;
    last_dt = step.T_target_source.translation().norm();
    last_dr = Eigen::AngleAxisd(step.T_target_source.linear()).angle();
    if (last_dt < cfg.converged_translation_m && last_dr < cfg.converged_rotation_rad) {
      res.converged = true;
      break;
    }
  }
  res.iterations = std::min(res.iterations, cfg.max_iterations);
  // Final score at the returned transform.
  const Eigen::Matrix3f R = res.T_target_source.linear().cast<float>();
  const Eigen::Vector3f t = res.T_target_source.translation().cast<float>();
  double sum = 0.0;
  int paired = 0, inliers = 0;
  const double inlier2 = cfg.inlier_distance_m * cfg.inlier_distance_m;
  for (const auto& p : source) {
    float d2;
    if (target.nearest(R * p + t, max_d, &d2) < 0) continue;
    sum += d2;
    ++paired;
    if (d2 <= inlier2) ++inliers;
  }
  res.fitness_m2 = paired > 0 ? sum / paired : 1e9;
  res.inlier_ratio = static_cast<double>(inliers) / static_cast<double>(source.size());
  // Hitting the iteration cap with a still-moving estimate is not convergence.
  if (!res.converged && last_dt < 10 * cfg.converged_translation_m &&
      last_dr < 10 * cfg.converged_rotation_rad)
    res.converged = true;
  if (!res.converged) res.failure = "not_converged";
  if (paired == 0) {
    res.converged = false;
    res.failure = "no_correspondences";
  }
  return res;
}

}  // namespace orchard::mapping
