#include "common/crc32.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <random>
#include <string_view>
#include <vector>

namespace orchard::common {
namespace {

TEST(Crc32, MatchesTheStandardCheckValue) {
  // The CRC-32/ISO-HDLC check value for "123456789" (as in zlib, PNG, Ethernet, MCAP).
  const std::string_view s = "123456789";
  const auto* d = reinterpret_cast<const uint8_t*>(s.data());
  EXPECT_EQ(crc32({d, s.size()}), 0xCBF43926u);
  // Continuation equals one pass.
  EXPECT_EQ(crc32({d + 4, 5}, crc32({d, 4})), 0xCBF43926u);
}

TEST(Crc32, AgreesWithZlibOnRandomBytes) {
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> byte(0, 255), len(0, 5000);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<uint8_t> b(static_cast<std::size_t>(len(rng)));
    for (auto& v : b) v = static_cast<uint8_t>(byte(rng));
    const uLong ref = ::crc32(::crc32(0L, Z_NULL, 0), b.data(), static_cast<uInt>(b.size()));
    EXPECT_EQ(crc32(b), static_cast<uint32_t>(ref)) << "length " << b.size();
  }
}

}  // namespace
}  // namespace orchard::common
