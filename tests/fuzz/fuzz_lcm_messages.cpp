// Every orchard LCM message as it arrives off the network, through the same validated decode
// the subscribers use (lcm_adapt: wire walk against the packet size and limits, lcm-gen decode
// inside a try, then finiteness, frames, arc length), then the converters to core values.
// The first byte picks the message type. A decode that throws, or a value that does not
// re-encode, is a bug.
#include <cstdint>
#include <vector>

#include "lcm_adapt/convert.hpp"
#include "lcm_adapt/decode.hpp"
#include "lcm_adapt/path_chunks.hpp"
#include "mapping/io/lcm_convert.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace la = orchard::lcm_adapt;

namespace {

template <class Msg>
void reencode(const la::Decoded<Msg>& d) {
  if (d.ok() == !d.error.empty()) __builtin_trap();  // a value xor a reason
  if (!d) return;
  std::vector<std::uint8_t> again(static_cast<std::size_t>(d.value->getEncodedSize()));
  if (d.value->encode(again.data(), 0, static_cast<int>(again.size())) < 0) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t* p = data + 1;
  const std::size_t n = size - 1;
  const la::Limits limits;
  switch (data[0] % 16) {
    case 0: (void)la::decode_path(p, n, limits); break;
    case 1: (void)la::decode_grid_map(p, n, limits); break;
    case 2: {
      const auto m = la::decode_point_cloud(p, n, limits);
      reencode(m);
      if (m) {
        try {
          (void)orchard::mapping::io::to_frame(*m.value);
        } catch (const std::invalid_argument&) {
        }
      }
      break;
    }
    case 3: {
      const auto m = la::decode_gnss_fix(p, n, limits);
      if (m) (void)orchard::mapping::io::to_gnss(*m.value);
      break;
    }
    case 4: {
      const auto c = la::decode_path_chunk(p, n, limits);
      reencode(c);
      if (c) {
        la::PathAssembler a({});
        (void)a.add(*c.value, 0);
        (void)a.request(0);
      }
      break;
    }
    case 5: reencode(la::decode_control_request(p, n, limits)); break;
    case 6: reencode(la::decode_controller_status(p, n, limits)); break;
    case 7: reencode(la::decode_path_request(p, n, limits)); break;
    case 8: reencode(la::decode_mapper_status(p, n, limits)); break;
    case 9: reencode(la::decode_plan_request(p, n, limits)); break;
    case 10: reencode(la::decode_planner_status(p, n, limits)); break;
    case 11: reencode(la::decode_robot_pose(p, n, limits)); break;
    case 12: reencode(la::decode_path_msg(p, n, limits)); break;
    case 13: reencode(la::decode_grid_map_msg(p, n, limits)); break;
    default: reencode(la::decode_tracking(p, n, limits)); break;
  }
  return 0;
}
