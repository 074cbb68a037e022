#pragma once
/// The simulated OS1-64 scan (tools/vineyard) as the mapper's core Scan: every returning pixel
/// becomes a point with its beam as ring, its time and its intensity. Shared by the vineyard
/// SLAM test and the Table 1 evaluation, which live here so the product never includes tools/.

#include <cstddef>
#include <cstdint>

#include "mapping/core/types.hpp"
#include "tools/vineyard/lidar.hpp"

namespace orchard::mapping::testing {

inline Scan to_core(const vineyard::Scan& s) {
  Scan out;
  out.stamp_s = s.t_start_s;
  for (int r = 0; r < s.rows; ++r) {
    for (int c = 0; c < s.cols; ++c) {
      const auto k = static_cast<std::size_t>(r * s.cols + c);
      if (s.range_m[k] <= 0.f) continue;
      out.points_lidar.emplace_back(s.xyz[3 * k], s.xyz[3 * k + 1], s.xyz[3 * k + 2]);
      out.ring.push_back(static_cast<std::uint16_t>(r));
      out.time_s.push_back(s.time_s[k]);
      out.intensity.push_back(s.intensity[k]);
    }
  }
  return out;
}

}  // namespace orchard::mapping::testing
