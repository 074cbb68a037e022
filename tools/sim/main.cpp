// orchard-sim: the simulated robot. RTK NMEA on a pseudo-terminal, the AgileX chassis on a unix
// CAN endpoint, the true pose on SIM_TRUTH; faults scripted on the simulated time line. Runs on
// the wall clock, or with --lockstep on its own SIM_CLOCK as fast as the controller keeps up.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include "common/angles.hpp"
#include "common/atomic_file.hpp"
#include "common/clock.hpp"
#include "common/logging.hpp"
#include "tools/sim/nmea_capture.hpp"
#include "tools/sim/sim_io.hpp"
#include "tools/sim/sim_loop.hpp"
#include "tools/sim/sim_world.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

/// The command line: a config file and the flags that override it.
struct SimArgs {
  std::string config_path, can, pty_link, lcm_url, log_level = "info";
  orchard::description::DescriptionFiles description;
  std::vector<std::string> overrides, events;
  std::optional<double> duration, start_x, start_y, start_yaw;
  std::optional<int64_t> seed;
  bool lockstep = false;
  orchard::sim::LockstepSimConfig lockstep_cfg;
  std::string gnss_capture;        ///< replay this raw receiver capture instead of simulating
  double capture_speed = 1.0;      ///< x recorded pace
  double capture_wait_s = 0.0;     ///< pause before the first line (a reader opens the pty)
  double capture_hold_s = 0.5;     ///< keep the pty open this long after the last line
};

void add_options(CLI::App& app, SimArgs& a) {
  app.add_option("-c,--config", a.config_path, "simulator YAML (config/sim.yaml)")->check(CLI::ExistingFile);
  app.add_option("--robot", a.description.robot, "robot description (config/robot.yaml)")->check(CLI::ExistingFile);
  app.add_option("--site", a.description.site, "site description (config/site.yaml)")->check(CLI::ExistingFile);
  app.add_option("--set", a.overrides, "override any key: --set rtk.rate_hz=20, --set plant.surface.preset=concrete");
  // Shorthands for --set that the mission, the tests and run-table2.sh use.
  app.add_option("--can", a.can, "CAN endpoint to listen on, unix:PATH (= --set can_endpoint=...)");
  app.add_option("--pty-link", a.pty_link, "write the NMEA pty's slave path to this file (= --set pty_link_file=...)");
  app.add_option("--lcm-url", a.lcm_url, "LCM URL (= --set lcm_url=...)");
  app.add_option("--event", a.events, "scripted event KIND@START[+DURATION] (repeatable)");
  app.add_option("--duration", a.duration, "stop after this much simulated time [s] (= --set duration_s=...)");
  app.add_option("--start-x", a.start_x, "start x [m] (= --set start.x_m=...)");
  app.add_option("--start-y", a.start_y, "start y [m] (= --set start.y_m=...)");
  app.add_option("--start-yaw-deg", a.start_yaw, "start yaw, ENU [deg] (= --set start.yaw_deg=...)");
  app.add_option("--seed", a.seed, "random seed (= --set seed=...)");
  app.add_flag("--lockstep", a.lockstep,
               "lockstep simulated time: publish SIM_CLOCK and advance only when the controller "
               "(orchard-controller --sim-clock) acknowledged each tick; as fast as the CPU allows");
  app.add_option("--lockstep-period", a.lockstep_cfg.tick_period_s,
                 "simulated time per SIM_CLOCK tick, the controller's loop period [s]")
      ->check(CLI::Range(0.001, 0.1));
  app.add_option("--log-level", a.log_level, "trace..off");
  app.add_option("--gnss-capture", a.gnss_capture,
                 "replay a raw receiver capture (NMEA as recorded) through the pty at its recorded "
                 "pace (the sentences' UTC times), then exit; nothing else is simulated")
      ->check(CLI::ExistingFile);
  app.add_option("--capture-speed", a.capture_speed, "with --gnss-capture: x recorded pace")
      ->check(CLI::Range(0.01, 1000.0));
  app.add_option("--capture-wait", a.capture_wait_s,
                 "with --gnss-capture: wait this long before the first line [s]")
      ->check(CLI::Range(0.0, 600.0));
  app.add_option("--capture-hold", a.capture_hold_s,
                 "with --gnss-capture: keep the pty open this long after the last line, or until "
                 "SIGTERM, so the reader drains it and its device number is not given to another "
                 "pty while the reader may still re-open it [s]")
      ->check(CLI::Range(0.0, 3600.0));
}

/// config/sim.yaml with the command line's overrides applied; throws naming the bad value.
orchard::sim::SimConfig load_config(const SimArgs& a) {
  const auto number = [](double v) { return fmt::format("{:.17g}", v); };
  std::vector<std::string> overrides = a.overrides;
  if (!a.can.empty()) overrides.push_back("can_endpoint=" + a.can);
  if (!a.pty_link.empty()) overrides.push_back("pty_link_file=" + a.pty_link);
  if (!a.lcm_url.empty()) overrides.push_back("lcm_url=" + a.lcm_url);
  if (a.duration) overrides.push_back("duration_s=" + number(*a.duration));
  if (a.start_x) overrides.push_back("start.x_m=" + number(*a.start_x));
  if (a.start_y) overrides.push_back("start.y_m=" + number(*a.start_y));
  if (a.start_yaw) overrides.push_back("start.yaw_deg=" + number(*a.start_yaw));
  if (a.seed) overrides.push_back("seed=" + std::to_string(*a.seed));
  orchard::sim::SimConfig cfg = orchard::sim::load_sim_config({a.config_path, a.description}, overrides);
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

/// --gnss-capture: the capture's bytes through the pty at the recorded pace, nothing else.
int replay_capture(const SimArgs& a, const std::string& pty_link_file) {
  std::ifstream in(a.gnss_capture, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in && !in.eof()) throw std::runtime_error(a.gnss_capture + ": cannot read the GNSS capture");
  const std::vector<orchard::sim::CaptureLine> lines = orchard::sim::pace_capture(ss.str());
  if (lines.empty()) throw std::runtime_error(a.gnss_capture + ": the GNSS capture is empty");
  orchard::sim::PtyPort pty(1 << 20);  // a reader that pauses must not lose the capture
  std::printf("orchard-sim: replaying %s (%zu lines, %.1f s recorded, x%.2f) on %s\n",
              a.gnss_capture.c_str(), lines.size(), lines.back().due_s, a.capture_speed,
              pty.slave_path().c_str());
  std::fflush(stdout);
  if (!pty_link_file.empty()) orchard::common::write_file_atomically(pty_link_file, pty.slave_path() + "\n");
  using clock = std::chrono::steady_clock;
  const auto start = clock::now() + std::chrono::duration_cast<clock::duration>(
                                        std::chrono::duration<double>(a.capture_wait_s));
  std::size_t sent = 0, bytes = 0;
  for (const auto& line : lines) {
    std::this_thread::sleep_until(start + std::chrono::duration_cast<clock::duration>(
                                              std::chrono::duration<double>(line.due_s / a.capture_speed)));
    if (g_stop) break;
    bytes += pty.write(line.bytes);
    ++sent;
  }
  // Let the reader drain the pty. Until the pty closes its number cannot be given to another
  // pty, which a reader re-opening the device path would then read.
  const auto hold_until = clock::now() + std::chrono::duration_cast<clock::duration>(
                                             std::chrono::duration<double>(a.capture_hold_s));
  while (!g_stop && clock::now() < hold_until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  spdlog::info("replayed {} of {} lines, {} bytes ({} dropped unread)", sent, lines.size(), bytes,
               pty.bytes_dropped());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"orchard-sim: simulated tracked robot (RTK NMEA on a pty, AgileX CAN on unix:PATH, SIM_TRUTH on LCM)"};
  SimArgs args;
  add_options(app, args);
  CLI11_PARSE(app, argc, argv);
  orchard::common::setup_logging("orchard-sim", args.log_level);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);  // both modes below stop on them
  if (!args.gnss_capture.empty()) {
    try {
      return replay_capture(args, args.pty_link);
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
      return 1;
    }
  }
  orchard::sim::SimConfig cfg;
  try {
    cfg = load_config(args);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  try {
    return run(cfg, args);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
