#include "tools/vineyard/lidar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "tools/vineyard/tests/test_util.hpp"

namespace orchard::vineyard {
namespace {

LidarConfig exact_config() {
  LidarConfig c;
  c.range_noise_sigma_m = 0.0;
  c.dropout_probability = 0.0;
  c.intensity_noise = 0.0;
  return c;
}

Eigen::Isometry3d at_height(double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, z);
  return T;
}

class LidarTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::have_metadata()) GTEST_SKIP() << "shared data absent";
    meta_ = common::read_ouster_metadata(testing::os1_64_metadata_path());
  }
  common::OusterMetadata meta_;
};

// Recorded sweeps: start i * interval, every one ends within the drive, none more fits, and
// with interval == period the count is floor(duration / period) (the generator's old rule).
TEST(SweepStartTimes, FollowTheIntervalAndFitTheDrive) {
  for (double duration : {0.05, 0.1, 1.0, 7.33, 123.4}) {
    for (double interval : {0.1, 0.25, 0.5, 0.75, 1.3}) {
      const auto t = sweep_start_times_s(duration, 0.1, interval);
      for (std::size_t i = 0; i < t.size(); ++i) {
        EXPECT_NEAR(t[i], static_cast<double>(i) * interval, 1e-12);
        EXPECT_LE(t[i] + 0.1, duration + 1e-9);
      }
      EXPECT_GT(static_cast<double>(t.size()) * interval + 0.1, duration - 1e-9)
          << "one more sweep would still fit: duration " << duration << ", interval " << interval;
      if (interval == 0.1) {
        EXPECT_EQ(static_cast<double>(t.size()), std::floor(duration / 0.1 + 1e-9)) << duration;
      }
      const auto capped = sweep_start_times_s(duration, 0.1, interval, 3);
      EXPECT_EQ(capped.size(), std::min<std::size_t>(3, t.size()));
    }
  }
  EXPECT_THROW(sweep_start_times_s(1.0, 0.1, 0.0), std::invalid_argument);
}

TEST_F(LidarTest, BeamAnglesEqualTheMetadata) {
  const OusterLidar lidar(meta_, exact_config());
  ASSERT_EQ(lidar.rows(), 64);
  ASSERT_EQ(lidar.cols(), 1024);
  for (int r = 0; r < 64; ++r) {
    for (int c : {0, 100, 511, 1000}) {
      const Eigen::Vector3f d = lidar.beam_direction(r, c);
      EXPECT_NEAR(std::asin(d.z()) * 180 / M_PI, meta_.beam_altitude_deg[r], 1e-4);
      // Sensor frame = lidar frame turned 180 deg about z; encoder 2 pi (1 - c / W).
      const double expected = 2 * M_PI * (1.0 - c / 1024.0) - meta_.azimuth_rad(r) + M_PI;
      const double got = std::atan2(d.y(), d.x());
      EXPECT_NEAR(std::remainder(got - expected, 2 * M_PI), 0.0, 1e-5);
    }
  }
}

TEST_F(LidarTest, PlaneAtKnownHeightGivesTheRightRangeForEveryBeam) {
  const World w = testing::flat_world();
  const Scene scene(w);
  const OusterLidar lidar(meta_, exact_config());
  const double h = 1.0;
  const Scan s = lidar.scan(scene, 0, 0.0, [&](double) { return at_height(h); });
  const double n = meta_.lidar_origin_to_beam_origin_mm * 1e-3;
  int checked = 0;
  for (int c = 0; c < lidar.cols(); c += 7) {
    for (int r = 0; r < lidar.rows(); ++r) {
      const std::size_t i = static_cast<std::size_t>(r) * lidar.cols() + lidar.destaggered_column(r, c);
      const Eigen::Vector3f o = lidar.beam_origin(r, c), d = lidar.beam_direction(r, c);
      if (d.z() >= 0) {
        EXPECT_EQ(s.range_m[i], 0.0f);
        continue;
      }
      // Distance from the beam origin (h + o.z above the plane) along d, plus Ouster's n.
      const double expected = (h + o.z()) / -d.z() + n;
      if (s.range_m[i] == 0.0f) {  // only far, grazing returns from dark ground may be lost
        EXPECT_GT(expected, 10.0) << r << " " << c;
        continue;
      }
      EXPECT_NEAR(s.range_m[i], expected, 1e-3 * expected) << r << " " << c;
      EXPECT_NEAR(s.xyz[3 * i + 2] + h, 0.0, 2e-3);
      ++checked;
    }
  }
  EXPECT_GT(checked, 3000);
}

TEST_F(LidarTest, SameSeedSameBytesWhateverTheThreads) {
  const World w = build_world(testing::small_world_config());
  const Scene scene(w);
  LidarConfig one;
  one.threads = 1;
  LidarConfig three = one;
  three.threads = 3;
  const auto pose = [](double t) {
    Eigen::Isometry3d T = at_height(1.0);
    T.translation().x() = 6.0;
    T.translation().y() = 10.0 + t;
    return T;
  };
  const Scan a = OusterLidar(meta_, one).scan(scene, 4, 0.4, pose);
  const Scan b = OusterLidar(meta_, three).scan(scene, 4, 0.4, pose);
  ASSERT_EQ(a.xyz.size(), b.xyz.size());
  EXPECT_EQ(std::memcmp(a.xyz.data(), b.xyz.data(), a.xyz.size() * 4), 0);
  EXPECT_EQ(std::memcmp(a.intensity.data(), b.intensity.data(), a.intensity.size() * 4), 0);
  EXPECT_GT(a.returns(), 30000u);
  LidarConfig other = one;
  other.seed = 8;
  const Scan c = OusterLidar(meta_, other).scan(scene, 4, 0.4, pose);
  EXPECT_NE(std::memcmp(a.xyz.data(), c.xyz.data(), a.xyz.size() * 4), 0);
}

// A wall at x = 20 while the sensor moves toward it at 2 m/s: each point is measured from
// the pose at its own column time, so x_sensor + v t is the same for every point.
TEST_F(LidarTest, ColumnTimesAndMotionDistortionFollowTheTrajectory) {
  World w = testing::flat_world();
  w.boxes.push_back({Eigen::Vector3f(20.5f, 0, 2), Eigen::Vector3f(0.5f, 40, 4), 0.0f,
                     Material::kBuilding});
  const Scene scene(w);
  const OusterLidar lidar(meta_, exact_config());
  const double v = 2.0, t0 = 3.0;
  const Scan s = lidar.scan(scene, 30, t0, [&](double t) {
    Eigen::Isometry3d T = at_height(1.0);
    T.translation().x() = v * (t - t0);
    return T;
  });
  EXPECT_NEAR(s.t_end_s - s.t_start_s, 0.1, 1e-12);
  int wall = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(s.time_s[i], s.measurement_id[i] * 0.1 / 1024, 1e-7);
    if (s.material[i] != static_cast<uint8_t>(Material::kBuilding) || s.range_m[i] == 0) continue;
    EXPECT_NEAR(s.xyz[3 * i] + v * s.time_s[i], 20.0, 1e-3);
    ++wall;
  }
  EXPECT_GT(wall, 5000);
}

TEST_F(LidarTest, RangeNoiseHasTheConfiguredSigma) {
  const World w = testing::flat_world();
  const Scene scene(w);
  LidarConfig noisy = exact_config();
  noisy.range_noise_sigma_m = 0.015;
  const OusterLidar exact(meta_, exact_config()), lidar(meta_, noisy);
  const auto pose = [](double) { return at_height(1.0); };
  const Scan a = exact.scan(scene, 1, 0.0, pose), b = lidar.scan(scene, 1, 0.0, pose);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.range_m[i] == 0 || b.range_m[i] == 0) continue;
    const double e = b.range_m[i] - a.range_m[i];
    sum += e;
    sum2 += e * e;
    ++n;
  }
  ASSERT_GT(n, 10000);
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.001);
  EXPECT_NEAR(sd, 0.015, 0.0015);
}

}  // namespace
}  // namespace orchard::vineyard

namespace orchard::vineyard {
namespace {

// Without shared data the nominal OS1-64 still gives a 64 x 1024 sweep with the right ranges.
TEST(NominalLidar, FlatGroundRangesWithoutMetadataFile) {
  const common::OusterMetadata m = nominal_os1_64_metadata();
  ASSERT_EQ(m.beam_altitude_deg.size(), 64u);
  EXPECT_DOUBLE_EQ(m.beam_altitude_deg.front(), 16.6);
  EXPECT_NEAR(m.beam_altitude_deg.back(), -16.6, 1e-12);
  LidarConfig c;
  c.range_noise_sigma_m = 0.0;
  c.dropout_probability = 0.0;
  const OusterLidar lidar(m, c);
  const World w = testing::flat_world();
  const Scene scene(w);
  const Scan s = lidar.scan(scene, 0, 0.0, [](double) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation().z() = 1.0;
    return T;
  });
  ASSERT_EQ(s.size(), 64u * 1024u);
  int n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.range_m[i] == 0) continue;
    EXPECT_NEAR(s.xyz[3 * i + 2], -1.0, 2e-3);
    ++n;
  }
  EXPECT_GT(n, 15000);
}

}  // namespace
}  // namespace orchard::vineyard
