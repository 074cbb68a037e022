#include "lcm_adapt/wire.hpp"

namespace orchard::lcm_adapt {

int32_t read_be_int32(const unsigned char* p) {
  const uint32_t v = (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) |
                     uint32_t{p[3]};
  return static_cast<int32_t>(v);
}

int64_t read_be_int64(const unsigned char* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | uint64_t{p[i]};
  return static_cast<int64_t>(v);
}

WireCursor::WireCursor(const void* data, std::size_t size, const char* type)
    : data_(static_cast<const unsigned char*>(data)), size_(data ? size : 0), type_(type) {}

bool WireCursor::fail(const char* field, const std::string& what) {
  if (error_.empty()) {
    error_ = std::string(type_) + ": " + field + " at byte " + std::to_string(pos_) + " " + what;
  }
  return false;
}

bool WireCursor::fingerprint(int64_t expected) {
  if (!ok()) return false;
  if (remaining() < 8) return fail("fingerprint", "truncated (" + std::to_string(size_) + " bytes)");
  const int64_t got = read_be_int64(data_ + pos_);
  if (got != expected) return fail("fingerprint", "does not match (not this message type)");
  pos_ += 8;
  return true;
}

bool WireCursor::fixed(std::size_t bytes, const char* field) {
  if (!ok()) return false;
  if (remaining() < bytes) return fail(field, "truncated: packet ends at byte " + std::to_string(size_));
  pos_ += bytes;
  return true;
}

bool WireCursor::int32(const char* field, int32_t& value) {
  if (!ok()) return false;
  if (remaining() < 4) return fail(field, "truncated: packet ends at byte " + std::to_string(size_));
  value = read_be_int32(data_ + pos_);
  pos_ += 4;
  return true;
}

bool WireCursor::count(const char* field, int64_t max, int32_t& n) {
  const std::size_t at = pos_;
  if (!int32(field, n)) return false;
  if (n < 0 || n > max) {
    pos_ = at;
    return fail(field, std::to_string(n) + " outside [0, " + std::to_string(max) + "]");
  }
  return true;
}

bool WireCursor::string(const char* field, std::size_t max_bytes) {
  const std::size_t at = pos_;
  int32_t len = 0;
  if (!int32(field, len)) return false;
  // The length counts the terminating NUL: 0 would make decode build a string of SIZE_MAX.
  if (len < 1 || static_cast<std::size_t>(len) > max_bytes + 1) {
    pos_ = at;
    return fail(field, "string length " + std::to_string(len) + " outside [1, " +
                           std::to_string(max_bytes + 1) + "]");
  }
  if (remaining() < static_cast<std::size_t>(len)) {
    pos_ = at;
    return fail(field, "string of " + std::to_string(len) + " bytes overruns the packet (" +
                           std::to_string(size_) + " bytes)");
  }
  pos_ += static_cast<std::size_t>(len);
  return true;
}

bool WireCursor::strings(int32_t n, const char* field, std::size_t max_bytes) {
  for (int32_t i = 0; i < n; ++i) {
    if (!string(field, max_bytes)) return false;
  }
  return ok();
}

bool WireCursor::array(int32_t n, std::size_t element_bytes, const char* field) {
  if (!ok()) return false;
  if (n < 0) return fail(field, "count " + std::to_string(n) + " is negative");
  const auto need = static_cast<uint64_t>(n) * element_bytes;
  if (need > remaining()) {
    return fail(field, std::to_string(n) + " elements need " + std::to_string(need) +
                           " bytes, the packet has " + std::to_string(remaining()) + " left");
  }
  pos_ += static_cast<std::size_t>(need);
  return true;
}

}  // namespace orchard::lcm_adapt
