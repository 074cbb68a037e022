#pragma once
/// Test helper: a grid path is valid when every cell is free, every step goes to one of the 8
/// neighbours, and no diagonal step cuts a blocked corner.

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "planner/core/astar.hpp"

namespace orchard::planner::testing {

inline void expect_valid_path(const GridPathResult& r, const std::vector<uint8_t>& blocked,
                              int w) {
  for (std::size_t i = 0; i < r.cells.size(); ++i) {
    const auto& c = r.cells[i];
    ASSERT_FALSE(blocked[c.y() * w + c.x()]) << "through an obstacle at " << c.transpose();
    if (i == 0) continue;
    const Eigen::Vector2i d = c - r.cells[i - 1];
    ASSERT_LE(d.cwiseAbs().maxCoeff(), 1);
    if (d.x() != 0 && d.y() != 0) {  // no corner cutting
      ASSERT_FALSE(blocked[r.cells[i - 1].y() * w + c.x()]);
      ASSERT_FALSE(blocked[c.y() * w + r.cells[i - 1].x()]);
    }
  }
}

}  // namespace orchard::planner::testing
