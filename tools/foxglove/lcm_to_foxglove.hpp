#pragma once
/// Adapter: orchard LCM messages -> Foxglove messages (JSON) by channel name. Each LCM channel
/// keeps its name as the topic; a few derived topics are added for Foxglove's 3D panel:
///
/// | LCM channel                         | topic            | schema                  |
/// |-------------------------------------|------------------|-------------------------|
/// | LIDAR_POINTS                        | LIDAR_POINTS     | foxglove.PointCloud     |
/// | GRID_MAP                            | GRID_MAP         | foxglove.Grid           |
/// | GRID_CHUNK (assembled, once per id) | GRID_MAP         | foxglove.Grid           |
/// | GNSS_FIX                            | GNSS_FIX         | foxglove.LocationFix    |
/// |                                     | GNSS_FIX/status  | orchard.gnss_fix_t      |
/// | ROBOT_POSE, SLAM_POSE, SIM_TRUTH    | same             | foxglove.PoseInFrame    |
/// |                                     | /tf              | foxglove.FrameTransform |
/// | PATH                                | PATH             | foxglove.SceneUpdate    |
/// | PATH_CHUNK (assembled, once per id) | PATH             | foxglove.SceneUpdate    |
/// | TRACKING                            | TRACKING         | orchard.tracking_t      |
/// |                                     | TRACKING/markers | foxglove.SceneUpdate    |
/// | CONTROLLER_STATUS, DRIVE_CMD, ...   | same             | orchard.<type>          |
///
/// Frames: "map" (ENU at the datum), "base_link" (ROBOT_POSE, RTK), "base_slam" (SLAM_POSE),
/// "base_truth" (SIM_TRUTH); a LiDAR sweep with a known pose is placed in "map".
///
/// Grids and paths travel in chunks (GRID_CHUNK from orchard-mapper online, PATH_CHUNK from
/// the planner; lcm_adapt/grid_chunks, lcm_adapt/path_chunks): the converter assembles them
/// with the same assemblers as the planner and the controller and emits the whole grid or path
/// once, when its last chunk arrives. A chunk adds no message of its own; re-publications of a
/// grid or path already shown are counted as duplicates, bad or corrupt chunks as errors.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tools/foxglove/schemas.hpp"

namespace orchard::foxglove {

struct TopicSpec {
  std::string topic;
  Schema schema;
  std::string source_channel;  ///< the LCM channel it comes from
};

struct FoxgloveMessage {
  std::size_t topic_index = 0;  ///< into LcmToFoxglove::topics()
  std::string json;             ///< UTF-8 JSON text
  uint64_t stamp_ns = 0;        ///< the data's own time (publish time) [ns since the epoch]
};

struct ConvertResult {
  bool known_channel = false;   ///< false: not an orchard channel (nothing converted)
  bool ok = true;               ///< false: the bytes do not decode as the channel's type
  std::string error;            ///< why, when !ok
  std::vector<FoxgloveMessage> messages;
};

struct ConverterConfig {
  double track_segment_s = 1.0;              ///< driven-track marker segment length [s]
  double lateral_error_full_scale_m = 0.10;  ///< |e| drawn fully red on the track [m]
  double path_line_width_m = 0.08;           ///< planned path line width [m]
};

/// What the chunk assemblers have seen.
struct ChunkStats {
  uint64_t grid_chunks = 0, grids_assembled = 0;  ///< GRID_CHUNK in, whole grids out
  uint64_t path_chunks = 0, paths_assembled = 0;  ///< PATH_CHUNK in, whole paths out
  uint64_t duplicates = 0;       ///< chunks of a grid or path already held (re-publications)
  uint64_t refused = 0;          ///< invalid, corrupt or undecodable chunks
  uint64_t foreign = 0;          ///< PATH_CHUNK of another path while one was being assembled
};

/// Stateful (the driven track accumulates over TRACKING messages, chunks over GRID_CHUNK and
/// PATH_CHUNK); one per output stream.
class LcmToFoxglove {
 public:
  explicit LcmToFoxglove(ConverterConfig config = {});
  ~LcmToFoxglove();
  LcmToFoxglove(LcmToFoxglove&&) noexcept;
  LcmToFoxglove& operator=(LcmToFoxglove&&) noexcept;

  /// LCM channels whose messages are assembled into another channel's topic: GRID_CHUNK ->
  /// GRID_MAP, PATH_CHUNK -> PATH (the bridge routes them and latches the result).
  static const std::vector<std::pair<std::string, std::string>>& assembled_channels();
  const ChunkStats& chunk_stats() const;

  /// Every topic this converter can produce; indices are stable.
  const std::vector<TopicSpec>& topics() const { return topics_; }
  /// The topic index of an LCM channel's primary topic, if it is an orchard channel.
  std::optional<std::size_t> primary_topic(std::string_view channel) const;

  /// Converts one LCM message received at `log_time_us` [us since the epoch]. Never throws
  /// for bad bytes: the result says what was wrong.
  ConvertResult convert(std::string_view channel, std::span<const uint8_t> data,
                        int64_t log_time_us);

 private:
  struct TrackPoint { double x_m, y_m, lateral_error_m; };
  std::size_t index_of(std::string_view topic) const;
  ConvertResult convert_known(std::string_view channel, std::span<const uint8_t> data,
                              int64_t log_time_us);
  /// TRACKING, and every track_segment_s the driven track since the last segment (coloured
  /// by lateral error) with the look-ahead point as markers.
  void convert_tracking(std::span<const uint8_t> data, int64_t log_time_us, ConvertResult& r);

  void convert_grid_chunk(std::span<const uint8_t> data, int64_t log_time_us, ConvertResult& r);
  void convert_path_chunk(std::span<const uint8_t> data, int64_t log_time_us, ConvertResult& r);

  struct Assemblers;  // lcm_adapt's GridAssembler and PathAssembler (kept out of this header)
  ConverterConfig config_;
  std::unique_ptr<Assemblers> assemblers_;
  std::vector<TopicSpec> topics_;
  std::vector<TrackPoint> track_;  ///< points of the open driven-track segment
  int64_t track_segment_start_us_ = 0;
  int track_segment_count_ = 0;
};

}  // namespace orchard::foxglove
