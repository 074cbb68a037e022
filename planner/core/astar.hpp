#pragma once
/// Improved A* on an 8-connected grid held in flat arrays: octile heuristic, no corner cutting
/// (a diagonal step needs both orthogonal neighbours free), step cost times (1 + clearance
/// cost), an optional turn penalty, ties broken towards larger g, buffers reused across queries.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace orchard::planner {

/// The grid A* searches: `blocked` (and optionally `cost`) are row-major, x fastest.
struct SearchGrid {
  int width = 0;
  int height = 0;
  std::span<const uint8_t> blocked;  ///< non-zero: impassable
  std::span<const float> cost;       ///< per-cell extra cost factor (empty: none)
};

struct AStarConfig {
  bool use_cost = true;        ///< multiply step length by (1 + cost of the entered cell)
  double turn_penalty = 0.0;   ///< added per 45 degrees of heading change [cells]
  double heuristic_weight = 1.0;  ///< 1 = optimal; > 1 trades optimality for speed
  /// Jump point search (Harabor & Grastien) when every step costs its length (no cost grid
  /// or use_cost off, no turn penalty): the same optimal lengths, far fewer expansions.
  bool jump_points = true;
};

struct GridPathResult {
  bool found = false;
  std::string reason;                ///< why no path came back (empty on success)
  std::vector<Eigen::Vector2i> cells;  ///< start .. goal inclusive
  double cost = 0.0;                 ///< accumulated cost [cells]
  double length_cells = 0.0;         ///< geometric length [cells]
  std::size_t expansions = 0;        ///< nodes taken off the open list
};

class AStar {
 public:
  explicit AStar(const AStarConfig& config = {});
  /// Plans from start to goal (cell coordinates). Never throws for unreachable or blocked
  /// ends: the result carries the reason.
  GridPathResult plan(const SearchGrid& grid, const Eigen::Vector2i& start,
                      const Eigen::Vector2i& goal);
  const AStarConfig& config() const { return config_; }

 private:
  struct HeapEntry {
    double f;
    double g;
    int32_t index;
  };
  void prepare(std::size_t cells);
  /// Why the query cannot be searched ("" when it can).
  static std::string query_problem(const SearchGrid& grid, const Eigen::Vector2i& start,
                                   const Eigen::Vector2i& goal);
  /// Plain A*: relaxes the 8 neighbours of `cur` (index into the unpadded grid).
  void expand_neighbours(const SearchGrid& grid, const HeapEntry& cur,
                         const Eigen::Vector2i& goal, bool use_cost);
  GridPathResult plan_jps(const SearchGrid& grid, const Eigen::Vector2i& start,
                          const Eigen::Vector2i& goal, GridPathResult out);
  /// Copies the blocked cells into padded_ (and rebuilds the jump tables) when they changed.
  void pad_blocked(const SearchGrid& grid);
  /// Directions to search from padded cell i reached from `parent` (-1: start); their count.
  int successor_directions(int32_t i, int32_t parent, int dirs[8][2]) const;
  /// JPS: pushes the jump points reachable from `cur` (padded index) towards goal t.
  void expand_jump_points(const HeapEntry& cur, int32_t t, const Eigen::Vector2i& goal, int width);
  /// The cells from start to padded goal t along the jump point parents.
  std::vector<Eigen::Vector2i> unroll_jumps(int32_t t, int width) const;
  /// Next jump point from padded index i in direction (dx, dy), or -1 (padded indices).
  int32_t jump(int32_t i, int dx, int dy, int32_t goal) const;
  void push(const HeapEntry& e);
  HeapEntry pop();

  AStarConfig config_;
  // Per-cell search state packed together (one cache line touched per neighbour).
  struct Node {
    double g = 0.0;
    int32_t parent = -1;
    uint32_t stamp = 0;  // == stamp_: g/parent valid this query
  };
  std::vector<Node> nodes_;
  std::vector<uint32_t> closed_stamp_;  // == stamp_: expanded this query
  std::vector<HeapEntry> heap_;
  void build_jump_tables();
  int32_t straight(int32_t i, int dir, int32_t goal) const;
  std::vector<uint8_t> padded_;  // blocked grid with a blocked 1-cell border (jump points)
  int pw_ = 0;                   // padded width
  int ph_ = 0;                   // padded height
  // Per direction (E, W, N, S): distance to the next straight jump point (>= 0) or, as
  // -(k + 1), to the next blocked cell k steps on. Built in O(cells) when the blocked cells
  // change, reused while they do not.
  std::vector<int32_t> jump_table_[4];
  uint32_t stamp_ = 0;
};

/// Octile distance between two cells [cells].
double octile_distance(const Eigen::Vector2i& a, const Eigen::Vector2i& b);

}  // namespace orchard::planner
