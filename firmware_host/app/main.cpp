// orchard-controller: the hard loop that follows a PATH on RTK-GNSS and drives the chassis.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <csignal>
#include <thread>

#ifdef ORCHARD_HAVE_SYSTEMD
#include <systemd/sd-daemon.h>
#endif

#include "common/logging.hpp"
#include "description/cli.hpp"
#include "firmware_host/app/bringup_checks.hpp"
#include "firmware_host/app/controller_config.hpp"
#include "firmware_host/app/io_threads.hpp"
#include "firmware_host/app/lcm_bridge.hpp"
#include "firmware_host/app/sim_clock_link.hpp"
#include "firmware_host/rt/rt_setup.hpp"

using namespace orchard::firmware;

namespace {

void notify(const char* state) {
#ifdef ORCHARD_HAVE_SYSTEMD
  sd_notify(0, state);
#else
  (void)state;
#endif
}

void log_setup(const RtSetupResult& r) {
  if (r.ok) spdlog::info("{}", r.message);
  else spdlog::warn("{}", r.message);
}

/// How the controller keeps time: the monotonic clock (the robot, the default), or the
/// simulator's SIM_CLOCK in lockstep (`--sim-clock`, simulation on one host only).
struct ClockOptions {
  bool sim_clock = false;
  LockstepConfig lockstep;
};

/// `--insecure`: accept unsigned commands (bench and simulation only; never in the units).
struct SecurityOptions {
  bool insecure = false;
};

/// Blocks until SIGINT/SIGTERM or the loop's end (a stalled clock), sending the systemd
/// watchdog while the loop makes progress.
void wait_for_signal(const ControlLoop& loop) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  uint64_t watchdog_us = 0;
#ifdef ORCHARD_HAVE_SYSTEMD
  if (sd_watchdog_enabled(0, &watchdog_us) <= 0) watchdog_us = 0;
#endif
  int64_t last_cycles = -1;
  auto last_kick = std::chrono::steady_clock::now();
  const timespec tick{0, 100'000'000};
  while (true) {
    const int sig = sigtimedwait(&set, nullptr, &tick);
    if (sig == SIGINT || sig == SIGTERM) {
      spdlog::info("signal {}: stopping (commanding zero)", sig);
      return;
    }
    if (loop.ended()) return;
    // Kick at half the watchdog period, and only while the loop is making progress.
    const auto now = std::chrono::steady_clock::now();
    if (watchdog_us > 0 && loop.cycles() != last_cycles &&
        now - last_kick >= std::chrono::microseconds(watchdog_us / 2)) {
      last_cycles = loop.cycles();
      last_kick = now;
      notify("WATCHDOG=1");
    }
  }
}

/// SCHED_FIFO priority of the GNSS and CAN input threads: 10 below the loop's (at least 1).
int input_thread_priority(int loop_priority) { return std::max(1, loop_priority - 10); }

/// Signals go to sigtimedwait in main only: block them before any thread starts.
void block_stop_signals() {
  sigset_t sigs;
  sigemptyset(&sigs);
  sigaddset(&sigs, SIGINT);
  sigaddset(&sigs, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &sigs, nullptr);
}

/// The LCM bridge's settings from the config, and its signing key (or why it has none, then it
/// refuses every command and says so in the status).
BridgeConfig make_bridge_config(const AppConfig& cfg, const SecurityOptions& security,
                                const orchard::common::Clock& wall, LockstepClock* mono) {
  BridgeConfig b;
  b.status_rate_hz = cfg.status_rate_hz;
  b.path_limits = cfg.path_limits;
  b.wall = &wall;
  b.mono = mono;
  b.resend_after_s = cfg.path_resend_after_s;
  b.stall_timeout_s = cfg.path_stall_timeout_s;
  b.commander_timeout_s = cfg.commander_timeout_s;
  b.datum = cfg.datum;
  b.security.insecure = security.insecure;
  b.security.verifier.window_s = cfg.signature_window_s;
  if (security.insecure) {
    spdlog::warn("*** --insecure: PATH, PATH_CHUNK and CONTROL_REQUEST are NOT authenticated; "
                 "any process on the LCM group can drive this robot. Bench/simulation only. ***");
    return b;
  }
  orchard::lcm_adapt::KeyLoad key = orchard::lcm_adapt::load_key_file(cfg.key_file);
  if (key.ok()) {
    b.security.key = key.key;
    spdlog::info("signatures: verifying with {} (window {} s)", cfg.key_file,
                 cfg.signature_window_s);
  } else {
    b.security.key_error = key.error;
    spdlog::error("signatures: {}: refusing every PATH, PATH_CHUNK and CONTROL_REQUEST "
                  "(status auth_mode says why); provision the key (docs/operations.md)",
                  key.error);
  }
  return b;
}

/// The exit code once the loop has stopped: 4 when it stopped because the clock stalled.
int report_stop(const ControlLoop& loop, const ClockOptions& clock_opt) {
  const auto s = loop.status().read();
  spdlog::info("stopped after {} cycles ({} overruns)", loop.cycles(), s ? s->stats.overruns : 0);
  if (s && s->fault == FaultReason::kClockStalled) {
    spdlog::error("fault: clock stalled (no SIM_CLOCK tick for {} s): stopped",
                  clock_opt.lockstep.stall_timeout_s);
    return 4;
  }
  return 0;
}

/// Opens the devices, starts the threads, waits for a signal, stops in order.
int run(const AppConfig& cfg, const ClockOptions& clock_opt, const SecurityOptions& security) {
  block_stop_signals();
  if (cfg.loop.lock_memory) log_setup(lock_memory());

  try {
    auto can = open_can_endpoint(cfg.can_endpoint);
    auto protocol = make_chassis_protocol(cfg.chassis_protocol);
    auto estop = open_estop(cfg.estop);
    if (cfg.estop.chip == "none") spdlog::warn("e-stop: none configured (simulation/bench only)");
    lcm::LCM lcm(cfg.lcm_url);
    if (!lcm.good()) throw std::runtime_error("LCM: cannot open '" + cfg.lcm_url + "'");
    orchard::common::WallClock real_wall;
    std::unique_ptr<LockstepClock> sim_clock;
    if (clock_opt.sim_clock) sim_clock = std::make_unique<LockstepClock>(clock_opt.lockstep);
    const orchard::common::Clock& wall = sim_clock ? static_cast<const orchard::common::Clock&>(*sim_clock) : real_wall;
    ControlLoop loop(cfg.loop, cfg.controller, *can, *protocol, *estop, wall, sim_clock.get());
    GnssReader gnss(cfg.gnss, cfg.datum, loop.gnss(), sim_clock.get(), cfg.geoid_separation_m);
    if (!gnss.port().is_open()) {
      spdlog::warn("GNSS {}: {} (retrying)", cfg.gnss.device, gnss.port().last_error());
    }
    ChassisReceiver chassis(*can, *protocol, loop.chassis(), sim_clock.get());
    std::unique_ptr<SimClockLink> clock_link;
    if (sim_clock) {
      clock_link = std::make_unique<SimClockLink>(cfg.lcm_url, *sim_clock, [&] { return can->counters().frames_tx; });
      clock_link->start();
      spdlog::warn("clock: the simulator's SIM_CLOCK in lockstep (simulation only; stall timeout {} s)",
                   clock_opt.lockstep.stall_timeout_s);
    }
    LcmBridge bridge(lcm, loop, make_bridge_config(cfg, security, wall, sim_clock.get()),
                     [&] {
                       return StatusCounters{gnss.sentences_ok(), gnss.sentences_bad(),
                                             can->counters()};
                     },
                     [](const std::string& line) { spdlog::info("{}", line); });

    std::atomic<bool> stop_loop{false}, stop_io{false};
    std::thread rt([&] {
      log_setup(set_fifo_priority(cfg.loop.rt_priority));
      log_setup(set_cpu_affinity(cfg.loop.cpu));
      prefault_stack();
      loop.run(stop_loop);
    });
    // The input threads feed the loop's freshness checks: where the loop runs SCHED_FIFO they
    // run SCHED_FIFO just below it, or ordinary load could starve them while the loop runs on,
    // and the loop would fault (chassis feedback lost, CAN write failed) on data that did arrive.
    const int io_priority = input_thread_priority(cfg.loop.rt_priority);
    std::thread gnss_thread([&] {
      log_setup(set_fifo_priority(io_priority));
      gnss.run(stop_io);
    });
    std::thread can_thread([&] {
      log_setup(set_fifo_priority(io_priority));
      chassis.run(stop_io);
    });
    std::thread lcm_thread([&] { bridge.run(stop_io); });
    spdlog::info("running at {} Hz: GNSS {} @ {} baud, CAN {}, e-stop {}, LCM {}", cfg.loop.rate_hz,
                 cfg.gnss.device, cfg.gnss.baud, can->describe(), estop->describe(), cfg.lcm_url);
    notify("READY=1");

    wait_for_signal(loop);
    notify("STOPPING=1");
    stop_loop = true;
    rt.join();  // the loop commands zero until the chassis reports stopped (at most 1 s)
    stop_io = true;
    gnss_thread.join();
    can_thread.join();
    lcm_thread.join();
    if (clock_link) clock_link->stop();
    return report_stop(loop, clock_opt);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}

/// What the command line says besides the config overrides.
struct CliOptions {
  std::string config_path;
  orchard::description::DescriptionFiles description;
  std::vector<std::string> overrides;  ///< --set and its shorthands, in order
  bool check_only = false;
  ClockOptions clock;
  SecurityOptions security;
};

void add_options(CLI::App& cli, CliOptions& o) {
  using orchard::description::add_set_alias;
  cli.add_option("-c,--config", o.config_path, "YAML config (see config/controller.yaml)");
  cli.add_option("--robot", o.description.robot,
                 "robot description (config/robot.yaml; installed /etc/orchard/robot.yaml)");
  cli.add_option("--site", o.description.site,
                 "site description (config/site.yaml; installed /etc/orchard/site.yaml)");
  orchard::description::add_set_option(
      cli, o.overrides, "--set safety.allow_rtk_float=true, --set robot.limits.max_speed_mps=1");
  add_set_alias(cli, o.overrides, "--lcm-url", "lcm.url", "LCM URL");
  add_set_alias(cli, o.overrides, "--gnss-device", "gnss.device", "NMEA serial device");
  add_set_alias(cli, o.overrides, "--can,--can-endpoint", "robot.chassis.can_endpoint",
                "CAN endpoint: can0 or unix:PATH");
  add_set_alias(cli, o.overrides, "--rate", "loop.rate_hz", "control rate [Hz]");
  add_set_alias(cli, o.overrides, "--log-level", "log_level", "trace, debug, info, warn, error");
  add_set_alias(cli, o.overrides, "--key", "security.key_file",
                "LCM signing key file, mode 0600 (default /etc/orchard/lcm.key)");
  cli.add_flag("--insecure", o.security.insecure,
               "accept unsigned PATH/PATH_CHUNK/CONTROL_REQUEST: anyone on the LCM group can "
               "then drive the robot. Bench and simulation only; never in the systemd units.");
  cli.add_flag("--check-config", o.check_only, "validate the configuration and exit");
  cli.add_flag("--sim-clock", o.clock.sim_clock,
               "simulation only: run on the simulator's SIM_CLOCK in lockstep (orchard-sim "
               "--lockstep) instead of the monotonic clock; refused unless the LCM URL keeps "
               "traffic on this host (ttl=0 or memq://). Never used on the robot.");
  cli.add_option("--clock-stall-timeout", o.clock.lockstep.stall_timeout_s,
                 "with --sim-clock: fault 'clock stalled' and stop after this long without a "
                 "tick (wall) [s]")
      ->check(CLI::Range(0.1, 60.0));
}

/// --check-config: the configuration loaded; says whether the key would let commands in.
int check_config(const AppConfig& cfg, const SecurityOptions& security) {
  if (!security.insecure) {
    const auto key = orchard::lcm_adapt::load_key_file(cfg.key_file);
    if (!key.ok()) spdlog::warn("{}: the controller would refuse every command", key.error);
  }
  spdlog::info("configuration OK");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (const auto rc = run_bringup_check(argc, argv)) return *rc;  // check-gnss/-can/-estop
  CLI::App cli{"orchard-controller: pure pursuit on RTK-GNSS, AgileX chassis over CAN, LCM telemetry"};
  CliOptions o;
  add_options(cli, o);
  CLI11_PARSE(cli, argc, argv);
  AppConfig cfg;
  try {
    cfg = load_controller_config({o.config_path, o.description}, o.overrides);
    orchard::common::setup_logging("orchard-controller", cfg.log_level);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orchard-controller: configuration error: %s\n", e.what());
    return 2;
  }
  if (o.clock.sim_clock) {
    if (const auto why = sim_clock_refusal(cfg.lcm_url)) {
      std::fprintf(stderr, "orchard-controller: --sim-clock refused: %s\n", why->c_str());
      return 2;
    }
  }
  if (o.check_only) return check_config(cfg, o.security);
  return run(cfg, o.clock, o.security);
}
