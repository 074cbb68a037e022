#pragma once
/// Assembles Ouster lidar packets into frames (one rotation), destaggers them by
/// pixel_shift_by_row and turns them into a LidarFrame. A frame with missing packets is still
/// produced; its counters say what is missing.

#include "common/ouster_metadata.hpp"
#include "mapping/io/ouster_packet.hpp"
#include "mapping/io/lidar_frame.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace orchard::mapping::io {

/// One frame in measurement order (row-major beams x measurement columns, not destaggered).
struct OusterFrame {
  std::int64_t frame_id = -1;
  int rows = 0;
  int cols = 0;
  std::vector<std::uint32_t> range_mm;      ///< 0 = no return
  std::vector<std::uint16_t> reflectivity;
  std::vector<std::uint16_t> signal;
  std::vector<std::uint16_t> nir;
  std::vector<std::uint64_t> column_timestamp_ns;  ///< 0 for columns never received
  std::vector<char> column_received;        ///< per measurement column
  int packets_received = 0;
  int packets_expected = 0;
  int columns_received = 0;                 ///< valid columns inside the column window
  int columns_expected = 0;

  bool complete() const { return columns_received >= columns_expected; }
  /// Pixels with a non-zero range.
  int returning_pixels() const;
  /// Earliest column timestamp [ns] (0 if no column arrived).
  std::uint64_t first_timestamp_ns() const;
};

/// Destaggers one channel image: out[u][(v + shift[u]) mod cols] = in[u][v] (Ouster SDK's
/// destagger). Throws std::invalid_argument if sizes do not match.
template <class T>
std::vector<T> destagger(const std::vector<T>& image, int rows, int cols,
                         const std::vector<int>& pixel_shift_by_row);

/// Counters of the assembler.
struct OusterDecodeStats {
  std::int64_t packets = 0;              ///< lidar packets accepted
  std::int64_t packets_wrong_size = 0;   ///< packets whose size did not match the metadata
  std::int64_t last_wrong_size = 0;      ///< size of the last such packet [bytes]
  std::int64_t columns_invalid = 0;      ///< columns flagged invalid by the sensor
  std::int64_t columns_bad_id = 0;       ///< measurement id outside the frame
  std::int64_t frames = 0;               ///< frames handed out
  std::int64_t frames_incomplete = 0;    ///< of which with missing columns
};

class OusterFrameAssembler {
 public:
  /// Validates the metadata against itself (packet layout, LUT); throws std::invalid_argument.
  explicit OusterFrameAssembler(const common::OusterMetadata& meta);

  /// Adds one lidar packet payload; returns the previous frame when this packet starts a new
  /// one. A packet of the wrong size is counted and ignored.
  std::optional<OusterFrame> add_packet(const std::uint8_t* data, std::size_t size);
  /// Hands out the frame being assembled (end of the capture), if it has any column.
  std::optional<OusterFrame> flush();

  /// The destaggered LidarFrame of a frame: returning pixels only, ring = beam, col = destaggered
  /// column, intensity = reflectivity, time offsets from the column timestamps.
  LidarFrame to_scan(const OusterFrame& frame) const;

  const OusterPacketFormat& format() const { return format_; }
  const OusterDecodeStats& stats() const { return stats_; }
  const common::OusterMetadata& metadata() const { return meta_; }

 private:
  void start_frame(std::int64_t frame_id);
  bool in_window(int column) const;

  common::OusterMetadata meta_;
  OusterPacketFormat format_;
  OusterXyzLut lut_;
  std::vector<int> shift_;
  int columns_expected_ = 0;
  std::optional<OusterFrame> current_;
  OusterDecodeStats stats_;
};

}  // namespace orchard::mapping::io
