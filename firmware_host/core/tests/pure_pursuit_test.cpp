#include "firmware_host/core/pure_pursuit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "firmware_host/core/antenna.hpp"
#include "firmware_host/core/speed_control.hpp"

namespace orchard::firmware {
namespace {

using common::Path;
using common::Se2;

Path straight(double length_m, double speed_mps) {
  std::vector<Eigen::Vector2d> pts;
  for (double x = 0.0; x <= length_m + 1e-9; x += 0.05) pts.emplace_back(x, 0.0);
  return Path::from_points(pts, speed_mps);
}

Path circle(double radius_m, double speed_mps, double turns = 1.0) {
  std::vector<Eigen::Vector2d> pts;
  const int n = static_cast<int>(2 * M_PI * radius_m * turns / 0.05);
  for (int i = 0; i <= n; ++i) {
    const double a = 2 * M_PI * turns * i / n - M_PI / 2;  // start at (0, -R), heading east
    pts.emplace_back(radius_m * std::cos(a), radius_m + radius_m * std::sin(a) - radius_m);
  }
  return Path::from_points(pts, speed_mps);
}

/// Unicycle integration of (v, omega) over dt (exact arc).
Se2 integrate(const Se2& T, double v, double omega, double dt) {
  if (std::abs(omega) < 1e-9) {
    return {T.x_m + v * dt * std::cos(T.yaw_rad), T.y_m + v * dt * std::sin(T.yaw_rad), T.yaw_rad};
  }
  const double yaw2 = T.yaw_rad + omega * dt;
  const double r = v / omega;
  return {T.x_m + r * (std::sin(yaw2) - std::sin(T.yaw_rad)),
          T.y_m - r * (std::cos(yaw2) - std::cos(T.yaw_rad)), common::wrap_angle(yaw2)};
}

TEST(PurePursuit, LookaheadLaw) {
  PurePursuit pp{PurePursuitConfig{}};
  EXPECT_DOUBLE_EQ(pp.lookahead_for(0.0), 1.0);   // Ld0
  EXPECT_DOUBLE_EQ(pp.lookahead_for(1.0), 2.0);   // Ld0 + Kv v
  EXPECT_DOUBLE_EQ(pp.lookahead_for(-1.0), 2.0);
  EXPECT_DOUBLE_EQ(pp.lookahead_for(10.0), 4.0);  // clamp
}

TEST(PurePursuit, RegulatedLookaheadOnTightCurves) {
  const Path c = circle(2.0, 0.5, 0.5);
  PurePursuitConfig cfg;
  cfg.lookahead_curvature_ratio = 0.5;
  PurePursuit pp(cfg);
  const PurePursuitResult r = pp.step(c, Se2{0.0, -2.0, 0.0}, 1.0, 0.02);
  EXPECT_NEAR(r.lookahead_m, 0.5 * 2.0, 0.02);  // ratio * R instead of Ld0 + Kv v = 2 m
  cfg.lookahead_curvature_ratio = 0.0;         // the paper's plain law
  PurePursuit plain(cfg);
  EXPECT_DOUBLE_EQ(plain.step(c, Se2{0.0, -2.0, 0.0}, 1.0, 0.02).lookahead_m, 2.0);
  const Path line = straight(20.0, 1.0);
  cfg.lookahead_curvature_ratio = 0.5;
  PurePursuit on_line(cfg);
  EXPECT_DOUBLE_EQ(on_line.step(line, Se2{1.0, 0.0, 0.0}, 1.0, 0.02).lookahead_m, 2.0);
}

TEST(PurePursuit, CurvatureIsTwoSinAlphaOverDistance) {
  const Path path = straight(20.0, 1.0);
  PurePursuitConfig cfg;
  cfg.integral_gain = 0.0;
  PurePursuit pp(cfg);
  const Se2 T{0.0, 0.5, 0.0};  // 0.5 m left of the path, heading along it
  const PurePursuitResult r = pp.step(path, T, 0.0, 0.02);
  EXPECT_NEAR(r.projection.lateral_error_m, 0.5, 1e-9);
  EXPECT_NEAR(r.lookahead_point_m.x(), 1.0, 1e-9);  // s + Ld0 along the path
  EXPECT_NEAR(r.lookahead_point_m.y(), 0.0, 1e-9);
  const double l = std::hypot(1.0, 0.5);
  const double alpha = std::atan2(-0.5, 1.0);
  EXPECT_NEAR(r.alpha_rad, alpha, 1e-12);
  EXPECT_NEAR(r.curvature_radpm, 2 * std::sin(alpha) / l, 1e-12);
  EXPECT_LT(r.curvature_radpm, 0.0);  // steer right, back to the path
}

TEST(PurePursuit, LateralOffsetDecaysWithoutOvershoot) {
  const Path path = straight(40.0, 1.0);
  PurePursuit pp{PurePursuitConfig{}};
  SpeedController sc{SpeedControlConfig{}};
  Se2 T{0.0, 0.5, 0.0};
  double v = 0.0, max_overshoot = 0.0, e_at_10m = 1.0;
  const double dt = 0.02;
  for (int i = 0; i < 2000 && T.x_m < 35.0; ++i) {
    const PurePursuitResult r = pp.step(path, T, v, dt);
    const double target = sc.target(path, r.projection.s_m, r.curvature_radpm,
                                    r.projection.heading_error_rad(T.yaw_rad), r.remaining_m);
    const SpeedCommand c = sc.command(target, r.curvature_radpm, r.omega_correction_radps, v, dt);
    v = c.v_mps;
    T = integrate(T, c.v_mps, c.omega_radps, dt);
    max_overshoot = std::max(max_overshoot, -r.projection.lateral_error_m);
    if (T.x_m < 10.0) e_at_10m = std::abs(r.projection.lateral_error_m);
  }
  EXPECT_LT(e_at_10m, 0.05);             // decayed to < 10 % within 10 m
  EXPECT_LT(max_overshoot, 0.05);        // crosses by less than 10 % of the offset
  EXPECT_GT(T.x_m, 30.0);
}

TEST(PurePursuit, CircleSteadyStateCurvatureTendsToInverseRadius) {
  for (const double radius : {3.0, 5.0, 10.0}) {
    const Path path = circle(radius, 0.5, 0.9);
    PurePursuitConfig cfg;
    cfg.lookahead_gain_s = 0.0;  // Ld fixed at Ld0
    PurePursuit pp(cfg);
    Se2 T{0.0, -radius, 0.0};
    const double v = 0.5, dt = 0.02;
    double kappa = 0.0, e = 1.0;
    for (int i = 0; i < 1500; ++i) {
      const PurePursuitResult r = pp.step(path, T, v, dt);
      kappa = r.curvature_radpm;
      e = r.projection.lateral_error_m;
      T = integrate(T, v, v * r.curvature_radpm + r.omega_correction_radps, dt);
      if (r.remaining_m < 3.0) break;
    }
    // 1/R within 3 % (the chord through points on the circle is exact; the integral term
    // removes the residual offset).
    EXPECT_NEAR(kappa, 1.0 / radius, 0.03 / radius) << "R = " << radius;
    EXPECT_LT(std::abs(e), 0.03) << "R = " << radius;
  }
}

TEST(PurePursuit, IntegralClampedAndResetOnSegmentChange) {
  std::vector<common::PathSample> s;
  for (int i = 0; i <= 400; ++i) {
    common::PathSample p;
    p.x_m = i * 0.05;
    p.s_m = p.x_m;
    p.speed_mps = 1.0;
    p.kind = i < 200 ? common::SegmentKind::kRow : common::SegmentKind::kHeadlandTurn;
    s.push_back(p);
  }
  const Path path{s};
  PurePursuitConfig cfg;
  PurePursuit pp(cfg);
  PurePursuitResult r;
  for (int i = 0; i < 5000; ++i) r = pp.step(path, Se2{5.0, 0.05, 0.0}, 1.0, 0.02);
  EXPECT_DOUBLE_EQ(r.integral_m_s, cfg.integral_limit_m_s);  // anti-windup clamp
  // Default, the paper's literal form: on omega.
  EXPECT_DOUBLE_EQ(r.omega_correction_radps, -cfg.integral_gain * cfg.integral_limit_m_s);
  EXPECT_DOUBLE_EQ(r.lookahead_offset_m, 0.0);
  pp.relocalise();
  r = pp.step(path, Se2{11.0, 0.05, 0.0}, 1.0, 0.02);  // now on the headland turn
  EXPECT_NEAR(r.integral_m_s, 0.05 * 0.02, 1e-12);    // reset, then one step
  r = pp.step(path, Se2{11.0, -0.05, 0.0}, 1.0, 0.02);  // crossing the path empties it
  EXPECT_NEAR(r.integral_m_s, -0.05 * 0.02, 1e-12);
  // On the look-ahead point, without the reset on crossings.
  PurePursuitConfig shifted = cfg;
  shifted.integral_on_lookahead = true;
  shifted.integral_reset_on_crossing = false;
  PurePursuit ps(shifted);
  for (int i = 0; i < 5000; ++i) r = ps.step(path, Se2{5.0, 0.05, 0.0}, 1.0, 0.02);
  EXPECT_DOUBLE_EQ(r.lookahead_offset_m, cfg.integral_gain * cfg.integral_limit_m_s);
  EXPECT_DOUBLE_EQ(r.omega_correction_radps, 0.0);
  // The goal moved right of the path (e > 0: steer back harder) by exactly the offset.
  EXPECT_NEAR(r.lookahead_point_m.y(), -r.lookahead_offset_m, 1e-12);
  const double before = r.integral_m_s;
  r = ps.step(path, Se2{5.0, -0.05, 0.0}, 1.0, 0.02);  // crossing: integrates on through it
  EXPECT_NEAR(r.integral_m_s, before - 0.05 * 0.02, 1e-12);
  // Outside the integration band nothing accumulates.
  PurePursuit pp2(cfg);
  for (int i = 0; i < 10; ++i) r = pp2.step(path, Se2{5.0, 0.3, 0.0}, 1.0, 0.02);
  EXPECT_DOUBLE_EQ(r.integral_m_s, 0.0);
}

TEST(PurePursuit, LookaheadExtendsPastTheEnd) {
  const Path path = straight(5.0, 1.0);
  const Eigen::Vector2d p = point_at_extended(path, 6.5);
  EXPECT_NEAR(p.x(), 6.5, 1e-9);
  EXPECT_NEAR(p.y(), 0.0, 1e-9);
}

TEST(SpeedControl, CurvatureHeadingAndEndLimits) {
  SpeedControlConfig cfg;
  SpeedController sc(cfg);
  const Path line = straight(50.0, 1.0);
  EXPECT_DOUBLE_EQ(sc.target(line, 10.0, 0.0, 0.0, 40.0), 1.0);
  // v <= sqrt(a_lat / |kappa|): kappa 2 -> sqrt(0.25) = 0.5
  EXPECT_NEAR(sc.target(line, 10.0, 2.0, 0.0, 40.0), 0.5, 1e-12);
  // half the slowdown angle -> half speed
  EXPECT_NEAR(sc.target(line, 10.0, 0.0, cfg.heading_slowdown_rad / 2, 40.0), 0.5, 1e-12);
  // stop at the end: v = sqrt(2 a d)
  EXPECT_NEAR(sc.target(line, 49.75, 0.0, 0.0, 0.25), std::sqrt(2 * 0.5 * 0.25), 1e-12);
  EXPECT_DOUBLE_EQ(sc.target(line, 50.0, 0.0, 0.0, 0.0), 0.0);
  // A curve ahead within the preview already slows the target.
  const Path c = circle(1.0, 1.0, 0.5);
  EXPECT_NEAR(sc.target(c, 0.5, 0.0, 0.0, 2.0), std::sqrt(0.5 / 1.0), 0.02);
}

TEST(SpeedControl, RateAndChassisLimits) {
  SpeedControlConfig cfg;
  cfg.max_omega_radps = 0.5;
  SpeedController sc(cfg);
  SpeedCommand c = sc.command(1.0, 0.0, 0.0, 0.0, 0.1);
  EXPECT_NEAR(c.v_mps, cfg.accel_mps2 * 0.1, 1e-12);
  c = sc.command(0.0, 0.0, 0.0, 1.0, 0.1);
  EXPECT_NEAR(c.v_mps, 1.0 - cfg.decel_mps2 * 0.1, 1e-12);
  c = sc.command(5.0, 0.0, 0.0, 5.0, 0.1);
  EXPECT_DOUBLE_EQ(c.v_mps, cfg.max_speed_mps);
  c = sc.command(1.0, 1.0, 0.0, 1.0, 0.1);  // omega would be 1.0 > 0.5: slow to keep kappa
  EXPECT_NEAR(c.v_mps, 0.5, 1e-12);
  EXPECT_NEAR(c.omega_radps, 0.5, 1e-12);
  // Controlled stop keeps the curvature while slowing.
  c = sc.stop_step(1.0, 0.4, 0.1);
  EXPECT_NEAR(c.v_mps, 1.0 - cfg.stop_decel_mps2 * 0.1, 1e-12);
  EXPECT_NEAR(c.omega_radps / c.v_mps, 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(sc.stop_step(0.01, 0.1, 0.1).v_mps, 0.0);
}

TEST(Antenna, LeverArmAndHeadingOffset) {
  AntennaConfig cfg;
  cfg.primary_x_m = -0.5;  // rear antenna
  cfg.primary_y_m = 0.1;
  cfg.heading_offset_rad = 0.0;
  // Heading 0 deg = north = ENU yaw pi/2: base x points north.
  const Se2 T = base_pose_from_antenna(10.0, 20.0, 0.0, cfg);
  EXPECT_NEAR(T.yaw_rad, M_PI / 2, 1e-12);
  // The antenna is 0.5 m behind (south of) the centre and 0.1 m left (west).
  EXPECT_NEAR(T.x_m, 10.0 + 0.1, 1e-12);
  EXPECT_NEAR(T.y_m, 20.0 + 0.5, 1e-12);
  const Se2 back = T * Se2{cfg.primary_x_m, cfg.primary_y_m, 0.0};
  EXPECT_NEAR(back.x_m, 10.0, 1e-12);
  EXPECT_NEAR(back.y_m, 20.0, 1e-12);
  cfg.heading_offset_rad = M_PI / 2;  // baseline across the chassis, pointing left
  EXPECT_NEAR(base_pose_from_antenna(0, 0, 90.0, cfg).yaw_rad, -M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace orchard::firmware
