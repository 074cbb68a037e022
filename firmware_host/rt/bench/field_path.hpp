#pragma once
/// The controller benches' shared workload: a 132 m coverage-like path of 10 rows 120 m long,
/// 3 m apart, joined by semicircles of radius 1.5 m, sampled every 5 cm, at 1 m/s.

#include <cmath>
#include <vector>

#include "common/path.hpp"

namespace orchard::firmware::bench {

inline common::Path field_path() {
  std::vector<Eigen::Vector2d> pts;
  for (int row = 0; row < 10; ++row) {
    const double y = row * 3.0;
    const bool east = row % 2 == 0;
    for (double t = 0.0; t < 120.0; t += 0.05) pts.emplace_back(east ? t : 120.0 - t, y);
    if (row == 9) break;
    for (double a = -M_PI / 2; a < M_PI / 2; a += 0.05 / 1.5) {
      pts.emplace_back(east ? 120.0 + 1.5 * std::cos(a) : -1.5 * std::cos(a),
                       y + 1.5 + 1.5 * std::sin(a));
    }
  }
  return common::Path::from_points(pts, 1.0);
}

}  // namespace orchard::firmware::bench
