#include "mapping/core/pose_graph.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>

namespace orchard::mapping {
namespace {

Eigen::Isometry3d pose2d(double x, double y, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0);
  return T;
}

/// A square loop of 20 poses; odometry has a yaw bias so the loop does not close.
std::vector<Eigen::Isometry3d> square_truth() {
  std::vector<Eigen::Isometry3d> T;
  for (int i = 0; i < 20; ++i) {
    const int side = i / 5, k = i % 5;
    const double yaw = side * M_PI / 2;
    const Eigen::Vector2d corner[4] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    const Eigen::Vector2d dir(std::cos(yaw), std::sin(yaw));
    const Eigen::Vector2d p = corner[side] + dir * (2.0 * k);
    T.push_back(pose2d(p.x(), p.y(), yaw));
  }
  return T;
}

double position_rmse(const PoseGraph& g, const std::vector<Eigen::Isometry3d>& truth) {
  double sq = 0;
  for (size_t i = 0; i < truth.size(); ++i)
    sq += (g.pose(static_cast<int>(i)).translation() - truth[i].translation()).squaredNorm();
  return std::sqrt(sq / static_cast<double>(truth.size()));
}

TEST(PoseGraph, LoopEdgeRemovesOdometryDrift) {
  const auto truth = square_truth();
  const Eigen::Isometry3d bias = pose2d(0.0, 0.0, 0.02);
  PoseGraph g;
  Eigen::Isometry3d est = truth[0];
  g.add_node(est);
  for (size_t i = 1; i < truth.size(); ++i) {
    const Eigen::Isometry3d odo = truth[i - 1].inverse() * truth[i] * bias;
    est = est * odo;
    g.add_node(est);
    g.add_odometry(static_cast<int>(i) - 1, static_cast<int>(i), odo);
  }
  const double before = position_rmse(g, truth);
  g.add_loop(0, 19, truth[0].inverse() * truth[19]);  // exact loop constraint
  const PoseGraphReport rep = g.optimize();
  ASSERT_TRUE(rep.ok);
  EXPECT_GT(rep.iterations, 0);
  EXPECT_LT(rep.final_error, rep.initial_error);
  EXPECT_GT(before, 0.5);
  EXPECT_LT(position_rmse(g, truth), 0.25 * before);
  // Node 0 is the fixed root without position factors.
  EXPECT_LT((g.pose(0).translation() - truth[0].translation()).norm(), 1e-9);
  EXPECT_EQ(g.loop_edges(), 1);
}

TEST(PoseGraph, PositionFactorsWithLeverArmGeoreference) {
  // The graph starts in an arbitrary frame (shifted and rotated); RTK fixes of an antenna
  // 0.5 m behind and 1.3 m above each node pull it onto the ENU truth.
  const auto truth = square_truth();
  const Eigen::Isometry3d offset = pose2d(5.0, -3.0, 0.3);
  const Eigen::Vector3d lever(-0.5, 0.0, 1.3);
  std::mt19937 rng(9);
  std::normal_distribution<double> n(0.0, 0.01);
  PoseGraph g;
  for (size_t i = 0; i < truth.size(); ++i) g.add_node(offset * truth[i]);
  for (size_t i = 1; i < truth.size(); ++i)
    g.add_odometry(static_cast<int>(i) - 1, static_cast<int>(i), truth[i - 1].inverse() * truth[i]);
  for (size_t i = 0; i < truth.size(); ++i) {
    const Eigen::Vector3d antenna = truth[i] * lever + Eigen::Vector3d(n(rng), n(rng), n(rng));
    g.add_position(static_cast<int>(i), antenna, Eigen::Vector3d(0.01, 0.01, 0.02), lever);
  }
  const PoseGraphReport rep = g.optimize();
  ASSERT_TRUE(rep.ok);
  EXPECT_EQ(g.position_factors(), 20);
  EXPECT_LT(position_rmse(g, truth), 0.02);
  for (size_t i = 0; i < truth.size(); ++i) {
    const double yaw_err = Eigen::AngleAxisd(g.pose(static_cast<int>(i)).linear().transpose() *
                                             truth[i].linear()).angle();
    EXPECT_LT(yaw_err, 0.01) << i;
  }
  EXPECT_THROW(g.add_position(99, lever, lever, lever), std::invalid_argument);
}

// A chain georeferenced by RTK with a roll error in its odometry: position factors leave roll
// almost free, so it stays; attitude factors (the ground-tilt measurement) remove it and leave
// yaw and position to the other edges.
TEST(PoseGraph, AttitudeFactorsLevelTheChainAndLeaveYawFree) {
  std::vector<Eigen::Isometry3d> truth;
  for (int i = 0; i < 15; ++i) truth.push_back(pose2d(2.0 * i, 0.0, 0.0));
  const Eigen::Vector3d lever(-0.5, 0.0, 0.8);
  const double roll_step = 0.002;  // odometry rolls 0.11 deg a step: 1.6 deg at the end
  const auto build = [&](bool attitudes) {
    PoseGraph g;
    Eigen::Isometry3d T = truth[0];
    for (std::size_t i = 0; i < truth.size(); ++i) {
      g.add_node(T);
      if (i + 1 < truth.size()) {
        Eigen::Isometry3d step = truth[i].inverse() * truth[i + 1];
        step.linear() = step.linear() * Eigen::AngleAxisd(roll_step, Eigen::Vector3d::UnitX()).toRotationMatrix();
        T = T * step;
      }
    }
    for (std::size_t i = 1; i < truth.size(); ++i) {
      Eigen::Isometry3d step = truth[i - 1].inverse() * truth[i];
      step.linear() = step.linear() * Eigen::AngleAxisd(roll_step, Eigen::Vector3d::UnitX()).toRotationMatrix();
      g.add_odometry(static_cast<int>(i) - 1, static_cast<int>(i), step);
    }
    for (std::size_t i = 0; i < truth.size(); ++i)
      g.add_position(static_cast<int>(i), truth[i] * lever, Eigen::Vector3d(0.01, 0.01, 0.02), lever);
    Eigen::Matrix3d info = Eigen::Matrix3d::Zero();
    info(0, 0) = info(1, 1) = 1.0 / (0.0035 * 0.0035);
    if (attitudes)
      for (std::size_t i = 0; i < truth.size(); ++i)
        g.add_attitude(static_cast<int>(i), truth[i].linear(), info);
    const PoseGraphReport rep = g.optimize();
    EXPECT_TRUE(rep.ok);
    EXPECT_TRUE(std::isfinite(rep.initial_error) && std::isfinite(rep.final_error))
        << rep.initial_error << " -> " << rep.final_error;
    EXPECT_LE(rep.final_error, rep.initial_error);
    double worst_tilt = 0.0, worst_yaw = 0.0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const Eigen::Matrix3d R = g.pose(static_cast<int>(i)).linear();
      worst_tilt = std::max(worst_tilt, std::acos(std::min(1.0, R.col(2).dot(truth[i].linear().col(2)))));
      worst_yaw = std::max(worst_yaw, std::abs(std::atan2(R(1, 0), R(0, 0))));
    }
    EXPECT_EQ(g.attitude_factors(), attitudes ? 15 : 0);
    return std::pair{worst_tilt, worst_yaw};
  };
  const auto [tilt_without, yaw_without] = build(false);
  const auto [tilt_with, yaw_with] = build(true);
  EXPECT_GT(tilt_without, 0.01);  // the drifted roll stays without them
  EXPECT_LT(tilt_with, 0.002);
  EXPECT_LT(yaw_with, 0.01);
  std::cout << "worst tilt without / with attitude factors " << tilt_without << " / " << tilt_with
            << " rad; worst yaw with " << yaw_with << " rad (without " << yaw_without << ")\n";
  PoseGraph g;
  g.add_node(truth[0]);
  EXPECT_THROW(g.add_attitude(3, Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()),
               std::invalid_argument);
}

}  // namespace
}  // namespace orchard::mapping
