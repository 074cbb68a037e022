// The pipeline on the simulated vineyard (tools/vineyard: OS1-64 from the real metadata,
// motion distortion, range noise, dropouts, RTK with Gauss-Markov noise): the first 15 s of the
// inspection loop, up the first lane. Ground truth comes from the simulator.
#include "common/ouster_metadata.hpp"
#include "mapping/core/slam_pipeline.hpp"
#include "mapping/core/testing/real_data.hpp"
#include "tools/vineyard/drive.hpp"
#include "tools/vineyard/gnss.hpp"
#include "tools/vineyard/lidar.hpp"
#include "tools/vineyard/raycast.hpp"
#include "tools/vineyard/world.hpp"
#include "tests/mapping/vineyard_scan.hpp"

#include <gtest/gtest.h>

namespace orchard::mapping {
namespace {

namespace ov = orchard::vineyard;

struct Drive {
  std::vector<Scan> scans;
  std::vector<Eigen::Isometry3d> truth;
  std::vector<GnssFix> fixes;
  SlamConfig cfg;
  double length_m = 0;
};

/// `frames` sweeps, one every `period_s` (each a full 0.1 s revolution), at `speed_mps`.
Drive simulate(int frames, double period_s = 0.1, double speed_mps = 1.0) {
  Drive d;
  ov::WorldConfig wc;
  wc.field.width_m = 24;
  wc.field.length_m = 30;
  const ov::World world = ov::build_world(wc);
  const auto scene = std::make_unique<ov::Scene>(world);
  ov::DriveConfig dc;
  dc.speed_mps = speed_mps;
  const ov::Trajectory traj = ov::drive_route(world, ov::make_route(world, dc), dc);
  const auto meta = common::read_ouster_metadata(testdata::data_dir() +
                                                 "/lidar/ouster/OS-1-64_sensor_config_reduced.json");
  const ov::OusterLidar lidar(meta, ov::LidarConfig{});
  d.cfg.sensor.columns = lidar.cols();
  d.cfg.sensor.beam_altitudes_rad.clear();
  for (size_t i = 0; i < meta.beam_altitude_deg.size(); ++i)
    d.cfg.sensor.beam_altitudes_rad.push_back(meta.altitude_rad(static_cast<int>(i)));
  d.cfg.sensor.min_range_m = 0.5;
  d.cfg.T_base_lidar = lidar.T_base_sensor();
  const ov::GnssConfig gc;
  d.cfg.antenna_base_m = gc.primary_antenna_m;
  auto pose = [&](double t) { return traj.T_map_base(t) * lidar.T_base_sensor(); };
  for (int k = 0; k < frames; ++k) {
    const double t = period_s * k;
    d.scans.push_back(testing::to_core(lidar.scan(*scene, k, t, pose)));
    d.truth.push_back(traj.T_map_base(t));
  }
  d.length_m = traj.at(period_s * (frames - 1)).s_m;
  for (const auto& f : ov::simulate_gnss(traj, common::LocalEnu(wc.datum), gc)) {
    if (f.t_s > period_s * frames) break;
    d.fixes.push_back({f.t_s, f.p_map_m, {f.std_east_m, f.std_north_m, f.std_up_m}, f.fix_quality,
                       true, f.yaw_enu_rad});
  }
  return d;
}

TEST(VineyardSlam, LaneDriveDriftAndRtkGeoreferencing) {
  if (!testdata::exists(testdata::data_dir() + "/lidar/ouster/OS-1-64_sensor_config_reduced.json"))
    GTEST_SKIP() << "Ouster metadata absent under " << testdata::data_dir();
  const Drive d = simulate(150);
  ASSERT_GT(d.length_m, 10.0);
  for (const bool rtk : {false, true}) {
    const common::SimClock clock;  // timings are not under test
    SlamPipeline slam(d.cfg, clock);
    for (const auto& s : d.scans) ASSERT_TRUE(slam.process(s).ok);
    if (rtk)
      for (const auto& f : d.fixes) slam.add_gnss(f);
    const SlamResult res = slam.finish();
    ASSERT_EQ(res.trajectory.size(), d.truth.size());
    EXPECT_EQ(res.georeferenced, rtk);
    // Without RTK the map frame is the first base frame: align on the first true pose.
    const Eigen::Isometry3d align =
        rtk ? Eigen::Isometry3d::Identity()
            : d.truth.front() * res.trajectory.front().T_map_base.inverse();
    double sq = 0;
    for (size_t i = 0; i < d.truth.size(); ++i)
      sq += ((align * res.trajectory[i].T_map_base).translation() - d.truth[i].translation())
                .squaredNorm();
    const double rmse = std::sqrt(sq / static_cast<double>(d.truth.size()));
    const double end_err = ((align * res.trajectory.back().T_map_base).translation() -
                            d.truth.back().translation()).norm();
    if (rtk) {
      EXPECT_GT(res.stats.gnss_factors, 5);
      EXPECT_LT(rmse, 0.05) << "RTK-georeferenced RMSE";
    } else {
      EXPECT_LT(end_err / d.length_m, 0.01) << "drift over " << d.length_m << " m";
    }
  }
}

// Sweeps 1.5 m apart (1 Hz at 1.5 m/s: the constant-velocity guess loses track beyond ~0.3 m):
// each registration seeded from the RTK poses around its sweep, fixes arriving as in a log
// (every fix stamped up to the end of a sweep before it). The trajectory, georeferenced, stays
// within 5 cm RMS of the simulator's truth, and every frame after the first was RTK-seeded.
TEST(VineyardSlam, SparseSweepsTrackWithRtkSeeding) {
  if (!testdata::exists(testdata::data_dir() + "/lidar/ouster/OS-1-64_sensor_config_reduced.json"))
    GTEST_SKIP() << "Ouster metadata absent under " << testdata::data_dir();
  const double period_s = 1.0;
  const Drive d = simulate(36, period_s, 1.5);
  ASSERT_GT(d.length_m, 45.0);  // up the lane and into the headland turn
  const common::SimClock clock;
  SlamPipeline slam(d.cfg, clock);
  size_t next_fix = 0;
  for (size_t k = 0; k < d.scans.size(); ++k) {
    for (; next_fix < d.fixes.size() && d.fixes[next_fix].stamp_s <= period_s * k + 0.1; ++next_fix)
      slam.add_gnss(d.fixes[next_fix]);
    const FrameReport rep = slam.process(d.scans[k]);
    ASSERT_TRUE(rep.ok) << k;
    EXPECT_EQ(rep.seeded_from_gnss, k > 0) << k;
  }
  const SlamResult res = slam.finish();
  ASSERT_EQ(res.trajectory.size(), d.truth.size());
  EXPECT_TRUE(res.georeferenced);
  EXPECT_EQ(res.stats.seeded_from_gnss, static_cast<int>(d.scans.size()) - 1);
  EXPECT_EQ(res.stats.seeded_constant_velocity, 0);
  double sq = 0, worst = 0;
  for (size_t i = 0; i < d.truth.size(); ++i) {
    const double e = (res.trajectory[i].T_map_base.translation() - d.truth[i].translation()).norm();
    sq += e * e;
    worst = std::max(worst, e);
  }
  const double rmse = std::sqrt(sq / static_cast<double>(d.truth.size()));
  EXPECT_LT(rmse, 0.05) << "RTK-seeded RMSE at " << 1.5 * period_s << " m between sweeps";
  EXPECT_LT(worst, 0.15);
}

}  // namespace
}  // namespace orchard::mapping
