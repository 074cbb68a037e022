// Whole-loop timing: runs the real ControlLoop at a fixed rate against a socketpair bus and
// prints wake-up jitter and compute time (p50/p99/max), beside a baseline loop that sleeps a
// relative period (std::this_thread::sleep_for) instead of absolute deadlines. Optionally
// loads the other core with `stress-ng --cpu 1`.
#include <CLI/CLI.hpp>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "common/clock.hpp"
#include "firmware_host/rt/control_loop.hpp"
#include "firmware_host/rt/rt_setup.hpp"

extern char** environ;
using namespace orchard::firmware;

namespace {

orchard::common::Path straight_path() {
  std::vector<Eigen::Vector2d> pts;
  for (double x = 0.0; x <= 2000.0; x += 0.05) pts.emplace_back(x, 0.0);
  return orchard::common::Path::from_points(pts, 1.0);
}

void print(const char* name, double rate, const LatencyHistogram& j, const LatencyHistogram& c,
           int64_t overruns) {
  std::printf("%-34s rate %5.0f Hz  cycles %7lld  jitter p50 %6.1f p99 %7.1f max %8.1f us  "
              "compute p50 %5.1f p99 %6.1f max %7.1f us  overruns %lld\n",
              name, rate, static_cast<long long>(j.count()), j.percentile_us(0.5),
              j.percentile_us(0.99), j.max_us(), c.percentile_us(0.5), c.percentile_us(0.99),
              c.max_us(), static_cast<long long>(overruns));
}

/// Ours: ControlLoop::run (absolute deadlines), following a path with fresh inputs.
void run_ours(double rate, double seconds, int priority, int cpu) {
  int sv[2];
  ::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK, 0, sv);
  FdCanTransport can(sv[0], "pair");
  AgilexChassis protocol;
  NoEstop estop;
  orchard::common::WallClock wall;
  LoopConfig lc;
  lc.rate_hz = rate;
  ControlLoop loop(lc, ControllerConfig{}, can, protocol, estop, wall);
  loop.paths().back().path = straight_path();
  loop.paths().back().path_id = 1;
  loop.paths().back().valid = loop.paths().back().present = true;
  loop.paths().publish();
  loop.requests().try_push({Request::kStart, 1});
  std::atomic<bool> stop{false}, done{false};
  std::thread feeder([&] {  // GNSS, chassis and a drained bus, like the real threads
    orchard::common::SteadyClock clock;
    can_frame f{};
    double x = 0.0;
    while (!done) {
      const int64_t now = clock.now_ns();
      GnssFix g;
      g.seq = now;
      g.position_time_ns = g.heading_time_ns = now;
      g.position_valid = g.heading_valid = true;
      g.quality = 4;
      g.east_m = x;
      g.heading_true_deg = 90.0;
      loop.gnss().write(g);
      ChassisFeedback fb;
      fb.system_time_ns = fb.motion_time_ns = now;
      loop.chassis().write(fb);
      while (::recv(sv[1], &f, sizeof(f), 0) > 0) x += 0.01 / 1.0;
      while (loop.telemetry().try_pop()) {
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  std::thread rt([&] {
    set_fifo_priority(priority);
    set_cpu_affinity(cpu);
    prefault_stack();
    loop.run(stop);
  });
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  stop = true;
  rt.join();
  done = true;
  feeder.join();
  ::close(sv[1]);
  const auto s = loop.status().read();
  std::printf("%-34s rate %5.0f Hz  cycles %7lld  jitter p50 %6.1f p99 %7.1f max %8.1f us  "
              "compute p50 %5.1f p99 %6.1f max %7.1f us  overruns %lld\n",
              "ours (absolute deadlines)", rate, static_cast<long long>(s->stats.cycles),
              s->stats.jitter_p50_us, s->stats.jitter_p99_us, s->stats.jitter_max_us,
              s->stats.compute_p50_us, s->stats.compute_p99_us, s->stats.compute_max_us,
              static_cast<long long>(s->stats.overruns));
}

/// Baseline: sleep_for(period) after the work. Each wake is late by its own oversleep (the
/// "jitter" printed), and the lateness accumulates against the ideal schedule (drift).
void run_baseline(double rate, double seconds, int priority, int cpu) {
  std::thread t([&] {
    set_fifo_priority(priority);
    set_cpu_affinity(cpu);
    orchard::common::SteadyClock clock;
    LatencyHistogram jitter, compute;
    const auto period_ns = static_cast<int64_t>(1e9 / rate);
    const int64_t start = clock.now_ns();
    int64_t overruns = 0, cycles = 0, prev_end = start;
    volatile double sink = 0.0;
    while (clock.now_ns() - start < static_cast<int64_t>(seconds * 1e9)) {
      std::this_thread::sleep_for(std::chrono::nanoseconds(period_ns));
      const int64_t wake = clock.now_ns();
      jitter.add_ns(wake - (prev_end + period_ns));  // oversleep of this sleep
      for (int i = 0; i < 200; ++i) sink = sink + std::sqrt(static_cast<double>(i));
      prev_end = clock.now_ns();
      compute.add_ns(prev_end - wake);
      ++cycles;
      if (wake - (start + cycles * period_ns) > period_ns) ++overruns;
    }
    const double drift_ms = static_cast<double>(prev_end - (start + cycles * period_ns)) * 1e-6;
    print("baseline (relative sleep_for)", rate, jitter, compute, overruns);
    std::printf("%-34s schedule drift after %lld cycles: %.1f ms (ours: 0 by construction)\n", "",
                static_cast<long long>(cycles), drift_ms);
  });
  t.join();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Control-loop wake-up jitter and compute time, ours beside a relative-sleep baseline"};
  double rate = 100.0, seconds = 10.0;
  bool stress = false;
  int priority = 80, cpu = -1;
  cli.add_option("--rate", rate, "loop rate [Hz]");
  cli.add_option("--duration", seconds, "seconds per run (the issue's figure: 60)");
  cli.add_flag("--stress", stress, "load the other core with stress-ng --cpu 1 during the runs");
  cli.add_option("--priority", priority, "SCHED_FIFO priority where permitted");
  cli.add_option("--cpu", cpu, "pin the loop thread to this CPU");
  CLI11_PARSE(cli, argc, argv);
  RtSetupResult fifo_probe;
  std::thread([&] { fifo_probe = set_fifo_priority(priority); }).join();  // main stays SCHED_OTHER
  std::printf("# %s; %s\n", fifo_probe.message.c_str(), lock_memory().message.c_str());
  pid_t stress_pid = -1;
  if (stress) {
    const std::string timeout = std::to_string(static_cast<int>(2 * seconds + 10)) + "s";
    std::vector<std::string> args = {"stress-ng", "--cpu", "1", "--timeout", timeout, "--quiet"};
    std::vector<char*> argv_s;
    for (auto& a : args) argv_s.push_back(a.data());
    argv_s.push_back(nullptr);
    if (posix_spawnp(&stress_pid, "stress-ng", nullptr, nullptr, argv_s.data(), environ) != 0) {
      std::fprintf(stderr, "stress-ng not found\n");
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  std::printf("# %.0f s per run, %s\n", seconds, stress ? "stress-ng --cpu 1 running" : "idle");
  run_ours(rate, seconds, priority, cpu);
  run_baseline(rate, seconds, priority, cpu);
  if (stress_pid > 0) {
    ::kill(stress_pid, SIGTERM);
    ::waitpid(stress_pid, nullptr, 0);
  }
  return 0;
}
