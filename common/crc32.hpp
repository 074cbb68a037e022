#pragma once
// CRC-32 (IEEE 802.3 / zlib: reflected polynomial 0xEDB88320, init and final xor 0xFFFFFFFF),
// the checksum of chunked path delivery and of MCAP records.

#include <cstdint>
#include <span>

namespace orchard::common {

/// CRC-32 of `bytes`, continuing from `crc` (start with 0): crc32(b, crc32(a)) == crc32(a + b).
uint32_t crc32(std::span<const uint8_t> bytes, uint32_t crc = 0);

}  // namespace orchard::common
