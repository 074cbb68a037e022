#pragma once
/// LCM event log -> MCAP file for Foxglove (tools/foxglove: the writer and the converters).
/// Every orchard channel keeps its name as the topic with one MCAP message per LCM event;
/// channels the converter does not know are kept as raw LCM bytes (message encoding "lcm",
/// no schema), so the per-channel message counts equal the log's.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "common/grid_map.hpp"
#include "tools/foxglove/lcm_to_foxglove.hpp"
#include "tools/foxglove/mcap_writer.hpp"
#include "lcm_log/event_log.hpp"

namespace orchard::replay {

struct McapExportConfig {
  foxglove::McapWriterConfig writer;
  foxglove::ConverterConfig converter;
  bool keep_unknown_channels = true;  ///< raw LCM bytes for channels without a converter
};

struct McapExportResult {
  foxglove::McapStats stats;
  std::map<std::string, uint64_t> messages_per_topic;
  uint64_t events_read = 0;
  uint64_t events_skipped = 0;          ///< undecodable orchard messages (see errors)
  std::vector<std::string> errors;      ///< each names the byte offset and the channel
};

/// The events of a log in order; nullopt at the end (e.g. lcm_log::EventLogReader::next).
using EventSource = std::function<std::optional<lcm_log::EventView>()>;

/// Writes the events from `next` as MCAP into `out`, one event at a time. `map`, when given,
/// is added once on GRID_MAP at the log's first timestamp (a mission log has no GRID_MAP of its
/// own: the grid came from a file).
McapExportResult export_mcap(const EventSource& next, std::ostream& out,
                             const McapExportConfig& config = {},
                             const std::optional<common::OccupancyGrid>& map = std::nullopt);

/// Streams `log_path` (the project's lcm_log reader: damage is reported with byte offsets in
/// the result's errors and skipped) into `out_path`, written atomically (common/atomic_file).
/// Throws std::runtime_error naming the file on I/O failure.
McapExportResult export_mcap_file(const std::string& log_path, const std::string& out_path,
                                  const McapExportConfig& config = {},
                                  const std::string& map_yaml_path = "");

}  // namespace orchard::replay
