#pragma once
/// Message stamps in simulated time for the processes that do not step with the simulator
/// (orchard-planner serve, orchard-mapper online): with `--sim-clock` they stamp what they
/// publish with the newest SIM_CLOCK tick's time instead of the wall clock, so a `--fast` run
/// is stamped on one clock end to end. Only on an LCM URL that cannot leave the host
/// (sim_time_refusal): the robot always stamps wall time, and the systemd units never pass
/// `--sim-clock` (tests/deploy/verify_units.sh).

#include <lcm/lcm-cpp.hpp>
#include <orchard/sim_clock_t.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace orchard::lcm_adapt {

/// Why simulated time may not be used on `lcm_url` (nullopt: allowed): only udpm with ttl=0,
/// or memq://.
std::optional<std::string> sim_time_refusal(const std::string& lcm_url);

/// The newest simulated time seen on SIM_CLOCK, or the wall clock when not following it.
class SimTime {
 public:
  /// Not following: utime_us() is the wall clock.
  SimTime() = default;
  SimTime(const SimTime&) = delete;  // the SIM_CLOCK subscription holds `this`
  SimTime& operator=(const SimTime&) = delete;

  /// From now on follows SIM_CLOCK on `lcm` (the owner's thread handles it, like its other
  /// channels). Throws std::invalid_argument when sim_time_refusal(lcm_url) refuses.
  void follow(lcm::LCM& lcm, const std::string& lcm_url);

  /// A tick as received; ticks with no time (utime <= 0) or older than the newest are ignored.
  void on_tick(const orchard::sim_clock_t& tick);
  /// Simulated time [us since the epoch] when following (0 before the first tick), else wall.
  int64_t utime_us() const;
  bool following() const { return following_; }
  int64_t ticks() const { return ticks_; }

 private:
  bool following_ = false;
  int64_t utime_us_ = 0;
  int64_t ticks_ = 0;
};

}  // namespace orchard::lcm_adapt
