#pragma once
/// Test helper (header-only): an in-memory LCM event log of `n` DRIVE_CMD events written by
/// lcm_log::append_event, event i at logger time 1 s + 20 ms * i with utime 1 ms * i, cycle i and
/// v 0.01 * i m/s; `offsets` gets the byte offset of every event.

#include <orchard/drive_cmd_t.hpp>
#include <orchard_lcm/channels.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lcm_adapt/encode.hpp"
#include "lcm_log/event_log.hpp"

namespace orchard::lcm_log::testing {

inline std::vector<uint8_t> drive_log(int n, std::vector<std::size_t>* offsets = nullptr) {
  std::vector<uint8_t> out;
  for (int i = 0; i < n; ++i) {
    orchard::drive_cmd_t m{};
    m.utime = 1000 * i;
    m.cycle = i;
    m.v_mps = 0.01 * i;
    if (offsets) offsets->push_back(out.size());
    append_event(out, i, 1'000'000 + 20'000 * i, channels::kDriveCmd,
                 lcm_adapt::encode_message(m));
  }
  return out;
}

}  // namespace orchard::lcm_log::testing
