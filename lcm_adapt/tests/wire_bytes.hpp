#pragma once
// Test helpers: encode a message to bytes and patch big-endian fields, as a hostile sender would.

#include <cstdint>
#include <vector>

namespace orchard::lcm_adapt::test {

template <class Msg>
std::vector<unsigned char> encode(const Msg& m) {
  std::vector<unsigned char> b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

inline void put_be_int32(std::vector<unsigned char>& b, std::size_t at, int32_t v) {
  const auto u = static_cast<uint32_t>(v);
  for (int i = 0; i < 4; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<unsigned char>(u >> (24 - 8 * i));
}

}  // namespace orchard::lcm_adapt::test
