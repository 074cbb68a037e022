// Every orchard LCM message as it arrives off the network: lcm-gen's decode (which throws
// length_error/bad_alloc on hostile array sizes: caught here as every handler must), then the
// converters the subscribers use. The first byte picks the message type.
//
// When the lcm_adapt library (issue 15 part 1) lands, its validated decode replaces the
// decode + converter pairs below.
#include <orchard/chassis_state_t.hpp>
#include <orchard/control_request_t.hpp>
#include <orchard/controller_status_t.hpp>
#include <orchard/drive_cmd_t.hpp>
#include <orchard/gnss_fix_t.hpp>
#include <orchard/grid_map_t.hpp>
#include <orchard/mapper_status_t.hpp>
#include <orchard/path_t.hpp>
#include <orchard/plan_request_t.hpp>
#include <orchard/planner_status_t.hpp>
#include <orchard/point_cloud_t.hpp>
#include <orchard/robot_pose_t.hpp>
#include <orchard/tracking_t.hpp>

#include <new>
#include <stdexcept>

#include "firmware_host/app/lcm_convert.hpp"
#include "mapping/io/lcm_convert.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

template <class Msg>
bool decode(Msg& m, const std::uint8_t* data, std::size_t size) {
  try {
    return m.decode(data, 0, static_cast<int>(size)) >= 0;
  } catch (const std::length_error&) {
  } catch (const std::bad_alloc&) {
  }
  return false;
}

template <class Msg>
void decode_only(const std::uint8_t* data, std::size_t size) {
  Msg m{};
  if (decode(m, data, size)) {
    std::vector<std::uint8_t> again(static_cast<std::size_t>(m.getEncodedSize()));
    if (m.encode(again.data(), 0, static_cast<int>(again.size())) < 0) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t* p = data + 1;
  const std::size_t n = size - 1;
  switch (data[0] % 13) {
    case 0: {
      orchard::path_t m{};
      std::string error;
      if (decode(m, p, n)) (void)orchard::firmware::to_core(m, error);
      break;
    }
    case 1: {
      orchard::grid_map_t m{};
      if (decode(m, p, n)) {
        try {
          (void)orchard::mapping::io::to_grid(m);
        } catch (const std::invalid_argument&) {
        }
      }
      break;
    }
    case 2: {
      orchard::point_cloud_t m{};
      if (decode(m, p, n)) {
        try {
          (void)orchard::mapping::io::to_frame(m);
        } catch (const std::invalid_argument&) {
        }
      }
      break;
    }
    case 3: {
      orchard::gnss_fix_t m{};
      if (decode(m, p, n)) (void)orchard::mapping::io::to_gnss(m);
      break;
    }
    case 4: decode_only<orchard::chassis_state_t>(p, n); break;
    case 5: decode_only<orchard::control_request_t>(p, n); break;
    case 6: decode_only<orchard::controller_status_t>(p, n); break;
    case 7: decode_only<orchard::drive_cmd_t>(p, n); break;
    case 8: decode_only<orchard::mapper_status_t>(p, n); break;
    case 9: decode_only<orchard::plan_request_t>(p, n); break;
    case 10: decode_only<orchard::planner_status_t>(p, n); break;
    case 11: decode_only<orchard::robot_pose_t>(p, n); break;
    default: decode_only<orchard::tracking_t>(p, n); break;
  }
  return 0;
}
