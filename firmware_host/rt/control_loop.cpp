#include "firmware_host/rt/control_loop.hpp"
#include "firmware_host/rt/sensor_inputs.hpp"

#include <time.h>

#include <cmath>

namespace orchard::firmware {
namespace {

// CPU time of a cycle is measured on the real clock whatever the loop's clock source.
int64_t mono_now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// The LQR's gains are designed for the loop's period.
ControllerConfig with_period(ControllerConfig config, double period_s) {
  config.lqr.period_s = period_s;
  return config;
}
}  // namespace

ControlLoop::ControlLoop(const LoopConfig& loop, const ControllerConfig& controller,
                         CanTransport& can, const ChassisProtocol& protocol, EstopInput& estop,
                         const common::Clock& wall, LoopClock* clock)
    : loop_(loop),
      controller_(with_period(controller, loop.period_s())),
      can_(can),
      protocol_(protocol),
      estop_(estop, loop.estop_debounce_s),
      wall_(wall),
      clock_(clock != nullptr ? *clock : monotonic_) {}

void ControlLoop::cycle(int64_t now_ns, int64_t wake_latency_ns, bool shutting_down) {
  cycle_start_ns_ = mono_now_ns();  // CPU time on the real clock, whatever the loop runs on
  paths_.update();
  const PathSnapshot& snap = paths_.front();
  if (auto g = gnss_.read(4)) {
    last_gnss_ = *g;
    have_gnss_ = true;
  }
  if (auto c = chassis_.read(4)) last_chassis_ = *c;
  const RequestMsg req = requests_.try_pop().value_or(RequestMsg{});

  ControllerInputs in;
  in.now_ns = now_ns;
  in.dt_s = loop_.period_s();
  if (have_gnss_) set_gnss_inputs(last_gnss_, in);
  set_chassis_inputs(last_chassis_, in);
  in.can_write_failures = can_failures_;
  in.estop_line = estop_.pressed(now_ns);
  estop_active_ = in.estop_line || in.chassis_vehicle_state == 1;
  in.request = req.request;
  in.request_path_id = req.path_id;
  in.path = {snap.present ? &snap.path : nullptr, snap.path_id, snap.present && snap.valid};
  in.clock_stalled = clock_stalled_;

  ControllerOutput out = controller_.step(in);
  if (shutting_down) {
    out.v_mps = 0.0;
    out.omega_radps = 0.0;
    out.enabled = false;
  }
  const CanWriteStatus st = can_.try_write(protocol_.motion_frame(out.v_mps, out.omega_radps));
  can_failures_ = st == CanWriteStatus::kOk ? 0 : can_failures_ + 1;

  TelemetryRecord rec;
  rec.cycle = cycle_count_;
  rec.mono_ns = now_ns;
  rec.wall_utime_us = wall_.now_ns() / 1000;
  rec.out = out;
  rec.gnss_present = have_gnss_;
  rec.gnss = last_gnss_;
  rec.gnss_new = have_gnss_ && last_gnss_.seq != last_gnss_seq_;
  last_gnss_seq_ = last_gnss_.seq;
  rec.chassis = last_chassis_;
  rec.can_status = st;
  telemetry_.try_push(rec);
  last_out_ = out;

  ++cycle_count_;
  jitter_.add_ns(wake_latency_ns);
  compute_.add_ns(mono_now_ns() - cycle_start_ns_);
  // Percentiles scan the histogram: about 5 times a second is plenty for a 2 Hz status.
  const int64_t every = std::max<int64_t>(1, static_cast<int64_t>(loop_.rate_hz / 5.0));
  if (cycle_count_ % every == 0 || cycle_count_ == 1) publish_status();
}

void ControlLoop::publish_status() noexcept {
  LoopStatus s;
  s.stats.cycles = cycle_count_;
  s.stats.overruns = overruns_;
  s.stats.rate_hz = loop_.rate_hz;
  s.stats.jitter_p50_us = jitter_.percentile_us(0.5);
  s.stats.jitter_p99_us = jitter_.percentile_us(0.99);
  s.stats.jitter_max_us = jitter_.max_us();
  s.stats.compute_p50_us = compute_.percentile_us(0.5);
  s.stats.compute_p99_us = compute_.percentile_us(0.99);
  s.stats.compute_max_us = compute_.max_us();
  s.state = last_out_.state;
  s.fault = last_out_.fault;
  s.path_id = last_out_.path_id;
  s.estop_active = estop_active_;
  s.telemetry_dropped = telemetry_.dropped();
  status_.write(s);
}

void ControlLoop::run(const std::atomic<bool>& stop) {
  const auto period_ns = static_cast<int64_t>(std::llround(1e9 / loop_.rate_hz));
  if (clock_.wait_start() == WaitResult::kStalled) {
    clock_stalled_ = true;
    cycle(clock_.now_ns(), 0, true);
    publish_status();
    ended_.store(true, std::memory_order_release);
    return;
  }
  int64_t deadline = clock_.now_ns() + period_ns;
  clock_.cycle_done(deadline);
  run_start_ns_ = deadline;
  int64_t shutdown_start = 0;
  while (true) {
    if (clock_.sleep_until(deadline) == WaitResult::kStalled) {
      clock_stalled_ = true;  // the controller faults and commands zero; the run ends
      cycle(clock_.now_ns(), 0, true);
      break;
    }
    const int64_t wake = clock_.now_ns();
    const bool stopping = stop.load(std::memory_order_acquire);
    if (stopping && shutdown_start == 0) shutdown_start = wake;
    cycle(wake, wake - deadline, stopping);
    deadline += period_ns;
    const int64_t end = clock_.now_ns();
    if (end > deadline) {
      ++overruns_;
      // Missed whole periods are skipped rather than run back to back.
      deadline += ((end - deadline) / period_ns + 1) * period_ns;
    }
    clock_.cycle_done(deadline);
    if (stopping) {
      const bool fresh = wake - last_chassis_.motion_time_ns < 3 * period_ns + 100'000'000;
      const bool stopped = fresh && std::abs(last_chassis_.v_mps) < loop_.stopped_speed_mps &&
                           std::abs(last_chassis_.omega_radps) < 0.02;
      if (stopped || static_cast<double>(wake - shutdown_start) * 1e-9 >= loop_.shutdown_timeout_s) {
        break;
      }
    }
  }
  publish_status();
  ended_.store(true, std::memory_order_release);
}

}  // namespace orchard::firmware
