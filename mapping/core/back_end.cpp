#include "mapping/core/back_end.hpp"

#include "mapping/core/voxel.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace orchard::mapping {
namespace {

double cloud_mb(const PointCloud& c) {
  return static_cast<double>(c.capacity() * sizeof(PointCloud::value_type)) / (1024.0 * 1024.0);
}

}  // namespace

void BackEndConfig::validate() const {
  if (apply_after_frames < 1)
    throw std::invalid_argument("BackEndConfig.apply_after_frames: must be >= 1");
  if (max_outstanding_keyframes < 1)
    throw std::invalid_argument("BackEndConfig.max_outstanding_keyframes: must be >= 1");
  if (!(keyframe_memory_budget_mb >= 0))
    throw std::invalid_argument("BackEndConfig.keyframe_memory_budget_mb: must be >= 0");
  if (max_coarsenings < 0 || max_coarsenings > 8)
    throw std::invalid_argument("BackEndConfig.max_coarsenings: must be in [0, 8]");
  if (thread_nice < 0 || thread_nice > 19)
    throw std::invalid_argument("BackEndConfig.thread_nice: must be in [0, 19]");
  if (!(optimise_min_correction_m >= 0) || !std::isfinite(optimise_min_correction_m))
    throw std::invalid_argument("BackEndConfig.optimise_min_correction_m: must be >= 0");
  if (!(optimise_min_correction_rad >= 0) || !std::isfinite(optimise_min_correction_rad))
    throw std::invalid_argument("BackEndConfig.optimise_min_correction_rad: must be >= 0");
  if (max_deferred_loops < 0)
    throw std::invalid_argument("BackEndConfig.max_deferred_loops: must be >= 0");
  store_cap.validate();
}

BackEnd::BackEnd(BackEndParams params, const common::Clock& clock)
    : params_(std::move(params)), clock_(&clock), loops_(params_.loop), graph_(params_.graph),
      voxel_m_(params_.keyframe_voxel_m), cap_(params_.backend.store_cap) {
  params_.backend.validate();
  stats_.keyframe_voxel_m = voxel_m_;
  if (params_.backend.threaded) thread_ = std::thread([this] { run_thread(); });
}

BackEnd::~BackEnd() { drain(); }

void BackEnd::submit(KeyframeJob job) {
  ++outstanding_;
  due_frames_.push_back(job.frame + params_.backend.apply_after_frames);
  if (!params_.backend.threaded) {
    BackEndResult r = work(std::move(job));
    std::lock_guard<std::mutex> lock(mutex_);
    results_.push_back(std::move(r));
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back(std::move(job));
  }
  jobs_cv_.notify_one();
}

std::vector<BackEndResult> BackEnd::take_due(int frame, double* waited_ms) {
  std::vector<BackEndResult> out;
  *waited_ms = 0.0;
  std::unique_lock<std::mutex> lock(mutex_);
  while (!due_frames_.empty() && due_frames_.front() <= frame) {
    if (results_.empty()) {
      if (!params_.backend.wait_for_results) break;
      const double t0 = clock_->now_s();
      results_cv_.wait(lock, [&] { return !results_.empty(); });
      *waited_ms += 1e3 * (clock_->now_s() - t0);
    }
    out.push_back(std::move(results_.front()));
    results_.pop_front();
    due_frames_.pop_front();
    --outstanding_;
  }
  return out;
}

std::vector<KeyframePose> BackEnd::poses() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return poses_;
}

void BackEnd::drain() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  jobs_cv_.notify_one();
  thread_.join();
}

void BackEnd::run_thread() {
  // Below the front end: on one core the sweeps come first, the back end takes what is left.
  if (params_.backend.thread_nice > 0) {
    const pid_t tid = gettid();
    errno = 0;
    const int now = getpriority(PRIO_PROCESS, static_cast<id_t>(tid));
    if (errno == 0)
      (void)setpriority(PRIO_PROCESS, static_cast<id_t>(tid), now + params_.backend.thread_nice);
  }
  for (;;) {
    KeyframeJob job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      jobs_cv_.wait(lock, [&] { return stop_ || !jobs_.empty(); });
      if (jobs_.empty()) return;  // stopped and nothing left
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    BackEndResult r = work(std::move(job));
    {
      std::lock_guard<std::mutex> lock(mutex_);
      results_.push_back(std::move(r));
    }
    results_cv_.notify_one();
  }
}

void BackEnd::add_keyframe(const KeyframeJob& job) {
  Keyframe kf;
  kf.id = static_cast<int>(keyframes_.size());
  kf.stamp_s = job.stamp_s;
  // Chained on the back end's (possibly corrected) previous pose: the front end's relative
  // motion holds in any map frame.
  kf.T_map_lidar = keyframes_.empty() ? job.T_map_lidar
                                      : keyframes_.back().T_map_lidar * job.T_prev_curr;
  kf.points_lidar = voxel_downsample(job.points_lidar, voxel_m_);
  if (params_.ground_tilt.enabled)
    kf.ground = sample_ground(job.points_lidar, params_.T_base_lidar, params_.ground_tilt);
  // The descriptor sees the scan levelled into the base frame (ground near z = 0).
  kf.descriptor = make_descriptor(transform_points(kf.points_lidar, params_.T_base_lidar),
                                  params_.descriptor);
  const int node = graph_.add_node(kf.T_map_lidar);
  if (node > 0) graph_.add_odometry(node - 1, node, job.T_prev_curr);
  stats_.keyframe_store_mb += cloud_mb(kf.points_lidar);
  stats_.ground_samples_mb += static_cast<double>(kf.ground.cells.capacity() * sizeof(kf.ground.cells[0])) / (1024.0 * 1024.0);
  keyframes_.push_back(std::move(kf));
  ++stats_.keyframes;
}

bool BackEnd::close_loops() {
  const std::vector<LoopConstraint> found = loops_.detect(keyframes_);
  if (found.empty()) return false;
  bool moves = false;
  for (const auto& c : found) {
    graph_.add_loop(c.to, c.from, c.T_to_from);
    moves = moves || c.correction_m >= params_.backend.optimise_min_correction_m ||
            c.correction_rad >= params_.backend.optimise_min_correction_rad;
  }
  if (!moves && deferred_loops_ < params_.backend.max_deferred_loops) {
    ++deferred_loops_;
    ++stats_.loops_deferred;
    return false;
  }
  deferred_loops_ = 0;
  ++stats_.loop_optimisations;
  last_report_ = graph_.optimize();
  for (auto& kf : keyframes_) kf.T_map_lidar = graph_.pose(kf.id);
  return true;
}

std::string BackEnd::keep_within_budget() {
  const double budget = params_.backend.keyframe_memory_budget_mb;
  std::string notice;
  while (budget > 0 && stats_.keyframe_store_mb > budget &&
         stats_.coarsenings < params_.backend.max_coarsenings) {
    const double before_mb = stats_.keyframe_store_mb, from_m = voxel_m_;
    voxel_m_ = 2.0 * voxel_m_;
    stats_.keyframe_store_mb = 0.0;
    for (auto& kf : keyframes_) {
      kf.points_lidar = voxel_downsample(kf.points_lidar, voxel_m_);
      kf.points_lidar.shrink_to_fit();
      stats_.keyframe_store_mb += cloud_mb(kf.points_lidar);
    }
    ++stats_.coarsenings;
    stats_.keyframe_voxel_m = voxel_m_;
    char buf[256];
    std::snprintf(buf, sizeof(buf),
                  "keyframe store %.1f MB over its budget of %.1f MB at keyframe %zu: clouds "
                  "re-voxelised %.2f -> %.2f m (%.1f MB)",
                  before_mb, budget, keyframes_.size() - 1, from_m, voxel_m_,
                  stats_.keyframe_store_mb);
    notice += (notice.empty() ? "" : "; ") + std::string(buf);
  }
  if (budget > 0 && stats_.keyframe_store_mb > budget &&
      stats_.coarsenings == params_.backend.max_coarsenings && stats_.notices.size() < 100 &&
      (stats_.notices.empty() || stats_.notices.back().rfind("keyframe store at", 0) != 0)) {
    char buf[200];
    std::snprintf(buf, sizeof(buf),
                  "keyframe store at its coarsest (%.2f m voxels, %d coarsenings) and still "
                  "%.1f MB over a budget of %.1f MB",
                  voxel_m_, stats_.coarsenings, stats_.keyframe_store_mb, budget);
    notice += (notice.empty() ? "" : "; ") + std::string(buf);
  }
  if (!notice.empty()) stats_.notices.push_back(notice);
  return notice;
}

void BackEnd::cap_archived_keyframes() {
  const std::size_t n = keyframes_.size();
  const auto window = static_cast<std::size_t>(std::max(0, params_.local_map_keyframes));
  while (capped_keyframes_ + window < n) {
    Keyframe& kf = keyframes_[capped_keyframes_++];
    VoxelCapResult r = cap_.admit(kf.points_lidar, kf.T_map_lidar);
    stats_.keyframe_store_mb -= cloud_mb(kf.points_lidar);
    kf.points_lidar = std::move(r.kept_lidar);
    stats_.keyframe_store_mb += cloud_mb(kf.points_lidar);
    stats_.cap_dropped_points += r.dropped;
  }
  stats_.cap_points = cap_.points();
  stats_.cap_voxels = cap_.voxels();
  stats_.cap_index_mb = cap_.index_mb();
}

std::shared_ptr<const NdtIcpMatcher> BackEnd::local_map(int* points) const {
  PointCloud local;
  const int n = static_cast<int>(keyframes_.size());
  for (int k = std::max(0, n - params_.local_map_keyframes); k < n; ++k) {
    const Keyframe& kf = keyframes_[static_cast<size_t>(k)];
    const PointCloud moved = transform_points(kf.points_lidar, kf.T_map_lidar);
    local.insert(local.end(), moved.begin(), moved.end());
  }
  auto m = std::make_shared<NdtIcpMatcher>(params_.matcher);
  const PointCloud target = voxel_downsample(local, params_.local_map_voxel_m);
  *points = static_cast<int>(target.size());
  m->set_target(target);
  return m;
}

BackEndResult BackEnd::work(KeyframeJob job) {
  const double t0 = clock_->now_s();
  add_keyframe(job);
  BackEndResult r;
  r.keyframe = job.id;
  r.due_frame = job.frame + params_.backend.apply_after_frames;
  r.loop_closed = params_.enable_loop_closure && keyframes_.size() > 1 && close_loops();
  cap_archived_keyframes();
  r.notice = keep_within_budget();
  stats_.keyframe_store_peak_mb =
      std::max(stats_.keyframe_store_peak_mb, stats_.keyframe_store_mb + stats_.cap_index_mb);
  r.matcher = local_map(&r.local_map_points);
  r.T_map_lidar = keyframes_.back().T_map_lidar;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (r.loop_closed) {
      poses_.clear();
      for (const auto& kf : keyframes_) poses_.push_back({kf.id, kf.stamp_s, kf.T_map_lidar});
    } else {
      poses_.push_back({keyframes_.back().id, keyframes_.back().stamp_s, r.T_map_lidar});
    }
  }
  r.work_ms = 1e3 * (clock_->now_s() - t0);
  stats_.work_ms.push_back(r.work_ms);
  return r;
}

}  // namespace orchard::mapping
