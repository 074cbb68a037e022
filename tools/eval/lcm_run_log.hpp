#pragma once
/// Reads what the evaluation needs from an LCM event log (lcm-logger) of a run: the PATH that
/// was followed and the SIM_TRUTH trajectory.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/path.hpp"
#include "tools/eval/tracking_stats.hpp"

namespace orchard::eval {

struct RunLog {
  common::Path path;                        ///< the PATH message chosen (empty if none)
  int64_t path_id = 0;
  int paths_seen = 0;
  std::vector<TrajectorySample> truth;      ///< SIM_TRUTH, t_s from the first message
  int64_t first_utime = 0;                  ///< utime of the first SIM_TRUTH [us]
  int64_t events = 0;                       ///< events read in total
  int64_t decode_errors = 0;               ///< messages refused by lcm_adapt's validated decode
  std::map<std::string, int64_t> rejects_by_channel;  ///< decode_errors per channel
  std::string last_reject;                  ///< "CHANNEL: reason" of the last one
  /// Damage found in the log (each names its byte offset): a truncated or corrupted log is
  /// scored on its readable part only, so the caller must flag the result.
  std::vector<std::string> log_errors;
  bool truncated = false;                   ///< the log ends inside an event
  uint64_t bytes_skipped = 0;               ///< bytes not covered by a readable event
  bool damaged() const { return !log_errors.empty(); }
};

struct RunLogOptions {
  std::string path_channel = "PATH";
  std::string truth_channel = "SIM_TRUTH";
  int64_t path_id = 0;   ///< 0: the last PATH in the log
  /// Keep only truth samples after the chosen PATH was published.
  bool truth_after_path = true;
};

/// Reads the log with the project's streaming reader (lcm_log::EventLogReader); throws
/// std::runtime_error naming the file when it cannot be opened. Damage is reported in the
/// result (log_errors, truncated), never by a crash.
RunLog read_run_log(const std::string& file, const RunLogOptions& options = {});

}  // namespace orchard::eval
