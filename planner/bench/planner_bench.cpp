// Side-by-side benchmarks of orchard-planner: our A* beside MRPT's PlannerSimple2D (wavefront)
// on the Moving AI maps and on a 132 m x 144 m vineyard at 0.1 m corner to corner, and the full
// coverage plan with smoothing for that vineyard. Prints a table; not a test.
#include <mrpt/nav/planners/PlannerSimple2D.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/core/astar.hpp"
#include "planner/core/planner.hpp"
#include "planner/io/movingai.hpp"
#include "planner/io/mrpt_grid.hpp"
#include "planner/core/synthetic_vineyard.hpp"

using namespace orchard;
using namespace orchard::planner;

namespace {

double seconds(const std::function<void()>& f, int repeats = 1) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeats;
}

mrpt::maps::COccupancyGridMap2D movingai_to_mrpt(const io::MovingAiMap& m) {
  common::OccupancyGrid g(m.width, m.height, 1.0, 0.0, 0.0, 0);
  for (std::size_t i = 0; i < g.cells.size(); ++i) g.cells[i] = m.blocked[i] ? 100 : 0;
  return io::to_mrpt(g);
}

void bench_movingai(const std::string& dir) {
  std::printf("\n== Moving AI maps: all scenarios (ours: A*, no clearance cost; MRPT: PlannerSimple2D)\n");
  std::printf("%-18s %6s %10s %14s %9s %12s %10s %8s\n", "map", "scen", "ours_s", "expansions", "optimal", "mrpt_s", "mrpt_found", "ratio");
  for (const char* name : {"den204d.map", "maze-100-1.map", "room-100-10.map"}) {
    const std::string path = dir + "/" + name;
    if (!std::filesystem::exists(path)) {
      std::printf("%-18s (missing)\n", name);
      continue;
    }
    io::MovingAiMap m;
    std::vector<io::MovingAiScenario> scen;
    try {
      m = io::read_movingai_map(path);
      scen = io::read_movingai_scenarios(path + ".scen", m);  // refuses out-of-map cells
    } catch (const std::runtime_error& e) {
      std::printf("%-18s (refused: %s)\n", name, e.what());
      continue;
    }
    const SearchGrid g{m.width, m.height, m.blocked, {}};
    double ours_t[2];
    std::size_t exp_t[2], opt_t[2];
    for (int jps = 0; jps < 2; ++jps) {
      AStar astar(AStarConfig{.use_cost = false, .jump_points = jps == 1});
      std::size_t expansions = 0, optimal = 0;
      ours_t[jps] = seconds([&] {
        expansions = optimal = 0;
        for (const auto& s : scen) {
          const GridPathResult r = astar.plan(g, s.start, s.goal);
          expansions += r.expansions;
          optimal += r.found && std::abs(r.length_cells - s.optimal_length) <= 1e-3;
        }
      }, 3);
      exp_t[jps] = expansions;
      opt_t[jps] = optimal;
    }
    const auto mm = movingai_to_mrpt(m);
    mrpt::nav::PlannerSimple2D mrpt_planner;
    mrpt_planner.robotRadius = 0.1f;  // below half a cell: no obstacle growth
    std::size_t found = 0;
    const double theirs = seconds([&] {
      found = 0;
      for (const auto& s : scen) {
        std::deque<mrpt::math::TPoint2D> out;
        bool not_found = true;
        mrpt_planner.computePath(mm, {s.start.x() + 0.5, s.start.y() + 0.5, 0.0},
                                 {s.goal.x() + 0.5, s.goal.y() + 0.5, 0.0}, out, not_found);
        found += !not_found;
      }
    });
    for (int jps = 0; jps < 2; ++jps) {
      std::printf("%-18s %6zu %10.4f %14zu %5zu/%-4zu %12.4f %10zu %7.1fx\n", (std::string(name) + (jps ? " JPS" : " A*")).c_str(),
                  scen.size(), ours_t[jps], exp_t[jps], opt_t[jps], scen.size(), theirs, found, theirs / ours_t[jps]);
    }
  }
}

SyntheticVineyard big_vineyard() {
  SyntheticVineyardSpec s;  // 132 x 144 m, 43 rows 3 m apart, 0.1 m cells, 8 m headlands
  return make_synthetic_vineyard(s);
}

void bench_vineyard_query(const SyntheticVineyard& v) {
  std::printf("\n== Vineyard 132 x 144 m at 0.1 m (%d x %d cells), corner (1,1) to corner (131,143)\n", v.grid.width, v.grid.height);
  PlannerConfig c;
  const Eigen::Vector2i a(10, 10), b(v.grid.width - 10, v.grid.height - 10);
  std::unique_ptr<CostMap> map;
  const double build = seconds([&] { map = std::make_unique<CostMap>(v.grid, c.cost_map); });
  AStar astar(c.astar);
  const SearchGrid g{map->width(), map->height(), map->blocked(), map->clearance_cost()};
  GridPathResult r;
  const double ours = seconds([&] { r = astar.plan(g, a, b); }, 5);
  AStar plain(AStarConfig{.use_cost = false, .jump_points = false});
  GridPathResult rp;
  const double ours_plain = seconds([&] { rp = plain.plan(g, a, b); }, 5);
  GridPathResult rj;
  const double ours_jps_first = seconds([&] {
    AStar fresh(AStarConfig{.use_cost = false, .jump_points = true});
    rj = fresh.plan(g, a, b);
  });
  AStar jps(AStarConfig{.use_cost = false, .jump_points = true});
  jps.plan(g, a, b);
  const double ours_jps = seconds([&] { rj = jps.plan(g, a, b); }, 20);
  const auto mm = io::to_mrpt(v.grid);
  mrpt::nav::PlannerSimple2D mp;
  mp.robotRadius = static_cast<float>(c.cost_map.robot_half_width_m + c.cost_map.inflation_margin_m);
  std::deque<mrpt::math::TPoint2D> out;
  bool not_found = true;
  const double theirs = seconds([&] {
    out.clear();
    mp.computePath(mm, {1.0, 1.0, 0.0}, {131.0, 143.0, 0.0}, out, not_found);
  });
  double mrpt_len = 0.0;
  for (std::size_t i = 1; i < out.size(); ++i) mrpt_len += std::hypot(out[i].x - out[i - 1].x, out[i].y - out[i - 1].y);
  std::printf("%-40s %10s %12s %10s %8s\n", "", "time_s", "expansions", "length_m", "ratio");
  std::printf("%-40s %10.4f %12s %10s\n", "ours: cost map (EDT inflation + clearance)", build, "-", "-");
  std::printf("%-40s %10.4f %12zu %10.2f %7.1fx\n", "ours: A* with clearance cost", ours, r.expansions, r.length_cells * 0.1, theirs / ours);
  std::printf("%-40s %10.4f %12zu %10.2f %7.1fx\n", "ours: A* length only", ours_plain, rp.expansions, rp.length_cells * 0.1, theirs / ours_plain);
  std::printf("%-40s %10.4f %12zu %10.2f %7.1fx\n", "ours: jump points, first query (+tables)", ours_jps_first, rj.expansions, rj.length_cells * 0.1, theirs / ours_jps_first);
  std::printf("%-40s %10.4f %12zu %10.2f %7.1fx\n", "ours: jump points, next queries", ours_jps, rj.expansions, rj.length_cells * 0.1, theirs / ours_jps);
  std::printf("%-40s %10.4f %12zu %10.2f %7.1fx\n", "ours: cost map + A* (clearance)", build + ours, r.expansions, r.length_cells * 0.1, theirs / (build + ours));
  std::printf("%-40s %10.4f %12s %10.2f %8s  found=%d\n", "MRPT PlannerSimple2D (wavefront)", theirs, "-", mrpt_len, "1.0x", !not_found);
}

void bench_coverage(const SyntheticVineyard& v) {
  std::printf("\n== Full coverage of the 132 x 144 m vineyard (start (1.5, 2, 90 deg)), smoothing + speed profile\n");
  PlannerConfig c;
  for (bool smooth : {true, false}) {
    PlanResult r;
    double build = 0.0;
    const double total = seconds([&] {
      const auto t0 = std::chrono::steady_clock::now();
      Planner planner(v.grid, c);
      build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      r = planner.plan_coverage(make_field_layout(v.rows, c.field), {.start = {1.5, 2.0, M_PI / 2}, .smooth = smooth});
    }, 3);
    std::printf("%-8s ok=%d lanes=%d turns=%s length=%.1f m samples=%zu max|k|=%.3f max|dk/ds|=%.3f | cost map %.3f s, plan %.3f s, total %.3f s\n",
                smooth ? "smooth" : "comb", r.ok, r.stats.lanes_covered, r.stats.turn_mode.c_str(), r.stats.length_m,
                r.path.size(), r.stats.max_abs_curvature_radpm, r.stats.max_abs_dcurvature_ds, build, total - build, total);
    if (!r.ok) std::printf("  reason: %s\n", r.reason.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : std::string(ORCHARD_TEST_DATA_DIR) + "/movingai";
  bench_movingai(dir);
  const auto v = big_vineyard();
  bench_vineyard_query(v);
  bench_coverage(v);
  return 0;
}
