#include "mapping/core/registration.hpp"

#include <gtest/gtest.h>

#include <random>

namespace orchard::mapping {
namespace {

Eigen::Isometry3d make_T(double roll, double pitch, double yaw, Eigen::Vector3d t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = t;
  return T;
}

PointCloud random_cloud(std::mt19937& rng, int n, double extent) {
  std::uniform_real_distribution<float> u(static_cast<float>(-extent), static_cast<float>(extent));
  PointCloud pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  return pts;
}

PointCloud transformed(const PointCloud& pts, const Eigen::Isometry3d& T) {
  PointCloud out;
  for (const auto& p : pts) out.push_back((T * p.cast<double>()).cast<float>());
  return out;
}

TEST(SvdAlignment, RecoversKnownTransforms) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ang(-M_PI, M_PI), tr(-20, 20);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Isometry3d T = make_T(ang(rng), ang(rng) / 2, ang(rng), Eigen::Vector3d(tr(rng), tr(rng), tr(rng)));
    const PointCloud src = random_cloud(rng, 40, 10.0);
    const SvdAlignment a = align_svd(src, transformed(src, T));
    ASSERT_TRUE(a.ok) << a.failure;
    EXPECT_LT((a.T_target_source.matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_LT(a.rms_m, 1e-4);
    EXPECT_NEAR(a.T_target_source.linear().determinant(), 1.0, 1e-9);
  }
}

TEST(SvdAlignment, NoisyPairsGiveLeastSquaresAnswer) {
  std::mt19937 rng(11);
  std::normal_distribution<float> noise(0.f, 0.01f);
  const Eigen::Isometry3d T = make_T(0.1, -0.2, 1.3, Eigen::Vector3d(1.0, -2.0, 0.5));
  const PointCloud src = random_cloud(rng, 2000, 10.0);
  PointCloud dst = transformed(src, T);
  for (auto& p : dst) p += Eigen::Vector3f(noise(rng), noise(rng), noise(rng));
  const SvdAlignment a = align_svd(src, dst);
  ASSERT_TRUE(a.ok);
  EXPECT_LT((a.T_target_source.translation() - T.translation()).norm(), 0.005);
  EXPECT_LT(Eigen::AngleAxisd(a.T_target_source.linear().transpose() * T.linear()).angle(), 1e-3);
  EXPECT_NEAR(a.rms_m, 0.01 * std::sqrt(3.0), 0.002);
}

TEST(SvdAlignment, PlanarInputStillProperRotation) {
  // Coplanar points: W has rank 2 and U V^T may be a reflection; the det fix must handle it.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-5, 5);
  PointCloud src;
  for (int i = 0; i < 30; ++i) src.emplace_back(u(rng), u(rng), 0.f);
  const Eigen::Isometry3d T = make_T(0.3, 0.2, -2.0, Eigen::Vector3d(0.5, 0.1, -3));
  const SvdAlignment a = align_svd(src, transformed(src, T));
  ASSERT_TRUE(a.ok);
  EXPECT_NEAR(a.T_target_source.linear().determinant(), 1.0, 1e-9);
  EXPECT_LT((a.T_target_source.matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(SvdAlignment, CollinearAndTinyInputsAreDegenerate) {
  PointCloud line;
  for (int i = 0; i < 20; ++i) line.emplace_back(0.5f * i, 0.25f * i, -0.1f * i);
  const Eigen::Isometry3d T = make_T(0.0, 0.0, 0.7, Eigen::Vector3d(1, 2, 3));
  const SvdAlignment a = align_svd(line, transformed(line, T));
  EXPECT_FALSE(a.ok);
  EXPECT_EQ(a.failure, "degenerate");
  PointCloud same(10, Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(align_svd(same, same).failure, "degenerate");
  EXPECT_EQ(align_svd(PointCloud(2), PointCloud(2)).failure, "too_few_points");
  EXPECT_EQ(align_svd(PointCloud(4), PointCloud(3)).failure, "size_mismatch");
}

TEST(IcpSvd, ConvergesOnSyntheticRoom) {
  // Three walls and a floor: well-conditioned; start 0.3 m and 5 deg off.
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-4, 4);
  PointCloud room;
  for (int i = 0; i < 3000; ++i) {
    room.emplace_back(u(rng), u(rng), -1.f);
    room.emplace_back(4.f, u(rng), u(rng) * 0.3f);
    room.emplace_back(u(rng), 4.f, u(rng) * 0.3f);
    room.emplace_back(u(rng), -4.f, u(rng) * 0.3f);
  }
  const Eigen::Isometry3d T = make_T(0.0, 0.0, 0.0873, Eigen::Vector3d(0.3, -0.2, 0.05));
  const PointCloud src = transformed(room, T.inverse());
  const PointIndex target(room);
  IcpConfig cfg;
  cfg.max_iterations = 60;
  const RegistrationResult r = icp_svd(src, target, Eigen::Isometry3d::Identity(), cfg);
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_LT((r.T_target_source.translation() - T.translation()).norm(), 0.02);
  EXPECT_LT(Eigen::AngleAxisd(r.T_target_source.linear().transpose() * T.linear()).angle(), 0.005);
  EXPECT_GT(r.inlier_ratio, 0.95);
}

}  // namespace
}  // namespace orchard::mapping
