// AgileX V2 CAN frames from the bus: id, DLC and payload as the chassis (or a stranger on the
// bus) sends them, through every decoder, and what decodes re-encoded.
#include <algorithm>
#include <cstring>

#include "firmware_host/drivers/agilex_protocol.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orchard::firmware;
  std::size_t at = 0;
  while (at + 5 <= size) {  // frames: 4 bytes id (LE), 1 byte DLC, then up to 8 bytes
    can_frame f{};
    std::uint32_t id = 0;
    std::memcpy(&id, data + at, 4);
    f.can_id = id;
    f.can_dlc = data[at + 4];  // not clipped: a hostile DLC must be refused by the decoder
    at += 5;
    const std::size_t n = std::min<std::size_t>({8, size - at, f.can_dlc});
    std::memcpy(f.data, data + at, n);
    at += n;
    const DecodeResult r = decode_feedback(f);
    (void)r.ok();
    if (const auto cmd = decode_motion_command(f)) (void)encode_motion_command(*cmd);
    if (const auto mode = decode_control_mode(f)) (void)encode_control_mode(*mode);
    if (const auto clear = decode_error_clear(f)) (void)encode_error_clear(*clear);
  }
  return 0;
}
