#include "tools/sim/sim_loop.hpp"

#include <orchard/robot_pose_t.hpp>
#include <orchard/sim_clock_ack_t.hpp>
#include <orchard/sim_clock_t.hpp>
#include <orchard_lcm/channels.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <ctime>
#include <string>

#include "common/angles.hpp"
#include "common/clock.hpp"
#include "tools/sim/truth_message.hpp"

namespace orchard::sim {
namespace {

void sleep_until(int64_t deadline_ns, const volatile std::sig_atomic_t& stop) {
  timespec ts{static_cast<time_t>(deadline_ns / 1'000'000'000), static_cast<long>(deadline_ns % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR && !stop) {
  }
}

// SIM_TRUTH at its rate and a status line every 5 s of simulated time, in either loop.
class Periodic {
 public:
  explicit Periodic(const SimConfig& c) : config_(c) {}
  void after_step(SimPorts& io, int64_t utime) {
    SimWorld& w = io.world;
    if (w.link_lost() && !was_lost_) spdlog::warn("chassis link lost at {:.2f} s", w.t_s());
    was_lost_ = w.link_lost();
    if (w.t_s() >= next_truth_s_) {
      next_truth_s_ += 1.0 / config_.truth_rate_hz;
      const auto msg = truth_message(w.truth(), utime);
      io.lcm.publish(channels::kSimTruth, &msg);
    }
    if (w.t_s() >= next_status_s_) {
      next_status_s_ += 5.0;
      const auto& s = w.truth();
      spdlog::info("t={:.1f}s pose=({:.2f}, {:.2f}, {:.1f} deg) v={:.2f} can_mode={} estop={} "
                   "fix={} can rx/tx={}/{} accepts={} pty dropped={}",
                   s.t_s, s.pose.x_m, s.pose.y_m, common::rad_to_deg(s.pose.yaw_rad), s.v_mps,
                   w.chassis().can_mode(), w.estop_pressed(), static_cast<int>(w.fix_mode()),
                   io.bus.frames_rx(), io.bus.frames_tx(), io.bus.accepts(), io.pty.bytes_dropped());
    }
  }

 private:
  const SimConfig& config_;
  double next_truth_s_ = 0.0, next_status_s_ = 5.0;
  bool was_lost_ = false;
};

void step_once(const SimConfig& config, SimPorts& io) {
  const StepOutput out = io.world.step(config.physics_step_s);
  io.pty.write(out.serial_bytes);
  for (const can_frame& f : out.can_frames) io.bus.send(f);
}

bool running(const SimConfig& c, const SimWorld& w, const volatile std::sig_atomic_t& stop) {
  return !stop && (c.duration_s <= 0.0 || w.t_s() < c.duration_s);
}

// The controller's acknowledgements, as they arrive.
struct AckListener {
  int64_t tick = 0;
  int64_t can_frames = 0;
  int64_t decode_errors = 0;
  void on(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    orchard::sim_clock_ack_t m{};
    try {
      if (m.decode(rbuf->data, 0, rbuf->data_size) < 0) throw std::runtime_error("short");
    } catch (const std::exception&) {
      ++decode_errors;
      return;
    }
    if (m.tick > tick) {
      tick = m.tick;
      can_frames = m.can_frames;
    }
  }
  static void dispatch(const lcm::ReceiveBuffer* rbuf, const std::string& ch, AckListener* self) {
    self->on(rbuf, ch);
  }
};

}  // namespace

SimLoopStats run_realtime(const SimConfig& cfg, SimPorts& io, const volatile std::sig_atomic_t& stop) {
  const common::SteadyClock steady;
  const common::WallClock wall;
  const auto period_ns = static_cast<int64_t>(cfg.physics_step_s * 1e9);
  const int64_t t0_ns = steady.now_ns();
  int64_t deadline = t0_ns;
  SimLoopStats st;
  Periodic periodic(cfg);
  while (running(cfg, io.world, stop)) {
    deadline += period_ns;
    sleep_until(deadline, stop);
    io.bus.poll([&](const can_frame& f) { io.world.receive(f); });
    // Real time: catch up if we overslept, at most 50 steps at once.
    const double target_s = static_cast<double>(steady.now_ns() - t0_ns) * 1e-9;
    const double late_s = target_s - io.world.t_s();
    if (late_s > 0.05) {  // starved of CPU: NMEA and feedback leave late (as logged)
      ++st.late_loops;
      if (late_s > st.max_late_s + 0.05) spdlog::warn("simulation {:.0f} ms behind real time at t={:.2f}s", late_s * 1e3, io.world.t_s());
    }
    st.max_late_s = std::max(st.max_late_s, late_s);
    for (int i = 0; i < 50 && io.world.t_s() + 0.5 * cfg.physics_step_s < target_s; ++i, ++st.steps) {
      step_once(cfg, io);
    }
    periodic.after_step(io, wall.now_ns() / 1000);
  }
  st.wall_s = static_cast<double>(steady.now_ns() - t0_ns) * 1e-9;
  return st;
}

SimLoopStats run_lockstep(const SimConfig& cfg, const LockstepSimConfig& ls, SimPorts& io,
                          const volatile std::sig_atomic_t& stop) {
  const common::SteadyClock steady;
  const int64_t t0_wall = steady.now_ns();
  AckListener acks;
  io.lcm.subscribeFunction(channels::kSimClockAck, &AckListener::dispatch, &acks);
  const int steps_per_tick = std::max(1, static_cast<int>(std::lround(ls.tick_period_s / cfg.physics_step_s)));
  SimLoopStats st;
  Periodic periodic(cfg);
  auto utime_now = [&] { return cfg.utc_start_us + static_cast<int64_t>(std::llround(io.world.t_s() * 1e6)); };
  orchard::sim_clock_t tick{};
  tick.period_s = steps_per_tick * cfg.physics_step_s;
  auto publish_tick = [&] {
    tick.utime = utime_now();
    tick.serial_bytes = io.pty.bytes_written() - io.pty.bytes_flushed();
    tick.can_frames = io.bus.frames_tx();
    io.lcm.publish(channels::kSimClock, &tick);
  };
  tick.tick = 1;
  publish_tick();
  int64_t published_at = steady.now_ns();
  int64_t waiting_since = published_at;
  while (running(cfg, io.world, stop)) {
    // 1. Wait for the controller to finish this tick (re-publishing it now and then).
    if (acks.tick < tick.tick) {
      io.lcm.handleTimeout(10);
      io.bus.poll([&](const can_frame& f) { io.world.receive(f); });
      const int64_t now = steady.now_ns();
      if (acks.tick < tick.tick && now - published_at > static_cast<int64_t>(ls.resend_after_s * 1e9)) {
        io.lcm.publish(channels::kSimClock, &tick);
        published_at = now;
        ++st.resends;
        if (now - waiting_since > 10'000'000'000) {
          spdlog::info("lockstep: waiting for the controller to acknowledge tick {} (t={:.2f}s)", tick.tick, io.world.t_s());
          waiting_since = now;
        }
      }
      continue;
    }
    // 2. Its CAN frames of this tick must be in before the plant moves on.
    const int64_t frames_deadline = steady.now_ns() + static_cast<int64_t>(ls.frames_timeout_s * 1e9);
    io.bus.poll([&](const can_frame& f) { io.world.receive(f); });
    while (io.bus.frames_rx() < acks.can_frames && io.bus.connected()) {
      if (steady.now_ns() > frames_deadline) {
        ++st.frames_late;
        break;
      }
      const timespec nap{0, 50'000};
      nanosleep(&nap, nullptr);
      io.bus.poll([&](const can_frame& f) { io.world.receive(f); });
    }
    ++st.ticks;
    // 3. Advance one tick of simulated time, then announce it.
    for (int i = 0; i < steps_per_tick && running(cfg, io.world, stop); ++i, ++st.steps) {
      step_once(cfg, io);
      periodic.after_step(io, utime_now());
    }
    ++tick.tick;
    publish_tick();
    published_at = waiting_since = steady.now_ns();
  }
  st.wall_s = static_cast<double>(steady.now_ns() - t0_wall) * 1e-9;
  return st;
}

}  // namespace orchard::sim
