#include "mapping/app/online.hpp"

#include <lcm/lcm-cpp.hpp>
#include <orchard/gnss_fix_t.hpp>
#include <orchard/mapper_status_t.hpp>
#include <orchard/point_cloud_t.hpp>
#include <orchard/robot_pose_t.hpp>
#include <orchard_lcm/channels.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <deque>
#include <map>
#include <memory>

#include "common/clock.hpp"
#include "mapping/app/frame_convert.hpp"
#include "mapping/app/offline.hpp"
#include "mapping/app/scan_store.hpp"
#include "mapping/core/voxel.hpp"
#include "mapping/grid/navigation_grid.hpp"
#include "mapping/io/lcm_convert.hpp"
#include "lcm_adapt/convert.hpp"
#include "lcm_adapt/decode.hpp"
#include "lcm_adapt/grid_chunks.hpp"
#include "lcm_adapt/reject_counters.hpp"
#include "lcm_adapt/sim_time.hpp"
#include "lcm_adapt/signing.hpp"

namespace orchard::mapping::app {
namespace {

using Clock = std::chrono::steady_clock;

/// Keyframes folded into the online grid per loop turn (~9 ms each on the small world): a loop
/// closure's full rebuild is spread over frames instead of stalling one.
constexpr std::size_t kGridKeyframesPerStep = 2;

/// Online, a back-end result is applied at the first frame boundary after it is ready: the
/// sweep thread never waits for it (offline waits, for a run that repeats exactly).
SlamConfig online_slam_config(SlamConfig c) {
  c.backend.wait_for_results = false;
  return c;
}

class OnlineMapper {
 public:
  OnlineMapper(const MapperConfig& cfg, lcm::LCM& lcm, bool sim_clock, lcm_adapt::Signer* signer)
      : cfg_(cfg), lcm_(lcm), signer_(signer), slam_(online_slam_config(cfg.slam), clock_) {
    if (sim_clock) time_.follow(lcm_, cfg.online.lcm_url);
    sender_.set_signer(signer_);
    lcm_.subscribe(channels::kLidarPoints, &OnlineMapper::on_points, this);
    lcm_.subscribe(channels::kGnssFix, &OnlineMapper::on_gnss, this);
  }

  /// Handles pending messages, then processes at most one frame.
  void step(OnlineResult& r) {
    lcm_.handleTimeout(20);
    while (lcm_.handleTimeout(0) > 0) {
    }
    r.frames_bad = bad_;
    r.frames_dropped = dropped_;
    if (queue_.empty()) return;
    io::LidarFrame f = std::move(queue_.front());
    queue_.pop_front();
    const Clock::time_point arrived = arrivals_.front();
    arrivals_.pop_front();
    io::sanitize(f, cfg_.slam.sensor.min_range_m, cfg_.slam.sensor.max_range_m);
    if (f.empty()) {
      ++bad_;
      return;
    }
    const Scan scan = to_core(f, static_cast<int>(cfg_.slam.sensor.beam_altitudes_rad.size()));
    const FrameReport rep = slam_.process(scan);
    if (rep.ok && rep.keyframe) say(scans_.add(scan.stamp_s, scan.points_lidar));
    say(rep.notice);
    ++r.frames;
    if (!rep.ok) {
      ++skipped_;
      return;
    }
    times_ms_.push_back(rep.total_ms);
    publish_pose(rep, f.utime_us);
    lags_ms_.push_back(
        std::chrono::duration<double, std::milli>(Clock::now() - arrived).count());
    ++r.poses_published;
    if (rep.loop_closed) rebuild_grid_ = true;
  }

  void publish_status(const std::string& message) {
    orchard::mapper_status_t s{};
    s.utime = time_.utime_us();
    s.frames = static_cast<std::int64_t>(times_ms_.size()) + skipped_;
    s.frames_skipped = skipped_ + bad_ + dropped_;
    s.keyframes = static_cast<std::int32_t>(slam_.keyframe_poses().size());
    s.frame_time_p50_ms = percentile(times_ms_, 0.5);
    s.frame_time_p99_ms = percentile(times_ms_, 0.99);
    s.distance_m = distance_m_;
    s.georeferenced = cfg_.use_gnss && gnss_ > 0;
    s.message = last_notice_.empty() ? message : message + ": " + last_notice_;
    rejects_.fill(s);
    lcm_.publish(channels::kMapperStatus, &s);
  }

  /// Folds at most `max_keyframes` keyframes into the grid, so that no frame waits for a whole
  /// grid: new keyframes go into the published builder; after a loop closure a fresh builder
  /// is filled on the side (the old grid is still sent meanwhile) and replaces it when it has
  /// caught up.
  void advance_grid(std::size_t max_keyframes) {
    const std::vector<KeyframePose> kfs = slam_.keyframe_poses();
    if (rebuild_grid_) {
      next_ = std::make_unique<grid::NavigationGridBuilder>(cfg_.grid);
      in_next_ = 0;
      rebuild_grid_ = false;
    }
    grid::NavigationGridBuilder& b = next_ ? *next_ : *grid_;
    std::size_t& done = next_ ? in_next_ : in_grid_;
    PointCloud full;
    for (std::size_t n = 0; done < kfs.size() && n < max_keyframes; ++done, ++n) {
      const KeyframePose& k = kfs[done];
      if (scans_.find(k.stamp_s, 0.0, &full))  // every keyframe's scan is held (step())
        b.add_keyframe(k.T_map_lidar, full);
      if (!next_) grid_changed_ = true;
    }
    if (next_ && in_next_ == kfs.size()) {
      grid_ = std::move(next_);
      in_grid_ = in_next_;
      grid_changed_ = true;
    }
  }

  /// GRID_CHUNK: the grid under a new grid id when keyframes went into it since the last one,
  /// else the held grid again under its id (a receiver fills the chunks it lost). True when a
  /// new grid was published.
  bool publish_grid() {
    if (!grid_changed_) {
      sender_.republish();
      return false;
    }
    grid_changed_ = false;
    const common::OccupancyGrid& g = grid_->grid();
    // GRID_CHUNK names the frame it is in (the site datum)
    const std::size_t bytes = sender_.send(g, time_.utime_us(), lcm_adapt::to_message(cfg_.datum));
    spdlog::debug("grid {}: {} x {} cells, {} bytes in {} chunks", sender_.grid_id(), g.width,
                  g.height, bytes, sender_.chunk_count());
    return true;
  }

  /// Frame wall times and lags so far, into `r`.
  void timings(OnlineResult& r) const {
    r.frame_ms_p50 = percentile(times_ms_, 0.5);
    r.frame_ms_p99 = percentile(times_ms_, 0.99);
    r.frame_ms_max = percentile(times_ms_, 1.0);
    r.lag_ms_p50 = percentile(lags_ms_, 0.5);
    r.lag_ms_p99 = percentile(lags_ms_, 0.99);
    r.lag_ms_max = percentile(lags_ms_, 1.0);
  }

  SlamPipeline& slam() { return slam_; }
  ScanStore& keyframe_scans() { return scans_; }

 private:
  void say(const std::string& notice) {
    if (notice.empty()) return;
    spdlog::warn("{}", notice);
    last_notice_ = notice;
  }
  // Raw subscriptions: the bytes are validated (lcm_adapt) before lcm-gen decode sees them.
  void refused(const std::string& channel, const std::string& why) {
    if (rejects_.count(channel, why)) {
      spdlog::warn("{} rejected ({} so far): {}", channel, rejects_.on(channel), why);
    }
  }
  void on_points(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    const auto m = lcm_adapt::decode_point_cloud(rbuf->data, rbuf->data_size, limits_);
    if (!m) return refused(channel, m.error);
    try {
      queue_.push_back(io::to_frame(*m.value));
      arrivals_.push_back(Clock::now());
    } catch (const std::invalid_argument& e) {
      ++bad_;
      return refused(channel, e.what());
    }
    while (static_cast<int>(queue_.size()) > cfg_.online.max_queue) {
      queue_.pop_front();
      arrivals_.pop_front();
      ++dropped_;
    }
  }
  void on_gnss(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    const auto m = lcm_adapt::decode_gnss_fix(rbuf->data, rbuf->data_size, limits_);
    if (!m) return refused(channel, m.error);
    ++gnss_;
    if (cfg_.use_gnss) slam_.add_gnss(to_core(io::to_gnss(*m.value)));
  }
  void publish_pose(const FrameReport& rep, std::int64_t utime) {
    const Eigen::Isometry3d T_map_base = rep.T_map_lidar * cfg_.slam.T_base_lidar.inverse();
    orchard::robot_pose_t p = io::to_pose_message(T_map_base, utime, orchard::robot_pose_t::SOURCE_SLAM);
    if (have_last_) {
      const double dt = rep.stamp_s - last_stamp_s_;
      const Eigen::Vector3d d = T_map_base.translation() - last_T_.translation();
      distance_m_ += d.head<2>().norm();
      if (dt > 1e-6) {
        const Eigen::Vector3d fwd = T_map_base.linear().col(0);
        p.v_mps = d.dot(fwd) / dt;
        const Eigen::Vector3d f0 = last_T_.linear().col(0);
        p.omega_radps = std::atan2(f0.x() * fwd.y() - f0.y() * fwd.x(), f0.dot(fwd)) / dt;
      }
    }
    last_T_ = T_map_base;
    last_stamp_s_ = rep.stamp_s;
    have_last_ = true;
    lcm_.publish(channels::kSlamPose, &p);
  }

  const MapperConfig& cfg_;
  lcm::LCM& lcm_;
  lcm_adapt::Signer* signer_;  ///< nullptr: GRID_CHUNK unsigned
  common::SteadyClock clock_;  // before slam_, which keeps a reference
  SlamPipeline slam_;
  lcm_adapt::SimTime time_;  // wall clock, or SIM_CLOCK with --sim-clock
  lcm_adapt::GridSender sender_{lcm_, {}};
  std::unique_ptr<grid::NavigationGridBuilder> grid_ =
      std::make_unique<grid::NavigationGridBuilder>(cfg_.grid);
  std::deque<io::LidarFrame> queue_;
  std::deque<Clock::time_point> arrivals_;  // of the frames in queue_
  std::vector<double> lags_ms_;
  ScanStore scans_{cfg_.grid_scans_voxel_m, cfg_.grid_scans_budget_mb};  // full keyframe scans for the grid
  std::string last_notice_;  // the latest degradation, in MAPPER_STATUS
  std::vector<double> times_ms_;
  std::unique_ptr<grid::NavigationGridBuilder> next_;  // a rebuild after a loop, being filled
  std::size_t in_grid_ = 0, in_next_ = 0;  // keyframes folded into grid_ / next_
  bool rebuild_grid_ = false;
  bool grid_changed_ = false;  // keyframes went into grid_ since it was last sent
  long bad_ = 0, dropped_ = 0, skipped_ = 0, gnss_ = 0;
  double distance_m_ = 0.0;
  lcm_adapt::Limits limits_;
  lcm_adapt::RejectCounters rejects_;
  Eigen::Isometry3d last_T_ = Eigen::Isometry3d::Identity();
  double last_stamp_s_ = 0.0;
  bool have_last_ = false;
};

}  // namespace

OnlineResult run_online(const MapperConfig& cfg, const OnlineOptions& opt,
                        const std::atomic<bool>& stop) {
  lcm::LCM lcm(cfg.online.lcm_url);
  if (!lcm.good()) throw std::runtime_error("cannot open LCM on '" + cfg.online.lcm_url + "'");
  std::unique_ptr<lcm_adapt::Signer> signer;
  if (!opt.insecure) {
    const lcm_adapt::KeyLoad key = lcm_adapt::load_key_file(opt.key_file);
    if (key.ok()) {
      signer = std::make_unique<lcm_adapt::Signer>(*key.key, lcm_adapt::kLinkMapper);
    } else {
      spdlog::error("signatures: {}: GRID_CHUNK goes out unsigned and the planner will refuse it",
                    key.error);
    }
  }
  OnlineMapper mapper(cfg, lcm, opt.sim_clock, signer.get());
  OnlineResult r;
  const auto start = Clock::now();
  auto next_status = start, next_grid = start + std::chrono::duration_cast<Clock::duration>(
                                                    std::chrono::duration<double>(cfg.online.grid_period_s));
  const auto period = [](double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  };
  spdlog::info("online: listening on {} ({})", cfg.online.lcm_url, channels::kLidarPoints);
  while (!stop.load()) {
    mapper.step(r);
    mapper.advance_grid(kGridKeyframesPerStep);
    const auto now = Clock::now();
    if (now >= next_status) {
      mapper.publish_status("running");
      next_status = now + period(cfg.online.status_period_s);
    }
    if (now >= next_grid) {
      r.grids_published += mapper.publish_grid() ? 1 : 0;
      next_grid = now + period(cfg.online.grid_period_s);
    }
    if (opt.max_frames > 0 && r.frames >= opt.max_frames) break;
    if (opt.duration_s > 0 && now - start >= period(opt.duration_s)) break;
  }
  mapper.timings(r);
  mapper.advance_grid(static_cast<std::size_t>(-1));  // the final grid holds every keyframe
  r.grids_published += mapper.publish_grid() ? 1 : 0;
  mapper.publish_grid();  // the final grid once more (same id): a lost chunk is filled
  mapper.publish_status("stopping");
  if (!opt.out_dir.empty() && r.frames > 0) {
    common::AtomicDir dir(opt.out_dir);  // out_dir.partial, renamed into place when complete
    OfflineOptions o;
    o.out_dir = dir.partial().string();
    SlamResult res = mapper.slam().finish(SlamPipeline::MapCloud::kLeaveToCaller);
    nlohmann::json j = write_products(res, cfg, o, &mapper.keyframe_scans());
    dir.commit();
    publish_paths(j, dir);
    spdlog::info("online: wrote {}", j["outputs"]["map"].get<std::string>());
  }
  return r;
}

}  // namespace orchard::mapping::app
