#pragma once
/// The project's one LCM event-log reader (the format lcm-logger writes). It never trusts a
/// length it has not checked: a truncated or corrupted log yields errors naming the byte offset,
/// the events before the damage (and any found after a resynchronisation) are kept, and nothing
/// is allocated from an unchecked header. liblcm's reader (lcm_eventlog_read_next_event) is not
/// used anywhere: on a corrupted header it calls calloc(INT_MIN) and writes through it.
///
/// Event layout (all big-endian): uint32 sync word 0xEDA1DA01, int64 event number, int64
/// timestamp [us], int32 channel length, int32 data length, channel bytes, data bytes.
///
/// EventLogReader streams a file with a bounded buffer (about one event); parse_event_log and
/// read_event_log give the whole log as a value for tools that need every event at once.

#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace orchard::lcm_log {

inline constexpr uint32_t kLcmSyncWord = 0xEDA1DA01u;
inline constexpr std::size_t kLcmEventHeaderBytes = 28;

/// Limits that separate a plausible event header from garbage.
struct EventLogLimits {
  std::size_t max_channel_bytes = 256;          ///< LCM's own channel-name limit
  std::size_t max_data_bytes = 256u << 20;      ///< largest message accepted [bytes]
  bool resync = true;  ///< after a corrupted header, scan for the next good event
};

/// One event as a view (into the log's buffer, or the reader's until its next call).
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
  std::vector<uint8_t> bytes;       ///< storage the events view into
  std::vector<EventView> events;
  std::vector<LogError> errors;
  uint64_t bytes_skipped = 0;       ///< bytes not covered by a good event
  bool truncated = false;           ///< the last event is cut off
  bool ok() const { return errors.empty(); }
};

/// Parses `bytes` (taken over) into events. Never throws for bad content: problems go to
/// `errors` with their byte offset and every good event is kept.
EventLog parse_event_log(std::vector<uint8_t> bytes, const EventLogLimits& limits = {});

/// Reads a log file through EventLogReader (storing only the good events). Throws
/// std::runtime_error naming the path if it cannot be opened or read.
EventLog read_event_log(const std::string& path, const EventLogLimits& limits = {});

/// Serialises one event in the lcm-logger format (for tests and log writing tools).
void append_event(std::vector<uint8_t>& out, int64_t event_number, int64_t timestamp_us,
                  std::string_view channel, std::span<const uint8_t> data);

/// Streams the events of a log file in order with a bounded buffer. Bad content never throws:
/// it is recorded in errors() (each naming its byte offset), counted in bytes_skipped(), and
/// reading resumes at the next good event when limits.resync is set.
class EventLogReader {
 public:
  /// Opens `path`; throws std::runtime_error naming it if it is missing, a directory or
  /// unreadable.
  explicit EventLogReader(const std::string& path, const EventLogLimits& limits = {});
  ~EventLogReader();
  EventLogReader(const EventLogReader&) = delete;
  EventLogReader& operator=(const EventLogReader&) = delete;

  /// The next good event, or nullopt at the end of the log. The views stay valid until the
  /// next call. Throws std::runtime_error only on an I/O error (naming the path and byte).
  std::optional<EventView> next();

  const std::vector<LogError>& errors() const { return errors_; }
  bool truncated() const { return truncated_; }
  uint64_t bytes_skipped() const { return bytes_skipped_; }
  /// Bytes consumed so far (position in the file) and the file's size (0 when unknown).
  uint64_t position_bytes() const { return buf_offset_ + head_; }
  uint64_t file_bytes() const { return file_bytes_; }
  const std::string& path() const { return path_; }

 private:
  std::size_t fill(std::size_t want);  // ensures `want` bytes from head_ when the file has them
  bool at_end();
  void record(uint64_t offset, const std::string& problem, std::optional<uint64_t> next);
  std::optional<uint64_t> resync();  // position of the next good event after the damage

  std::string path_;
  EventLogLimits limits_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  uint64_t file_bytes_ = 0;
  std::vector<uint8_t> buf_;  // bytes [buf_offset_, buf_offset_ + buf_.size()) of the file
  uint64_t buf_offset_ = 0;
  std::size_t head_ = 0;       // index in buf_ of the next unread byte
  bool eof_ = false;
  std::vector<LogError> errors_;
  uint64_t bytes_skipped_ = 0;
  bool truncated_ = false;
  bool stopped_ = false;  // an error without resync ends the log
};

}  // namespace orchard::lcm_log
