// orchard-sim: the simulated robot. RTK NMEA on a pseudo-terminal, the AgileX chassis on a unix
// CAN endpoint, the true pose on SIM_TRUTH; faults scripted on the simulated time line. Runs on
// the wall clock, or with --lockstep on its own SIM_CLOCK as fast as the controller keeps up.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>
#include <spdlog/spdlog.h>

#include <csignal>
#include <cstdio>
#include <optional>

#include "common/angles.hpp"
#include "common/atomic_file.hpp"
#include "common/clock.hpp"
#include "common/logging.hpp"
#include "tools/sim/sim_io.hpp"
#include "tools/sim/sim_loop.hpp"
#include "tools/sim/sim_world.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

/// The command line: a config file and the flags that override it.
struct SimArgs {
  std::string config_path, can, pty_link, lcm_url, surface, log_level = "info";
  std::vector<std::string> events;
  double rtk_rate = 0.0, duration = -1.0;
  std::optional<double> start_x, start_y, start_yaw;
  int64_t seed = -1;
  bool lockstep = false;
  orchard::sim::LockstepSimConfig lockstep_cfg;
};

void add_options(CLI::App& app, SimArgs& a) {
  app.add_option("-c,--config", a.config_path, "simulator YAML (config/sim.yaml)")->check(CLI::ExistingFile);
  app.add_option("--can", a.can, "CAN endpoint to listen on, unix:PATH");
  app.add_option("--pty-link", a.pty_link, "write the NMEA pty's slave path to this file");
  app.add_option("--lcm-url", a.lcm_url, "LCM URL");
  app.add_option("--rtk-rate", a.rtk_rate, "NMEA output rate [Hz], 1..20")->check(CLI::Range(1.0, 20.0));
  app.add_option("--surface", a.surface, "ideal | concrete | grass | loose_soil");
  app.add_option("--event", a.events, "scripted event KIND@START[+DURATION] (repeatable)");
  app.add_option("--duration", a.duration, "stop after this much simulated time [s]");
  app.add_option("--start-x", a.start_x, "start x [m]");
  app.add_option("--start-y", a.start_y, "start y [m]");
  app.add_option("--start-yaw-deg", a.start_yaw, "start yaw, ENU [deg]");
  app.add_option("--seed", a.seed, "random seed");
  app.add_flag("--lockstep", a.lockstep,
               "lockstep simulated time: publish SIM_CLOCK and advance only when the controller "
               "(orchard-controller --sim-clock) acknowledged each tick; as fast as the CPU allows");
  app.add_option("--lockstep-period", a.lockstep_cfg.tick_period_s,
                 "simulated time per SIM_CLOCK tick, the controller's loop period [s]")
      ->check(CLI::Range(0.001, 0.1));
  app.add_option("--log-level", a.log_level, "trace..off");
}

/// config/sim.yaml with the command line's overrides applied; throws naming the bad value.
orchard::sim::SimConfig load_config(const SimArgs& a) {
  const auto reader = a.config_path.empty()
                          ? orchard::common::ConfigReader::from_string("{}", "<defaults>")
                          : orchard::common::ConfigReader::from_file(a.config_path);
  orchard::sim::SimConfig cfg = orchard::sim::load_sim_config(reader);
  reader.reject_unknown_keys();
  if (!a.can.empty()) cfg.can_endpoint = a.can;
  if (!a.pty_link.empty()) cfg.pty_link_file = a.pty_link;
  if (!a.lcm_url.empty()) cfg.lcm_url = a.lcm_url;
  if (a.rtk_rate > 0.0) cfg.rtk.rate_hz = a.rtk_rate;
  if (!a.surface.empty()) cfg.plant.surface = orchard::sim::surface_preset(a.surface);
  if (a.duration >= 0.0) cfg.duration_s = a.duration;
  if (a.start_x) cfg.start.x_m = *a.start_x;
  if (a.start_y) cfg.start.y_m = *a.start_y;
  if (a.start_yaw) cfg.start.yaw_rad = orchard::common::wrap_angle(orchard::common::deg_to_rad(*a.start_yaw));
  if (a.seed >= 0) {
    cfg.plant.seed = static_cast<uint64_t>(a.seed);
    cfg.rtk.seed = static_cast<uint64_t>(a.seed) + 1;
    cfg.seed = static_cast<uint64_t>(a.seed);
  }
  for (const auto& e : a.events) cfg.events.push_back(orchard::sim::parse_event(e));
  if (cfg.utc_start_us == 0) cfg.utc_start_us = orchard::common::WallClock().now_ns() / 1000;
  return cfg;
}

/// Opens LCM, the CAN endpoint and the pty, then runs the chosen time loop.
int run(const orchard::sim::SimConfig& cfg, const SimArgs& a) {
  lcm::LCM lcm(cfg.lcm_url);
  if (!lcm.good()) throw std::runtime_error("LCM init failed for " + cfg.lcm_url);
  orchard::sim::SimWorld world(cfg);
  orchard::sim::CanBusServer bus(cfg.can_endpoint);
  orchard::sim::PtyPort pty;
  std::printf("orchard-sim: NMEA on %s, CAN on %s\n", pty.slave_path().c_str(), cfg.can_endpoint.c_str());
  std::fflush(stdout);
  if (!cfg.pty_link_file.empty()) orchard::common::write_file_atomically(cfg.pty_link_file, pty.slave_path() + "\n");
  for (const auto& e : cfg.events) {
    spdlog::info("event {} at {:.1f} s for {:.1f} s", orchard::sim::to_string(e.kind), e.start_s, e.duration_s);
  }
  orchard::sim::SimPorts io{lcm, world, bus, pty};
  if (a.lockstep) {
    spdlog::info("lockstep simulated time: SIM_CLOCK every {} s, waiting for orchard-controller --sim-clock",
                 a.lockstep_cfg.tick_period_s);
    const auto st = orchard::sim::run_lockstep(cfg, a.lockstep_cfg, io, g_stop);
    spdlog::info("stopped at t={:.1f}s after {} steps, {} ticks in {:.1f} s wall ({:.1f}x real time); "
                 "{} ticks re-sent, {} with late CAN frames",
                 world.t_s(), st.steps, st.ticks, st.wall_s, st.wall_s > 0 ? world.t_s() / st.wall_s : 0.0,
                 st.resends, st.frames_late);
  } else {
    const auto st = orchard::sim::run_realtime(cfg, io, g_stop);
    spdlog::info("stopped at t={:.1f}s after {} steps; {} loops over 50 ms late (worst {:.0f} ms)",
                 world.t_s(), st.steps, st.late_loops, st.max_late_s * 1e3);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"orchard-sim: simulated tracked robot (RTK NMEA on a pty, AgileX CAN on unix:PATH, SIM_TRUTH on LCM)"};
  SimArgs args;
  add_options(app, args);
  CLI11_PARSE(app, argc, argv);
  orchard::common::setup_logging("orchard-sim", args.log_level);
  orchard::sim::SimConfig cfg;
  try {
    cfg = load_config(args);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    return run(cfg, args);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
