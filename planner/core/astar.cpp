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
  if (nodes_.size() != cells) {
    nodes_.assign(cells, Node{});
    closed_stamp_.assign(cells, 0);
    stamp_ = 0;
  }
  if (++stamp_ == 0) {  // wrapped: clear once every 2^32 queries
    for (Node& node : nodes_) node.stamp = 0;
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

std::string AStar::query_problem(const SearchGrid& grid, const Eigen::Vector2i& start,
                                 const Eigen::Vector2i& goal) {
  const std::size_t n = static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
  if (grid.width <= 0 || grid.height <= 0 || grid.blocked.size() != n ||
      (!grid.cost.empty() && grid.cost.size() != n)) {
    return "search grid sizes are inconsistent";
  }
  const auto inside = [&](const Eigen::Vector2i& c) {
    return c.x() >= 0 && c.y() >= 0 && c.x() < grid.width && c.y() < grid.height;
  };
  const auto blocked = [&](const Eigen::Vector2i& c) { return grid.blocked[c.y() * grid.width + c.x()] != 0; };
  if (!inside(start)) return "start lies outside the map";
  if (!inside(goal)) return "goal lies outside the map";
  if (blocked(start)) return "start lies inside an (inflated) obstacle";
  if (blocked(goal)) return "goal lies inside an (inflated) obstacle";
  return "";
}

GridPathResult AStar::plan(const SearchGrid& grid, const Eigen::Vector2i& start,
                           const Eigen::Vector2i& goal) {
  GridPathResult out;
  out.reason = query_problem(grid, start, goal);
  if (!out.reason.empty()) return out;
  prepare(static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height));
  const bool use_cost = config_.use_cost && !grid.cost.empty();
  if (!use_cost && config_.jump_points && config_.turn_penalty == 0.0) {
    return plan_jps(grid, start, goal, std::move(out));
  }
  const int32_t s = start.y() * grid.width + start.x();
  const int32_t t = goal.y() * grid.width + goal.x();
  nodes_[s].g = 0.0;
  nodes_[s].parent = -1;
  nodes_[s].stamp = stamp_;
  // Paper P1 (A* evaluation): f(n) = g(n) + h(n), h the octile distance (times heuristic_weight).
  push({config_.heuristic_weight * octile_distance(start, goal), 0.0, s});
  while (!heap_.empty()) {
    const HeapEntry cur = pop();
    if (closed_stamp_[cur.index] == stamp_ || cur.g > nodes_[cur.index].g) continue;  // stale
    closed_stamp_[cur.index] = stamp_;
    ++out.expansions;
    if (cur.index == t) break;
    expand_neighbours(grid, cur, goal, use_cost);
  }
  if (closed_stamp_[t] != stamp_) {
    out.reason = "goal unreachable from start (" + std::to_string(out.expansions) +
                 " cells expanded)";
    return out;
  }
  out.found = true;
  out.cost = nodes_[t].g;
  for (int32_t i = t; i >= 0; i = nodes_[i].parent) out.cells.emplace_back(i % grid.width, i / grid.width);
  std::reverse(out.cells.begin(), out.cells.end());
  for (std::size_t i = 1; i < out.cells.size(); ++i) {
    const Eigen::Vector2i d = out.cells[i] - out.cells[i - 1];
    out.length_cells += (d.x() != 0 && d.y() != 0) ? kSqrt2 : 1.0;
  }
  return out;
}

void AStar::expand_neighbours(const SearchGrid& grid, const HeapEntry& cur,
                              const Eigen::Vector2i& goal, bool use_cost) {
  const auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < grid.width && y < grid.height; };
  const auto idx = [&](int x, int y) { return static_cast<int32_t>(y * grid.width + x); };
  const int cx = cur.index % grid.width;
  const int cy = cur.index / grid.width;
  int incoming = -1;
  if (config_.turn_penalty > 0.0 && nodes_[cur.index].parent >= 0) {
    const int32_t p = nodes_[cur.index].parent;
    incoming = direction_of(cx - p % grid.width, cy - p / grid.width);
  }
  for (int d = 0; d < 8; ++d) {
    const int nx = cx + kDx[d], ny = cy + kDy[d];
    if (!inside(nx, ny)) continue;
    const int32_t ni = idx(nx, ny);
    // (Closed cells need no check here: with a consistent heuristic their g is final, so
    // the g comparison below rejects them, saving a memory access per neighbour.)
    if (grid.blocked[ni]) continue;
    const bool diagonal = (d & 1) != 0;
    // No corner cutting: both orthogonal neighbours of a diagonal step must be free.
    if (diagonal && (grid.blocked[idx(nx, cy)] || grid.blocked[idx(cx, ny)])) continue;
    // Paper P2 (improved A* cost): g(n) = g(parent) + step length * (1 + c(n)) + turn penalty,
    // c(n) the entered cell's clearance cost (cost_map.cpp).
    double step = diagonal ? kSqrt2 : 1.0;
    if (use_cost) step *= 1.0 + grid.cost[ni];
    if (incoming >= 0) {
      const int turn = std::abs(d - incoming);
      step += config_.turn_penalty * std::min(turn, 8 - turn);
    }
    const double g = cur.g + step;
    if (nodes_[ni].stamp == stamp_ && g >= nodes_[ni].g) continue;
    nodes_[ni].stamp = stamp_;
    nodes_[ni].g = g;
    nodes_[ni].parent = cur.index;
    push({g + config_.heuristic_weight * octile_distance({nx, ny}, goal), g, ni});
  }
}

// Straight jump tables, one sweep per direction against its travel (rows stay contiguous in
// memory for the vertical ones too). A cell is a jump point moving along `step` when a side
// cell is free but the cell behind it is blocked (the no-corner-cutting forced neighbour).
void AStar::build_jump_tables() {
  const std::size_t n = padded_.size();
  const uint8_t* b = padded_.data();
  const int32_t steps[4] = {1, -1, pw_, -pw_};
  for (int dir = 0; dir < 4; ++dir) {
    std::vector<int32_t>& t = jump_table_[dir];
    t.assign(n, -1);
    const int32_t step = steps[dir];
    const int32_t side = (dir < 2) ? pw_ : 1;
    const bool backwards_x = dir == 0, backwards_y = dir == 2;  // sweep against the travel
    for (int yy = 1; yy < ph_ - 1; ++yy) {
      const int y = backwards_y ? ph_ - 1 - yy : yy;
      for (int xx = 1; xx < pw_ - 1; ++xx) {
        const int x = backwards_x ? pw_ - 1 - xx : xx;
        const int32_t i = y * pw_ + x;
        if (b[i]) {
          t[i] = -1;
        } else if ((!b[i - side] && b[i - side - step]) || (!b[i + side] && b[i + side - step])) {
          t[i] = 0;
        } else {
          const int32_t next = t[i + step];
          t[i] = next >= 0 ? next + 1 : next - 1;
        }
      }
    }
  }
}

// Straight jump from padded cell i (dir 0..3 = E, W, N, S): the jump point, the goal if it
// lies on the way, or -1 at a wall.
int32_t AStar::straight(int32_t i, int dir, int32_t goal) const {
  const int32_t v = jump_table_[dir][i];
  int32_t kg = -1;  // steps to the goal along this ray, if it is on it
  switch (dir) {
    case 0: if (goal / pw_ == i / pw_ && goal >= i) kg = goal - i; break;
    case 1: if (goal / pw_ == i / pw_ && goal <= i) kg = i - goal; break;
    case 2: if (goal % pw_ == i % pw_ && goal >= i) kg = (goal - i) / pw_; break;
    default: if (goal % pw_ == i % pw_ && goal <= i) kg = (i - goal) / pw_; break;
  }
  const int32_t step = dir == 0 ? 1 : dir == 1 ? -1 : dir == 2 ? pw_ : -pw_;
  if (v >= 0) return (kg >= 0 && kg <= v) ? goal : i + v * step;
  return (kg >= 0 && kg < -v - 1) ? goal : -1;
}

// Successor of padded cell i in direction (dx, dy): the next jump point, or -1. Diagonal
// steps need both orthogonal neighbours free (no corner cutting); a diagonal cell is a jump
// point when a straight jump from it succeeds (PathFinding.js "only when no obstacles" rules).
// The padded border is blocked, so no bounds checks are needed.
int32_t AStar::jump(int32_t i, int dx, int dy, int32_t goal) const {
  const uint8_t* b = padded_.data();
  if (dx == 0 || dy == 0) return straight(i, dx > 0 ? 0 : dx < 0 ? 1 : dy > 0 ? 2 : 3, goal);
  const int32_t sx = dx, sy = dy * pw_;
  const int hdir = dx > 0 ? 0 : 1, vdir = dy > 0 ? 2 : 3;
  while (true) {
    if (b[i]) return -1;
    if (i == goal) return i;
    if (straight(i + sx, hdir, goal) >= 0 || straight(i + sy, vdir, goal) >= 0) return i;
    if (b[i + sx] || b[i + sy]) return -1;
    i += sx + sy;
  }
}

void AStar::pad_blocked(const SearchGrid& grid) {
  // The padded grid and its jump tables depend only on the blocked cells: rebuild them when
  // those differ from the last query's (a row-by-row compare is far cheaper than the tables).
  bool same = pw_ == grid.width + 2 && ph_ == grid.height + 2;
  for (int y = 0; same && y < grid.height; ++y) {
    same = std::equal(grid.blocked.data() + static_cast<std::size_t>(y) * grid.width,
                      grid.blocked.data() + static_cast<std::size_t>(y + 1) * grid.width,
                      padded_.data() + static_cast<std::size_t>(y + 1) * pw_ + 1);
  }
  if (same) return;
  pw_ = grid.width + 2;
  ph_ = grid.height + 2;
  padded_.assign(static_cast<std::size_t>(pw_) * ph_, 1);
  for (int y = 0; y < grid.height; ++y) {
    std::copy_n(grid.blocked.data() + static_cast<std::size_t>(y) * grid.width, grid.width,
                padded_.data() + static_cast<std::size_t>(y + 1) * pw_ + 1);
  }
  build_jump_tables();
}

// Harabor & Grastien (2011), Algorithm 1 "identify successors", pruning step: the natural and
// forced neighbours of padded cell i reached from `parent`, in the no-corner-cutting variant
// (a diagonal move needs both orthogonal cells free, so forced neighbours come from the sides
// of straight moves only). All eight directions at the start.
int AStar::successor_directions(int32_t i, int32_t parent, int dirs[8][2]) const {
  const uint8_t* b = padded_.data();
  const auto free = [&](int ddx, int ddy) { return !b[i + ddx + ddy * pw_]; };
  int nd = 0;
  const auto add = [&](int ax, int ay) { dirs[nd][0] = ax, dirs[nd++][1] = ay; };
  if (parent < 0) {
    for (int d = 0; d < 8; ++d) add(kDx[d], kDy[d]);
    return nd;
  }
  const int dx = (i % pw_ > parent % pw_) - (i % pw_ < parent % pw_);
  const int dy = (i / pw_ > parent / pw_) - (i / pw_ < parent / pw_);
  if (dx != 0 && dy != 0) {  // diagonal: the two straight components, then the diagonal
    if (free(0, dy)) add(0, dy);
    if (free(dx, 0)) add(dx, 0);
    if (free(0, dy) && free(dx, 0)) add(dx, dy);
  } else if (dx != 0) {  // horizontal: straight on, and the sides (forced when behind is blocked)
    const bool up = free(0, 1), down = free(0, -1);
    if (free(dx, 0)) {
      add(dx, 0);
      if (up) add(dx, 1);
      if (down) add(dx, -1);
    }
    if (up) add(0, 1);
    if (down) add(0, -1);
  } else {  // vertical
    const bool right = free(1, 0), left = free(-1, 0);
    if (free(0, dy)) {
      add(0, dy);
      if (right) add(1, dy);
      if (left) add(-1, dy);
    }
    if (right) add(1, 0);
    if (left) add(-1, 0);
  }
  return nd;
}

void AStar::expand_jump_points(const HeapEntry& cur, int32_t t, const Eigen::Vector2i& goal,
                               int width) {
  const uint8_t* b = padded_.data();
  const int32_t i = cur.index;
  const auto cell = [&](int32_t p) { return (p / pw_ - 1) * width + (p % pw_ - 1); };
  const auto unpad = [&](int32_t p) { return Eigen::Vector2i(p % pw_ - 1, p / pw_ - 1); };
  int dirs[8][2];
  const int nd = successor_directions(i, nodes_[cell(i)].parent, dirs);
  const Eigen::Vector2i c = unpad(i);
  for (int k = 0; k < nd; ++k) {
    const int dx = dirs[k][0], dy = dirs[k][1];
    if (dx != 0 && dy != 0 && (b[i + dx] || b[i + dy * pw_])) continue;  // no corner cutting
    // Algorithm 2 "jump": the next jump point in this direction, if any.
    const int32_t j = jump(i + dx + dy * pw_, dx, dy, t);
    if (j < 0) continue;
    const int32_t cj = cell(j);
    if (closed_stamp_[cj] == stamp_) continue;
    const Eigen::Vector2i jc = unpad(j);
    // Every step costs its length here, so g grows by the octile distance between jump points.
    const double g = cur.g + octile_distance(c, jc);
    if (nodes_[cj].stamp == stamp_ && g >= nodes_[cj].g) continue;
    nodes_[cj].stamp = stamp_;
    nodes_[cj].g = g;
    nodes_[cj].parent = i;
    push({g + config_.heuristic_weight * octile_distance(jc, goal), g, j});
  }
}

std::vector<Eigen::Vector2i> AStar::unroll_jumps(int32_t t, int width) const {
  const auto cell = [&](int32_t p) { return (p / pw_ - 1) * width + (p % pw_ - 1); };
  std::vector<Eigen::Vector2i> jumps;
  for (int32_t p = t; p >= 0; p = nodes_[cell(p)].parent) jumps.emplace_back(p % pw_ - 1, p / pw_ - 1);
  std::reverse(jumps.begin(), jumps.end());
  // Each leg between two jump points is straight or diagonal: walk it cell by cell.
  std::vector<Eigen::Vector2i> cells{jumps.front()};
  for (std::size_t k = 1; k < jumps.size(); ++k) {
    Eigen::Vector2i c = jumps[k - 1];
    const Eigen::Vector2i step((jumps[k].x() > c.x()) - (jumps[k].x() < c.x()),
                               (jumps[k].y() > c.y()) - (jumps[k].y() < c.y()));
    while (c != jumps[k]) {
      c += step;
      cells.push_back(c);
    }
  }
  return cells;
}

GridPathResult AStar::plan_jps(const SearchGrid& grid, const Eigen::Vector2i& start,
                               const Eigen::Vector2i& goal, GridPathResult out) {
  pad_blocked(grid);
  const auto pad = [&](const Eigen::Vector2i& c) { return (c.y() + 1) * pw_ + (c.x() + 1); };
  // Search state (nodes_, closed_stamp_) is indexed by unpadded cells; heap entries and
  // parents hold padded indices.
  const auto cell = [&](int32_t p) { return (p / pw_ - 1) * grid.width + (p % pw_ - 1); };
  const int32_t s = pad(start);
  const int32_t t = pad(goal);
  nodes_[cell(s)].g = 0.0;
  nodes_[cell(s)].parent = -1;
  nodes_[cell(s)].stamp = stamp_;
  push({config_.heuristic_weight * octile_distance(start, goal), 0.0, s});
  while (!heap_.empty()) {
    const HeapEntry cur = pop();
    const int32_t ci = cell(cur.index);
    if (closed_stamp_[ci] == stamp_ || cur.g > nodes_[ci].g) continue;  // stale
    closed_stamp_[ci] = stamp_;
    ++out.expansions;
    if (cur.index == t) break;
    expand_jump_points(cur, t, goal, grid.width);
  }
  if (closed_stamp_[cell(t)] != stamp_) {
    out.reason = "goal unreachable from start (" + std::to_string(out.expansions) + " jump points expanded)";
    return out;
  }
  out.found = true;
  out.cost = out.length_cells = nodes_[cell(t)].g;
  out.cells = unroll_jumps(t, grid.width);
  return out;
}

}  // namespace orchard::planner
