#pragma once
/// LCM event-log reading (the format lcm-logger writes) with byte offsets, so that a truncated
/// or corrupted log yields a clear error naming the byte while the events before it (and any
/// events found after a resynchronisation) are kept.
///
/// Event layout (all big-endian): uint32 sync word 0xEDA1DA01, int64 event number, int64
/// timestamp [us], int32 channel length, int32 data length, channel bytes, data bytes.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace orchard::replay {

inline constexpr uint32_t kLcmSyncWord = 0xEDA1DA01u;
inline constexpr std::size_t kLcmEventHeaderBytes = 28;

/// Limits that separate a plausible event header from garbage.
struct EventLogLimits {
  std::size_t max_channel_bytes = 256;          ///< LCM's own channel-name limit
  std::size_t max_data_bytes = 256u << 20;      ///< largest message accepted [bytes]
  bool resync = true;  ///< after a corrupted header, scan for the next good event
};

/// One event as a view into the log's byte buffer (valid while the EventLog lives).
struct EventView {
  uint64_t offset_bytes = 0;  ///< position of the sync word in the file
  int64_t event_number = 0;
  int64_t timestamp_us = 0;   ///< logger receive time [us]
  std::string_view channel;
  std::span<const uint8_t> data;
};

/// A problem found at a byte position: truncation, bad sync word, implausible lengths.
struct LogError {
  uint64_t offset_bytes = 0;
  std::string message;  ///< already names the byte offset
};

/// The parsed log: events in file order and the errors met on the way.
struct EventLog {
  std::vector<uint8_t> bytes;       ///< the whole file (events view into it)
  std::vector<EventView> events;
  std::vector<LogError> errors;
  uint64_t bytes_skipped = 0;       ///< bytes not covered by a good event
  bool truncated = false;           ///< the last event is cut off
  bool ok() const { return errors.empty(); }
};

/// Parses `bytes` (taken over) into events. Never throws for bad content: problems go to
/// `errors` with their byte offset and every good event is kept.
EventLog parse_event_log(std::vector<uint8_t> bytes, const EventLogLimits& limits = {});

/// Reads a log file and parses it. Throws std::runtime_error naming the path if it cannot be
/// opened or read.
EventLog read_event_log(const std::string& path, const EventLogLimits& limits = {});

/// Serialises one event in the lcm-logger format (for tests and log writing tools).
void append_event(std::vector<uint8_t>& out, int64_t event_number, int64_t timestamp_us,
                  std::string_view channel, std::span<const uint8_t> data);

/// Writes events to `path` atomically (temporary file renamed into place).
void write_file_atomically(const std::string& path, std::span<const uint8_t> bytes);

}  // namespace orchard::replay
