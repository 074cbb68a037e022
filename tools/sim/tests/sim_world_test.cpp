#include "tools/sim/sim_world.hpp"

#include <gtest/gtest.h>

#include <variant>

#include "firmware_host/drivers/agilex_protocol.hpp"
#include "firmware_host/drivers/nmea_parser.hpp"

using namespace orchard::sim;
namespace fw = orchard::firmware;

namespace {

struct Capture {
  std::vector<std::pair<double, fw::NmeaSentence>> sentences;
  std::vector<std::pair<double, can_frame>> frames;
  int64_t garbage_errors = 0;
};

Capture run(SimWorld& w, double seconds, bool drive = false) {
  Capture r;
  fw::NmeaStreamParser parser;
  const int n = static_cast<int>(seconds / 0.002 + 0.5);
  for (int i = 0; i < n; ++i) {
    if (drive && i % 10 == 0) {
      w.receive(fw::encode_control_mode({}));
      w.receive(fw::encode_motion_command({1.0, 0.0, 0.0, 0.0}));
    }
    const StepOutput out = w.step(0.002);
    parser.feed(out.serial_bytes, [&](const fw::NmeaSentence& s) { r.sentences.emplace_back(w.t_s(), s); });
    for (const can_frame& f : out.can_frames) r.frames.emplace_back(w.t_s(), f);
  }
  r.garbage_errors = parser.counters().total_bad();
  return r;
}

int count_gga(const Capture& r, int quality = -1) {
  int n = 0;
  for (const auto& [t, s] : r.sentences) {
    if (const auto* g = std::get_if<fw::GgaSentence>(&s); g && (quality < 0 || g->quality == quality)) ++n;
  }
  return n;
}

SimConfig base() {
  SimConfig c;
  c.utc_start_us = 1'765'540'800'000'000;
  return c;
}

}  // namespace

TEST(SimWorld, EmitsEpochsAtTheConfiguredRateAfterTheLatency) {
  for (double rate : {10.0, 20.0, 1.0}) {
    SimConfig c = base();
    c.rtk.rate_hz = rate;
    c.rtk.latency_s = 0.05;
    SimWorld w(c);
    const Capture r = run(w, 3.0);
    EXPECT_EQ(count_gga(r, 4), static_cast<int>(rate * 3.0 - rate * 0.05 + 1e-9) + 1) << rate;
    ASSERT_FALSE(r.sentences.empty());
    EXPECT_GE(r.sentences.front().first, 0.05 - 1e-9);
    EXPECT_EQ(r.garbage_errors, 0);
  }
}

TEST(SimWorld, ScriptedRtkFaults) {
  SimConfig c = base();
  c.events = {parse_event("rtk_float@1+1"), parse_event("rtk_no_fix@2+1"),
              parse_event("rtk_silence@3+1"), parse_event("rtk_garbage@4+1")};
  SimWorld w(c);
  const Capture r = run(w, 5.0);
  int fixed = 0, flt = 0, none = 0, silent = 0;
  for (const auto& [t, s] : r.sentences) {
    const auto* g = std::get_if<fw::GgaSentence>(&s);
    if (!g) continue;
    // Epochs in [k, k + 1) s leave the receiver 20 ms later.
    if (t > 1.01 && t < 2.01) flt += g->quality == 5;
    if (t > 2.01 && t < 3.01) none += g->quality == 0;
    if (t > 3.01 && t < 4.01) ++silent;
    if (t > 4.01 && t < 5.01) fixed += g->quality == 4;
  }
  EXPECT_EQ(flt, 10);
  EXPECT_EQ(none, 10);
  EXPECT_EQ(silent, 0);
  EXPECT_EQ(fixed, 10);  // valid sentences still arrive among the garbage
  EXPECT_GT(r.garbage_errors, 0);
  EXPECT_EQ(w.counters().epochs_silenced, 10);
}

TEST(SimWorld, DrivesOnCommandsAndLosesTheLinkWhenScripted) {
  SimConfig c = base();
  c.events = {parse_event("chassis_link_loss@2+2")};
  SimWorld w(c);
  Capture r = run(w, 2.0, true);
  EXPECT_GT(w.truth().pose.x_m, 1.0);
  EXPECT_FALSE(r.frames.empty());
  r = run(w, 2.0, true);
  EXPECT_TRUE(r.frames.empty());
  EXPECT_LT(w.truth().v_mps, 0.05);  // commands unheard: the chassis timed out and stopped
  EXPECT_GT(w.counters().frames_dropped_link, 0);
  r = run(w, 1.0, true);
  EXPECT_FALSE(r.frames.empty());
  EXPECT_GT(w.truth().v_mps, 0.5);
}

TEST(SimWorld, EstopShowsInSystemState) {
  SimConfig c = base();
  c.events = {parse_event("estop@1+1")};
  SimWorld w(c);
  const Capture r = run(w, 3.0, true);
  int estop_frames = 0, normal_after = 0;
  for (const auto& [t, f] : r.frames) {
    const auto d = fw::decode_feedback(f);
    if (!d.ok()) continue;
    if (const auto* s = std::get_if<fw::SystemState>(&*d.feedback)) {
      if (t > 1.0 && t < 2.0) estop_frames += s->vehicle_state == 1;
      if (t > 2.1) normal_after += s->vehicle_state == 0;
    }
  }
  EXPECT_GE(estop_frames, 19);
  EXPECT_GT(normal_after, 0);
}
