#include "tools/sim/sim_config.hpp"

#include <cmath>
#include <stdexcept>

#include "common/angles.hpp"

namespace orchard::sim {
namespace {

using common::ConfigReader;

void read_surface(const ConfigReader& r, SurfaceConfig& s) {
  // A preset named here replaces the surface; then its own keys. A pass without "preset" (the
  // --set pass after sim.yaml) keeps what the earlier pass set.
  if (r.has("preset")) {
    std::string preset = s.name;
    r.read("preset", preset);
    try {
      s = surface_preset(preset);
    } catch (const std::invalid_argument& e) {
      r.fail("preset", e.what());
    }
  }
  r.read("icr_expansion_base", s.icr_expansion_base, 1.0, 5.0);
  r.read("icr_expansion_per_radps", s.icr_expansion_per_radps, 0.0, 10.0);
  r.read("sideslip_gain_s", s.sideslip_gain_s, -1.0, 1.0);
  r.read("longitudinal_slip", s.longitudinal_slip, 0.0, 0.9);
  r.read("roughness_yaw_rate_sigma_radps", s.roughness_yaw_rate_sigma_radps, 0.0, 1.0);
  r.read("roughness_lateral_sigma_mps", s.roughness_lateral_sigma_mps, 0.0, 1.0);
  r.read("roughness_correlation_s", s.roughness_correlation_s, 1e-3, 100.0);
}

void read_plant(const ConfigReader& r, VehiclePlantConfig& p) {
  // track width and speed limit: robot.yaml
  r.read("max_yaw_rate_radps", p.max_yaw_rate_radps, 0.01, 10.0);
  r.read("max_accel_mps2", p.max_accel_mps2, 0.01, 50.0);
  r.read("max_yaw_accel_radps2", p.max_yaw_accel_radps2, 0.01, 100.0);
  r.read("speed_lag_s", p.speed_lag_s, 0.0, 5.0);
  r.read("yaw_rate_lag_s", p.yaw_rate_lag_s, 0.0, 5.0);
  r.read("delay_s", p.delay_s, 0.0, 2.0);
  read_surface(r.section("surface"), p.surface);
}

void read_noise(const ConfigReader& r, RtkNoiseConfig& n) {
  r.read("sigma_h_correlated_m", n.sigma_h_correlated_m, 0.0, 100.0);
  r.read("sigma_h_white_m", n.sigma_h_white_m, 0.0, 100.0);
  r.read("sigma_v_m", n.sigma_v_m, 0.0, 100.0);
  r.read("correlation_s", n.correlation_s, 1e-3, 1000.0);
  r.read("heading_sigma_deg", n.heading_sigma_deg, 0.0, 90.0);
}

void read_rtk(const ConfigReader& r, RtkReceiverConfig& c, NmeaOptions& nmea) {
  r.read("rate_hz", c.rate_hz, 1.0, 20.0);
  r.read("latency_s", c.latency_s, 0.0, 0.99);
  read_noise(r.section("fixed"), c.fixed);
  read_noise(r.section("float"), c.floating);
  r.read("speed_sigma_mps", c.speed_sigma_mps, 0.0, 10.0);
  r.read("satellites", c.satellites, 0, 99);
  r.read("hdop", c.hdop, 0.0, 99.0);
  r.read("age_of_corrections_s", c.age_of_corrections_s, 0.0, 999.0);
  r.read("ground_height_m", c.ground_height_m, -1000.0, 10000.0);
  r.read("talker", nmea.talker);
  if (nmea.talker.size() != 2) r.fail("talker", "expected a two-letter talker ID such as GN or GP");
  r.read("geoid_separation_m", nmea.geoid_separation_m, -200.0, 200.0);
  r.read("station_id", nmea.station_id, 0, 1023);
}

void read_chassis(const ConfigReader& r, ChassisSimConfig& c) {
  r.read("command_timeout_s", c.command_timeout_s, 0.01, 10.0);
  r.read("system_state_hz", c.system_state_hz, 0.1, 1000.0);
  r.read("motion_state_hz", c.motion_state_hz, 0.1, 1000.0);
  r.read("odometry_hz", c.odometry_hz, 0.1, 1000.0);
  r.read("actuator_hz", c.actuator_hz, 0.0, 1000.0);
  r.read("battery_v", c.battery_v, 0.0, 100.0);
  r.read("sprocket_radius_m", c.sprocket_radius_m, 0.01, 1.0);
  r.read("gear_ratio", c.gear_ratio, 0.1, 1000.0);
}

void read_events(const ConfigReader& r, std::vector<SimEvent>& events) {
  int i = 0;
  for (const ConfigReader& e : r.children("events")) {
    const std::string key = "events[" + std::to_string(i++) + "]";
    SimEvent ev;
    const std::string kind = e.require<std::string>("kind");
    const auto k = event_kind_from_string(kind);
    if (!k) {
      e.fail("kind", "unknown event kind '" + kind + "' (rtk_float, rtk_no_fix, rtk_silence, "
                     "rtk_garbage, estop, chassis_link_loss)");
    }
    ev.kind = *k;
    ev.start_s = e.require<double>("at_s");
    if (!(ev.start_s >= 0.0)) e.fail("at_s", "must be >= 0");
    e.read("duration_s", ev.duration_s);
    if (!(ev.duration_s > 0.0)) e.fail("duration_s", "must be positive (omit it for 'forever')");
    events.push_back(ev);
  }
}

}  // namespace

void read_sim_config(const ConfigReader& r, SimConfig& c) {
  read_plant(r.section("plant"), c.plant);
  read_rtk(r.section("rtk"), c.rtk, c.nmea);
  read_chassis(r.section("chassis"), c.chassis);
  const ConfigReader s = r.section("start");
  s.read("x_m", c.start.x_m);
  s.read("y_m", c.start.y_m);
  double yaw_deg = common::rad_to_deg(c.start.yaw_rad);
  s.read("yaw_deg", yaw_deg, -360.0, 360.0);
  c.start.yaw_rad = common::wrap_angle(common::deg_to_rad(yaw_deg));
  read_events(r, c.events);
  r.read("can_endpoint", c.can_endpoint);
  if (c.can_endpoint.rfind("unix:", 0) != 0 || c.can_endpoint.size() <= 5) {
    r.fail("can_endpoint", "expected unix:PATH (the simulator listens there)");
  }
  r.read("pty_link_file", c.pty_link_file);
  r.read("lcm_url", c.lcm_url);
  r.read("truth_rate_hz", c.truth_rate_hz, 1.0, 1000.0);
  r.read("physics_step_s", c.physics_step_s, 1e-4, 0.02);
  r.read("duration_s", c.duration_s, 0.0, 1e7);
  r.read("utc_start_us", c.utc_start_us);
  r.read("seed", c.seed);
}

void apply_description(const description::Description& d, SimConfig& c) {
  c.datum = d.site.datum;
  c.plant.track_width_m = d.robot.track_width_m;
  c.plant.max_speed_mps = d.robot.max_speed_mps;
  c.rtk.primary_antenna_base_m = d.robot.primary_antenna_base_m;
  c.rtk.secondary_antenna_base_m = d.robot.secondary_antenna_base_m;
}

namespace {

void finish(SimConfig& c, const std::string& source) {
  c.plant.seed = c.seed;
  c.rtk.seed = c.seed + 1;
  try {
    validate(c.plant);
    validate(c.rtk);
    validate(c.chassis);
    common::validate_datum(c.datum);
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(source + ": " + e.what());
  }
}

}  // namespace

SimConfig load_sim_config(const ConfigReader& r) {
  SimConfig c;
  apply_description(description::Description{}, c);
  read_sim_config(r, c);
  finish(c, r.source());
  return c;
}

SimConfig load_sim_config(const description::ConfigFiles& files,
                          const std::vector<std::string>& overrides) {
  SimConfig c;
  description::load_config_files(files, overrides, c, apply_description, read_sim_config);
  finish(c, files.config.empty() ? "sim" : files.config);
  return c;
}

}  // namespace orchard::sim
