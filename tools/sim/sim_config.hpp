#pragma once
/// orchard-sim's configuration: every model's config struct, filled from YAML (config/sim.yaml)
/// through ConfigReader so that errors name the file, the line and the key. The robot's track
/// width, speed limit and antennas (robot.yaml) and the site's datum (site.yaml) come from the
/// descriptions, as for every program.

#include <cstdint>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "common/geodesy.hpp"
#include "common/se2.hpp"
#include "description/description.hpp"
#include "tools/sim/chassis_sim.hpp"
#include "tools/sim/nmea_writer.hpp"
#include "tools/sim/rtk_receiver.hpp"
#include "tools/sim/scenario.hpp"
#include "tools/sim/vehicle_plant.hpp"

namespace orchard::sim {

struct SimConfig {
  common::Datum datum{};
  VehiclePlantConfig plant{};
  RtkReceiverConfig rtk{};
  NmeaOptions nmea{};
  ChassisSimConfig chassis{};
  common::Se2 start{};                 ///< initial T_map_base
  std::vector<SimEvent> events;        ///< scripted faults on the simulated time line
  std::string can_endpoint = "unix:/tmp/orchard-sim-can.sock";  ///< "unix:PATH" (we listen)
  std::string pty_link_file;           ///< where to write the pty slave path ("" = nowhere)
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  double truth_rate_hz = 50.0;         ///< SIM_TRUTH rate [Hz]
  double physics_step_s = 0.002;       ///< plant integration step and loop period [s]
  double duration_s = 0.0;             ///< stop after this much simulated time; 0 = run on
  int64_t utc_start_us = 0;            ///< receiver UTC at t = 0 [us]; 0 = the wall clock
  uint64_t seed = 1;                   ///< seeds the plant, the receiver and the garbage
};

/// Reads the simulator's own keys the reader has (absent keys keep their values); throws
/// common::ConfigError naming file, line and key.
void read_sim_config(const common::ConfigReader& reader, SimConfig& cfg);

/// The robot's and site's part: plant track width and speed limit, antennas, datum.
void apply_description(const description::Description& d, SimConfig& cfg);

/// One reader over the built-in robot and site, validated (tests, orchard-sim-experiment).
SimConfig load_sim_config(const common::ConfigReader& reader);

/// The front door: robot.yaml + site.yaml, sim.yaml (empty: defaults), then "key=value"
/// overrides (robot./site. keys to the descriptions); unknown keys are errors; validated.
SimConfig load_sim_config(const description::ConfigFiles& files,
                          const std::vector<std::string>& overrides);

}  // namespace orchard::sim
