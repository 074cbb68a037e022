#include "mapping/core/slam_pipeline.hpp"

#include "mapping/core/slam_internal.hpp"
#include "mapping/core/voxel.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace orchard::mapping {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double angle_of(const Eigen::Isometry3d& T) { return Eigen::AngleAxisd(T.linear()).angle(); }

}  // namespace

void SlamConfig::validate() const {
  sensor.validate();
  auto positive = [](double v, const char* name) {
    if (!(v > 0)) throw std::invalid_argument(std::string("SlamConfig.") + name + ": must be > 0");
  };
  positive(mapping.keyframe_distance_m, "mapping.keyframe_distance_m");
  positive(mapping.keyframe_angle_rad, "mapping.keyframe_angle_rad");
  positive(mapping.matcher.ndt_resolution_m, "mapping.matcher.ndt_resolution_m");
  positive(loop.search_radius_m, "loop.search_radius_m");
  positive(graph.odom_sigma_translation_m, "graph.odom_sigma_translation_m");
  positive(graph.odom_sigma_rotation_rad, "graph.odom_sigma_rotation_rad");
  if (mapping.local_map_keyframes < 1)
    throw std::invalid_argument("SlamConfig.mapping.local_map_keyframes: must be >= 1");
  if (features.neighbours < 1 || features.sectors < 1)
    throw std::invalid_argument("SlamConfig.features: neighbours and sectors must be >= 1");
}

SlamPipeline::SlamPipeline(SlamConfig cfg) {
  cfg.validate();
  impl_ = std::make_unique<Impl>(std::move(cfg));
}
SlamPipeline::~SlamPipeline() = default;
const SlamConfig& SlamPipeline::config() const { return impl_->cfg; }
const std::vector<Keyframe>& SlamPipeline::keyframes() const { return impl_->keyframes; }
void SlamPipeline::add_gnss(const GnssFix& fix) { impl_->gnss.push_back(fix); }

void SlamPipeline::Impl::rebuild_local_map() {
  PointCloud local;
  const int n = static_cast<int>(keyframes.size());
  for (int k = std::max(0, n - cfg.mapping.local_map_keyframes); k < n; ++k) {
    const Keyframe& kf = keyframes[static_cast<size_t>(k)];
    const PointCloud moved = transform_points(kf.points_lidar, kf.T_map_lidar);
    local.insert(local.end(), moved.begin(), moved.end());
  }
  matcher.set_target(voxel_downsample(local, cfg.mapping.local_map_voxel_m));
}

void SlamPipeline::Impl::add_keyframe(double stamp_s, const PointCloud& points_lidar,
                                      const Eigen::Isometry3d& T_map_lidar) {
  Keyframe kf;
  kf.id = static_cast<int>(keyframes.size());
  kf.stamp_s = stamp_s;
  kf.T_map_lidar = T_map_lidar;
  kf.points_lidar = voxel_downsample(points_lidar, cfg.mapping.keyframe_voxel_m);
  // The descriptor sees the scan levelled into the base frame (ground near z = 0).
  kf.descriptor = make_descriptor(transform_points(kf.points_lidar, cfg.T_base_lidar),
                                  cfg.descriptor);
  const int node = graph.add_node(T_map_lidar);
  if (node > 0) {
    const Keyframe& prev = keyframes.back();
    graph.add_odometry(node - 1, node, prev.T_map_lidar.inverse() * T_map_lidar);
  }
  keyframes.push_back(std::move(kf));
  ++stats.keyframes;
}

void SlamPipeline::Impl::apply_graph() {
  for (auto& kf : keyframes) kf.T_map_lidar = graph.pose(kf.id);
}

bool SlamPipeline::Impl::close_loops() {
  const std::vector<LoopConstraint> found = loops.detect(keyframes);
  if (found.empty()) return false;
  for (const auto& c : found) graph.add_loop(c.to, c.from, c.T_to_from);
  const Eigen::Isometry3d T_old = keyframes.back().T_map_lidar;
  stats.graph = graph.optimize();
  apply_graph();
  // Carry the correction of the newest keyframe over to the running pose.
  T_map_last = keyframes.back().T_map_lidar * T_old.inverse() * T_map_last;
  rebuild_local_map();
  return true;
}

FrameReport SlamPipeline::process(const Scan& raw) {
  Impl& s = *impl_;
  const auto t0 = std::chrono::steady_clock::now();
  FrameReport rep;
  rep.frame = s.frame_counter++;
  rep.stamp_s = raw.stamp_s;
  rep.input_points = static_cast<int>(raw.points_lidar.size());
  ++s.stats.frames;
  auto skip = [&](const std::string& why) {
    rep.skip_reason = why;
    ++s.stats.frames_skipped;
    ++s.stats.skipped[why];
    rep.total_ms = ms_since(t0);
    return rep;
  };
  if (raw.points_lidar.empty()) return skip("empty_scan");
  if (!raw.time_s.empty() && raw.time_s.size() != raw.points_lidar.size())
    return skip("bad_time_field");
  if (!raw.ring.empty() && raw.ring.size() != raw.points_lidar.size())
    return skip("bad_ring_field");
  for (auto r : raw.ring)
    if (r >= s.cfg.sensor.beam_altitudes_rad.size()) return skip("bad_ring_index");
  // Odometry runs on the raw (distorted) features of consecutive scans: under constant velocity
  // both are distorted alike, and deskewing them with the running estimate would feed its
  // error back (an undamped oscillation). The estimate then deskews the cloud for the map.
  const Scan& scan = raw;
  const RangeImage img = project_to_range_image(scan, s.cfg.sensor);
  rep.invalid_points = img.invalid_points;
  if (img.valid_pixels < 100) return skip("too_few_points");
  const Segmentation seg = segment(img, s.cfg.segmentation);
  const OrderedCloud cloud = make_ordered_cloud(img, seg);
  const FeatureSet feats = extract_features(cloud, s.cfg.features);
  rep.edge_features = static_cast<int>(feats.sharp.size());
  rep.planar_features = static_cast<int>(feats.flat.size());
  if (feats.sharp.size() + feats.flat.size() < 20) return skip("too_few_features");
  const OdometryResult odo = s.odom.process(feats, s.velocity);
  rep.odometry_ms = ms_since(t0);

  Eigen::Isometry3d T_map_curr = s.cfg.T_base_lidar;
  // The gate needs a measured velocity: the first match (vehicle possibly already moving) is
  // only checked for failure.
  const bool odo_ok = odo.failure.empty() && odo.T_prev_curr.matrix().allFinite() &&
                      (!s.velocity_known || s.within_gate(s.velocity, odo.T_prev_curr));
  if (s.started && !odo_ok) ++s.stats.odometry_rejected;
  const Eigen::Isometry3d motion = odo_ok ? odo.T_prev_curr : s.velocity;
  const bool do_deskew = s.cfg.deskew && s.started && !cloud.time_s.empty();
  const PointCloud points =
      do_deskew ? deskew_points(cloud.points, cloud.time_s, motion, s.cfg.sensor.scan_period_s)
                : cloud.points;
  if (s.started) {
    T_map_curr = s.T_map_last * motion;
    const auto t1 = std::chrono::steady_clock::now();
    if (s.cfg.mapping.enable_scan_to_map && s.matcher.has_target()) {
      const RegistrationResult m = s.matcher.align(points, T_map_curr);
      if (m.converged && m.fitness_m2 <= s.cfg.mapping.max_scan_to_map_fitness_m2 &&
          s.within_gate(T_map_curr, m.T_target_source)) {
        T_map_curr = m.T_target_source;
        rep.scan_to_map_used = true;
      } else {
        ++s.stats.scan_to_map_rejected;
      }
    }
    rep.mapping_ms = ms_since(t1);
    s.velocity = s.T_map_last.inverse() * T_map_curr;
    s.velocity_known = s.velocity_known || odo_ok;
  }
  s.T_map_last = T_map_curr;

  const bool first = s.keyframes.empty();
  if (!first) {
    const Eigen::Isometry3d d = s.keyframes.back().T_map_lidar.inverse() * T_map_curr;
    rep.keyframe = d.translation().norm() >= s.cfg.mapping.keyframe_distance_m ||
                   angle_of(d) >= s.cfg.mapping.keyframe_angle_rad;
  }
  if (first || rep.keyframe) {
    rep.keyframe = true;
    s.add_keyframe(scan.stamp_s, points, T_map_curr);
    const auto t2 = std::chrono::steady_clock::now();
    bool reoptimised = false;
    if (s.cfg.enable_loop_closure && !first) reoptimised = s.close_loops();
    rep.loop_closed = reoptimised;
    if (!reoptimised) s.rebuild_local_map();
    rep.loop_ms = ms_since(t2);
  }
  s.started = true;
  const Keyframe& ref = s.keyframes.back();
  s.frames.push_back({scan.stamp_s, ref.id, ref.T_map_lidar.inverse() * s.T_map_last});
  rep.T_map_lidar = s.T_map_last;
  rep.ok = true;
  rep.total_ms = ms_since(t0);
  s.stats.frame_total_ms.push_back(rep.total_ms);
  s.stats.frame_odometry_ms.push_back(rep.odometry_ms);
  return rep;
}

}  // namespace orchard::mapping
