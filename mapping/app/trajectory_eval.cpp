#include "mapping/app/trajectory_eval.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace orchard::mapping::app {

TrajectoryError compare_trajectory(const std::vector<TrajectoryPose>& est,
                                   const std::vector<StampedTruth>& truth_in) {
  TrajectoryError e;
  std::vector<StampedTruth> truth = truth_in;
  std::sort(truth.begin(), truth.end(),
            [](const StampedTruth& x, const StampedTruth& y) { return x.stamp_s < y.stamp_s; });
  std::vector<Eigen::Vector3d> a, b;
  for (const TrajectoryPose& p : est) {
    const auto it = std::lower_bound(truth.begin(), truth.end(), p.stamp_s - 1e-3,
                                     [](const StampedTruth& t, double s) { return t.stamp_s < s; });
    if (it == truth.end() || std::abs(it->stamp_s - p.stamp_s) > 1e-3) continue;
    a.push_back(p.T_map_lidar.translation());
    b.push_back(it->T_map_sensor.translation());
  }
  e.matched = static_cast<int>(a.size());
  if (a.empty()) return e;
  double direct = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) direct += (a[i] - b[i]).squaredNorm();
  e.rmse_direct_m = std::sqrt(direct / static_cast<double>(a.size()));
  for (std::size_t i = 1; i < b.size(); ++i) e.distance_m += (b[i] - b[i - 1]).norm();
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  if (a.size() >= 3) {
    Eigen::Matrix3Xd A(3, static_cast<Eigen::Index>(a.size())), B(3, A.cols());
    for (std::size_t i = 0; i < a.size(); ++i) {
      A.col(static_cast<Eigen::Index>(i)) = a[i];
      B.col(static_cast<Eigen::Index>(i)) = b[i];
    }
    T = Eigen::umeyama(A, B, false);
  } else {
    T.block<3, 1>(0, 3) = b[0] - a[0];
  }
  double sq = 0.0;
  double last = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Eigen::Vector3d p = T.topLeftCorner<3, 3>() * a[i] + T.block<3, 1>(0, 3);
    const double d = (p - b[i]).norm();
    sq += d * d;
    e.max_aligned_m = std::max(e.max_aligned_m, d);
    last = d;
  }
  e.rmse_aligned_m = std::sqrt(sq / static_cast<double>(a.size()));
  e.drift_percent = e.distance_m > 0 ? 100.0 * last / e.distance_m : 0.0;
  return e;
}

nlohmann::json trajectory_error(const std::vector<TrajectoryPose>& est,
                                const std::vector<StampedTruth>& truth) {
  const TrajectoryError e = compare_trajectory(est, truth);
  return {{"matched", e.matched},         {"rmse_direct_m", e.rmse_direct_m},
          {"rmse_aligned_m", e.rmse_aligned_m}, {"max_aligned_m", e.max_aligned_m},
          {"distance_m", e.distance_m},   {"drift_percent", e.drift_percent}};
}

}  // namespace orchard::mapping::app
