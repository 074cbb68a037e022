// orchard-sim: the simulated robot. RTK NMEA on a pseudo-terminal, the AgileX chassis on a unix
// CAN endpoint, the true pose on SIM_TRUTH; faults scripted on the simulated time line.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>
#include <orchard/robot_pose_t.hpp>
#include <orchard_lcm/channels.hpp>
#include <spdlog/spdlog.h>

#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "common/clock.hpp"
#include "common/atomic_file.hpp"
#include "common/logging.hpp"
#include "tools/sim/sim_io.hpp"
#include "tools/sim/sim_world.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

orchard::robot_pose_t truth_message(const orchard::sim::PlantState& s, int64_t utime) {
  orchard::robot_pose_t m{};
  m.utime = utime;
  m.x_m = s.pose.x_m;
  m.y_m = s.pose.y_m;
  m.yaw_rad = s.pose.yaw_rad;
  m.v_mps = s.v_mps;
  m.omega_radps = s.omega_radps;
  m.source = orchard::robot_pose_t::SOURCE_SIM_TRUTH;
  return m;
}

void sleep_until(int64_t deadline_ns) {
  timespec ts{static_cast<time_t>(deadline_ns / 1'000'000'000), static_cast<long>(deadline_ns % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR && !g_stop) {
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"orchard-sim: simulated tracked robot (RTK NMEA on a pty, AgileX CAN on unix:PATH, SIM_TRUTH on LCM)"};
  std::string config_path, can, pty_link, lcm_url, surface, log_level = "info";
  std::vector<std::string> events;
  double rtk_rate = 0.0, duration = -1.0;
  std::optional<double> start_x, start_y, start_yaw;
  int64_t seed = -1;
  app.add_option("-c,--config", config_path, "simulator YAML (config/sim.yaml)")->check(CLI::ExistingFile);
  app.add_option("--can", can, "CAN endpoint to listen on, unix:PATH");
  app.add_option("--pty-link", pty_link, "write the NMEA pty's slave path to this file");
  app.add_option("--lcm-url", lcm_url, "LCM URL");
  app.add_option("--rtk-rate", rtk_rate, "NMEA output rate [Hz], 1..20")->check(CLI::Range(1.0, 20.0));
  app.add_option("--surface", surface, "ideal | concrete | grass | loose_soil");
  app.add_option("--event", events, "scripted event KIND@START[+DURATION] (repeatable)");
  app.add_option("--duration", duration, "stop after this much simulated time [s]");
  app.add_option("--start-x", start_x, "start x [m]");
  app.add_option("--start-y", start_y, "start y [m]");
  app.add_option("--start-yaw-deg", start_yaw, "start yaw, ENU [deg]");
  app.add_option("--seed", seed, "random seed");
  app.add_option("--log-level", log_level, "trace..off");
  CLI11_PARSE(app, argc, argv);
  orchard::common::setup_logging("orchard-sim", log_level);

  orchard::sim::SimConfig cfg;
  try {
    const auto reader = config_path.empty()
                            ? orchard::common::ConfigReader::from_string("{}", "<defaults>")
                            : orchard::common::ConfigReader::from_file(config_path);
    cfg = orchard::sim::load_sim_config(reader);
    reader.reject_unknown_keys();
    if (!can.empty()) cfg.can_endpoint = can;
    if (!pty_link.empty()) cfg.pty_link_file = pty_link;
    if (!lcm_url.empty()) cfg.lcm_url = lcm_url;
    if (rtk_rate > 0.0) cfg.rtk.rate_hz = rtk_rate;
    if (!surface.empty()) cfg.plant.surface = orchard::sim::surface_preset(surface);
    if (duration >= 0.0) cfg.duration_s = duration;
    if (start_x) cfg.start.x_m = *start_x;
    if (start_y) cfg.start.y_m = *start_y;
    if (start_yaw) cfg.start.yaw_rad = orchard::common::wrap_angle(orchard::common::deg_to_rad(*start_yaw));
    if (seed >= 0) {
      cfg.plant.seed = static_cast<uint64_t>(seed);
      cfg.rtk.seed = static_cast<uint64_t>(seed) + 1;
      cfg.seed = static_cast<uint64_t>(seed);
    }
    for (const auto& e : events) cfg.events.push_back(orchard::sim::parse_event(e));
    if (cfg.utc_start_us == 0) cfg.utc_start_us = orchard::common::WallClock().now_ns() / 1000;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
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

    const orchard::common::SteadyClock steady;
    const orchard::common::WallClock wall;
    const auto period_ns = static_cast<int64_t>(cfg.physics_step_s * 1e9);
    const int64_t t0_ns = steady.now_ns();
    int64_t deadline = t0_ns, steps = 0;
    double next_truth_s = 0.0, next_status_s = 5.0;
    bool was_lost = false;
    double max_late_s = 0.0;
    int64_t late_loops = 0;
    while (!g_stop && (cfg.duration_s <= 0.0 || world.t_s() < cfg.duration_s)) {
      deadline += period_ns;
      sleep_until(deadline);
      bus.poll([&](const can_frame& f) { world.receive(f); });
      // Real time: catch up if we overslept, at most 50 steps at once.
      const double target_s = static_cast<double>(steady.now_ns() - t0_ns) * 1e-9;
      const double late_s = target_s - world.t_s();
      if (late_s > 0.05) {  // starved of CPU: NMEA and feedback leave late (as logged)
        ++late_loops;
        if (late_s > max_late_s + 0.05) spdlog::warn("simulation {:.0f} ms behind real time at t={:.2f}s", late_s * 1e3, world.t_s());
      }
      max_late_s = std::max(max_late_s, late_s);
      for (int i = 0; i < 50 && world.t_s() + 0.5 * cfg.physics_step_s < target_s; ++i, ++steps) {
        const orchard::sim::StepOutput out = world.step(cfg.physics_step_s);
        pty.write(out.serial_bytes);
        for (const can_frame& f : out.can_frames) bus.send(f);
      }
      if (world.link_lost() && !was_lost) spdlog::warn("chassis link lost at {:.2f} s", world.t_s());
      was_lost = world.link_lost();
      if (world.t_s() >= next_truth_s) {
        next_truth_s += 1.0 / cfg.truth_rate_hz;
        const auto msg = truth_message(world.truth(), wall.now_ns() / 1000);
        lcm.publish(orchard::channels::kSimTruth, &msg);
      }
      if (world.t_s() >= next_status_s) {
        next_status_s += 5.0;
        const auto& s = world.truth();
        spdlog::info("t={:.1f}s pose=({:.2f}, {:.2f}, {:.1f} deg) v={:.2f} can_mode={} estop={} "
                     "fix={} can rx/tx={}/{} accepts={} pty dropped={}",
                     s.t_s, s.pose.x_m, s.pose.y_m, orchard::common::rad_to_deg(s.pose.yaw_rad),
                     s.v_mps, world.chassis().can_mode(), world.estop_pressed(),
                     static_cast<int>(world.fix_mode()), bus.frames_rx(), bus.frames_tx(),
                     bus.accepts(), pty.bytes_dropped());
      }
    }
    spdlog::info("stopped at t={:.1f}s after {} steps; {} loops over 50 ms late (worst {:.0f} ms)",
                 world.t_s(), steps, late_loops, max_late_s * 1e3);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
