// Compute time of one controller cycle per mode (the paper's pure pursuit on the raw fix, pure
// pursuit on the estimator, the lateral LQR on the estimator): a robot driving a 10-row field
// path at 1 m/s, RTK at 20 Hz arriving 30 ms after its epoch (so the estimator re-propagates
// its history), odometry every cycle. Prints p50 / p99 / max per mode.
//   firmware_mode_bench [--cycles N] [--rate HZ]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "firmware_host/core/controller.hpp"
#include "firmware_host/rt/bench/field_path.hpp"

namespace {

using namespace orchard;

using firmware::bench::field_path;

struct Figures {
  double p50_us, p99_us, max_us;
};

Figures run(const firmware::ControllerConfig& base, int cycles, double rate_hz,
            const common::Path& path) {
  firmware::ControllerConfig cfg = base;
  cfg.lqr.period_s = 1.0 / rate_hz;
  firmware::Controller c(cfg);
  firmware::ControllerInputs in;
  in.dt_s = 1.0 / rate_hz;
  in.gnss_quality = 4;
  in.gnss_gst_valid = true;
  in.gnss_std_east_m = in.gnss_std_north_m = 0.01;
  in.path = {&path, 1, true};
  const auto period_ns = static_cast<int64_t>(1e9 / rate_hz);
  const int64_t epoch_ns = 50'000'000, latency_ns = 30'000'000, utc0_us = 1'765'540'800'000'000;
  int64_t t = 1'000'000'000, next_epoch = t;
  double x = 0.0, y = 0.0, yaw = 0.0;
  int following = 0;
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(cycles));
  for (int i = 0; i < cycles; ++i) {
    t += period_ns;
    in.now_ns = t;
    if (t >= next_epoch + latency_ns) {  // the epoch's fix arrives now
      in.gnss_position_time_ns = in.gnss_heading_time_ns = t;
      in.gnss_epoch_utime_us = utc0_us + (next_epoch - 1'000'000'000) / 1000;
      in.antenna_east_m = x - 0.5 * std::cos(yaw);
      in.antenna_north_m = y - 0.5 * std::sin(yaw);
      in.heading_true_deg = 90.0 - yaw * 180.0 / M_PI;
      next_epoch += epoch_ns;
    }
    in.chassis_time_ns = in.chassis_motion_time_ns = t;
    const auto t0 = std::chrono::steady_clock::now();
    const firmware::ControllerOutput out = c.step(in);
    const auto t1 = std::chrono::steady_clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    following += out.state == firmware::ControllerState::kFollowing;
    // START once localised; a fault (none expected) is reset and started again.
    in.request = firmware::Request::kNone;
    if (out.state == firmware::ControllerState::kFault) {
      in.request = firmware::Request::kResetFault;
    } else if (out.state != firmware::ControllerState::kFollowing && i > 20) {
      in.request = firmware::Request::kStart;
    }
    // The robot moves by the command (unicycle).
    yaw += out.omega_radps * in.dt_s;
    x += out.v_mps * in.dt_s * std::cos(yaw);
    y += out.v_mps * in.dt_s * std::sin(yaw);
    in.chassis_v_mps = out.v_mps;
    in.chassis_omega_radps = out.omega_radps;
  }
  if (following < cycles * 9 / 10) {
    std::fprintf(stderr, "only %d of %d cycles following (%s)\n", following, cycles,
                 firmware::to_string(c.fault()));
  }
  std::sort(us.begin(), us.end());
  const auto at = [&](double q) { return us[static_cast<std::size_t>(q * (us.size() - 1))]; };
  return {at(0.5), at(0.99), us.back()};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"firmware_mode_bench: controller cycle compute time per tracking mode"};
  int cycles = 200000;
  double rate_hz = 50.0;
  app.add_option("--cycles", cycles, "cycles per mode")->check(CLI::Range(1000, 100000000));
  app.add_option("--rate", rate_hz, "control rate [Hz]")->check(CLI::Range(10.0, 500.0));
  CLI11_PARSE(app, argc, argv);
  const common::Path path = field_path();
  firmware::ControllerConfig lqr;  // the default
  firmware::ControllerConfig pp_est = lqr;
  pp_est.law = firmware::TrackingLaw::kPurePursuit;
  struct Mode {
    const char* name;
    firmware::ControllerConfig cfg;
  };
  const Mode modes[] = {{"paper: pure pursuit, raw fix", firmware::paper_controller_config()},
                        {"pure pursuit + estimator", pp_est},
                        {"lqr + estimator (default)", lqr}};
  std::printf("controller cycle at %.0f Hz, %d cycles per mode, RTK 20 Hz with 30 ms latency\n",
              rate_hz, cycles);
  for (const Mode& m : modes) {
    const Figures f = run(m.cfg, cycles, rate_hz, path);
    std::printf("  %-32s p50 %6.2f us  p99 %6.2f us  max %7.2f us\n", m.name, f.p50_us, f.p99_us,
                f.max_us);
  }
  return 0;
}
