#include "mapping/app/offline.hpp"

#include <spdlog/spdlog.h>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "common/angles.hpp"
#include "common/clock.hpp"
#include "common/datum.hpp"
#include "common/map_server_io.hpp"
#include "mapping/app/frame_convert.hpp"
#include "mapping/app/progress.hpp"
#include "mapping/app/scan_store.hpp"
#include "mapping/app/trajectory_eval.hpp"
#include "mapping/core/slam_pipeline.hpp"
#include "mapping/core/voxel.hpp"
#include "mapping/io/grid_files.hpp"
#include "common/atomic_file.hpp"
#include "mapping/io/pcd_io.hpp"
#include "mapping/io/trajectory_io.hpp"

namespace orchard::mapping::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct RunState {
  explicit RunState(const MapperConfig& cfg) : keyframe_scans(cfg.grid_scans_voxel_m, cfg.grid_scans_budget_mb) {}
  long frames_in = 0;
  long frames_skipped_app = 0;
  std::map<std::string, long> skipped_app;
  std::int64_t invalid_points = 0;
  std::vector<StampedTruth> truth;
  /// The sanitised scans of keyframes (5 cm voxels) by stamp: the grid wants every return,
  /// the core keeps its keyframe clouds filtered for matching.
  ScanStore keyframe_scans;
  std::vector<std::string> notices;  ///< degradations (memory budgets), in order
  double first_stamp_s = 0.0, last_stamp_s = 0.0;
  /// Resident memory along the drive, every 500 frames: [frames read, RSS MB, grid scans MB].
  json rss_trace = json::array();
};

/// Resident set size of this process [MB] (/proc/self/statm), 0 where unreadable.
double rss_mb() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0.0;
  long pages_total = 0, pages_resident = 0;
  const int n = std::fscanf(f, "%ld %ld", &pages_total, &pages_resident);
  std::fclose(f);
  return n == 2 ? static_cast<double>(pages_resident) * 4096.0 / (1024.0 * 1024.0) : 0.0;
}

/// The process's peak resident set so far [MB] (getrusage's ru_maxrss, kB on Linux), 0 where
/// unreadable.
double peak_rss_mb() {
  rusage u{};
  return getrusage(RUSAGE_SELF, &u) == 0 ? static_cast<double>(u.ru_maxrss) / 1024.0 : 0.0;
}

void drain(io::ScanSource& src, SlamPipeline& slam, bool use_gnss) {
  for (const std::string& w : src.take_warnings()) spdlog::warn("{}", w);
  for (const io::GnssSample& g : src.take_gnss()) {
    if (use_gnss) slam.add_gnss(to_core(g));
  }
}

/// Feeds every frame of the source to the pipeline.
void process_all(io::ScanSource& src, SlamPipeline& slam, const MapperConfig& cfg,
                 const OfflineOptions& opt, RunState& st) {
  ProgressBar bar(opt.progress, stderr, opt.progress_line_period_s);
  const int beams = static_cast<int>(cfg.slam.sensor.beam_altitudes_rad.size());
  std::optional<Eigen::Isometry3d> last_pose;  // of the last frame SLAM took
  double last_stamp_s = 0.0;
  for (;;) {
    std::optional<io::LidarFrame> f = src.next();
    drain(src, slam, cfg.use_gnss);
    if (!f) break;
    ++st.frames_in;
    const io::SanitizeReport s =
        io::sanitize(*f, cfg.slam.sensor.min_range_m, cfg.slam.sensor.max_range_m);
    st.invalid_points += static_cast<std::int64_t>(s.non_finite);
    if (f->empty()) {
      ++st.frames_skipped_app;
      ++st.skipped_app["empty_after_filtering"];
      spdlog::warn("{}: frame {}: no valid point after filtering; skipped", src.describe(),
                   f->index);
      continue;
    }
    const Scan scan = to_core(*f, beams);
    if (st.frames_in == 1) st.first_stamp_s = scan.stamp_s;
    st.last_stamp_s = scan.stamp_s;
    if (f->T_map_sensor) st.truth.push_back({scan.stamp_s, *f->T_map_sensor});
    const FrameReport r = slam.process(scan);
    if (r.ok && r.keyframe) {
      // Deskewed to the sweep start (where the pose holds) by the last frame's motion.
      const bool deskew = last_pose && scan.time_s.size() == scan.points_lidar.size() &&
                          scan.stamp_s > last_stamp_s;
      const std::string notice = st.keyframe_scans.add(
          scan.stamp_s,
          deskew ? deskew_points(scan.points_lidar, scan.time_s, last_pose->inverse() * r.T_map_lidar,
                                 scan.stamp_s - last_stamp_s)
                 : scan.points_lidar);
      if (!notice.empty()) {
        spdlog::warn("{}", notice);
        st.notices.push_back(notice);
      }
    }
    if (!r.notice.empty()) {
      spdlog::warn("{}", r.notice);
      st.notices.push_back(r.notice);
    }
    if (r.ok) {
      last_pose = r.T_map_lidar;
      last_stamp_s = scan.stamp_s;
    }
    if (!r.ok) spdlog::debug("frame {} skipped by SLAM: {}", f->index, r.skip_reason);
    bar.update(src.progress(), st.frames_in);
    if (st.frames_in % 500 == 0)
      st.rss_trace.push_back({st.frames_in, rss_mb(), st.keyframe_scans.megabytes()});
    if (opt.max_frames > 0 && st.frames_in >= opt.max_frames) break;
  }
  bar.finish(st.frames_in);
}

json grid_outputs(const SlamResult& res, const MapperConfig& cfg, const OfflineOptions& opt,
                  const ScanStore* scans) {
  const auto t0 = std::chrono::steady_clock::now();
  grid::NavigationGridBuilder builder(cfg.grid);
  int raw = 0;
  PointCloud full;
  for (const Keyframe& k : res.keyframes) {
    const bool found = scans != nullptr && scans->find(k.stamp_s, 1e-4, &full);
    raw += found ? 1 : 0;
    builder.add_keyframe(k.T_map_lidar, found ? full : k.points_lidar);
  }
  const io::GridFiles files = io::write_grid_files(builder, opt.out_dir, "grid", cfg.datum);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const common::OccupancyGrid g = builder.grid();
  json j = {{"yaml", files.yaml},      {"pgm", files.pgm},
            {"gridmap", files.gridmap}, {"width", g.width},
            {"height", g.height},       {"resolution_m", g.resolution_m},
            {"origin_m", {g.origin_x_m, g.origin_y_m}},
            {"keyframes", builder.stats().keyframes},
            {"keyframes_with_full_scan", raw},
            {"obstacle_points", builder.stats().obstacle_points},
            {"build_ms", ms}};
  if (!opt.truth_grid_yaml.empty()) {
    const common::OccupancyGrid truth = common::read_map_server(opt.truth_grid_yaml);
    const grid::GridComparison c0 = grid::compare_obstacles(g, truth, 0);
    const grid::GridComparison c1 = grid::compare_obstacles(g, truth, 1);
    j["truth"] = {{"file", opt.truth_grid_yaml},
                  {"obstacle_iou", c0.iou},
                  {"obstacle_iou_tol1", c1.iou},
                  {"precision", c0.precision},
                  {"recall", c0.recall},
                  {"estimate_occupied", c0.estimate_occupied},
                  {"truth_occupied", c0.truth_occupied}};
  }
  return j;
}

std::vector<io::StampedPose> poses_of(const SlamResult& res, bool base) {
  std::vector<io::StampedPose> out;
  for (const TrajectoryPose& p : res.trajectory) {
    out.push_back({p.stamp_s, base ? p.T_map_base : p.T_map_lidar});
  }
  return out;
}

json summary_json(const SlamResult& res, const RunState& st, const io::ScanSource& src,
                  const MapperConfig& cfg, double wall_s) {
  const SlamStats& s = res.stats;
  json skipped = json::object();
  for (const auto& [k, v] : src.stats().skipped) skipped["source:" + k] = v;
  for (const auto& [k, v] : st.skipped_app) skipped["filter:" + k] = v;
  for (const auto& [k, v] : s.skipped) skipped["slam:" + k] = v;
  json rejected = json::object();
  int rejected_total = 0;
  for (const auto& [k, v] : s.loops.rejected) {
    rejected[k] = v;
    rejected_total += v;
  }
  const double data_s = st.last_stamp_s - st.first_stamp_s;
  return {{"source", src.describe()},
          {"config", cfg.source},
          {"frames", st.frames_in},
          {"frames_processed", s.frames - s.frames_skipped},
          {"frames_skipped", src.stats().frames_skipped + st.frames_skipped_app + s.frames_skipped},
          {"skipped", skipped},
          {"frames_incomplete", src.stats().frames_incomplete},
          {"invalid_points", st.invalid_points},
          {"frame_time_ms", {{"p50", percentile(s.frame_total_ms, 0.5)},
                             {"p99", percentile(s.frame_total_ms, 0.99)}}},
          {"odometry_time_ms", {{"p50", percentile(s.frame_odometry_ms, 0.5)},
                                {"p99", percentile(s.frame_odometry_ms, 0.99)}}},
          {"keyframes", s.keyframes},
          {"keyframes_deferred", s.keyframes_deferred},
          {"ground_tilt", {{"factors", s.tilt_factors},
                           {"correction_mean_deg", common::rad_to_deg(s.tilt_correction_mean_rad)},
                           {"correction_max_deg", common::rad_to_deg(s.tilt_correction_max_rad)},
                           {"refused", s.tilt_refused},
                           {"ground_heights_mb", s.backend.ground_samples_mb}}},
          {"seed", {{"from_gnss", s.seeded_from_gnss},
                    {"constant_velocity", s.seeded_constant_velocity},
                    {"odometry_rejected", s.odometry_rejected},
                    {"scan_to_map_rejected", s.scan_to_map_rejected}}},
          {"backend", {{"threaded", cfg.slam.backend.threaded},
                       {"apply_after_frames", cfg.slam.backend.apply_after_frames},
                       {"work_ms", {{"p50", percentile(s.backend.work_ms, 0.5)},
                                    {"p99", percentile(s.backend.work_ms, 0.99)}}},
                       {"loop_optimisations", s.backend.loop_optimisations},
                       {"loops_deferred", s.backend.loops_deferred},
                       {"waits", s.backend_waits},
                       {"wait_ms_total", s.backend_wait_ms}}},
          {"memory", {{"keyframe_store_mb", s.backend.keyframe_store_mb},
                      {"keyframe_store_peak_mb", s.backend.keyframe_store_peak_mb},
                      {"keyframe_store_budget_mb", cfg.slam.backend.keyframe_memory_budget_mb},
                      {"keyframe_voxel_m", s.backend.keyframe_voxel_m},
                      {"keyframe_store_coarsenings", s.backend.coarsenings},
                      {"point_cap", {{"max_points_per_voxel",
                                      cfg.slam.backend.store_cap.max_points_per_voxel},
                                     {"voxel_m", cfg.slam.backend.store_cap.voxel_m},
                                     {"points", s.backend.cap_points},
                                     {"dropped_points", s.backend.cap_dropped_points},
                                     {"voxels", s.backend.cap_voxels},
                                     {"index_mb", s.backend.cap_index_mb}}},
                      {"grid_scans_mb", st.keyframe_scans.megabytes()},
                      {"grid_scans_budget_mb", cfg.grid_scans_budget_mb},
                      {"grid_scans_voxel_m", st.keyframe_scans.voxel_m()},
                      {"grid_scans_coarsenings", st.keyframe_scans.coarsenings()},
                      {"grid_scans_points_out_of_range", st.keyframe_scans.dropped_out_of_range()},
                      {"notices", st.notices},
                      {"rss_trace_frames_rss_mb_grid_scans_mb", st.rss_trace}}},
          {"loops", {{"queries", s.loops.queries},
                     {"candidates", s.loops.candidates},
                     {"accepted", s.loops.accepted},
                     {"rejected", rejected_total},
                     {"rejected_reasons", rejected}}},
          {"graph", {{"ok", s.graph.ok},
                     {"iterations", s.graph.iterations},
                     {"initial_error", s.graph.initial_error},
                     {"final_error", s.graph.final_error},
                     {"nodes", s.graph.nodes},
                     {"edges", s.graph.edges}}},
          {"gnss_fixes", src.stats().gnss_fixes},
          {"gnss_factors", s.gnss_factors},
          {"georeferenced", res.georeferenced},
          {"wall_time_s", wall_s},
          {"data_duration_s", data_s},
          {"realtime_factor", wall_s > 0 ? data_s / wall_s : 0.0}};
}

/// Every frame was read but none could be mapped: the error names the reasons (no empty map
/// or trajectory is written).
std::string nothing_mapped(const io::ScanSource& src, const RunState& st, const SlamStats& s) {
  std::string why;
  for (const auto& [k, v] : src.stats().skipped) why += " source:" + k + "=" + std::to_string(v);
  for (const auto& [k, v] : st.skipped_app) why += " filter:" + k + "=" + std::to_string(v);
  for (const auto& [k, v] : s.skipped) why += " slam:" + k + "=" + std::to_string(v);
  return src.describe() + ": nothing to map: " + std::to_string(st.frames_in) +
         " frames read, none usable (" + std::to_string(st.invalid_points) +
         " non-finite points dropped; skipped:" + (why.empty() ? " none" : why) + ")";
}

}  // namespace

void publish_paths(json& j, const common::AtomicDir& dir) {
  if (j.is_string()) {
    j = dir.published(j.get<std::string>());
  } else if (j.is_structured()) {
    for (auto& item : j) publish_paths(item, dir);
  }
}

DatumChoice choose_datum(const std::optional<common::Datum>& from_input, const common::Datum& site) {
  if (!from_input) return {site, "site.yaml", "", false};
  DatumChoice c{*from_input, "log (GNSS_FIX)", "", false};
  const double off_m = common::datum_offset(*from_input, site).origin_in_to_m.norm();
  if (off_m > 0.05) {
    c.disagrees = true;
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.3f m", off_m);
    c.note = "the log's GNSS_FIX are in datum " + common::datum_line(*from_input) +
             ", not site.yaml's " + common::datum_line(site) + " (" + buf +
             " apart): the outputs are in the log's datum";
  }
  return c;
}

json write_products(SlamResult& res, const MapperConfig& cfg, const OfflineOptions& opt,
                    ScanStore* keyframe_scans,
                    const std::string& datum_source) {
  fs::create_directories(opt.out_dir);
  const fs::path out(opt.out_dir);
  const std::optional<common::Datum> datum = cfg.datum;
  json j;
  // The grid first, then its scans freed, then the map's voxels: the two peaks apart.
  j["grid"] = grid_outputs(res, cfg, opt, keyframe_scans);
  if (keyframe_scans != nullptr) {
    keyframe_scans->release();
#ifdef __GLIBC__
    malloc_trim(0);  // the scans' pages back to the system (freed heap memory stays resident)
#endif
  }
  if (res.map_points.empty()) res.map_points = global_map(res.keyframes, cfg.map_voxel_m);
  j["map_points"] = res.map_points.size();
  io::write_pcd((out / "map.pcd").string(), res.map_points, {}, datum);
  io::write_kitti_trajectory((out / "trajectory_kitti.txt").string(), poses_of(res, false), datum);
  io::write_tum_trajectory((out / "trajectory_tum.txt").string(), poses_of(res, false), datum);
  io::write_tum_trajectory((out / "trajectory_base_tum.txt").string(), poses_of(res, true), datum);
  j["datum"] = {{"latitude_deg", cfg.datum.latitude_deg},
                {"longitude_deg", cfg.datum.longitude_deg},
                {"height_m", cfg.datum.height_m},
                {"source", datum_source}};
  j["outputs"] = {{"map", (out / "map.pcd").string()},
                  {"trajectory_kitti", (out / "trajectory_kitti.txt").string()},
                  {"trajectory_tum", (out / "trajectory_tum.txt").string()},
                  {"trajectory_base_tum", (out / "trajectory_base_tum.txt").string()}};
  return j;
}

/// Moves every output of the run by T (map frame change).
void transform_result(SlamResult& res, const Eigen::Isometry3d& T) {
  for (Keyframe& k : res.keyframes) k.T_map_lidar = T * k.T_map_lidar;
  for (TrajectoryPose& p : res.trajectory) {
    p.T_map_lidar = T * p.T_map_lidar;
    p.T_map_base = T * p.T_map_base;
  }
  res.map_points = transform_points(res.map_points, T);
}

/// The change of map frame that puts the first processed frame on its known pose.
std::optional<Eigen::Isometry3d> first_pose_anchor(const SlamResult& res,
                                                   const std::vector<StampedTruth>& truth) {
  if (res.trajectory.empty()) return std::nullopt;
  const TrajectoryPose& first = res.trajectory.front();
  for (const StampedTruth& t : truth) {
    if (std::abs(t.stamp_s - first.stamp_s) < 1e-3) return t.T_map_sensor * first.T_map_lidar.inverse();
  }
  return std::nullopt;
}

namespace {

/// Each reading thread's own CPU time (the sweep thread's, the back end's): stateless, so any
/// thread may read it.
class ThreadCpuClock final : public common::Clock {
 public:
  int64_t now_ns() const override { return common::kernel_clock_ns(CLOCK_THREAD_CPUTIME_ID); }
};

}  // namespace

json run_offline(io::ScanSource& source, const MapperConfig& cfg_in, const OfflineOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  MapperConfig cfg = cfg_in;
  common::AtomicDir dir(opt.out_dir);
  OfflineOptions staged = opt;
  staged.out_dir = dir.partial().string();
  const common::SteadyClock wall_clock;
  const ThreadCpuClock cpu_clock;
  SlamPipeline slam(cfg.slam, opt.frame_cpu_time ? static_cast<const common::Clock&>(cpu_clock)
                                                 : static_cast<const common::Clock&>(wall_clock));
  RunState st(cfg);
  process_all(source, slam, cfg, opt, st);
  if (st.frames_in == 0) {
    throw std::runtime_error(source.describe() + ": no usable LiDAR frame (" +
                             std::to_string(source.stats().frames_skipped) + " skipped)");
  }
  // Where the peak memory is reached: the peak so far after each stage.
  json peak = {{"mapping", peak_rss_mb()}};
  SlamResult res = slam.finish(SlamPipeline::MapCloud::kLeaveToCaller);  // write_products builds it
  peak["finish"] = peak_rss_mb();
  if (res.trajectory.empty()) throw std::runtime_error(nothing_mapped(source, st, res.stats));
  const DatumChoice datum = choose_datum(source.stated_datum(), cfg.datum);
  if (datum.disagrees) spdlog::warn("{}", datum.note);
  cfg.datum = datum.datum;
  std::optional<Eigen::Isometry3d> anchor;
  if (opt.anchor_to_truth && !res.georeferenced) anchor = first_pose_anchor(res, st.truth);
  if (anchor) transform_result(res, *anchor);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  json summary = summary_json(res, st, source, cfg, wall_s);
  summary["anchored_to_first_known_pose"] = anchor.has_value();
  summary["frame_clock"] = opt.frame_cpu_time ? "thread_cpu" : "wall";
  summary.update(write_products(res, cfg, staged, &st.keyframe_scans, datum.source));
  peak["products"] = peak_rss_mb();
  summary["memory"]["peak_rss_mb_after"] = peak;
  if (!datum.note.empty()) summary["datum"]["note"] = datum.note;
  publish_paths(summary, dir);
  if (!st.truth.empty()) summary["trajectory_error"] = trajectory_error(res.trajectory, st.truth);
  common::write_file_atomically(dir.path("summary.json"), summary.dump(2) + "\n");
  dir.commit();
  return summary;
}

}  // namespace orchard::mapping::app
