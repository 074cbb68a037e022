#include "mapping/core/registration.hpp"
#include "mapping/core/voxel.hpp"
#include "mapping/core/testing/real_data.hpp"

#include <gtest/gtest.h>

#include <random>

namespace orchard::mapping {
namespace {

TEST(NdtIcpReal, Hdl32PairFromPerturbedGuesses) {
  const std::string dir = testdata::data_dir() + "/lidar/hdl32_pair/";
  if (!testdata::exists(dir + "source.ply"))
    GTEST_SKIP() << "real data absent: " << dir << " (set ORCHARD_TEST_DATA_DIR)";
  const PointCloud source = testdata::read_ply(dir + "source.ply");
  const PointCloud target = testdata::read_ply(dir + "target.ply");
  ASSERT_EQ(source.size(), 69792u);
  ASSERT_EQ(target.size(), 69088u);
  const Eigen::Isometry3d T_ref = testdata::read_matrix4(dir + "T_target_source.txt");

  NdtIcpConfig cfg;
  cfg.ndt_coarse_resolution_m = 2.0;
  cfg.ndt_resolution_m = 1.0;
  cfg.source_voxel_m = 0.5;
  cfg.icp_source_voxel_m = 0.5;
  cfg.icp.max_correspondence_m = 1.0;
  cfg.icp.max_iterations = 30;
  cfg.icp.converged_translation_m = 1e-4;
  cfg.icp.converged_rotation_rad = 1e-4;
  cfg.ndt_epsilon = 1e-4;
  cfg.ndt_max_iterations = 30;
  cfg.plane_refine_iterations = 8;
  cfg.plane_refine_voxel_m = 0.3;
  NdtIcpMatcher matcher(cfg);
  matcher.set_target(voxel_downsample(target, 0.1));

  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 6; ++trial) {
    // Perturbation: 0.5 m and 10 deg at most, the first trial at the full extent.
    Eigen::Vector3d dt(unit(rng), unit(rng), unit(rng) * 0.3);
    Eigen::Vector3d axis(unit(rng), unit(rng), unit(rng));
    const double t_mag = trial == 0 ? 0.5 : 0.5 * std::abs(unit(rng));
    const double r_mag = (trial == 0 ? 10.0 : 10.0 * std::abs(unit(rng))) * M_PI / 180.0;
    Eigen::Isometry3d P = Eigen::Isometry3d::Identity();
    P.linear() = Eigen::AngleAxisd(r_mag, axis.normalized()).toRotationMatrix();
    P.translation() = dt.normalized() * t_mag;
    const Eigen::Isometry3d guess = P * T_ref;
    const RegistrationResult r = matcher.align(source, guess);
    ASSERT_TRUE(r.converged) << "trial " << trial << ": " << r.failure;
    const Eigen::Isometry3d E = T_ref.inverse() * r.T_target_source;
    EXPECT_LT(E.translation().norm(), 0.05) << "trial " << trial;
    EXPECT_LT(Eigen::AngleAxisd(E.linear()).angle() * 180.0 / M_PI, 0.5) << "trial " << trial;
  }
}

}  // namespace
}  // namespace orchard::mapping
