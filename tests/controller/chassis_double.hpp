#pragma once
// The world the controller drives in a test, built from the simulator's parts (tools/sim): the
// tracked-vehicle plant, the AgileX V2 chassis behaviour, the RTK receiver and its NMEA
// sentences, the pseudo-terminal and the unix-CAN bus server. On top of the simulator it lets
// the test switch faults at any moment: e-stop, chassis feedback cut, GNSS cut.

#include <atomic>
#include <mutex>
#include <string>
#include <thread>

#include "common/geodesy.hpp"
#include "common/se2.hpp"
#include "tools/sim/chassis_sim.hpp"
#include "tools/sim/rtk_receiver.hpp"
#include "tools/sim/sim_io.hpp"
#include "tools/sim/vehicle_plant.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::testing {

struct WorldConfig {
  std::string bus_path;            ///< where the bus listens (unix SOCK_SEQPACKET)
  common::Datum datum;
  double antenna_x_m = -0.5;       ///< primary antenna in base (matches controller.yaml)
  double lag_s = 0.1;              ///< first-order chassis response [s]
  double gnss_rate_hz = 20.0;      ///< receiver epochs [Hz]
  common::Se2 start;               ///< initial pose
};

/// The defaults with the CAN bus in the test's own folder.
inline WorldConfig world_config(const test_support::TestDir& dir) {
  WorldConfig wc;
  wc.bus_path = dir.file("can.sock");
  return wc;
}

class World {
 public:
  explicit World(const WorldConfig& config);
  ~World();
  /// The pty slave name to give the controller as its GNSS device.
  const std::string& gnss_device() const { return pty_.slave_path(); }
  /// The unix socket the chassis's CAN bus listens on.
  const std::string& bus_path() const { return cfg_.bus_path; }

  common::Se2 pose() const;
  double speed_mps() const;
  /// 0x111 commands received so far, and the last one.
  int64_t commands() const { return commands_.load(); }
  double last_cmd_v() const;
  bool command_mode() const { return can_mode_.load(); }

  std::atomic<bool> estop{false};        ///< the chassis's e-stop: vehicle_state 1 in 0x211
  std::atomic<bool> feedback_cut{false}; ///< no 0x211/0x221/... reach the controller
  std::atomic<bool> gnss_cut{false};     ///< the receiver sends nothing

 private:
  void loop();

  WorldConfig cfg_;
  sim::PtyPort pty_;
  sim::CanBusServer bus_;
  sim::ChassisSim chassis_;
  sim::RtkReceiver receiver_;
  mutable std::mutex mu_;
  sim::VehiclePlant plant_;  // guarded by mu_
  double cmd_v_ = 0.0;       // guarded by mu_
  std::atomic<int64_t> commands_{0};
  std::atomic<bool> can_mode_{false};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace orchard::testing
