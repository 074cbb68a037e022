#pragma once
/// The bridge's core: LCM messages (channel, bytes, receive time) in, Foxglove messages out to
/// a sink, through the same converters as the MCAP export (tools/foxglove). Knows nothing of
/// sockets or LCM handles, so it is tested by feeding events.

#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tools/foxglove/lcm_to_foxglove.hpp"
#include "tools/foxglove_bridge/ws_protocol.hpp"

namespace orchard::foxglove_bridge {

struct BridgeConfig {
  std::string address = "127.0.0.1";    ///< interface address to bind (0.0.0.0: all)
  int port = 8765;                      ///< TCP port
  std::string lcm_url;                  ///< "" = LCM's default
  double max_buffered_mb = 16.0;        ///< per client before dropping [MiB]
  double lidar_max_rate_hz = 2.0;       ///< LIDAR_POINTS forwarded at most this often [Hz]
  std::string log_level = "info";

  bool operator==(const BridgeConfig&) const = default;
};

/// The bridge's front door: config/foxglove_bridge.yaml at `path` (empty: the built-in
/// defaults, which equal the shipped file), then the `--set key=value` overrides. The bridge
/// takes no robot or site description, so a robot./site. key is unknown like any other. Throws
/// common::ConfigError naming the file (or "--set"), the line and the key.
BridgeConfig load_bridge_config(const std::string& path,
                                const std::vector<std::string>& overrides = {});

struct BridgeStats {
  uint64_t received = 0;        ///< LCM messages seen
  uint64_t forwarded = 0;       ///< Foxglove messages handed to the sink
  uint64_t rate_limited = 0;    ///< LiDAR sweeps skipped by lidar_max_rate_hz
  uint64_t undecodable = 0;     ///< orchard channels whose bytes did not decode
  uint64_t unknown_channel = 0; ///< channels without a converter
  std::string last_error;
};

class Bridge {
 public:
  /// channel id (1-based topic index), timestamp [ns], JSON payload, latch.
  using Sink = std::function<void(uint32_t, uint64_t, std::string, bool)>;
  /// Whether anyone watches a channel id (skip converting otherwise).
  using Wanted = std::function<bool(uint32_t)>;

  Bridge(const BridgeConfig& config, Sink sink, Wanted wanted);

  /// What to advertise: every topic the converters produce.
  std::vector<WsChannel> channels() const;
  /// Handles one LCM message received at `receive_time_us` [us since the epoch].
  void on_lcm(std::string_view channel, std::span<const uint8_t> data, int64_t receive_time_us);
  const BridgeStats& stats() const { return stats_; }

 private:
  BridgeConfig config_;
  Sink sink_;
  Wanted wanted_;
  foxglove::LcmToFoxglove converter_;
  std::map<std::string, std::vector<uint32_t>, std::less<>> outputs_;  ///< channel -> ids
  int64_t last_lidar_us_ = 0;
  BridgeStats stats_;
};

}  // namespace orchard::foxglove_bridge
