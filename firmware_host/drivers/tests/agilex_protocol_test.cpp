#include "firmware_host/drivers/agilex_protocol.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <variant>

namespace orchard::firmware {
namespace {

std::array<uint8_t, 8> bytes(const can_frame& f) {
  std::array<uint8_t, 8> b{};
  for (int i = 0; i < 8; ++i) b[i] = f.data[i];
  return b;
}

can_frame raw(canid_t id, std::array<uint8_t, 8> data, uint8_t dlc = 8) {
  can_frame f{};
  f.can_id = id;
  f.can_dlc = dlc;
  for (int i = 0; i < 8; ++i) f.data[i] = data[i];
  return f;
}

/// The feedback frame `id` with `data` decoded as a T (an added failure, and T{}, if it is not).
template <class T>
T feedback_as(canid_t id, std::array<uint8_t, 8> data) {
  const DecodeResult r = decode_feedback(raw(id, data));
  if (!r.ok() || !std::holds_alternative<T>(*r.feedback)) {
    ADD_FAILURE() << "frame 0x" << std::hex << id << " does not decode as the expected type";
    return T{};
  }
  return std::get<T>(*r.feedback);
}

TEST(AgilexProtocol, MotionCommandBytesHandComputed) {
  // 0.5 m/s = 500 mm/s = 0x01F4; -0.3 rad/s = -300 = 0xFED4 (two's complement, big-endian).
  const can_frame f = encode_motion_command({0.5, -0.3, 0.0, 0.0});
  EXPECT_EQ(f.can_id, 0x111u);
  EXPECT_EQ(f.can_dlc, 8);
  EXPECT_EQ(bytes(f), (std::array<uint8_t, 8>{0x01, 0xF4, 0xFE, 0xD4, 0, 0, 0, 0}));
}

TEST(AgilexProtocol, MotionCommandSaturatesAndRejectsNaN) {
  const can_frame f = encode_motion_command({100.0, -100.0, NAN, 0.0});
  EXPECT_EQ(bytes(f), (std::array<uint8_t, 8>{0x7F, 0xFF, 0x80, 0x00, 0, 0, 0, 0}));
}

TEST(AgilexProtocol, ControlModeAndErrorClear) {
  const can_frame m = encode_control_mode({});
  EXPECT_EQ(m.can_id, 0x421u);
  EXPECT_EQ(m.can_dlc, 1);
  EXPECT_EQ(m.data[0], 0x01);
  const can_frame e = encode_error_clear({});
  EXPECT_EQ(e.can_id, 0x441u);
  EXPECT_EQ(e.can_dlc, 1);
  EXPECT_EQ(e.data[0], 0x00);
  ASSERT_TRUE(decode_control_mode(m).has_value());
  EXPECT_EQ(decode_control_mode(m)->mode, 1);
  EXPECT_FALSE(decode_control_mode(e).has_value());
  ASSERT_TRUE(decode_error_clear(e).has_value());
}

TEST(AgilexProtocol, SystemStateDecodeHandComputed) {
  // e-stop, CAN mode, 25.6 V = 256 dV = 0x0100, error bits 0x0203, counter 7.
  const auto s = feedback_as<SystemState>(0x211, {0x01, 0x01, 0x01, 0x00, 0x02, 0x03, 0, 7});
  EXPECT_EQ(s.vehicle_state, 1);
  EXPECT_EQ(s.control_mode, 1);
  EXPECT_DOUBLE_EQ(s.battery_v, 25.6);
  EXPECT_EQ(s.error_bits, 0x0203);
  EXPECT_EQ(s.counter, 7);
  const can_frame back = encode_system_state(s);
  EXPECT_EQ(bytes(back), (std::array<uint8_t, 8>{0x01, 0x01, 0x01, 0x00, 0x02, 0x03, 0, 7}));
}

TEST(AgilexProtocol, MotionStateDecodeHandComputed) {
  // -1.2 m/s = -1200 = 0xFB50; 0.25 rad/s = 250 = 0x00FA.
  const auto m = feedback_as<MotionState>(0x221, {0xFB, 0x50, 0x00, 0xFA, 0, 0, 0, 0});
  EXPECT_DOUBLE_EQ(m.linear_mps, -1.2);
  EXPECT_DOUBLE_EQ(m.angular_radps, 0.25);
}

TEST(AgilexProtocol, OdometryDecodeHandComputed) {
  // left 70000 mm = 0x00011170, right -1 mm = 0xFFFFFFFF.
  const auto o = feedback_as<Odometry>(0x311, {0x00, 0x01, 0x11, 0x70, 0xFF, 0xFF, 0xFF, 0xFF});
  EXPECT_DOUBLE_EQ(o.left_m, 70.0);
  EXPECT_DOUBLE_EQ(o.right_m, -0.001);
}

TEST(AgilexProtocol, ActuatorDecodeHandComputed) {
  // actuator 3 (0x254): 1500 rpm = 0x05DC, 12.5 A = 125 = 0x007D, pulses 0x01020304.
  const auto a = feedback_as<ActuatorState>(0x254, {0x05, 0xDC, 0x00, 0x7D, 1, 2, 3, 4});
  EXPECT_EQ(a.index, 3);
  EXPECT_EQ(a.speed_rpm, 1500);
  EXPECT_DOUBLE_EQ(a.current_a, 12.5);
  EXPECT_EQ(a.pulse_count, 0x01020304);
  EXPECT_EQ(encode_actuator_state(a).can_id, 0x254u);
}

TEST(AgilexProtocol, RejectsWrongDlcUnknownIdAndFlags) {
  EXPECT_EQ(decode_feedback(raw(0x211, {}, 7)).error, DecodeError::kWrongDlc);
  EXPECT_EQ(decode_feedback(raw(0x123, {})).error, DecodeError::kUnknownId);
  EXPECT_EQ(decode_feedback(raw(0x211 | CAN_EFF_FLAG, {})).error, DecodeError::kBadFrameType);
  EXPECT_EQ(decode_feedback(raw(0x211 | CAN_RTR_FLAG, {})).error, DecodeError::kBadFrameType);
  EXPECT_FALSE(decode_feedback(raw(0x111, {})).ok());  // a command is not feedback
  EXPECT_FALSE(decode_motion_command(raw(0x111, {}, 4)).has_value());
}

TEST(AgilexProtocol, RoundTripWithinQuantisation) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> v(-3.0, 3.0);
  for (int i = 0; i < 1000; ++i) {
    const MotionCommand c{v(rng), v(rng), v(rng), v(rng)};
    const auto d = decode_motion_command(encode_motion_command(c));
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(d->linear_mps, c.linear_mps, 0.0005 + 1e-12);
    EXPECT_NEAR(d->angular_radps, c.angular_radps, 0.0005 + 1e-12);
    EXPECT_NEAR(d->lateral_mps, c.lateral_mps, 0.0005 + 1e-12);
    EXPECT_NEAR(d->steering_rad, c.steering_rad, 0.0005 + 1e-12);
    const Odometry o{v(rng) * 1000, v(rng) * 1000};
    const auto od = std::get<Odometry>(*decode_feedback(encode_odometry(o)).feedback);
    EXPECT_NEAR(od.left_m, o.left_m, 0.0005 + 1e-9);
    EXPECT_NEAR(od.right_m, o.right_m, 0.0005 + 1e-9);
  }
}

}  // namespace
}  // namespace orchard::firmware
