#include "tools/sim/rtk_receiver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/angles.hpp"

using namespace orchard::sim;
using orchard::common::Datum;
using orchard::common::LocalEnu;
using orchard::common::Se2;

namespace {

struct Moments {
  double mean = 0.0, sd = 0.0;
};
Moments moments(const std::vector<double>& v) {
  Moments m;
  for (double x : v) m.mean += x / v.size();
  for (double x : v) m.sd += (x - m.mean) * (x - m.mean) / (v.size() - 1);
  m.sd = std::sqrt(m.sd);
  return m;
}

}  // namespace

TEST(RtkReceiver, FixedNoiseHasTheConfiguredSpread) {
  RtkReceiverConfig c;
  c.fixed.correlation_s = 0.05;  // nearly white so that a short run estimates the spread
  c.primary_antenna_base_m = {0.0, 0.0, 0.8};
  c.secondary_antenna_base_m = {1.0, 0.0, 0.8};
  RtkReceiver rx(c, Datum{});
  RtkTruth truth;
  truth.pose = {10.0, -5.0, 0.3};
  std::vector<double> east, head;
  for (int i = 0; i < 20000; ++i) {
    const RtkEpoch e = rx.sample(i * 0.1, truth, FixMode::kFixed);
    ASSERT_EQ(e.quality, 4);
    east.push_back(e.enu_m.x() - 10.0);
    head.push_back(orchard::common::angle_diff(orchard::common::heading_deg_to_enu_yaw(e.heading_deg), 0.3));
  }
  const double sigma = std::hypot(c.fixed.sigma_h_correlated_m, c.fixed.sigma_h_white_m);
  EXPECT_NEAR(moments(east).mean, 0.0, 0.001);
  EXPECT_NEAR(moments(east).sd, sigma, 0.1 * sigma);
  EXPECT_NEAR(orchard::common::rad_to_deg(moments(head).sd), c.fixed.heading_sigma_deg, 0.02);
}

TEST(RtkReceiver, FloatIsWorseAndNoFixHasNoPosition) {
  RtkReceiverConfig c;
  c.floating.correlation_s = 0.05;
  RtkReceiver rx(c, Datum{});
  std::vector<double> north;
  for (int i = 0; i < 4000; ++i) {
    const RtkEpoch e = rx.sample(i * 0.1, RtkTruth{}, FixMode::kFloat);
    ASSERT_EQ(e.quality, 5);
    north.push_back(e.enu_m.y());
  }
  EXPECT_GT(moments(north).sd, 0.15);
  const RtkEpoch none = rx.sample(500.0, RtkTruth{}, FixMode::kNone);
  EXPECT_EQ(none.quality, 0);
  EXPECT_FALSE(none.heading_valid);
}

TEST(RtkReceiver, LeverArmsGivePositionHeadingAndVelocityOfTheAntenna) {
  RtkReceiverConfig c;
  c.fixed = RtkNoiseConfig{0.0, 0.0, 0.0, 1.0, 0.0};
  c.speed_sigma_mps = 0.0;
  c.primary_antenna_base_m = {0.5, 0.2, 1.0};
  c.secondary_antenna_base_m = {0.5, -0.8, 1.0};  // baseline points right: heading + 90 deg
  const Datum datum{};
  RtkReceiver rx(c, datum);
  RtkTruth t;
  t.pose = {3.0, 4.0, orchard::common::kPi / 2};  // facing north
  t.v_mps = 1.0;
  t.omega_radps = 0.5;
  const RtkEpoch e = rx.sample(0.0, t, FixMode::kFixed);
  // Antenna at base (0.5, 0.2) when facing north: map (3 - 0.2, 4 + 0.5).
  EXPECT_NEAR(e.enu_m.x(), 2.8, 1e-9);
  EXPECT_NEAR(e.enu_m.y(), 4.5, 1e-9);
  const Eigen::Vector3d back = LocalEnu(datum).to_enu(e.position);
  EXPECT_NEAR(back.x(), 2.8, 1e-6);
  EXPECT_NEAR(back.y(), 4.5, 1e-6);
  EXPECT_NEAR(back.z(), 1.0, 1e-6);
  EXPECT_NEAR(e.heading_deg, 90.0, 1e-9);  // baseline points east
  // v = v_base + omega x r: base (1 - 0.5*0.2, 0.5*0.5) = (0.9, 0.25)
  EXPECT_NEAR(e.speed_mps, std::hypot(0.9, 0.25), 1e-9);
}

TEST(RtkReceiver, SeededAndValidated) {
  RtkReceiverConfig c;
  RtkReceiver a(c, Datum{}), b(c, Datum{});
  EXPECT_EQ(a.sample(0.1, RtkTruth{}, FixMode::kFixed).enu_m, b.sample(0.1, RtkTruth{}, FixMode::kFixed).enu_m);
  c.rate_hz = 25.0;
  EXPECT_THROW(RtkReceiver(c, Datum{}), std::invalid_argument);
  c = {};
  c.secondary_antenna_base_m = c.primary_antenna_base_m;
  EXPECT_THROW(RtkReceiver(c, Datum{}), std::invalid_argument);
}
