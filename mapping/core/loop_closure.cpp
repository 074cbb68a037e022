#include "mapping/core/loop_closure.hpp"

#include "mapping/core/voxel.hpp"

#include <algorithm>
#include <utility>

namespace orchard::mapping {
namespace {

/// The candidate's neighbourhood (keyframes c-w .. c+w older than `max_id`) in c's frame.
PointCloud submap_in_frame(const std::vector<Keyframe>& kfs, int c, int w, int max_id,
                           double voxel_m) {
  PointCloud pts;
  const Eigen::Isometry3d T_c_map = kfs[static_cast<size_t>(c)].T_map_lidar.inverse();
  for (int k = std::max(0, c - w); k <= std::min(max_id, c + w); ++k) {
    const Keyframe& kf = kfs[static_cast<size_t>(k)];
    const PointCloud moved = transform_points(kf.points_lidar, T_c_map * kf.T_map_lidar);
    pts.insert(pts.end(), moved.begin(), moved.end());
  }
  return voxel_downsample(pts, voxel_m);
}

}  // namespace

LoopDetector::LoopDetector(LoopClosureConfig cfg) : cfg_(cfg) {}

std::vector<LoopConstraint> LoopDetector::detect(const std::vector<Keyframe>& kfs) {
  std::vector<LoopConstraint> out;
  if (kfs.size() < 2) return out;
  const Keyframe& cur = kfs.back();
  ++stats_.queries;
  // Keyframes old enough, in a KD-tree over positions.
  PointCloud positions;
  int last_old = -1;
  for (const auto& kf : kfs) {
    if (kf.stamp_s > cur.stamp_s - cfg_.min_time_gap_s) break;
    positions.push_back(kf.T_map_lidar.translation().cast<float>());
    last_old = kf.id;
  }
  if (positions.empty()) return out;
  const PointIndex tree(positions);
  constexpr int kNearest = 16;
  int ids[kNearest];
  float d2[kNearest];
  const int found = tree.knn(cur.T_map_lidar.translation().cast<float>(), kNearest, ids, d2);
  std::vector<std::pair<double, int>> cands;  // (score: higher first, keyframe id)
  for (int i = 0; i < found; ++i) {
    if (d2[i] > cfg_.search_radius_m * cfg_.search_radius_m) continue;
    if (cfg_.mode == LoopMode::kPlain) {
      cands.emplace_back(-d2[i], ids[i]);
      continue;
    }
    const double sim =
        compare_descriptors(cur.descriptor, kfs[static_cast<size_t>(ids[i])].descriptor).similarity;
    if (sim < cfg_.min_similarity) {
      ++stats_.rejected["descriptor_dissimilar"];
      continue;
    }
    cands.emplace_back(sim, ids[i]);
  }
  std::sort(cands.begin(), cands.end(), std::greater<>());
  const size_t tries =
      cfg_.mode == LoopMode::kPlain ? 1 : static_cast<size_t>(std::max(1, cfg_.max_candidates));
  const PointCloud source = voxel_downsample(cur.points_lidar, cfg_.source_voxel_m);
  for (size_t k = 0; k < std::min(tries, cands.size()); ++k) {
    const int c = cands[k].second;
    ++stats_.candidates;
    const Keyframe& cand = kfs[static_cast<size_t>(c)];
    const PointIndex target(
        submap_in_frame(kfs, c, cfg_.submap_half_width, last_old, cfg_.submap_voxel_m));
    const Eigen::Isometry3d guess = cand.T_map_lidar.inverse() * cur.T_map_lidar;
    const RegistrationResult r = icp_svd(source, target, guess, cfg_.icp);
    double travelled = 0.0;
    for (int j = c + 1; j <= cur.id; ++j)
      travelled += (kfs[static_cast<size_t>(j)].T_map_lidar.translation() -
                    kfs[static_cast<size_t>(j - 1)].T_map_lidar.translation()).norm();
    const Eigen::Isometry3d moved = guess.inverse() * r.T_target_source;
    const double correction = moved.translation().norm();
    const double correction_rad = Eigen::AngleAxisd(moved.linear()).angle();
    std::string reason;
    if (!r.converged) reason = "icp_" + r.failure;
    else if (r.fitness_m2 > cfg_.max_fitness_m2) reason = "fitness";
    else if (r.inlier_ratio < cfg_.min_inlier_ratio) reason = "inliers";
    else if (correction > std::max(cfg_.min_correction_m, cfg_.correction_per_m * travelled))
      reason = "implausible_correction";
    if (!reason.empty()) {
      ++stats_.rejected[reason];
      continue;
    }
    const double sim = cfg_.mode == LoopMode::kPlain ? 0.0 : cands[k].first;
    out.push_back({cur.id, c, r.T_target_source, r.fitness_m2, sim, correction, correction_rad});
    // The paper's extra constraints: the current frame against the candidate's previous frames.
    for (int j = 1; j <= cfg_.previous_frames && c - j >= 0; ++j) {
      const Keyframe& prev = kfs[static_cast<size_t>(c - j)];
      const PointIndex single(voxel_downsample(prev.points_lidar, cfg_.submap_voxel_m));
      const Eigen::Isometry3d g = prev.T_map_lidar.inverse() * cand.T_map_lidar * r.T_target_source;
      const RegistrationResult rj = icp_svd(source, single, g, cfg_.icp);
      if (rj.converged && rj.fitness_m2 <= cfg_.max_fitness_m2 &&
          rj.inlier_ratio >= cfg_.min_inlier_ratio)
        out.push_back({cur.id, c - j, rj.T_target_source, rj.fitness_m2, sim, correction,
                       correction_rad});
    }
    ++stats_.accepted;
    return out;
  }
  return out;
}

}  // namespace orchard::mapping
