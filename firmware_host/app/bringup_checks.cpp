#include "firmware_host/app/bringup_checks.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "firmware_host/app/controller_config.hpp"

namespace orchard::firmware {

SecondsFn steady_seconds() {
  return [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  };
}

GnssReport listen_gnss(SerialPort& port, double seconds, const SafetyConfig& safety,
                       const SecondsFn& now) {
  GnssCheck check(safety);
  const double t0 = now();
  char buf[512];
  for (double t = t0; t - t0 < seconds; t = now()) {
    const std::size_t n = port.read(buf, sizeof(buf), 50);
    if (n > 0) check.feed(std::string_view(buf, n), now());
  }
  return check.report(t0, now());
}

CanReport listen_can(CanTransport& can, double seconds, const SafetyConfig& safety,
                     const SecondsFn& now) {
  CanCheck check(safety);
  const double t0 = now();
  for (double t = t0; t - t0 < seconds; t = now()) {
    if (const auto f = can.read(50)) check.add(*f, now());
  }
  return check.report(t0, now());
}

EstopReport sample_estop(EstopInput& estop, double seconds, double period_s, const SecondsFn& now) {
  EstopCheck check;
  const double t0 = now();
  for (double t = t0; t - t0 < seconds; t = now()) {
    check.add(estop.pressed_raw());
    std::this_thread::sleep_for(std::chrono::duration<double>(period_s));
  }
  if (check.report().samples == 0) check.add(estop.pressed_raw());
  return check.report();
}

namespace {

/// The options every check shares: the controller's config and descriptions, --set.
struct CommonArgs {
  std::string config_path;
  description::DescriptionFiles description;
  std::vector<std::string> overrides;
  double seconds = 10.0;
};

void add_common(CLI::App& app, CommonArgs& a, double default_seconds) {
  a.seconds = default_seconds;
  app.add_option("-c,--config", a.config_path, "controller YAML (config/controller.yaml)");
  app.add_option("--robot", a.description.robot, "robot description (config/robot.yaml)");
  app.add_option("--site", a.description.site, "site description (config/site.yaml)");
  app.add_option("--set", a.overrides, "override any key, as for the controller");
  app.add_option("--seconds", a.seconds, "how long to listen [s]")->check(CLI::Range(0.1, 3600.0));
}

int check_gnss(const AppConfig& cfg, double seconds) {
  SerialPort port(cfg.gnss);
  if (!port.is_open()) {
    std::fprintf(stderr, "check-gnss: %s: %s (listening anyway)\n", cfg.gnss.device.c_str(),
                 port.last_error().c_str());
  }
  std::printf("check-gnss: %s at %d baud for %.1f s\n", cfg.gnss.device.c_str(), cfg.gnss.baud, seconds);
  const GnssReport r = listen_gnss(port, seconds, cfg.controller.safety, steady_seconds());
  std::fputs(format_gnss_report(r).c_str(), stdout);
  return r.would_run ? 0 : 1;
}

int check_can(const AppConfig& cfg, double seconds) {
  auto can = open_can_endpoint(cfg.can_endpoint);
  std::printf("check-can: listening on %s for %.1f s (sending nothing)\n", can->describe().c_str(), seconds);
  const CanReport r = listen_can(*can, seconds, cfg.controller.safety, steady_seconds());
  std::fputs(format_can_report(r).c_str(), stdout);
  const CanCounters c = can->counters();
  std::printf("transport: %lld frames received, %lld rejected, %lld error frames, %lld bus-off, "
              "%lld sent\n", static_cast<long long>(c.frames_rx), static_cast<long long>(c.rx_rejected),
              static_cast<long long>(c.error_frames), static_cast<long long>(c.bus_off),
              static_cast<long long>(c.frames_tx));
  return r.feedback_ok ? 0 : 1;
}

int check_estop(const AppConfig& cfg, double seconds) {
  auto estop = open_estop(cfg.estop);
  const EstopReport r = sample_estop(*estop, seconds, 0.01, steady_seconds());
  std::fputs(format_estop_report(r, estop->describe()).c_str(), stdout);
  if (cfg.estop.chip == "none") std::printf("note: estop.chip is none (no line configured)\n");
  return r.last_pressed ? 1 : 0;
}

}  // namespace

std::optional<int> run_bringup_check(int argc, char** argv) {
  if (argc < 2) return std::nullopt;
  const std::string which = argv[1];
  if (which != "check-gnss" && which != "check-can" && which != "check-estop") return std::nullopt;
  CLI::App app{"orchard-controller " + which + ": a bring-up check (exit 0 ok, 1 not ok, 2 error)"};
  CommonArgs a;
  std::string device, can;
  int baud = 0;
  if (which == "check-gnss") {
    add_common(app, a, 10.0);
    app.add_option("--device", device, "receiver serial device (overrides gnss.device)");
    app.add_option("--baud", baud, "baud rate (overrides gnss.baud)");
  } else if (which == "check-can") {
    add_common(app, a, 5.0);
    app.add_option("--can", can, "CAN endpoint: can0 or unix:PATH (overrides robot.chassis.can_endpoint)");
  } else {
    add_common(app, a, 1.0);
  }
  app.name("orchard-controller " + which);
  try {
    app.parse(argc - 1, argv + 1);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (!device.empty()) a.overrides.push_back("gnss.device=" + device);
  if (baud > 0) a.overrides.push_back("gnss.baud=" + std::to_string(baud));
  if (!can.empty()) a.overrides.push_back("robot.chassis.can_endpoint=" + can);
  try {
    const AppConfig cfg = load_controller_config({a.config_path, a.description}, a.overrides);
    if (which == "check-gnss") return check_gnss(cfg, a.seconds);
    if (which == "check-can") return check_can(cfg, a.seconds);
    return check_estop(cfg, a.seconds);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orchard-controller %s: %s\n", which.c_str(), e.what());
    return 2;
  }
}

}  // namespace orchard::firmware
