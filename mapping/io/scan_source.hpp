#pragma once
/// The mapper's input: a stream of LiDAR frames (and GNSS fixes where the source has them).
/// A frame that cannot be used is skipped, counted with its reason, and the stream goes on.

#include "common/geodesy.hpp"
#include "mapping/io/lidar_frame.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace orchard::mapping::io {

/// An RTK fix as the mapper needs it (map-frame ENU from the controller's GNSS_FIX).
struct GnssSample {
  std::int64_t utime_us = 0;       ///< receive time [us]
  Eigen::Vector3d p_enu_m = Eigen::Vector3d::Zero();  ///< antenna in the map frame [m]
  Eigen::Vector3d std_enu_m{0.02, 0.02, 0.04};        ///< 1-sigma (GST) [m]
  int fix_quality = 0;             ///< GGA quality (4 RTK fixed, 5 float)
  bool heading_valid = false;
  double yaw_enu_rad = 0.0;        ///< dual-antenna heading as ENU yaw [rad]
};

/// What a source has read and dropped.
struct SourceStats {
  std::int64_t frames = 0;                       ///< frames handed out
  std::int64_t frames_skipped = 0;               ///< frames dropped
  std::map<std::string, std::int64_t> skipped;   ///< reason -> count
  std::int64_t frames_incomplete = 0;            ///< handed out with missing data (packets)
  std::int64_t gnss_fixes = 0;
};

class ScanSource {
 public:
  virtual ~ScanSource() = default;
  /// The next usable frame, or nothing at the end of the input.
  virtual std::optional<LidarFrame> next() = 0;
  /// Fraction of the input consumed so far, in [0, 1] (for progress and ETA).
  virtual double progress() const = 0;
  /// Human-readable name of the input ("KITTI /data/seq00 (4541 frames)").
  virtual std::string describe() const = 0;
  /// GNSS fixes read so far that the caller has not taken yet.
  std::vector<GnssSample> take_gnss() { return std::exchange(gnss_, {}); }
  /// Messages about problems met (truncated file, missing packets), oldest first; cleared.
  std::vector<std::string> take_warnings() { return std::exchange(warnings_, {}); }
  const SourceStats& stats() const { return stats_; }
  /// The datum of the map frame the input's positions are in, when the input carries one (an
  /// LCM log: recovered from its first GNSS_FIX with a height); nullopt otherwise.
  const std::optional<common::Datum>& stated_datum() const { return datum_; }

 protected:
  void skip(const std::string& reason, const std::string& detail) {
    ++stats_.frames_skipped;
    ++stats_.skipped[reason];
    warnings_.push_back(detail);
  }
  void warn(std::string message) { warnings_.push_back(std::move(message)); }

  SourceStats stats_;
  std::vector<GnssSample> gnss_;
  std::vector<std::string> warnings_;
  std::optional<common::Datum> datum_;
};

/// A folder of one file per frame, read in name order (KITTI .bin, PCD): the cursor over the
/// files, their frame times, progress and the input's name.
class FrameFilesSource : public ScanSource {
 public:
  double progress() const override {
    return files_.empty() ? 1.0 : static_cast<double>(cursor_) / static_cast<double>(files_.size());
  }
  std::string describe() const override {
    return kind_ + " " + dir_ + " (" + std::to_string(files_.size()) + " frames)";
  }
  std::size_t frame_count() const { return files_.size(); }

 protected:
  /// `kind` names the format in describe() ("KITTI", "PCD").
  FrameFilesSource(std::string kind, std::string dir) : kind_(std::move(kind)), dir_(std::move(dir)) {}
  /// File i's frame time: line i of the folder's times.txt when it has one, else i periods [s].
  double frame_time_s(std::size_t i, double frame_period_s) const {
    return i < times_s_.size() ? times_s_[i] : static_cast<double>(i) * frame_period_s;
  }

  std::string kind_;
  std::string dir_;
  std::vector<std::string> files_;  ///< the frames, in name order
  std::vector<double> times_s_;     ///< times.txt, one per file (may be shorter or empty)
  std::size_t cursor_ = 0;          ///< the next file to read
};

}  // namespace orchard::mapping::io
