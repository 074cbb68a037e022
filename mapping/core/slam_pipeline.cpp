#include "mapping/core/slam_pipeline.hpp"

#include "mapping/core/slam_internal.hpp"
#include "mapping/core/voxel.hpp"

#include <cmath>
#include <stdexcept>

namespace orchard::mapping {
namespace {

double angle_of(const Eigen::Isometry3d& T) { return Eigen::AngleAxisd(T.linear()).angle(); }

/// Fixes older than this before the newest sweep are no seed any more [s].
constexpr double kGnssKeepS = 10.0;

/// Projects the rotation back onto SO(3). Isometry3d::inverse() takes R^T for R^-1, so a pose
/// that is fed back every scan (velocity = T_last^-1 T_curr) amplifies any rounding away from
/// orthonormality (about 2.4x per scan when nothing else renormalises).
Eigen::Isometry3d orthonormalised(const Eigen::Isometry3d& T) {
  Eigen::Isometry3d out = T;
  out.linear() = Eigen::Quaterniond(T.linear()).normalized().toRotationMatrix();
  return out;
}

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
  backend.validate();
  gnss_seed.validate();
  ground_tilt.validate();
  if (mapping.local_map_keyframes < 1)
    throw std::invalid_argument("SlamConfig.mapping.local_map_keyframes: must be >= 1");
  if (odometry.knn < 3 || odometry.knn > 32)
    throw std::invalid_argument("SlamConfig.odometry.knn: must be in [3, 32]");
  if (features.neighbours < 1 || features.sectors < 1)
    throw std::invalid_argument("SlamConfig.features: neighbours and sectors must be >= 1");
}

SlamPipeline::SlamPipeline(SlamConfig cfg, const common::Clock& clock) {
  cfg.validate();
  impl_ = std::make_unique<Impl>(std::move(cfg), clock);
}
SlamPipeline::~SlamPipeline() = default;
const SlamConfig& SlamPipeline::config() const { return impl_->cfg; }
std::vector<KeyframePose> SlamPipeline::keyframe_poses() const { return impl_->backend.poses(); }
void SlamPipeline::add_gnss(const GnssFix& fix) {
  impl_->gnss.push_back(fix);
  impl_->seed_track.add(fix);
}

void SlamPipeline::Impl::apply_back_end(FrameReport& rep) {
  double waited_ms = 0.0;
  std::vector<BackEndResult> due = backend.take_due(rep.frame, &waited_ms);
  rep.backend_wait_ms = waited_ms;
  if (waited_ms > 0.0) {
    ++stats.backend_waits;
    stats.backend_wait_ms += waited_ms;
  }
  for (BackEndResult& r : due) {
    // The back end's estimate of the keyframe against the front end's: the correction (a
    // loop, or none but rounding) moves the running pose and every keyframe still outstanding.
    const auto it = outstanding_keyframes.find(r.keyframe);
    const Eigen::Isometry3d C = r.T_map_lidar * it->second.inverse();
    outstanding_keyframes.erase(outstanding_keyframes.begin(), std::next(it));
    for (auto& [id, T] : outstanding_keyframes) T = orthonormalised(C * T);
    T_map_last = orthonormalised(C * T_map_last);
    T_map_last_keyframe = orthonormalised(C * T_map_last_keyframe);
    matcher = std::move(r.matcher);
    matcher_keyframe = r.keyframe;
    rep.loop_closed = rep.loop_closed || r.loop_closed;
    rep.loop_ms += r.work_ms;
    if (!r.notice.empty()) rep.notice += (rep.notice.empty() ? "" : "; ") + r.notice;
  }
}

namespace {

/// The scan's fields disagree with each other or with the sensor: the skip reason, else empty.
std::string input_problem(const Scan& scan, const SensorModel& sensor) {
  if (scan.points_lidar.empty()) return "empty_scan";
  if (!scan.time_s.empty() && scan.time_s.size() != scan.points_lidar.size())
    return "bad_time_field";
  if (!scan.ring.empty() && scan.ring.size() != scan.points_lidar.size()) return "bad_ring_field";
  for (auto r : scan.ring)
    if (r >= sensor.beam_altitudes_rad.size()) return "bad_ring_index";
  return {};
}

}  // namespace

std::string SlamPipeline::Impl::front_end(const Scan& scan, FrontEnd& out, FrameReport& rep) const {
  const RangeImage img = project_to_range_image(scan, cfg.sensor);
  rep.invalid_points = img.invalid_points;
  if (img.valid_pixels < 100) return "too_few_points";
  const Segmentation seg = segment(img, cfg.segmentation);
  out.cloud = make_ordered_cloud(img, seg);
  out.features = extract_features(out.cloud, cfg.features);
  rep.edge_features = static_cast<int>(out.features.sharp.size());
  rep.planar_features = static_cast<int>(out.features.flat.size());
  if (out.features.sharp.size() + out.features.flat.size() < 20) return "too_few_features";
  return {};
}

SlamPipeline::Impl::Motion SlamPipeline::Impl::predict(double stamp_s, FrameReport& rep) {
  std::optional<Eigen::Isometry3d> T_enu_base = seed_track.base_pose(stamp_s);
  Motion m;
  m.T_prev_curr = velocity;
  if (started && T_enu_base && T_enu_base_last) {
    m.T_prev_curr = orthonormalised(lidar_motion(*T_enu_base_last, *T_enu_base, cfg.T_base_lidar));
    m.seeded = true;
    ++stats.seeded_from_gnss;
  } else if (started) {
    ++stats.seeded_constant_velocity;
  }
  rep.seeded_from_gnss = m.seeded;
  T_enu_base_current = T_enu_base;
  return m;
}

SlamPipeline::Impl::Motion SlamPipeline::Impl::odometry_step(const FeatureSet& features,
                                                             Motion prediction) {
  // Odometry runs on the raw (distorted) features of consecutive scans: under constant velocity
  // both are distorted alike, and deskewing them with the running estimate would feed its
  // error back (an undamped oscillation). The estimate then deskews the cloud for the map.
  const OdometryResult odo = odom.process(features, prediction.T_prev_curr);
  // The gate needs a measured prediction (RTK, or a measured velocity): the first match
  // (vehicle possibly already moving) is only checked for failure.
  const bool gated = prediction.seeded || velocity_known;
  Motion m = prediction;
  m.odometry_ok = odo.failure.empty() && odo.T_prev_curr.matrix().allFinite() &&
                  (!gated || within_gate(prediction.T_prev_curr, odo.T_prev_curr));
  if (started && !m.odometry_ok) ++stats.odometry_rejected;
  if (m.odometry_ok) m.T_prev_curr = odo.T_prev_curr;
  return m;
}

Eigen::Isometry3d SlamPipeline::Impl::scan_to_map(const PointCloud& points, const Motion& motion,
                                                  FrameReport& rep) {
  Eigen::Isometry3d T_map_curr = T_map_last * motion.T_prev_curr;
  if (cfg.mapping.enable_scan_to_map && matcher && matcher->has_target()) {
    const RegistrationResult m = matcher->align(
        points, T_map_curr, motion.odometry_ok && (velocity_known || motion.seeded));
    if (m.converged && m.fitness_m2 <= cfg.mapping.max_scan_to_map_fitness_m2 &&
        within_gate(T_map_curr, m.T_target_source)) {
      T_map_curr = orthonormalised(m.T_target_source);
      rep.scan_to_map_used = true;
    } else {
      ++stats.scan_to_map_rejected;
    }
  }
  T_map_curr = orthonormalised(T_map_curr);
  velocity = orthonormalised(T_map_last.inverse() * T_map_curr);
  velocity_known = velocity_known || motion.odometry_ok;
  return T_map_curr;
}

void SlamPipeline::Impl::keyframe_step(double stamp_s, const PointCloud& points,
                                       const Eigen::Isometry3d& T_map_curr, FrameReport& rep) {
  const bool first = last_keyframe < 0;
  const Eigen::Isometry3d d = T_map_last_keyframe.inverse() * T_map_curr;
  if (!first && d.translation().norm() < cfg.mapping.keyframe_distance_m &&
      angle_of(d) < cfg.mapping.keyframe_angle_rad)
    return;
  if (!backend.can_submit()) {  // the back end is behind: try again next frame
    rep.keyframe_deferred = true;
    ++stats.keyframes_deferred;
    return;
  }
  KeyframeJob job;
  job.id = ++last_keyframe;
  job.frame = rep.frame;
  job.stamp_s = stamp_s;
  job.T_map_lidar = T_map_curr;
  job.T_prev_curr = first ? Eigen::Isometry3d::Identity() : d;
  job.points_lidar = points;
  T_map_last_keyframe = T_map_curr;
  outstanding_keyframes[job.id] = T_map_curr;
  backend.submit(std::move(job));
  rep.keyframe = true;
}

FrameReport SlamPipeline::process(const Scan& scan) {
  Impl& s = *impl_;
  const double t0 = s.clock->now_s();
  auto ms_since = [&](double t) { return 1e3 * (s.clock->now_s() - t); };
  FrameReport rep;
  rep.frame = s.frame_counter++;
  rep.stamp_s = scan.stamp_s;
  rep.input_points = static_cast<int>(scan.points_lidar.size());
  ++s.stats.frames;
  s.apply_back_end(rep);
  rep.local_map_keyframe = s.matcher_keyframe;
  auto skip = [&](const std::string& why) {
    rep.skip_reason = why;
    ++s.stats.frames_skipped;
    ++s.stats.skipped[why];
    rep.total_ms = ms_since(t0);
    return rep;
  };
  if (std::string why = input_problem(scan, s.cfg.sensor); !why.empty()) return skip(why);
  Impl::FrontEnd fe;
  if (std::string why = s.front_end(scan, fe, rep); !why.empty()) return skip(why);
  const Impl::Motion motion = s.odometry_step(fe.features, s.predict(scan.stamp_s, rep));
  rep.odometry_ms = ms_since(t0);

  // The sweep's own motion: the motion since the last frame at constant velocity over one
  // revolution (sweeps recorded sparser than the sensor spins are further apart than that).
  const bool do_deskew = s.cfg.deskew && s.started && !fe.cloud.time_s.empty();
  const double gap_s = scan.stamp_s - s.stamp_last_s;
  const double period_s = s.cfg.sensor.scan_period_s;
  const PointCloud points =
      do_deskew ? deskew_points(fe.cloud.points, fe.cloud.time_s,
                                gap_s > period_s ? scale_motion(motion.T_prev_curr, period_s / gap_s)
                                                 : motion.T_prev_curr,
                                period_s)
                : fe.cloud.points;
  Eigen::Isometry3d T_map_curr = s.cfg.T_base_lidar;
  if (s.started) {
    const double t1 = s.clock->now_s();
    T_map_curr = s.scan_to_map(points, motion, rep);
    rep.mapping_ms = ms_since(t1);
  }
  s.T_map_last = T_map_curr;
  s.stamp_last_s = scan.stamp_s;
  s.T_enu_base_last = s.T_enu_base_current;
  s.seed_track.forget_before(scan.stamp_s - kGnssKeepS);
  s.keyframe_step(scan.stamp_s, points, T_map_curr, rep);
  s.started = true;
  s.frames.push_back({scan.stamp_s, s.last_keyframe, s.T_map_last_keyframe.inverse() * s.T_map_last});
  rep.T_map_lidar = s.T_map_last;
  rep.ok = true;
  rep.total_ms = ms_since(t0);
  s.stats.frame_total_ms.push_back(rep.total_ms);
  s.stats.frame_odometry_ms.push_back(rep.odometry_ms);
  return rep;
}

}  // namespace orchard::mapping
