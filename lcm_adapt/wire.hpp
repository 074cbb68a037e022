#pragma once
/// A bounds-checked walk over LCM-encoded bytes, run before lcm-gen's decode so that no length
/// field read from the wire (a string length, an array count) can make decode allocate more
/// than the packet holds or the configured limit allows. LCM encodes big-endian: an 8-byte type
/// fingerprint, then the fields in order; a string is an int32 length that counts its NUL,
/// then the bytes; an array is its elements back to back, its count being an earlier field.

#include <cstddef>
#include <cstdint>
#include <string>

namespace orchard::lcm_adapt {

class WireCursor {
 public:
  /// `type`: the message type, named in every error ("path_t: ...").
  WireCursor(const void* data, std::size_t size, const char* type);

  /// Reads the 8-byte fingerprint and compares it with `expected` (Msg::getHash()).
  bool fingerprint(int64_t expected);
  /// Skips `bytes` bytes of fixed-size fields.
  bool fixed(std::size_t bytes, const char* field);
  /// Reads an int32 (e.g. an array count) without checking its range.
  bool int32(const char* field, int32_t& value);
  /// Reads an int32 array count and checks 0 <= n <= max.
  bool count(const char* field, int64_t max, int32_t& n);
  /// Checks one string: its length counts the NUL (>= 1), is at most max_bytes and fits.
  bool string(const char* field, std::size_t max_bytes);
  /// Checks `n` strings (an array of strings).
  bool strings(int32_t n, const char* field, std::size_t max_bytes);
  /// Checks that an array of `n` elements of `element_bytes` fits in what is left, and skips it.
  bool array(int32_t n, std::size_t element_bytes, const char* field);

  bool ok() const { return error_.empty(); }
  /// "path_t: num_samples -1 at byte 24 is negative"; empty while ok.
  const std::string& error() const { return error_; }
  std::size_t offset() const { return pos_; }
  std::size_t remaining() const { return size_ - pos_; }

 private:
  bool fail(const char* field, const std::string& what);
  const unsigned char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  const char* type_;
  std::string error_;
};

/// Big-endian int32 at `p` (the LCM wire order).
int32_t read_be_int32(const unsigned char* p);
/// Big-endian int64 at `p`.
int64_t read_be_int64(const unsigned char* p);

}  // namespace orchard::lcm_adapt
