// Loop closure on the synthetic vineyard: keyframes scanned at known true poses. Each candidate
// gate (time gap, search radius, descriptor cosine) rejects what it is there for.
#include "mapping/core/loop_closure.hpp"
#include "mapping/core/testing/synthetic_keyframe.hpp"
#include "mapping/core/testing/synthetic_scene.hpp"
#include "mapping/core/voxel.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orchard::mapping {
namespace {

Eigen::Isometry3d pose(double x, double y, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 1.0);  // the sensor 1 m above the ground
  return T;
}

class LoopClosure : public ::testing::Test, protected testing::VineyardKeyframes {
 protected:
  /// Out along the lane between rows 0 and 1 (x = 10 .. 50 every 5 m, 5 s apart), then the
  /// current keyframe back near the first at `stamp_s`, its estimate off by `drift`.
  std::vector<Keyframe> drive(double stamp_s, const Eigen::Isometry3d& drift) {
    std::vector<Keyframe> kfs;
    for (int i = 0; i <= 8; ++i) {
      const Eigen::Isometry3d T = pose(10.0 + 5.0 * i, 1.5, 0.0);
      true_.push_back(T);
      kfs.push_back(keyframe(i, 5.0 * i, T, T));
    }
    const Eigen::Isometry3d T_cur = pose(10.6, 1.7, 0.05);
    true_.push_back(T_cur);
    kfs.push_back(keyframe(9, stamp_s, T_cur, T_cur * drift));
    return kfs;
  }

};





TEST_F(LoopClosure, RecentKeyframesAreNoCandidates) {
  // 20 s after the drive started: only keyframes 30 s older count, and none are.
  const auto kfs = drive(20.0, Eigen::Isometry3d::Identity());
  LoopDetector d;
  EXPECT_TRUE(d.detect(kfs).empty());
  EXPECT_EQ(d.stats().queries, 1);
  EXPECT_EQ(d.stats().candidates, 0);
}

TEST_F(LoopClosure, FarFromEveryKeyframeIsNoCandidate) {
  auto kfs = drive(90.0, Eigen::Isometry3d::Identity());
  kfs.back().T_map_lidar = pose(10.0, 20.0, 0.0);  // estimate 18 m north of the lane
  LoopDetector d;
  EXPECT_TRUE(d.detect(kfs).empty());
  EXPECT_EQ(d.stats().candidates, 0);
}


TEST_F(LoopClosure, DissimilarPlaceIsGatedByTheDescriptor) {
  auto kfs = drive(90.0, Eigen::Isometry3d::Identity());
  // The estimate says "near keyframe 0", but the scan was taken on open ground far from the
  // block: nothing above the ground within the descriptor's radius, cosine 0.
  const Keyframe elsewhere = keyframe(9, 90.0, pose(-60.0, 60.0, 0.0), kfs.back().T_map_lidar);
  kfs.back() = elsewhere;
  LoopDetector d;
  EXPECT_TRUE(d.detect(kfs).empty());
  EXPECT_GT(d.stats().rejected.at("descriptor_dissimilar"), 0);
}

TEST(LoopClosureEdges, FewerThanTwoKeyframesIsNoQuery) {
  LoopDetector d;
  EXPECT_TRUE(d.detect({}).empty());
  EXPECT_TRUE(d.detect(std::vector<Keyframe>(1)).empty());
  EXPECT_EQ(d.stats().queries, 0);
}

}  // namespace
}  // namespace orchard::mapping
