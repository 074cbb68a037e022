#include "mapping/core/gnss_seed.hpp"
#include "mapping/core/slam_internal.hpp"
#include "mapping/core/voxel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace orchard::mapping {
namespace {

/// Yaw + translation taking map-frame points onto ENU points (the map frame is levelled, so
/// four degrees of freedom suffice and a straight drive is not degenerate).
Eigen::Isometry3d align_yaw_translation(const std::vector<Eigen::Vector3d>& map_pts,
                                        const std::vector<Eigen::Vector3d>& enu_pts) {
  Eigen::Vector3d cm = Eigen::Vector3d::Zero(), ce = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < map_pts.size(); ++i) {
    cm += map_pts[i];
    ce += enu_pts[i];
  }
  cm /= static_cast<double>(map_pts.size());
  ce /= static_cast<double>(enu_pts.size());
  double sin_sum = 0.0, cos_sum = 0.0;
  for (size_t i = 0; i < map_pts.size(); ++i) {
    const Eigen::Vector2d a = (map_pts[i] - cm).head<2>();
    const Eigen::Vector2d b = (enu_pts[i] - ce).head<2>();
    sin_sum += a.x() * b.y() - a.y() * b.x();
    cos_sum += a.dot(b);
  }
  const double yaw = (sin_sum == 0.0 && cos_sum == 0.0) ? 0.0 : std::atan2(sin_sum, cos_sum);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = ce - T.linear() * cm;
  return T;
}

}  // namespace

int SlamPipeline::Impl::add_gnss_factors() {
  std::vector<GnssFix> fixes;
  for (const auto& f : gnss)
    if (gga_quality_at_least(f.fix_quality, cfg.gnss_min_quality) && f.p_enu_m.allFinite() &&
        f.std_enu_m.allFinite())
      fixes.push_back(f);
  std::sort(fixes.begin(), fixes.end(),
            [](const GnssFix& a, const GnssFix& b) { return a.stamp_s < b.stamp_s; });
  const Eigen::Vector3d lever_lidar = cfg.T_base_lidar.inverse() * cfg.antenna_base_m;
  std::vector<int> nodes;
  std::vector<Eigen::Vector3d> map_pts, enu_pts;
  std::vector<GnssFix> used;
  std::vector<Keyframe>& keyframes = backend.keyframes();
  PoseGraph& graph = backend.graph();
  for (const auto& kf : keyframes) {
    const std::optional<GnssFix> f =
        interpolate_fix(fixes, kf.stamp_s, cfg.gnss_max_time_offset_s);
    if (!f) continue;
    nodes.push_back(kf.id);
    map_pts.push_back(kf.T_map_lidar * lever_lidar);
    enu_pts.push_back(f->p_enu_m);
    used.push_back(*f);
  }
  if (nodes.size() < 2) return 0;
  // Bring the whole graph into ENU first so the optimiser starts near the answer.
  const Eigen::Isometry3d T_enu_map = align_yaw_translation(map_pts, enu_pts);
  for (auto& kf : keyframes) {
    kf.T_map_lidar = T_enu_map * kf.T_map_lidar;
    graph.set_pose(kf.id, kf.T_map_lidar);
  }
  for (size_t i = 0; i < nodes.size(); ++i)
    graph.add_position(nodes[i], used[i].p_enu_m, used[i].std_enu_m, lever_lidar);
  return static_cast<int>(nodes.size());
}

int SlamPipeline::Impl::add_tilt_factors() {
  std::vector<Keyframe>& kfs = backend.keyframes();
  const GroundTiltConfig& tc = cfg.ground_tilt;
  const Eigen::Isometry3d T_lidar_base = cfg.T_base_lidar.inverse();
  // The ground: every keyframe's base origin (on the ground under the tracks, RTK-pinned), in
  // buckets of the tilt range for the neighbour search.
  std::vector<Eigen::Vector3d> ground;
  ground.reserve(kfs.size());
  for (const auto& kf : kfs) ground.push_back((kf.T_map_lidar * T_lidar_base).translation());
  const double R = tc.max_range_m;
  const auto bucket = [R](double v) { return static_cast<std::int64_t>(std::floor(v / R)); };
  const auto key = [](std::int64_t bx, std::int64_t by) { return bx * 1'000'003 + by; };
  std::unordered_map<std::int64_t, std::vector<int>> buckets;
  for (std::size_t i = 0; i < ground.size(); ++i)
    buckets[key(bucket(ground[i].x()), bucket(ground[i].y()))].push_back(static_cast<int>(i));
  const Eigen::Matrix3d R_base_lidar = cfg.T_base_lidar.linear();
  Eigen::Matrix3d info_base = Eigen::Matrix3d::Zero();  // roll and pitch of the base; yaw free
  info_base(0, 0) = info_base(1, 1) = 1.0 / (tc.sigma_rad * tc.sigma_rad);
  const Eigen::Matrix3d info_lidar = R_base_lidar.transpose() * info_base * R_base_lidar;
  int added = 0;
  double sum = 0.0;
  std::vector<Eigen::Vector3d> near;
  for (std::size_t k = 0; k < kfs.size(); ++k) {
    const Keyframe& kf = kfs[k];
    if (kf.ground.cells.empty()) {
      ++stats.tilt_refused["no ground heights"];
      continue;
    }
    near.clear();
    const std::int64_t bx = bucket(ground[k].x()), by = bucket(ground[k].y());
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        const auto it = buckets.find(key(bx + dx, by + dy));
        if (it == buckets.end()) continue;
        for (const int j : it->second)
          if (static_cast<std::size_t>(j) != k && (ground[static_cast<std::size_t>(j)] - ground[k]).head<2>().norm() <= R)
            near.push_back(ground[static_cast<std::size_t>(j)]);
      }
    const Eigen::Isometry3d T_map_base = kf.T_map_lidar * T_lidar_base;
    const TiltEstimate t = estimate_tilt(kf.ground, T_map_base, near, tc);
    if (!t.ok) {
      ++stats.tilt_refused[t.why];
      continue;
    }
    const double angle = t.delta_rad.norm();
    const Eigen::Matrix3d level =
        angle > 0 ? Eigen::AngleAxisd(angle, Eigen::Vector3d(t.delta_rad.x(), t.delta_rad.y(), 0.0) / angle)
                        .toRotationMatrix()
                  : Eigen::Matrix3d::Identity();
    backend.graph().add_attitude(kf.id, T_map_base.linear() * level * R_base_lidar, info_lidar);
    ++added;
    sum += angle;
    stats.tilt_correction_max_rad = std::max(stats.tilt_correction_max_rad, angle);
  }
  stats.tilt_factors = added;
  stats.tilt_correction_mean_rad = added > 0 ? sum / added : 0.0;
  return added;
}

PointCloud global_map(const std::vector<Keyframe>& keyframes, double voxel_m) {
  PointCloud out;
  if (voxel_m > 0.0) {
    VoxelCentroids map(voxel_m);
    for (const auto& kf : keyframes) map.add(kf.points_lidar, kf.T_map_lidar);
    out = map.take();
  } else {
    for (const auto& kf : keyframes) {
      const PointCloud moved = transform_points(kf.points_lidar, kf.T_map_lidar);
      out.insert(out.end(), moved.begin(), moved.end());
    }
  }
  return out;
}

SlamResult SlamPipeline::finish(MapCloud map) {
  Impl& s = *impl_;
  s.backend.drain();  // every keyframe taken; from here the back end's state is ours
  std::vector<Keyframe>& keyframes = s.backend.keyframes();
  SlamResult res;
  s.stats.gnss_factors = s.gnss.empty() ? 0 : s.add_gnss_factors();
  res.georeferenced = s.stats.gnss_factors > 0;
  s.stats.graph = s.backend.last_loop_report();
  if (!keyframes.empty()) {
    s.stats.graph = s.backend.graph().optimize();
    for (auto& kf : keyframes) kf.T_map_lidar = s.backend.graph().pose(kf.id);
    // Levelled onto the ground around each keyframe (measured on the georeferenced poses).
    if (res.georeferenced && s.cfg.ground_tilt.enabled && s.add_tilt_factors() > 0) {
      s.stats.graph = s.backend.graph().optimize();
      for (auto& kf : keyframes) kf.T_map_lidar = s.backend.graph().pose(kf.id);
    }
  }
  s.stats.loops = s.backend.loops().stats();
  s.stats.keyframes = s.backend.stats().keyframes;
  s.stats.backend = s.backend.stats();
  const Eigen::Isometry3d T_lidar_base = s.cfg.T_base_lidar.inverse();
  res.trajectory.reserve(s.frames.size());
  for (const auto& f : s.frames) {
    TrajectoryPose p;
    p.stamp_s = f.stamp_s;
    p.T_map_lidar = keyframes[static_cast<size_t>(f.keyframe)].T_map_lidar * f.T_kf_lidar;
    p.T_map_base = p.T_map_lidar * T_lidar_base;
    res.trajectory.push_back(p);
  }
  if (map == MapCloud::kBuild) res.map_points = global_map(keyframes, s.cfg.mapping.global_map_voxel_m);
  res.keyframes = std::move(keyframes);  // a long drive's store is not copied
  res.stats = s.stats;
  return res;
}

}  // namespace orchard::mapping
