#pragma once
// The world the controller drives in a test: a tracked chassis on the AgileX V2 bus (the
// unix:PATH listener side), and an RTK receiver writing NMEA GGA/RMC/HDT on a pseudo-terminal.

#include <atomic>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/geodesy.hpp"
#include "common/se2.hpp"

namespace orchard::testing {

struct WorldConfig {
  std::string bus_path;            ///< where the bus listens (unix SOCK_SEQPACKET)
  common::Datum datum;
  double antenna_x_m = -0.5;       ///< primary antenna in base (matches controller.yaml)
  double lag_s = 0.1;              ///< first-order chassis response
  common::Se2 start;               ///< initial pose
};

class World {
 public:
  explicit World(const WorldConfig& config);
  ~World();
  /// The pty slave name to give the controller as its GNSS device.
  const std::string& gnss_device() const { return slave_name_; }

  common::Se2 pose() const;
  double speed_mps() const;
  /// 0x111 commands received so far, and the last one.
  int64_t commands() const { return commands_.load(); }
  double last_cmd_v() const;
  bool command_mode() const { return can_mode_.load(); }

  std::atomic<bool> estop{false};        ///< reports vehicle_state 1 in 0x211
  std::atomic<bool> feedback_cut{false}; ///< stops sending 0x211/0x221
  std::atomic<bool> gnss_cut{false};

 private:
  void bus_loop();
  void gnss_loop();

  WorldConfig cfg_;
  common::LocalEnu enu_;
  int master_ = -1, slave_ = -1;
  std::string slave_name_;
  int listener_ = -1;
  mutable std::mutex mu_;
  common::Se2 pose_;
  double v_ = 0.0, omega_ = 0.0, cmd_v_ = 0.0, cmd_omega_ = 0.0;
  std::atomic<int64_t> commands_{0};
  std::atomic<bool> can_mode_{false};
  std::atomic<bool> stop_{false};
  std::thread bus_, gnss_;
};

}  // namespace orchard::testing
