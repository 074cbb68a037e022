#pragma once
/// The PCD header checked by us before PCL sees the file. PCL 1.13's PCDReader::readHeader
/// trusts the header: SIZE/TYPE/COUNT lines out of order or of another length than FIELDS, a
/// negative or huge POINTS, WIDTH x HEIGHT overflowing, corrupt the heap or read past the data.
/// This parser accepts only the canonical header (the order of the PCD v0.7 specification),
/// with every size bounded and every count consistent with the others and with the file's
/// length, so PCL is handed nothing it could misread.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace orchard::mapping::io {

struct PcdHeaderLimits {
  std::size_t max_header_bytes = 65'536;   ///< the DATA line must end within this [bytes]
  std::size_t max_fields = 256;
  std::uint64_t max_point_bytes = 65'536;  ///< one point, all fields and counts [bytes]
  std::uint64_t max_points = 1ull << 28;   ///< WIDTH x HEIGHT
};

enum class PcdData { kAscii, kBinary, kBinaryCompressed };

struct PcdField {
  std::string name;
  unsigned size_bytes = 4;   ///< of one element: 1, 2, 4 or 8
  char type = 'F';           ///< I (signed), U (unsigned) or F (float, size 4 or 8)
  std::uint32_t count = 1;   ///< elements per point
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t width = 0, height = 0, points = 0;
  PcdData data = PcdData::kAscii;
  std::uint64_t data_offset_bytes = 0;  ///< first byte after the DATA line
  std::uint64_t point_bytes() const;    ///< sum of size x count over the fields
  std::uint64_t values_per_point() const;  ///< sum of count over the fields
};

/// A header, or why the file is refused ("line N: ..." or "data: ...").
struct PcdHeaderCheck {
  std::optional<PcdHeader> header;
  std::string error;
  explicit operator bool() const { return header.has_value(); }
};

/// Checks the header found at the start of `head` (the file's first bytes: at least
/// max_header_bytes + 8 of them when the file is that long) against `file_bytes`, the file's
/// whole length: binary data must hold POINTS x point bytes, compressed data must declare
/// exactly that uncompressed size and a compressed size that fits, ASCII data must have at
/// least two bytes per value. Never throws for bad input.
PcdHeaderCheck check_pcd_header(std::string_view head, std::uint64_t file_bytes,
                                const PcdHeaderLimits& limits = {});

}  // namespace orchard::mapping::io
