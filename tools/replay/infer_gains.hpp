#pragma once
/// The gains a recorded run was driven with, read back from its TRACKING messages:
/// Ld = Ld0 + Kv |v_prev| (least squares over unclamped cycles) and
/// omega = v kappa - Ki * integral (least squares over cycles with a non-zero integral).

#include <string>

#include "tools/replay/resim.hpp"
#include "tools/replay/run_log.hpp"

namespace orchard::replay {

struct InferredGains {
  bool lookahead_ok = false;  ///< Ld0 and Kv were determined
  bool integral_ok = false;   ///< Ki was determined
  GainSet gains;              ///< determined values over the defaults passed in
  std::string message;
};

/// Infers what the log shows; the rest stays as in `defaults`.
InferredGains infer_gains(const RunLog& run, const GainSet& defaults);

}  // namespace orchard::replay
