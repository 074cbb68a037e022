#include "tools/replay/mcap_export.hpp"

#include <orchard/grid_map_t.hpp>
#include <orchard_lcm/channels.hpp>

#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/map_server_io.hpp"
#include "lcm_adapt/convert.hpp"
#include "lcm_adapt/encode.hpp"

namespace orchard::replay {
namespace {

std::vector<uint8_t> encode_grid(const common::OccupancyGrid& g, int64_t utime) {
  return lcm_adapt::encode_message(lcm_adapt::to_message(g, utime));
}

uint64_t to_ns(int64_t us) { return static_cast<uint64_t>(std::max<int64_t>(0, us)) * 1000u; }

}  // namespace

McapExportResult export_mcap(const EventSource& next, std::ostream& out,
                             const McapExportConfig& config,
                             const std::optional<common::OccupancyGrid>& map) {
  foxglove::LcmToFoxglove conv(config.converter);
  foxglove::McapWriter writer(out, config.writer);
  std::vector<uint16_t> channel_of_topic;
  for (const foxglove::TopicSpec& t : conv.topics()) {
    const uint16_t schema = writer.add_schema(t.schema.name, t.schema.encoding, t.schema.data);
    channel_of_topic.push_back(writer.add_channel(schema, t.topic, "json",
                                                  {{"lcm_channel", t.source_channel}}));
  }
  std::map<std::string, uint16_t, std::less<>> raw_channels;
  McapExportResult res;
  auto write = [&](const foxglove::ConvertResult& r, int64_t log_time_us) {
    for (const foxglove::FoxgloveMessage& m : r.messages) {
      const auto* p = reinterpret_cast<const uint8_t*>(m.json.data());
      writer.write_message(channel_of_topic[m.topic_index], to_ns(log_time_us), m.stamp_ns,
                           {p, m.json.size()});
      ++res.messages_per_topic[conv.topics()[m.topic_index].topic];
    }
  };
  bool first = true;
  for (std::optional<lcm_log::EventView> e = next(); e; e = next()) {
    const lcm_log::EventView& ev = *e;
    if (first && map) {
      const std::vector<uint8_t> bytes = encode_grid(*map, ev.timestamp_us);
      write(conv.convert(orchard::channels::kGridMap, bytes, ev.timestamp_us), ev.timestamp_us);
    }
    first = false;
    ++res.events_read;
    const foxglove::ConvertResult r = conv.convert(ev.channel, ev.data, ev.timestamp_us);
    if (!r.known_channel) {
      if (!config.keep_unknown_channels) continue;
      auto it = raw_channels.find(ev.channel);
      if (it == raw_channels.end()) {
        it = raw_channels.emplace(std::string(ev.channel),
                                  writer.add_channel(0, std::string(ev.channel), "lcm")).first;
      }
      writer.write_message(it->second, to_ns(ev.timestamp_us), to_ns(ev.timestamp_us), ev.data);
      ++res.messages_per_topic[std::string(ev.channel)];
      continue;
    }
    if (!r.ok) {
      ++res.events_skipped;
      res.errors.push_back("at byte " + std::to_string(ev.offset_bytes) + ": " +
                           std::string(ev.channel) + ": " + r.error);
      continue;
    }
    write(r, ev.timestamp_us);
  }
  res.stats = writer.finish();
  return res;
}

McapExportResult export_mcap_file(const std::string& log_path, const std::string& out_path,
                                  const McapExportConfig& config,
                                  const std::string& map_yaml_path) {
  std::optional<common::OccupancyGrid> map;
  if (!map_yaml_path.empty()) map = common::read_map_server(map_yaml_path);
  lcm_log::EventLogReader reader(log_path);
  McapExportResult res;
  common::write_file_atomically(out_path, [&](std::ostream& f) {
    res = export_mcap([&reader] { return reader.next(); }, f, config, map);
  });
  std::vector<std::string> damage;
  for (const lcm_log::LogError& e : reader.errors()) damage.push_back(e.message);
  res.errors.insert(res.errors.begin(), damage.begin(), damage.end());
  return res;
}

}  // namespace orchard::replay
