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
#include "lcm_log/event_log.hpp"

namespace orchard::replay::testing {
namespace {

constexpr int64_t kT0Us = 1'765'000'000'000'000;

class Writer {
 public:
  template <class T>
  void add(const char* channel, double t_s, const T& msg) {
    std::vector<uint8_t> data(static_cast<std::size_t>(msg.getEncodedSize()));
    msg.encode(data.data(), 0, static_cast<int>(data.size()));
    lcm_log::append_event(bytes, n_++, kT0Us + std::llround(t_s * 1e6), channel, data);
  }
  std::vector<uint8_t> bytes;

 private:
  int64_t n_ = 0;
};

orchard::path_t to_msg(const common::Path& p) {
  orchard::path_t m{};
  m.utime = kT0Us;
  m.path_id = 1;
  m.frame = "map";
  m.num_samples = static_cast<int32_t>(p.size());
  for (const auto& s : p.samples()) {
    m.x_m.push_back(s.x_m);
    m.y_m.push_back(s.y_m);
    m.yaw_rad.push_back(s.yaw_rad);
    m.curvature_radpm.push_back(s.curvature_radpm);
    m.speed_mps.push_back(s.speed_mps);
    m.s_m.push_back(s.s_m);
    m.segment_kind.push_back(static_cast<int8_t>(s.kind));
  }
  return m;
}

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
  orchard::robot_pose_t truth{};
  truth.x_m = s.pose.x_m;
  truth.y_m = s.pose.y_m;
  truth.yaw_rad = s.pose.yaw_rad;
  truth.v_mps = s.v_mps;
  truth.omega_radps = s.omega_radps;
  truth.source = orchard::robot_pose_t::SOURCE_SIM_TRUTH;
  w.add(channels::kSimTruth, s.t_s, truth);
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
  w.add(channels::kPath, 0.0, to_msg(path));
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
