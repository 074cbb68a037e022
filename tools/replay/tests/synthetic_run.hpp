#pragma once
/// Test helper: a run of the controller core on the simulator's plant recorded as an LCM
/// event log with the channels orchard-controller and orchard-sim publish, so the replay
/// pipeline can be checked against the live values of the same run.

#include <cstdint>
#include <vector>

#include "tools/replay/resim.hpp"

namespace orchard::replay::testing {

struct SyntheticRun {
  std::vector<uint8_t> log_bytes;  ///< lcm-logger format
  ResimResult live;                ///< what the run itself measured (truth trajectory kept)
};

/// Runs `gains` on `path` with `config` (seed `seed`) and records every cycle.
SyntheticRun record_synthetic_run(const common::Path& path, const GainSet& gains,
                                  const ResimConfig& config, uint64_t seed);

}  // namespace orchard::replay::testing
