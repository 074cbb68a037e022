#include "tools/replay/event_log.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace orchard::replay {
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

/// Why the header at `pos` is not a good event, or "" when it is.
std::string header_problem(std::span<const uint8_t> b, std::size_t pos,
                           const EventLogLimits& limits) {
  const std::size_t remain = b.size() - pos;
  if (remain < kLcmEventHeaderBytes) {
    return "truncated event header (" + std::to_string(remain) + " of " +
           std::to_string(kLcmEventHeaderBytes) + " bytes)";
  }
  const uint8_t* p = b.data() + pos;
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
  const std::size_t need = kLcmEventHeaderBytes + static_cast<std::size_t>(channel_len) +
                           static_cast<std::size_t>(data_len);
  if (need > remain) {
    return "truncated event (needs " + std::to_string(need) + " bytes, " +
           std::to_string(remain) + " remain)";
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

EventView view_at(std::span<const uint8_t> b, std::size_t pos) {
  const uint8_t* p = b.data() + pos;
  EventView ev;
  ev.offset_bytes = pos;
  ev.event_number = static_cast<int64_t>(be64(p + 4));
  ev.timestamp_us = static_cast<int64_t>(be64(p + 12));
  const auto channel_len = static_cast<std::size_t>(be32(p + 20));
  const auto data_len = static_cast<std::size_t>(be32(p + 24));
  ev.channel = std::string_view(reinterpret_cast<const char*>(p + kLcmEventHeaderBytes),
                                channel_len);
  ev.data = b.subspan(pos + kLcmEventHeaderBytes + channel_len, data_len);
  return ev;
}

/// Next position >= from whose header is a good event, or b.size().
std::size_t find_next_event(std::span<const uint8_t> b, std::size_t from,
                            const EventLogLimits& limits) {
  for (std::size_t pos = from; pos + 4 <= b.size(); ++pos) {
    if (be32(b.data() + pos) == kLcmSyncWord && header_problem(b, pos, limits).empty()) {
      return pos;
    }
  }
  return b.size();
}

}  // namespace

EventLog parse_event_log(std::vector<uint8_t> bytes, const EventLogLimits& limits) {
  EventLog log;
  log.bytes = std::move(bytes);
  const std::span<const uint8_t> b(log.bytes);
  log.events.reserve(b.size() / 128 + 1);
  std::size_t pos = 0;
  while (pos < b.size()) {
    const std::string problem = header_problem(b, pos, limits);
    if (problem.empty()) {
      log.events.push_back(view_at(b, pos));
      pos = log.events.back().data.data() + log.events.back().data.size() - b.data();
      continue;
    }
    std::size_t next = limits.resync ? find_next_event(b, pos + 1, limits) : b.size();
    if (next == b.size() && problem.rfind("truncated", 0) == 0) log.truncated = true;
    std::string message = at_byte(pos) + problem;
    if (next < b.size()) {
      message += "; skipped " + std::to_string(next - pos) + " bytes, resynchronised at byte " +
                 std::to_string(next);
    } else {
      message += "; " + std::to_string(b.size() - pos) + " bytes to the end of the log ignored";
    }
    log.errors.push_back({pos, std::move(message)});
    log.bytes_skipped += next - pos;
    pos = next;
  }
  return log;
}

EventLog read_event_log(const std::string& path, const EventLogLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open LCM log '" + path + "'");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  std::vector<uint8_t> bytes(static_cast<std::size_t>(size < 0 ? 0 : size));
  if (!bytes.empty() && !in.read(reinterpret_cast<char*>(bytes.data()), size)) {
    throw std::runtime_error("cannot read LCM log '" + path + "'");
  }
  return parse_event_log(std::move(bytes), limits);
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

void write_file_atomically(const std::string& path, std::span<const uint8_t> bytes) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace orchard::replay
