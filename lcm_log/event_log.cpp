#include "lcm_log/event_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace orchard::lcm_log {
namespace {

uint32_t be32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}
uint64_t be64(const uint8_t* p) { return (uint64_t{be32(p)} << 32) | be32(p + 4); }

void put32(std::vector<uint8_t>& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(v >> shift));
}
void put64(std::vector<uint8_t>& out, uint64_t v) {
  put32(out, static_cast<uint32_t>(v >> 32));
  put32(out, static_cast<uint32_t>(v));
}

std::string at_byte(uint64_t offset) { return "at byte " + std::to_string(offset) + ": "; }

/// Why the header at `p` is not a good event, or "" when it is. `available` bytes are readable
/// at `p` (at least min(remain, header + max channel)); `remain` bytes are left in the file.
std::string header_problem(const uint8_t* p, std::size_t available, uint64_t remain,
                           const EventLogLimits& limits) {
  if (remain < kLcmEventHeaderBytes || available < kLcmEventHeaderBytes) {
    return "truncated event header (" + std::to_string(std::min<uint64_t>(remain, available)) +
           " of " + std::to_string(kLcmEventHeaderBytes) + " bytes)";
  }
  const uint32_t sync = be32(p);
  if (sync != kLcmSyncWord) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "bad sync word 0x%08X (expected 0x%08X)", sync, kLcmSyncWord);
    return buf;
  }
  const auto channel_len = static_cast<int32_t>(be32(p + 20));
  const auto data_len = static_cast<int32_t>(be32(p + 24));
  if (channel_len <= 0 || static_cast<std::size_t>(channel_len) > limits.max_channel_bytes) {
    return "implausible channel length " + std::to_string(channel_len);
  }
  if (data_len < 0 || static_cast<std::size_t>(data_len) > limits.max_data_bytes) {
    return "implausible data length " + std::to_string(data_len);
  }
  const uint64_t need = kLcmEventHeaderBytes + static_cast<uint64_t>(channel_len) +
                        static_cast<uint64_t>(data_len);
  if (need > remain) {
    return "truncated event (needs " + std::to_string(need) + " bytes, " +
           std::to_string(remain) + " remain)";
  }
  if (kLcmEventHeaderBytes + static_cast<std::size_t>(channel_len) > available) {
    return "truncated event (channel name cut off)";
  }
  // Channel names are printable ASCII; anything else means the lengths are corrupted.
  for (int32_t i = 0; i < channel_len; ++i) {
    const uint8_t ch = p[kLcmEventHeaderBytes + static_cast<std::size_t>(i)];
    if (ch < 0x20 || ch > 0x7E) {
      return "channel name is not printable (corrupted lengths: channel " +
             std::to_string(channel_len) + ", data " + std::to_string(data_len) + " bytes)";
    }
  }
  return {};
}

std::size_t event_bytes(const uint8_t* p) {
  return kLcmEventHeaderBytes + static_cast<std::size_t>(be32(p + 20)) +
         static_cast<std::size_t>(be32(p + 24));
}

EventView view_at(const uint8_t* p, uint64_t offset) {
  EventView ev;
  ev.offset_bytes = offset;
  ev.event_number = static_cast<int64_t>(be64(p + 4));
  ev.timestamp_us = static_cast<int64_t>(be64(p + 12));
  const auto channel_len = static_cast<std::size_t>(be32(p + 20));
  const auto data_len = static_cast<std::size_t>(be32(p + 24));
  ev.channel = std::string_view(reinterpret_cast<const char*>(p + kLcmEventHeaderBytes),
                                channel_len);
  ev.data = std::span<const uint8_t>(p + kLcmEventHeaderBytes + channel_len, data_len);
  return ev;
}

std::string damage_message(uint64_t offset, const std::string& problem,
                           std::optional<uint64_t> next, uint64_t end) {
  std::string message = at_byte(offset) + problem;
  if (next) {
    message += "; skipped " + std::to_string(*next - offset) + " bytes, resynchronised at byte " +
               std::to_string(*next);
  } else {
    message += "; " + std::to_string(end - offset) + " bytes to the end of the log ignored";
  }
  return message;
}

/// Next position >= from whose header is a good event, or nullopt.
std::optional<std::size_t> find_next_event(std::span<const uint8_t> b, std::size_t from,
                                           const EventLogLimits& limits) {
  for (std::size_t pos = from; pos + 4 <= b.size(); ++pos) {
    const std::size_t remain = b.size() - pos;
    if (be32(b.data() + pos) == kLcmSyncWord &&
        header_problem(b.data() + pos, remain, remain, limits).empty()) {
      return pos;
    }
  }
  return std::nullopt;
}

}  // namespace

EventLog parse_event_log(std::vector<uint8_t> bytes, const EventLogLimits& limits) {
  EventLog log;
  log.bytes = std::move(bytes);
  const std::span<const uint8_t> b(log.bytes);
  log.events.reserve(b.size() / 128 + 1);
  std::size_t pos = 0;
  while (pos < b.size()) {
    const std::size_t remain = b.size() - pos;
    const std::string problem = header_problem(b.data() + pos, remain, remain, limits);
    if (problem.empty()) {
      log.events.push_back(view_at(b.data() + pos, pos));
      pos += event_bytes(b.data() + pos);
      continue;
    }
    const std::optional<std::size_t> next =
        limits.resync ? find_next_event(b, pos + 1, limits) : std::nullopt;
    if (!next && problem.rfind("truncated", 0) == 0) log.truncated = true;
    log.errors.push_back({pos, damage_message(pos, problem, next, b.size())});
    const std::size_t resume = next.value_or(b.size());
    log.bytes_skipped += resume - pos;
    pos = resume;
  }
  return log;
}

EventLog read_event_log(const std::string& path, const EventLogLimits& limits) {
  EventLogReader reader(path, limits);
  struct Stored {
    EventView header;
    std::size_t at = 0;
  };
  EventLog log;
  std::vector<Stored> stored;
  while (const std::optional<EventView> ev = reader.next()) {
    stored.push_back({*ev, log.bytes.size()});
    log.bytes.insert(log.bytes.end(), ev->channel.begin(), ev->channel.end());
    log.bytes.insert(log.bytes.end(), ev->data.begin(), ev->data.end());
  }
  log.events.reserve(stored.size());
  for (const Stored& s : stored) {  // views made once the storage no longer moves
    EventView v = s.header;
    const uint8_t* p = log.bytes.data() + s.at;
    v.channel = std::string_view(reinterpret_cast<const char*>(p), v.channel.size());
    v.data = std::span<const uint8_t>(p + v.channel.size(), v.data.size());
    log.events.push_back(v);
  }
  log.errors = reader.errors();
  log.bytes_skipped = reader.bytes_skipped();
  log.truncated = reader.truncated();
  return log;
}

void append_event(std::vector<uint8_t>& out, int64_t event_number, int64_t timestamp_us,
                  std::string_view channel, std::span<const uint8_t> data) {
  put32(out, kLcmSyncWord);
  put64(out, static_cast<uint64_t>(event_number));
  put64(out, static_cast<uint64_t>(timestamp_us));
  put32(out, static_cast<uint32_t>(channel.size()));
  put32(out, static_cast<uint32_t>(data.size()));
  out.insert(out.end(), channel.begin(), channel.end());
  out.insert(out.end(), data.begin(), data.end());
}

EventLogReader::EventLogReader(const std::string& path, const EventLogLimits& limits)
    : path_(path), limits_(limits), file_(nullptr, &std::fclose) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    throw std::runtime_error("cannot open LCM log '" + path + "': no such file");
  }
  if (std::filesystem::is_directory(status)) {
    throw std::runtime_error("cannot read LCM log '" + path + "': it is a directory");
  }
  file_.reset(std::fopen(path.c_str(), "rb"));
  if (!file_) {
    throw std::runtime_error("cannot open LCM log '" + path + "': " + std::strerror(errno));
  }
  if (std::filesystem::is_regular_file(status)) {
    file_bytes_ = std::filesystem::file_size(path, ec);
    if (ec) file_bytes_ = 0;
  }
}

EventLogReader::~EventLogReader() = default;

std::size_t EventLogReader::fill(std::size_t want) {
  std::size_t have = buf_.size() - head_;
  if (have >= want || eof_) return std::min(have, want);
  if (head_ > 0) {  // drop what was consumed: the buffer stays about one event long
    buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(head_));
    buf_offset_ += head_;
    head_ = 0;
  }
  const std::size_t chunk = std::max<std::size_t>(want - have, 64u << 10);
  while (have < want && !eof_) {
    buf_.resize(have + chunk);
    const std::size_t got = std::fread(buf_.data() + have, 1, chunk, file_.get());
    have += got;
    buf_.resize(have);
    if (got < chunk) {
      if (std::ferror(file_.get())) {
        throw std::runtime_error("LCM log '" + path_ + "': read error at byte " +
                                 std::to_string(buf_offset_ + have) + ": " +
                                 std::strerror(errno));
      }
      eof_ = true;
    }
  }
  return std::min(have, want);
}

bool EventLogReader::at_end() { return fill(1) == 0; }

void EventLogReader::record(uint64_t offset, const std::string& problem,
                            std::optional<uint64_t> next) {
  if (!next && problem.rfind("truncated", 0) == 0) truncated_ = true;
  const uint64_t end = next.value_or(position_bytes());
  errors_.push_back({offset, damage_message(offset, problem, next, end)});
  bytes_skipped_ += end - offset;
}

std::optional<uint64_t> EventLogReader::resync() {
  const std::size_t window = kLcmEventHeaderBytes + limits_.max_channel_bytes;
  ++head_;  // the damaged position itself is not an event
  while (fill(4) == 4) {
    const uint8_t* p = buf_.data() + head_;
    if (be32(p) == kLcmSyncWord) {
      const std::size_t avail = fill(window);
      p = buf_.data() + head_;
      const uint64_t pos = position_bytes();
      const uint64_t remain = file_bytes_ > pos ? file_bytes_ - pos : (eof_ ? avail : UINT64_MAX);
      if (header_problem(p, avail, remain, limits_).empty()) {
        const std::size_t need = event_bytes(p);
        if (fill(need) == need) return pos;
      }
    }
    ++head_;
  }
  head_ = buf_.size();  // the last < 4 bytes cannot hold a sync word
  return std::nullopt;
}

std::optional<EventView> EventLogReader::next() {
  const std::size_t window = kLcmEventHeaderBytes + limits_.max_channel_bytes;
  while (!stopped_ && !at_end()) {
    const uint64_t pos = position_bytes();
    const std::size_t avail = fill(window);
    const uint64_t remain = file_bytes_ > pos ? file_bytes_ - pos : (eof_ ? avail : UINT64_MAX);
    std::string problem = header_problem(buf_.data() + head_, avail, remain, limits_);
    if (problem.empty()) {
      const std::size_t need = event_bytes(buf_.data() + head_);
      const std::size_t got = fill(need);  // the file may have shrunk, or its size is unknown
      if (got == need) {
        const EventView ev = view_at(buf_.data() + head_, pos);
        head_ += need;
        return ev;
      }
      problem = "truncated event (needs " + std::to_string(need) + " bytes, " +
                std::to_string(got) + " remain)";
    }
    if (!limits_.resync) {
      head_ = buf_.size();
      while (!eof_) {  // the rest of the log is not read: count it as skipped
        fill(buf_.size() - head_ + (64u << 10));
        head_ = buf_.size();
      }
      record(pos, problem, std::nullopt);
      stopped_ = true;
      break;
    }
    const std::optional<uint64_t> next = resync();
    record(pos, problem, next);
  }
  return std::nullopt;
}

}  // namespace orchard::lcm_log
