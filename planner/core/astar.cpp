#include "planner/core/astar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace orchard::planner {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;
constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};

// Heading index 0..7 of the step from parent to child (-1 for none).
int direction_of(int dx, int dy) {
  for (int d = 0; d < 8; ++d) {
    if (kDx[d] == dx && kDy[d] == dy) return d;
  }
  return -1;
}

// Min-heap order on f, ties towards larger g (deeper nodes finish first).
bool heap_less(double fa, double ga, double fb, double gb) {
  return fa > fb || (fa == fb && ga < gb);
}

}  // namespace

double octile_distance(const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
  const int dx = std::abs(a.x() - b.x());
  const int dy = std::abs(a.y() - b.y());
  return (kSqrt2 - 1.0) * std::min(dx, dy) + std::max(dx, dy);
}

AStar::AStar(const AStarConfig& config) : config_(config) {}

void AStar::prepare(std::size_t cells) {
  if (g_.size() != cells) {
    g_.assign(cells, 0.0);
    parent_.assign(cells, -1);
    seen_stamp_.assign(cells, 0);
    closed_stamp_.assign(cells, 0);
    stamp_ = 0;
  }
  if (++stamp_ == 0) {  // wrapped: clear once every 2^32 queries
    std::fill(seen_stamp_.begin(), seen_stamp_.end(), 0);
    std::fill(closed_stamp_.begin(), closed_stamp_.end(), 0);
    stamp_ = 1;
  }
  heap_.clear();
}

void AStar::push(const HeapEntry& e) {
  heap_.push_back(e);
  std::push_heap(heap_.begin(), heap_.end(), [](const HeapEntry& a, const HeapEntry& b) {
    return heap_less(a.f, a.g, b.f, b.g);
  });
}

AStar::HeapEntry AStar::pop() {
  std::pop_heap(heap_.begin(), heap_.end(), [](const HeapEntry& a, const HeapEntry& b) {
    return heap_less(a.f, a.g, b.f, b.g);
  });
  const HeapEntry e = heap_.back();
  heap_.pop_back();
  return e;
}

GridPathResult AStar::plan(const SearchGrid& grid, const Eigen::Vector2i& start,
                           const Eigen::Vector2i& goal) {
  GridPathResult out;
  const auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < grid.width && y < grid.height; };
  const std::size_t n = static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
  if (grid.width <= 0 || grid.height <= 0 || grid.blocked.size() != n ||
      (!grid.cost.empty() && grid.cost.size() != n)) {
    out.reason = "search grid sizes are inconsistent";
    return out;
  }
  const auto idx = [&](int x, int y) { return static_cast<int32_t>(y * grid.width + x); };
  if (!inside(start.x(), start.y())) { out.reason = "start lies outside the map"; return out; }
  if (!inside(goal.x(), goal.y())) { out.reason = "goal lies outside the map"; return out; }
  if (grid.blocked[idx(start.x(), start.y())]) { out.reason = "start lies inside an (inflated) obstacle"; return out; }
  if (grid.blocked[idx(goal.x(), goal.y())]) { out.reason = "goal lies inside an (inflated) obstacle"; return out; }

  prepare(n);
  const bool use_cost = config_.use_cost && !grid.cost.empty();
  const double w = config_.heuristic_weight;
  const int32_t s = idx(start.x(), start.y());
  const int32_t t = idx(goal.x(), goal.y());
  g_[s] = 0.0;
  parent_[s] = -1;
  seen_stamp_[s] = stamp_;
  push({w * octile_distance(start, goal), 0.0, s});
  while (!heap_.empty()) {
    const HeapEntry cur = pop();
    if (closed_stamp_[cur.index] == stamp_ || cur.g > g_[cur.index]) continue;  // stale
    closed_stamp_[cur.index] = stamp_;
    ++out.expansions;
    if (cur.index == t) break;
    const int cx = cur.index % grid.width;
    const int cy = cur.index / grid.width;
    int incoming = -1;
    if (config_.turn_penalty > 0.0 && parent_[cur.index] >= 0) {
      const int32_t p = parent_[cur.index];
      incoming = direction_of(cx - p % grid.width, cy - p / grid.width);
    }
    for (int d = 0; d < 8; ++d) {
      const int nx = cx + kDx[d], ny = cy + kDy[d];
      if (!inside(nx, ny)) continue;
      const int32_t ni = idx(nx, ny);
      if (grid.blocked[ni] || closed_stamp_[ni] == stamp_) continue;
      const bool diagonal = (d & 1) != 0;
      // No corner cutting: both orthogonal neighbours of a diagonal step must be free.
      if (diagonal && (grid.blocked[idx(nx, cy)] || grid.blocked[idx(cx, ny)])) continue;
      double step = diagonal ? kSqrt2 : 1.0;
      if (use_cost) step *= 1.0 + grid.cost[ni];
      if (incoming >= 0) {
        const int turn = std::abs(d - incoming);
        step += config_.turn_penalty * std::min(turn, 8 - turn);
      }
      const double g = cur.g + step;
      if (seen_stamp_[ni] == stamp_ && g >= g_[ni]) continue;
      seen_stamp_[ni] = stamp_;
      g_[ni] = g;
      parent_[ni] = cur.index;
      push({g + w * octile_distance({nx, ny}, goal), g, ni});
    }
  }
  if (closed_stamp_[t] != stamp_) {
    out.reason = "goal unreachable from start (" + std::to_string(out.expansions) +
                 " cells expanded)";
    return out;
  }
  out.found = true;
  out.cost = g_[t];
  for (int32_t i = t; i >= 0; i = parent_[i]) out.cells.emplace_back(i % grid.width, i / grid.width);
  std::reverse(out.cells.begin(), out.cells.end());
  for (std::size_t i = 1; i < out.cells.size(); ++i) {
    const Eigen::Vector2i d = out.cells[i] - out.cells[i - 1];
    out.length_cells += (d.x() != 0 && d.y() != 0) ? kSqrt2 : 1.0;
  }
  return out;
}

}  // namespace orchard::planner
