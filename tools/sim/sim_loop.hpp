#pragma once
/// The simulator's time loops, moving the pure SimWorld's output to the pseudo-terminal, the
/// CAN socket and LCM:
///  - run_realtime: steps on the wall clock (CLOCK_MONOTONIC deadlines), as a robot would live.
///  - run_lockstep: simulated time as fast as the CPU allows. Every `tick_period_s` it
///    publishes SIM_CLOCK (time, bytes and frames written so far) and advances only once the
///    controller acknowledged the tick on SIM_CLOCK_ACK and its CAN frames have arrived, so
///    the result does not depend on the machine's speed. Simulation only: the robot has no
///    simulator.

#include <lcm/lcm-cpp.hpp>

#include <csignal>
#include <cstdint>

#include "tools/sim/sim_config.hpp"
#include "tools/sim/sim_io.hpp"
#include "tools/sim/sim_world.hpp"

namespace orchard::sim {

struct SimPorts {
  lcm::LCM& lcm;
  SimWorld& world;
  CanBusServer& bus;
  PtyPort& pty;
};

struct LockstepSimConfig {
  double tick_period_s = 0.02;       ///< simulated time per tick (the controller's period) [s]
  double resend_after_s = 0.2;       ///< re-publish an unacknowledged tick after this (wall) [s]
  double frames_timeout_s = 0.2;     ///< longest wait for the acknowledged CAN frames (wall) [s]
};

struct SimLoopStats {
  int64_t steps = 0;
  int64_t late_loops = 0;        ///< real time: loops over 50 ms behind
  double max_late_s = 0.0;
  int64_t ticks = 0;             ///< lockstep: ticks acknowledged
  int64_t resends = 0;           ///< lockstep: ticks published again for want of an ack
  int64_t frames_late = 0;       ///< lockstep: ticks whose CAN frames did not all arrive in time
  double wall_s = 0.0;           ///< wall time of the loop [s]
};

/// Runs until `stop` is set or config.duration_s of simulated time has passed.
SimLoopStats run_realtime(const SimConfig& config, SimPorts& io, const volatile std::sig_atomic_t& stop);
SimLoopStats run_lockstep(const SimConfig& config, const LockstepSimConfig& lockstep, SimPorts& io,
                          const volatile std::sig_atomic_t& stop);

}  // namespace orchard::sim
