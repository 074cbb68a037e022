#pragma once
/// orchard-replay's configuration (config/replay.yaml): identification, re-simulation, the
/// objective, the sweep grid and what the log cannot tell (chassis limits, controller limits,
/// antenna lever arm). Every field defaults to the struct's own value.

#include <string>

#include "tools/replay/identify.hpp"
#include "tools/replay/resim.hpp"
#include "tools/replay/sweep.hpp"

namespace orchard::replay {

struct ReplayConfig {
  IdentifyConfig identify{};
  ResimConfig resim{};           ///< resim.rate_hz <= 0: the recorded run's rate
  SweepGrid grid{};
  SweepConfig sweep{};
  GainSet baseline{};            ///< the recorded run's gains when the log cannot show them
  bool baseline_from_log = true; ///< infer Ld0, Kv, Ki from TRACKING when possible
};

/// Loads and validates; throws common::ConfigError naming file, line and key (unknown keys
/// too). An empty path gives the defaults.
ReplayConfig load_replay_config(const std::string& path);

}  // namespace orchard::replay
