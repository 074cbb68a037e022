#include "tools/sim/chassis_sim.hpp"

#include <gtest/gtest.h>

#include <map>
#include <variant>

#include "firmware_host/drivers/agilex_protocol.hpp"

using namespace orchard::sim;
namespace fw = orchard::firmware;

namespace {

VehiclePlantConfig quick_plant() {
  VehiclePlantConfig c;
  c.surface = surface_preset("ideal");
  return c;
}

// Runs chassis + plant for `t` seconds at 1 kHz, sending `frame_fn(t)` frames each 20 ms.
template <class F>
double run(ChassisSim& ch, VehiclePlant& p, double t0, double t, F frame_fn) {
  double now = t0;
  for (int i = 0; i < static_cast<int>(t * 1000); ++i) {
    now = t0 + i * 0.001;
    if (i % 20 == 0) {
      for (const can_frame& f : frame_fn(now)) ch.on_frame(f, now);
    }
    ch.drive(p, now);
    p.step(0.001);
    ch.feedback(p, now);
  }
  return now;
}

std::vector<can_frame> go(double) { return {fw::encode_motion_command({1.0, 0.0, 0.0, 0.0})}; }
std::vector<can_frame> none(double) { return {}; }

}  // namespace

TEST(ChassisSim, IgnoresMotionUntilCommandModeThenObeys) {
  ChassisSim ch({});
  VehiclePlant p(quick_plant());
  run(ch, p, 0.0, 1.0, go);
  EXPECT_DOUBLE_EQ(p.state().pose.x_m, 0.0);
  EXPECT_GT(ch.counters().commands_ignored, 0);
  ch.on_frame(fw::encode_control_mode({fw::agilex::kControlModeCan}), 1.0);
  EXPECT_TRUE(ch.can_mode());
  run(ch, p, 1.0, 3.0, go);
  EXPECT_NEAR(p.state().v_mps, 1.0 * (1.0 - p.config().surface.longitudinal_slip), 1e-3);
}

TEST(ChassisSim, StopsByItselfHalfASecondAfterTheLastCommand) {
  ChassisSim ch({});
  VehiclePlant p(quick_plant());
  ch.on_frame(fw::encode_control_mode({}), 0.0);
  run(ch, p, 0.0, 3.0, go);
  ASSERT_GT(p.state().v_mps, 0.9);
  // Commands stop at ~3.0 s: still driving 0.4 s later (delay + lag aside), stopped after.
  run(ch, p, 3.0, 0.4, none);
  EXPECT_GT(p.state().cmd_v_mps, 0.9);
  run(ch, p, 3.4, 2.0, none);
  EXPECT_DOUBLE_EQ(p.state().cmd_v_mps, 0.0);
  EXPECT_NEAR(p.state().v_mps, 0.0, 1e-3);
  EXPECT_EQ(ch.counters().timeouts, 1);
}

TEST(ChassisSim, EstopBrakesReportsAndIgnoresCommands) {
  ChassisSim ch({});
  VehiclePlant p(quick_plant());
  ch.on_frame(fw::encode_control_mode({}), 0.0);
  run(ch, p, 0.0, 2.0, go);
  ch.set_estop(true);
  run(ch, p, 2.0, 0.5, go);
  EXPECT_DOUBLE_EQ(p.state().v_mps, 0.0);
  bool saw_estop = false;
  for (const can_frame& f : ch.feedback(p, 10.0)) {
    const auto r = fw::decode_feedback(f);
    if (r.ok() && std::holds_alternative<fw::SystemState>(*r.feedback)) {
      saw_estop = std::get<fw::SystemState>(*r.feedback).vehicle_state == 1;
    }
  }
  EXPECT_TRUE(saw_estop);
  ch.set_estop(false);
  run(ch, p, 10.0, 2.0, go);
  EXPECT_GT(p.state().v_mps, 0.9);
}

TEST(ChassisSim, FeedbackAtItsRatesAndDecodable) {
  ChassisSim ch({});
  VehiclePlant p(quick_plant());
  ch.on_frame(fw::encode_control_mode({}), 0.0);
  std::map<canid_t, int> count;
  uint8_t last_counter = 0;
  int counter_steps = 0;
  for (int i = 0; i < 2000; ++i) {
    const double t = i * 0.001;
    if (i % 20 == 0) ch.on_frame(fw::encode_motion_command({0.5, 0.2, 0, 0}), t);
    ch.drive(p, t);
    p.step(0.001);
    for (const can_frame& f : ch.feedback(p, t)) {
      ++count[f.can_id];
      const auto r = fw::decode_feedback(f);
      ASSERT_TRUE(r.ok()) << std::hex << f.can_id;
      if (const auto* s = std::get_if<fw::SystemState>(&*r.feedback)) {
        if (count[f.can_id] > 1) counter_steps += (s->counter == static_cast<uint8_t>(last_counter + 1));
        last_counter = s->counter;
        EXPECT_EQ(s->control_mode, fw::agilex::kControlModeCan);
      }
      if (const auto* m = std::get_if<fw::MotionState>(&*r.feedback); m && t > 1.5) {
        EXPECT_NEAR(m->linear_mps, 0.5, 2e-3);
        EXPECT_NEAR(m->angular_radps, 0.2, 2e-3);
      }
    }
  }
  EXPECT_EQ(count[fw::agilex::kSystemStateId], 40);
  EXPECT_EQ(count[fw::agilex::kMotionStateId], 100);
  EXPECT_EQ(count[fw::agilex::kOdometryId], 100);
  EXPECT_EQ(count[fw::agilex::kActuatorFirstId], 20);
  EXPECT_EQ(counter_steps, 39);
}

TEST(ChassisSim, RejectsUnknownFrames) {
  ChassisSim ch({});
  can_frame f{};
  f.can_id = 0x7FF;
  f.can_dlc = 8;
  ch.on_frame(f, 0.0);
  EXPECT_EQ(ch.counters().frames_rejected, 1);
  ChassisSimConfig bad;
  bad.motion_state_hz = 0.0;
  EXPECT_THROW(ChassisSim{bad}, std::invalid_argument);
}
