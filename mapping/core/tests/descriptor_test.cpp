#include "mapping/core/descriptor.hpp"
#include "mapping/core/testing/synthetic_scene.hpp"
#include "mapping/core/voxel.hpp"

#include <gtest/gtest.h>

namespace orchard::mapping {
namespace {

TEST(Descriptor, CosineSimilarityIsEquationFour) {
  const std::vector<float> a{1, 2, 0, 3}, b{2, 1, 1, 0};
  EXPECT_NEAR(cosine_similarity(a, b), 4.0 / (std::sqrt(14.0) * std::sqrt(6.0)), 1e-12);
  EXPECT_NEAR(cosine_similarity(a, a), 1.0, 1e-12);
  EXPECT_EQ(cosine_similarity(a, std::vector<float>(4, 0.f)), 0.0);
  EXPECT_THROW(cosine_similarity(a, {1.f}), std::invalid_argument);
}

TEST(Descriptor, RotationInvariantWithYawAndPlaceSpecific) {
  const auto scene = testing::vineyard_scene(6, 60.0);
  const SensorModel sensor = SensorModel::uniform(32, 0.3, -0.4, 720);
  auto scan_at = [&](double x, double y, double yaw) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(x, y, 1.0);
    // Descriptor frame: levelled, ground at z = 0 (the sensor is 1 m up).
    Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
    up.translation().z() = 1.0;
    return make_descriptor(
        transform_points(testing::simulate_scan(scene, sensor, T, 0.0).points_lidar, up),
        DescriptorConfig{});
  };
  const PlaceDescriptor here = scan_at(20.0, 4.5, 0.0);
  const PlaceDescriptor turned = scan_at(20.0, 4.5, 0.5236);  // 30 deg = 5 sectors of 6 deg
  const PlaceDescriptor elsewhere = scan_at(-5.0, -6.0, 0.0);   // outside the block
  const DescriptorMatch same = compare_descriptors(turned, here);
  EXPECT_GT(same.similarity, 0.9);
  EXPECT_NEAR(same.yaw_rad, 0.5236, 0.06);
  EXPECT_NEAR(cosine_similarity(here.ring_key, turned.ring_key), 1.0, 0.02);
  EXPECT_LT(compare_descriptors(elsewhere, here).similarity, same.similarity - 0.1);
}

}  // namespace
}  // namespace orchard::mapping
