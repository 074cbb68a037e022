#include "tools/replay/tests/synthetic_run.hpp"

#include <orchard/chassis_state_t.hpp>
#include <orchard/controller_status_t.hpp>
#include <orchard/drive_cmd_t.hpp>
#include <orchard/gnss_fix_t.hpp>
#include <orchard/path_t.hpp>
#include <orchard/robot_pose_t.hpp>
#include <orchard/tracking_t.hpp>
#include <orchard_lcm/channels.hpp>

#include <cmath>

#include "common/angles.hpp"
#include "lcm_adapt/convert.hpp"
#include "lcm_adapt/encode.hpp"
#include "lcm_log/event_log.hpp"
#include "tools/sim/truth_message.hpp"

namespace orchard::replay::testing {
namespace {

constexpr int64_t kT0Us = 1'765'000'000'000'000;

class Writer {
 public:
  template <class T>
  void add(const char* channel, double t_s, const T& msg) {
    lcm_log::append_event(bytes, n_++, kT0Us + std::llround(t_s * 1e6), channel,
                          lcm_adapt::encode_message(msg));
  }
  std::vector<uint8_t> bytes;

 private:
  int64_t n_ = 0;
};

void record_cycle(Writer& w, const ResimCycle& c, int64_t cycle, double rate_hz) {
  const firmware::ControllerOutput& o = *c.output;
  const sim::PlantState& s = *c.plant;
  for (const sim::RtkEpoch& e : *c.epochs) {
    orchard::gnss_fix_t f{};
    f.east_m = e.enu_m.x();
    f.north_m = e.enu_m.y();
    f.fix_quality = static_cast<int8_t>(e.quality);
    f.gst_valid = 1;
    f.std_east_m = static_cast<float>(e.std_east_m);
    f.std_north_m = static_cast<float>(e.std_north_m);
    f.heading_valid = e.heading_valid ? 1 : 0;
    f.heading_true_deg = e.heading_deg;
    f.yaw_enu_rad = common::heading_deg_to_enu_yaw(e.heading_deg);
    w.add(channels::kGnssFix, c.t_s, f);
  }
  orchard::drive_cmd_t d{};
  d.cycle = cycle;
  d.v_mps = o.v_mps;
  d.omega_radps = o.omega_radps;
  d.enabled = o.enabled ? 1 : 0;
  d.reason = static_cast<int8_t>(o.state);
  w.add(channels::kDriveCmd, c.t_s, d);
  if (o.tracking_valid) {
    orchard::tracking_t t{};
    t.cycle = cycle;
    t.path_id = 1;
    t.s_m = o.tracking.projection.s_m;
    t.lateral_error_m = o.tracking.projection.lateral_error_m;
    t.heading_error_rad = o.heading_error_rad;
    t.lookahead_m = o.tracking.lookahead_m;
    t.curvature_cmd_radpm = o.tracking.curvature_radpm;
    t.integral_m_s = o.tracking.integral_m_s;
    t.v_cmd_mps = o.v_mps;
    t.omega_cmd_radps = o.omega_radps;
    t.segment_kind = static_cast<int8_t>(o.segment_kind);
    t.x_m = o.T_map_base.x_m;
    t.y_m = o.T_map_base.y_m;
    t.yaw_rad = o.T_map_base.yaw_rad;
    w.add(channels::kTracking, c.t_s, t);
  }
  orchard::chassis_state_t ch{};
  ch.v_mps = c.chassis_v_mps;
  ch.omega_radps = c.chassis_omega_radps;
  ch.odom_left_m = s.odom_left_m;
  ch.odom_right_m = s.odom_right_m;
  w.add(channels::kChassisState, s.t_s, ch);
  w.add(channels::kSimTruth, s.t_s, sim::truth_message(s, 0));
  if (cycle % static_cast<int64_t>(rate_hz / 4.0) == 0) {
    orchard::controller_status_t st{};
    st.state = static_cast<int8_t>(o.state);
    st.cycles = cycle + 1;
    st.rate_hz = rate_hz;
    st.path_id = 1;
    w.add(channels::kControllerStatus, c.t_s, st);
  }
}

}  // namespace

SyntheticRun record_synthetic_run(const common::Path& path, const GainSet& gains,
                                  const ResimConfig& config, uint64_t seed) {
  Writer w;
  w.add(channels::kPath, 0.0, lcm_adapt::to_message(path, 1, kT0Us));
  int64_t cycle = 0;
  SyntheticRun run;
  const common::Se2 start{path[0].x_m, path[0].y_m, path[0].yaw_rad};
  run.live = resimulate(path, start, gains, config, seed, true, [&](const ResimCycle& c) {
    record_cycle(w, c, cycle++, config.rate_hz);
  });
  run.log_bytes = std::move(w.bytes);
  return run;
}

}  // namespace orchard::replay::testing
