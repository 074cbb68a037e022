#pragma once
/// The whole simulated robot on one time line: plant, chassis, RTK receiver and the scripted
/// scenario. Pure: CAN frames and time go in, serial bytes and CAN frames come out; the
/// orchard-sim executable only moves them to the pseudo-terminal and the unix socket.

#include <linux/can.h>

#include <deque>
#include <random>
#include <string>
#include <vector>

#include "tools/sim/chassis_sim.hpp"
#include "tools/sim/rtk_receiver.hpp"
#include "tools/sim/scenario.hpp"
#include "tools/sim/sim_config.hpp"
#include "tools/sim/vehicle_plant.hpp"

namespace orchard::sim {

/// What one step produced.
struct StepOutput {
  std::string serial_bytes;          ///< NMEA (and garbage) due on the receiver's port
  std::vector<can_frame> can_frames; ///< chassis feedback due on the bus
  int epochs_emitted = 0;
};

struct WorldCounters {
  int64_t epochs = 0;              ///< receiver epochs sampled
  int64_t epochs_silenced = 0;     ///< epochs swallowed by an rtk_silence event
  int64_t garbage_bursts = 0;
  int64_t frames_dropped_link = 0; ///< frames lost to a chassis_link_loss event (both ways)
};

class SimWorld {
 public:
  /// `config.utc_start_us` must be set (non-zero) by the caller when real UTC is wanted.
  explicit SimWorld(const SimConfig& config);

  /// A frame from the controller arrives now.
  void receive(const can_frame& frame);
  /// Advances the simulated time by dt (> 0) [s].
  StepOutput step(double dt_s);

  double t_s() const { return plant_.state().t_s; }
  const PlantState& truth() const { return plant_.state(); }
  const VehiclePlant& plant() const { return plant_; }
  const ChassisSim& chassis() const { return chassis_; }
  const Scenario& scenario() const { return scenario_; }
  const WorldCounters& counters() const { return counters_; }
  bool link_lost() const { return scenario_.active(EventKind::kChassisLinkLoss, t_s()); }
  bool estop_pressed() const { return scenario_.active(EventKind::kEstop, t_s()); }
  FixMode fix_mode() const;

 private:
  struct Pending {
    double emit_t_s;
    std::string bytes;
  };
  void sample_epoch(double epoch_t_s);

  SimConfig config_;
  VehiclePlant plant_;
  ChassisSim chassis_;
  RtkReceiver receiver_;
  Scenario scenario_;
  std::deque<Pending> pending_;
  int64_t next_epoch_ = 0;
  double epoch_phase_s_ = 0.0;  ///< first epoch time, so that epochs fall on whole UTC periods
  std::mt19937_64 garbage_rng_;
  WorldCounters counters_;
};

}  // namespace orchard::sim
