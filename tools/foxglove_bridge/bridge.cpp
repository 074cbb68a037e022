#include "tools/foxglove_bridge/bridge.hpp"

#include <orchard_lcm/channels.hpp>

#include <algorithm>

#include "common/config.hpp"
#include "description/description.hpp"

namespace orchard::foxglove_bridge {

namespace {

void read_bridge(const common::ConfigReader& r, BridgeConfig& c) {
  r.read("bind.address", c.address);
  r.read("bind.port", c.port, 1, 65535);
  r.read("lcm.url", c.lcm_url);
  r.read("limits.max_buffered_mb", c.max_buffered_mb, 0.1, 4096.0);
  r.read("limits.lidar_max_rate_hz", c.lidar_max_rate_hz, 0.0, 100.0);
  r.read("log_level", c.log_level);
}

}  // namespace

BridgeConfig load_bridge_config(const std::string& path,
                                const std::vector<std::string>& overrides) {
  BridgeConfig c;
  description::read_file_and_overrides(path, overrides, c, read_bridge);
  return c;
}

Bridge::Bridge(const BridgeConfig& config, Sink sink, Wanted wanted)
    : config_(config), sink_(std::move(sink)), wanted_(std::move(wanted)) {
  const auto& topics = converter_.topics();
  std::vector<uint32_t> tf;
  for (std::size_t i = 0; i < topics.size(); ++i) {
    if (topics[i].source_channel.empty()) tf.push_back(static_cast<uint32_t>(i + 1));
  }
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const std::string& src = topics[i].source_channel;
    if (src.empty()) continue;
    std::vector<uint32_t>& ids = outputs_[src];
    ids.push_back(static_cast<uint32_t>(i + 1));
    if (src == orchard::channels::kRobotPose || src == orchard::channels::kSlamPose ||
        src == orchard::channels::kSimTruth) {
      ids.insert(ids.end(), tf.begin(), tf.end());  // poses also feed /tf
    }
  }
  // GRID_CHUNK and PATH_CHUNK are assembled into the GRID_MAP and PATH topics.
  for (const auto& [chunks, whole] : foxglove::LcmToFoxglove::assembled_channels()) {
    if (const auto it = outputs_.find(whole); it != outputs_.end()) outputs_[chunks] = it->second;
  }
}

std::vector<WsChannel> Bridge::channels() const {
  std::vector<WsChannel> out;
  const auto& topics = converter_.topics();
  for (std::size_t i = 0; i < topics.size(); ++i) {
    out.push_back({static_cast<uint32_t>(i + 1), topics[i].topic, "json", topics[i].schema.name,
                   topics[i].schema.data, topics[i].schema.encoding});
  }
  return out;
}

void Bridge::on_lcm(std::string_view channel, std::span<const uint8_t> data,
                    int64_t receive_time_us) {
  ++stats_.received;
  namespace ch = orchard::channels;
  const auto outputs = outputs_.find(channel);
  if (outputs == outputs_.end()) {
    ++stats_.unknown_channel;
    return;
  }
  // The map and the path come rarely and matter to every client that connects later: always
  // converted (their chunks always assembled) and latched. TRACKING always feeds the
  // accumulated driven-track markers.
  const bool latch = channel == ch::kGridMap || channel == ch::kPath ||
                     channel == ch::kGridChunk || channel == ch::kPathChunk;
  const bool watched = std::any_of(outputs->second.begin(), outputs->second.end(), wanted_);
  if (!latch && !watched && channel != ch::kTracking) return;
  if (channel == ch::kLidarPoints && config_.lidar_max_rate_hz > 0.0) {
    const auto min_gap_us = static_cast<int64_t>(1e6 / config_.lidar_max_rate_hz);
    if (last_lidar_us_ != 0 && receive_time_us - last_lidar_us_ < min_gap_us) {
      ++stats_.rate_limited;
      return;
    }
    last_lidar_us_ = receive_time_us;
  }
  const foxglove::ConvertResult r = converter_.convert(channel, data, receive_time_us);
  if (!r.ok) {
    ++stats_.undecodable;
    stats_.last_error = std::string(channel) + ": " + r.error;
    return;
  }
  for (const foxglove::FoxgloveMessage& m : r.messages) {
    const auto id = static_cast<uint32_t>(m.topic_index + 1);
    if (!latch && !wanted_(id)) continue;
    sink_(id, static_cast<uint64_t>(std::max<int64_t>(0, receive_time_us)) * 1000u, m.json,
          latch);
    ++stats_.forwarded;
  }
}

}  // namespace orchard::foxglove_bridge
