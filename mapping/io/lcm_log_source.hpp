#pragma once
/// LIDAR_POINTS frames and GNSS_FIX samples from an LCM event log (lcm-logger), plus the
/// simulator's SIM_TRUTH poses when present (for evaluation).

#include "lcm_adapt/reject_counters.hpp"
#include "mapping/io/scan_source.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace orchard::lcm_log {
class EventLogReader;
}

namespace orchard::mapping::io {

struct LcmLogConfig {
  std::string lidar_channel = "LIDAR_POINTS";
  std::string gnss_channel = "GNSS_FIX";
  std::string truth_channel = "SIM_TRUTH";
};

/// A truth pose of the base (SIM_TRUTH, planar).
struct TruthSample {
  std::int64_t utime_us = 0;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0, yaw_rad = 0.0;
};

class LcmLogSource final : public ScanSource {
 public:
  /// Opens the log; throws std::runtime_error naming the file when it cannot be opened.
  explicit LcmLogSource(const std::string& path, LcmLogConfig cfg = {});
  ~LcmLogSource() override;

  /// The next LiDAR frame; GNSS fixes met on the way are queued for take_gnss(). A message
  /// that does not pass lcm_adapt's validated decode is counted on its channel (rejects()) and
  /// skipped, with a throttled warning naming event, byte offset and reason; at the end of the
  /// log one warning sums the rejects per channel. Damage to the log itself (corrupted header,
  /// truncated tail) is a warning naming the byte offset, counted as skipped["log_damage"];
  /// reading resumes at the next good event. At the end of a log that had no LiDAR
  /// message at all, throws std::runtime_error naming the file and the channels it holds.
  std::optional<LidarFrame> next() override;
  double progress() const override;
  std::string describe() const override;

  /// Events per channel seen so far.
  const std::map<std::string, std::int64_t>& channels() const { return channels_; }
  /// Messages refused by the validated decode, per channel, so far.
  const lcm_adapt::RejectCounters& rejects() const { return rejects_; }
  /// "N message(s) did not decode ...: CHANNEL n ... (last: reason)".
  std::string rejects_summary() const;
  /// SIM_TRUTH samples read so far (kept, not drained).
  const std::vector<TruthSample>& truth() const { return truth_; }

 private:
  std::string path_;
  LcmLogConfig cfg_;
  std::unique_ptr<lcm_log::EventLogReader> log_;
  std::size_t errors_reported_ = 0;
  std::map<std::string, std::int64_t> channels_;
  lcm_adapt::RejectCounters rejects_;
  std::vector<TruthSample> truth_;
  bool ended_ = false;
};

}  // namespace orchard::mapping::io
