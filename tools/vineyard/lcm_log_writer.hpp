#pragma once
/// The drive as an LCM event log for online runs: LIDAR_POINTS (point_cloud_t: the returning
/// points with ring and time, cols = 0; or organised rows x cols, destaggered, no-return
/// pixels at (0, 0, 0)), GNSS_FIX (gnss_fix_t) and
/// SIM_TRUTH (robot_pose_t), event timestamps equal to the time each message would be
/// published (a sweep at its end), in time order.

#include <memory>
#include <string>

#include "tools/vineyard/drive.hpp"
#include "tools/vineyard/gnss.hpp"
#include "tools/vineyard/lidar.hpp"

namespace orchard::vineyard {

class LcmLogWriter {
 public:
  /// Opens `path` for writing; throws std::runtime_error naming it on failure.
  LcmLogWriter(const std::string& path, int64_t start_utime);
  ~LcmLogWriter();
  LcmLogWriter(const LcmLogWriter&) = delete;
  LcmLogWriter& operator=(const LcmLogWriter&) = delete;

  void write_scan(const Scan& scan, const std::string& sensor_name, bool organised);
  void write_gnss(const GnssFix& fix);
  void write_truth(const TrajectorySample& sample);
  int64_t events() const { return events_; }
  int64_t utime(double t_s) const;

 private:
  void write(const std::string& channel, int64_t utime, const void* data, int size);
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  int64_t start_utime_;
  int64_t events_ = 0;
};

}  // namespace orchard::vineyard
