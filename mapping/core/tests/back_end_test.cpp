// The back end off the sweep thread: same output threaded or inline, results applied at their
// frame, the bounded hand-off, and the keyframe store's memory budget.
#include "mapping/core/back_end.hpp"
#include "mapping/core/slam_pipeline.hpp"
#include "mapping/core/testing/slam_config.hpp"
#include "mapping/core/testing/synthetic_keyframe.hpp"
#include "mapping/core/testing/synthetic_scene.hpp"
#include "mapping/core/voxel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <set>
#include <tuple>

namespace orchard::mapping {
namespace {

SlamConfig small_config() {
  SlamConfig cfg = testing::synthetic_slam_config();
  cfg.loop.min_time_gap_s = 2.0;  // the short drive below comes back within seconds
  cfg.loop.max_fitness_m2 = 0.3;
  cfg.loop.min_inlier_ratio = 0.3;
  return cfg;
}

/// Out along a lane, a turn on the spot, back again (poses of the LiDAR in the scene).
std::vector<Eigen::Isometry3d> out_and_back() {
  std::vector<Eigen::Isometry3d> poses;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(5.0, 4.5, 1.0);
  for (int k = 0; k < 25; ++k) {
    poses.push_back(T);
    T.translation().x() += 0.15;
  }
  for (int k = 0; k < 20; ++k) {
    poses.push_back(T);
    T.linear() = Eigen::AngleAxisd(M_PI / 20, Eigen::Vector3d::UnitZ()) * T.linear();
  }
  for (int k = 0; k < 25; ++k) {
    poses.push_back(T);
    T.translation() += T.linear().col(0) * 0.15;
  }
  return poses;
}

struct Drive {
  SlamResult result;
  std::vector<FrameReport> reports;
};

Drive drive(SlamConfig cfg, const std::vector<Eigen::Isometry3d>& poses) {
  static const auto scene = testing::vineyard_scene(4, 40.0);
  const common::SimClock clock;
  SlamPipeline slam(cfg, clock);
  Drive run;
  for (size_t k = 0; k < poses.size(); ++k) {
    run.reports.push_back(slam.process(testing::simulate_scan(
        scene, cfg.sensor, poses[k], 0.1 * static_cast<double>(k), 0.01,
        100 + static_cast<unsigned>(k))));
  }
  run.result = slam.finish();
  return run;
}

TEST(BackEnd, ThreadedAndInlineGiveTheSameOutput) {
  SlamConfig threaded = small_config(), inline_cfg = small_config();
  threaded.backend.threaded = true;
  inline_cfg.backend.threaded = false;
  const auto poses = out_and_back();
  const Drive a = drive(threaded, poses), b = drive(inline_cfg, poses);
  ASSERT_EQ(a.result.trajectory.size(), poses.size());
  ASSERT_EQ(a.result.trajectory.size(), b.result.trajectory.size());
  for (size_t k = 0; k < a.result.trajectory.size(); ++k) {
    // Bit for bit: the same keyframes reach the back end in the same order and each result
    // is applied at the same frame, whichever thread computed it.
    ASSERT_EQ(a.result.trajectory[k].T_map_lidar.matrix(), b.result.trajectory[k].T_map_lidar.matrix())
        << "frame " << k;
    EXPECT_EQ(a.reports[k].keyframe, b.reports[k].keyframe) << "frame " << k;
    EXPECT_EQ(a.reports[k].loop_closed, b.reports[k].loop_closed) << "frame " << k;
    EXPECT_EQ(a.reports[k].scan_to_map_used, b.reports[k].scan_to_map_used) << "frame " << k;
  }
  ASSERT_EQ(a.result.keyframes.size(), b.result.keyframes.size());
  EXPECT_EQ(a.result.stats.loops.accepted, b.result.stats.loops.accepted);
  EXPECT_EQ(a.result.map_points.size(), b.result.map_points.size());
  // Across the lane and in height the scene pins the pose (along its idealised continuous rows
  // the slide is a known weakness, see SlamPipeline.PosesStayRotationsOverALongStraightDrive).
  const Eigen::Isometry3d anchor = poses[0] * a.result.trajectory[0].T_map_lidar.inverse();
  for (size_t k = 0; k < 25; ++k) {
    const Eigen::Vector3d e = (anchor * a.result.trajectory[k].T_map_lidar).translation() -
                              poses[k].translation();
    EXPECT_LT(std::abs(e.y()), 0.3) << "frame " << k;
    EXPECT_LT(std::abs(e.z()), 0.3) << "frame " << k;
  }
  std::cout << "keyframes " << a.result.keyframes.size() << ", loops accepted "
            << a.result.stats.loops.accepted << ", frames matched to the map "
            << std::count_if(a.reports.begin(), a.reports.end(),
                             [](const FrameReport& r) { return r.scan_to_map_used; })
            << " of " << a.reports.size() << "\n";
}

TEST(BackEnd, AResultIsAppliedAtItsDueFrame) {
  SlamConfig cfg = small_config();
  cfg.backend.threaded = true;
  cfg.backend.apply_after_frames = 4;
  cfg.enable_loop_closure = false;
  std::vector<Eigen::Isometry3d> poses = out_and_back();
  poses.resize(10);
  const Drive r = drive(cfg, poses);
  // Keyframe k's local map reaches the front end 4 frames after the frame that made it.
  std::vector<int> made_at;
  for (size_t k = 0; k < r.reports.size(); ++k)
    if (r.reports[k].keyframe) made_at.push_back(static_cast<int>(k));
  ASSERT_GE(made_at.size(), 2u);
  ASSERT_EQ(made_at[0], 0);
  for (size_t k = 0; k < r.reports.size(); ++k) {
    int expect = -1;
    for (size_t id = 0; id < made_at.size(); ++id)
      if (made_at[id] + 4 <= static_cast<int>(k)) expect = static_cast<int>(id);
    EXPECT_EQ(r.reports[k].local_map_keyframe, expect) << "frame " << k;
  }
}

TEST(BackEnd, KeyframesWaitWhenTheHandOffIsFull) {
  SlamConfig cfg = small_config();
  cfg.backend.threaded = true;
  cfg.backend.apply_after_frames = 5;
  cfg.backend.max_outstanding_keyframes = 1;
  cfg.mapping.keyframe_distance_m = 0.05;  // every 0.15 m frame wants a keyframe
  cfg.enable_loop_closure = false;
  std::vector<Eigen::Isometry3d> poses = out_and_back();
  poses.resize(22);
  const Drive r = drive(cfg, poses);
  // One outstanding at a time, each applied 5 frames on: keyframes at 0, 5, 10, 15, 20.
  for (size_t k = 0; k < poses.size(); ++k) {
    EXPECT_EQ(r.reports[k].keyframe, k % 5 == 0) << "frame " << k;
    EXPECT_EQ(r.reports[k].keyframe_deferred, k % 5 != 0) << "frame " << k;
  }
  EXPECT_EQ(r.result.stats.keyframes, 5);
  EXPECT_EQ(r.result.stats.keyframes_deferred, 17);
  EXPECT_EQ(r.result.trajectory.size(), poses.size());
}

/// Distinct voxels of side v that the points occupy (the count a centroid filter must give).
size_t occupied_voxels(const PointCloud& pts, double v) {
  std::set<std::tuple<long, long, long>> keys;
  for (const auto& p : pts)
    keys.insert({std::lround(std::floor(p.x() / v)), std::lround(std::floor(p.y() / v)),
                 std::lround(std::floor(p.z() / v))});
  return keys.size();
}

TEST(BackEnd, KeyframeStoreKeepsItsBudgetByCoarserVoxels) {
  BackEndParams p;
  p.backend.threaded = false;
  p.backend.keyframe_memory_budget_mb = 1.0;
  p.backend.max_coarsenings = 3;
  p.keyframe_voxel_m = 0.1;
  p.enable_loop_closure = false;
  const common::SimClock clock;
  BackEnd be(p, clock);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 6.0f);
  std::vector<PointCloud> raw;
  std::string notices;
  double bound_mb = 0.0;
  for (int k = 0; k < 12; ++k) {
    KeyframeJob job;
    job.id = k;
    job.frame = k;
    job.stamp_s = k;
    job.T_prev_curr.translation() = Eigen::Vector3d(1, 0, 0);
    for (int i = 0; i < 20000; ++i) job.points_lidar.emplace_back(u(rng), u(rng), u(rng));
    raw.push_back(job.points_lidar);
    be.submit(std::move(job));
    double waited = 0;
    for (const auto& r : be.take_due(k + 1, &waited)) notices += r.notice;
    // After each keyframe the store is within the budget, or at its coarsest.
    EXPECT_TRUE(be.stats().keyframe_store_mb <= 1.0 || be.stats().coarsenings == 3) << k;
    bound_mb = std::max(bound_mb, be.stats().keyframe_store_mb);
  }
  be.drain();
  const BackEndStats& s = be.stats();
  ASSERT_GE(s.coarsenings, 1);
  EXPECT_NE(notices.find("over its budget of 1.0 MB"), std::string::npos) << notices;
  EXPECT_DOUBLE_EQ(s.keyframe_voxel_m, 0.1 * std::pow(2.0, s.coarsenings));
  // Nested voxel grids: re-filtering centroids at twice the side keeps one point per voxel
  // the raw points occupy at that side (a few may cross a face through float rounding).
  size_t stored_bytes = 0;
  for (size_t k = 0; k < raw.size(); ++k) {
    const PointCloud& kept = be.keyframes()[k].points_lidar;
    const double expect = static_cast<double>(occupied_voxels(raw[k], s.keyframe_voxel_m));
    EXPECT_NEAR(static_cast<double>(kept.size()), expect, 0.01 * expect) << k;
    stored_bytes += kept.capacity() * sizeof(Eigen::Vector3f);
  }
  EXPECT_NEAR(s.keyframe_store_mb, static_cast<double>(stored_bytes) / (1024.0 * 1024.0), 1e-9);
}

/// Keyframe clouds of one fixed random world (a 40 x 6 x 3 m block), seen from poses driving
/// along it `passes` times, back and forth; each cloud holds the world points within 8 m.
struct LaneDrive {
  PointCloud world;
  std::vector<std::pair<Eigen::Isometry3d, PointCloud>> keyframes;  // T_map_lidar, points_lidar
};

LaneDrive lane_drive(int passes) {
  LaneDrive d;
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> x(0.0f, 40.0f), y(-3.0f, 3.0f), z(0.0f, 3.0f);
  for (int i = 0; i < 60000; ++i) d.world.emplace_back(x(rng), y(rng), z(rng));
  for (int pass = 0; pass < passes; ++pass) {
    for (int k = 0; k <= 40; ++k) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation() = Eigen::Vector3d(pass % 2 == 0 ? k : 40 - k, 0.0, 1.0);
      PointCloud seen;
      for (const auto& p : d.world)
        if ((p.cast<double>() - T.translation()).norm() < 8.0)
          seen.push_back((T.inverse() * p.cast<double>()).cast<float>());
      d.keyframes.emplace_back(T, std::move(seen));
    }
  }
  return d;
}

/// The back end fed `drive` (true poses, no loops) with the given cap; its stats at the end.
BackEndStats store_after(const LaneDrive& drive, VoxelCapConfig cap,
                         std::vector<size_t>* sizes) {
  BackEndParams p;
  p.backend.threaded = false;
  p.backend.store_cap = cap;
  p.enable_loop_closure = false;
  p.local_map_keyframes = 10;
  const common::SimClock clock;
  BackEnd be(p, clock);
  for (size_t k = 0; k < drive.keyframes.size(); ++k) {
    KeyframeJob job;
    job.id = static_cast<int>(k);
    job.frame = static_cast<int>(k);
    job.stamp_s = static_cast<double>(k);
    job.T_map_lidar = drive.keyframes[k].first;
    job.T_prev_curr = Eigen::Isometry3d::Identity();
    if (k > 0) job.T_prev_curr = drive.keyframes[k - 1].first.inverse() * drive.keyframes[k].first;
    job.points_lidar = drive.keyframes[k].second;
    be.submit(std::move(job));
    double waited = 0;
    be.take_due(static_cast<int>(k) + 2, &waited);
  }
  be.drain();
  for (const auto& kf : be.keyframes()) sizes->push_back(kf.points_lidar.size());
  return be.stats();
}

TEST(BackEnd, VoxelCapBoundsTheStoreByTheAreaNotTheDrive) {
  const LaneDrive drive = lane_drive(4);
  const VoxelCapConfig cap{0.5, 4};
  std::vector<size_t> capped, uncapped;
  const BackEndStats s = store_after(drive, cap, &capped);
  const BackEndStats u = store_after(drive, {0.5, 0}, &uncapped);
  // The world's own 0.5 m voxels times the cap bound every archived point (an independent
  // count), and the window (the last 10 keyframes) is stored whole.
  const double bound = static_cast<double>(occupied_voxels(drive.world, 0.5)) * 4;
  size_t archived = 0, window = 0;
  for (size_t k = 0; k < capped.size(); ++k)
    (k + 10 < capped.size() ? archived : window) += capped[k];
  EXPECT_EQ(static_cast<std::int64_t>(archived), s.cap_points);
  EXPECT_LE(static_cast<double>(s.cap_points), bound * 1.02);  // voxel faces, float rounding
  for (size_t k = capped.size() - 10; k < capped.size(); ++k) EXPECT_EQ(capped[k], uncapped[k]);
  // Four passes uncapped store about four times the first pass; capped, the first pass's
  // voxels are already full.
  size_t total_uncapped = 0;
  for (size_t n : uncapped) total_uncapped += n;
  EXPECT_GT(static_cast<double>(total_uncapped), 3.0 * static_cast<double>(archived + window));
  EXPECT_GT(s.cap_dropped_points, 0);
  EXPECT_LT(s.keyframe_store_peak_mb, u.keyframe_store_peak_mb / 3.0);
}

TEST(BackEnd, ConfigIsValidated) {
  BackEndConfig c;
  c.apply_after_frames = 0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = {};
  c.max_outstanding_keyframes = 0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = {};
  c.keyframe_memory_budget_mb = -1;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = {};
  c.store_cap.voxel_m = 0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = {};
  c.optimise_min_correction_m = std::nan("");
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = {};
  c.optimise_min_correction_rad = -0.1;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = {};
  c.max_deferred_loops = -1;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

/// Keyframes driven straight through the back end: out along the lane between rows 0 and 1
/// (x = 10 .. 50 every 5 m, 5 s apart), then 40 s later back over the same stretch at the same
/// heading, every keyframe scanned at its true pose and handed over with the true motion.
struct LaneRevisit : testing::VineyardKeyframes {
  struct Run {
    BackEndStats stats;
    int accepted = 0;
    std::vector<Eigen::Isometry3d> final_poses;  ///< after the finish's optimisation
    std::vector<Eigen::Isometry3d> truth;
  };

  /// `drift_y_m`: the odometry's error across the lane on the way back (added to the motion
  /// handed over at the first keyframe back).
  Run run(const BackEndConfig& backend, double drift_y_m = 0.0) const {
    BackEndParams p;
    p.backend = backend;
    p.backend.threaded = false;
    p.T_base_lidar.translation().z() = 1.0;  // the descriptor's ground at z = 0
    p.loop.max_fitness_m2 = 0.1;             // the detector's gates for 32-beam scans
    p.loop.submap_voxel_m = 0.2;
    p.loop.source_voxel_m = 0.2;
    std::vector<std::pair<double, Eigen::Isometry3d>> drive;  // (stamp, true pose)
    for (int i = 0; i <= 8; ++i) drive.emplace_back(5.0 * i, testing::lidar_pose(10.0 + 5.0 * i, 1.5, 0.0));
    for (int i = 0; i <= 7; ++i)
      drive.emplace_back(80.0 + 5.0 * i, testing::lidar_pose(47.0 - 5.0 * i, 1.6, 0.02));
    const common::SimClock clock;
    BackEnd be(p, clock);
    for (std::size_t k = 0; k < drive.size(); ++k) {
      KeyframeJob job;
      job.id = static_cast<int>(k);
      job.frame = static_cast<int>(k);
      job.stamp_s = drive[k].first;
      job.T_map_lidar = drive[k].second;
      if (k > 0) job.T_prev_curr = drive[k - 1].second.inverse() * drive[k].second;
      if (k == 9) job.T_prev_curr.translation().y() += drift_y_m;
      job.points_lidar =
          keyframe(job.id, job.stamp_s, drive[k].second, drive[k].second).points_lidar;
      be.submit(std::move(job));
      double waited_ms = 0.0;
      (void)be.take_due(static_cast<int>(k) + p.backend.apply_after_frames, &waited_ms);
    }
    be.drain();
    be.graph().optimize();  // as the pipeline's finish does
    Run r;
    r.truth.assign(drive.size(), Eigen::Isometry3d::Identity());
    for (std::size_t k = 0; k < drive.size(); ++k) r.truth[k] = drive[k].second;
    r.stats = be.stats();
    r.accepted = be.loops().stats().accepted;
    for (int n = 0; n < be.graph().size(); ++n) r.final_poses.push_back(be.graph().pose(n));
    return r;
  }
};

// Loops too small to move the graph wait for a later optimisation: every loop's edges still
// reach the graph, so the finish (which optimises them all) lands where optimising on each
// loop does; only the number of optimisations differs.
TEST(BackEnd, SmallLoopsAreDeferredToOneOptimisation) {
  const LaneRevisit lane;
  BackEndConfig every, deferred, batched;
  every.optimise_min_correction_m = 0.0;
  every.optimise_min_correction_rad = 0.0;
  deferred.optimise_min_correction_m = 1e3;  // no loop here is this large
  deferred.optimise_min_correction_rad = 1e3;
  deferred.max_deferred_loops = 1000;
  batched = deferred;
  batched.max_deferred_loops = 2;  // the third loop in a row optimises
  const LaneRevisit::Run a = lane.run(every), b = lane.run(deferred), c = lane.run(batched);
  ASSERT_GE(a.accepted, 3) << "the drive closes too few loops to tell";
  EXPECT_EQ(a.stats.loop_optimisations, a.accepted);
  EXPECT_EQ(a.stats.loops_deferred, 0);
  // Optimising moves the estimates later loops are searched from: each run counts its own.
  ASSERT_GE(b.accepted, 3);
  EXPECT_EQ(b.stats.loop_optimisations, 0);
  EXPECT_EQ(b.stats.loops_deferred, b.accepted);
  EXPECT_EQ(c.stats.loop_optimisations, c.accepted / 3);
  EXPECT_EQ(c.stats.loops_deferred, c.accepted - c.accepted / 3);
  ASSERT_EQ(a.final_poses.size(), b.final_poses.size());
  double worst_m = 0.0;
  for (std::size_t k = 0; k < a.final_poses.size(); ++k)
    worst_m = std::max(worst_m,
                       (a.final_poses[k].translation() - b.final_poses[k].translation()).norm());
  EXPECT_LT(worst_m, 0.02) << "deferring the loops moved the result";
  std::cout << "loops accepted " << a.accepted << "/" << b.accepted << "/" << c.accepted
            << ", optimisations every/deferred/batched " << a.stats.loop_optimisations << "/"
            << b.stats.loop_optimisations << "/" << c.stats.loop_optimisations
            << ", largest final pose difference " << worst_m << " m\n";
}

// With the shipped thresholds a loop that corrects drift is optimised at once (the local map
// the sweeps match against moves back), and the small loops after it wait.
TEST(BackEnd, ALoopThatCorrectsDriftIsOptimisedAtOnce) {
  const LaneRevisit lane;
  const LaneRevisit::Run r = lane.run(BackEndConfig{}, 0.25);
  ASSERT_GE(r.accepted, 3);
  EXPECT_GE(r.stats.loop_optimisations, 1);
  EXPECT_GE(r.stats.loops_deferred, 1);
  EXPECT_EQ(r.stats.loop_optimisations + r.stats.loops_deferred, r.accepted);
  // The way back ends up across the lane where it truly was (the drift was 0.25 m).
  double worst_y_m = 0.0;
  for (std::size_t k = 9; k < r.final_poses.size(); ++k)
    worst_y_m = std::max(worst_y_m, std::abs(r.final_poses[k].translation().y() -
                                             r.truth[k].translation().y()));
  EXPECT_LT(worst_y_m, 0.1);
  std::cout << "loops " << r.accepted << ": optimised " << r.stats.loop_optimisations
            << ", deferred " << r.stats.loops_deferred << "; worst across-lane error back "
            << worst_y_m << " m\n";
}

}  // namespace
}  // namespace orchard::mapping
