#pragma once
/// The bytes of an LCM message as lcm-gen's encoder writes them: what LCM sends and lcm-logger
/// records. The one place a program or test turns a message into bytes by hand.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace orchard::lcm_adapt {

template <class Message>
std::vector<uint8_t> encode_message(const Message& m) {
  std::vector<uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

}  // namespace orchard::lcm_adapt
