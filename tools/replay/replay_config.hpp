#pragma once
/// orchard-replay's configuration (config/replay.yaml): identification, re-simulation, the
/// objective, the sweep grid and what the log cannot tell; the chassis limits, track width and
/// antennas come from robot.yaml, the datum from site.yaml (as for every program).

#include <string>
#include <vector>

#include "description/description.hpp"
#include "tools/replay/identify.hpp"
#include "tools/replay/resim.hpp"
#include "tools/replay/sweep.hpp"

namespace orchard::replay {

struct ReplayConfig {
  IdentifyConfig identify{};
  ResimConfig resim{.rate_hz = 0.0};  ///< rate_hz <= 0 (the default): the recorded run's rate
  SweepGrid grid{};
  SweepConfig sweep{};
  GainSet baseline{};            ///< the recorded run's gains when the log cannot show them
  bool baseline_from_log = true; ///< infer Ld0, Kv, Ki from TRACKING when possible
};

/// The robot's and site's part: re-simulated plant, controller limits, antennas, datum.
void apply_description(const description::Description& d, ReplayConfig& cfg);

/// The front door: robot.yaml + site.yaml, replay.yaml (empty: defaults), then "key=value"
/// overrides (replay.* keys; robot./site. to the descriptions). Throws common::ConfigError
/// naming file, line and key (unknown keys too).
ReplayConfig load_replay_config(const description::ConfigFiles& files,
                                const std::vector<std::string>& overrides);
/// replay.yaml with the built-in robot and site.
ReplayConfig load_replay_config(const std::string& path);

}  // namespace orchard::replay
