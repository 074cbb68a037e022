#include "planner/app/commands.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>

#include "common/atomic_file.hpp"
#include "common/map_server_io.hpp"
#include "common/path_csv.hpp"
#include "planner/app/map_datum.hpp"
#include "planner/core/row_detection.hpp"
#include "planner/core/synthetic_vineyard.hpp"
#include "planner/io/field_io.hpp"
#include "planner/io/grid_io.hpp"
#include "planner/io/path_io.hpp"

namespace orchard::planner::app {
namespace {

namespace fs = std::filesystem;

std::optional<std::vector<Row>> rows_for(const AppConfig& config, const std::string& field_path,
                                         const common::OccupancyGrid& grid) {
  if (!field_path.empty()) {
    const io::FieldFile f = io::read_field_yaml(field_path);
    spdlog::info("field {}: {} rows ({})", field_path, f.rows.size(), f.latlon ? "lat/lon" : "ENU");
    return f.rows;
  }
  const RowDetectionResult det = detect_rows(grid, config.rows);
  if (!det.ok) {
    spdlog::error("row detection: {}", det.reason);
    return std::nullopt;
  }
  spdlog::info("detected {} rows at {:.2f} deg, spacing {:.3f} m (sd {:.3f}), fit rms {:.3f} m",
               det.rows.size(), det.direction_rad * 180.0 / M_PI, det.spacing_m, det.spacing_stddev_m,
               det.fit_rms_m);
  return det.rows;
}

/// The grid file in the site datum (converted or refused by config.map_datum); nullopt, with
/// the reason logged, when refused.
std::optional<common::OccupancyGrid> load_site_grid(const AppConfig& config, const std::string& path) {
  MapDatumResult r = reconcile_map_datum(io::load_grid(path), config.datum, config.map_datum, path);
  if (!r.grid) {
    spdlog::error("{}", r.message);
    return std::nullopt;
  }
  if (r.warning) spdlog::warn("{}", r.message);
  return r.grid;
}

void write_outputs(const AppConfig& config, const std::string& dir, const common::OccupancyGrid& grid,
                   const PlanResult& r, const std::vector<Row>& rows) {
  common::AtomicDir out(dir);  // DIR.partial, renamed into place when complete
  common::write_path_csv(out.path("path.csv"), r.path);
  io::write_path_geojson(out.path("path.geojson"), r.path, config.datum);
  io::write_plan_png(out.path("plan.png"), grid, r.path, rows,
                     {.title = "orchard-planner " + r.stats.turn_mode});
  out.commit();
  spdlog::info("wrote {}/path.csv, path.geojson, plan.png", dir);
}

void print_summary(const PlanResult& r, double seconds) {
  std::printf("length_m: %.3f\nlanes_covered: %d\nturns: %s\nmax_abs_curvature_radpm: %.4f\n"
              "max_abs_dcurvature_ds: %.4f\nsamples: %zu\ndetours: %zu\nastar_expansions: %zu\n"
              "planning_time_s: %.4f\n",
              r.stats.length_m, r.stats.lanes_covered, r.stats.turn_mode.c_str(),
              r.stats.max_abs_curvature_radpm, r.stats.max_abs_dcurvature_ds, r.path.size(),
              r.stats.detours, r.stats.astar_expansions, seconds);
  if (r.stats.lanes_requested > 0) {
    std::printf("lanes_requested: %d\nlanes_skipped: %zu\nturn_summary: %s\n", r.stats.lanes_requested,
                r.stats.skipped.size(), turn_summary(r.stats).c_str());
    for (const LaneSkip& k : r.stats.skipped) std::printf("skipped_lane %d: %s\n", k.lane, k.reason.c_str());
    double covered = 0.0, uncovered = 0.0;
    for (const LaneCoverage& c : r.stats.lane_coverage) {
      covered += c.covered_m;
      uncovered += c.uncovered_m;
      std::printf("lane %d: covered_m %.2f of %.2f, uncovered_m %.2f\n", c.lane, c.covered_m, c.length_m, c.uncovered_m);
    }
    std::printf("lanes_covered_m: %.2f\nlanes_uncovered_m: %.2f\n", covered, uncovered);
  }
  std::printf("sharp_corners: %zu\n", r.stats.sharp_corners_m.size());
  for (const Eigen::Vector2d& p : r.stats.sharp_corners_m) std::printf("sharp_corner: %.2f %.2f\n", p.x(), p.y());
  if (!r.stats.smoothing_repair.empty()) std::printf("smoothing_repair: %s\n", r.stats.smoothing_repair.c_str());
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int run_plan(const AppConfig& config, const PlanArgs& args) {
  const Pose2 start = parse_pose(args.start, "--start");
  spdlog::info("loading map {}", args.map_path);
  const auto site_grid = load_site_grid(config, args.map_path);
  if (!site_grid) return 1;
  const common::OccupancyGrid& grid = *site_grid;
  spdlog::info("map {}x{} cells at {} m", grid.width, grid.height, grid.resolution_m);
  const auto rows = rows_for(config, args.field_path, grid);
  if (!rows) return 1;
  const auto t0 = std::chrono::steady_clock::now();
  Planner planner(grid, config.planner);
  const FieldLayout field = make_field_layout(*rows, config.planner.field);
  spdlog::info("{} lanes, spacing {:.3f} m; planning {} coverage", field.lanes.size(), field.spacing_m,
               args.comb ? "plain comb" : "smooth");
  const PlanResult r = planner.plan_coverage(field, {.start = start, .first_lane = args.first_lane,
                                                     .last_lane = args.last_lane, .smooth = !args.comb});
  const double seconds = since(t0);
  if (!r.ok) {
    spdlog::error("planning failed: {}", r.reason);
    return 1;
  }
  write_outputs(config, args.out_dir, grid, r, *rows);
  print_summary(r, seconds);
  return 0;
}

int run_goal(const AppConfig& config, const PlanArgs& args) {
  const Pose2 start = parse_pose(args.start, "--start");
  const Pose2 goal = parse_pose(args.goal, "--goal");
  const auto site_grid = load_site_grid(config, args.map_path);
  if (!site_grid) return 1;
  const common::OccupancyGrid& grid = *site_grid;
  const auto t0 = std::chrono::steady_clock::now();
  Planner planner(grid, config.planner);
  const PlanResult r = planner.plan_goal({.start = start, .goal = goal, .smooth = !args.comb});
  const double seconds = since(t0);
  if (!r.ok) {
    spdlog::error("planning failed: {}", r.reason);
    return 1;
  }
  write_outputs(config, args.out_dir, grid, r, {});
  print_summary(r, seconds);
  return 0;
}

int run_synth(const AppConfig& config, const SynthArgs& args) {
  if (args.rows < 2 || !(args.spacing_m > 0.0) || !(args.row_length_m > 0.0) || !(args.resolution_m > 0.0) ||
      args.headland_m < 0.0) {
    spdlog::error("synth: need rows >= 2 and positive spacing, row length, resolution");
    return 1;
  }
  SyntheticVineyardSpec s;
  s.rows = args.rows;
  s.spacing_m = args.spacing_m;
  s.first_row_x_m = 2.0 * args.spacing_m;
  s.width_m = 2.0 * s.first_row_x_m + (args.rows - 1) * args.spacing_m;
  s.height_m = args.row_length_m + 2.0 * args.headland_m;
  s.headland_m = args.headland_m;
  s.resolution_m = args.resolution_m;
  s.row_width_m = args.row_width_m;
  const SyntheticVineyard v = make_synthetic_vineyard(s);
  common::AtomicDir out(args.out_dir);  // DIR.partial, renamed into place when complete
  common::write_map_server(out.path("grid.yaml"), v.grid);
  io::write_field_yaml(out.path("field.yaml"), v.rows, config.datum);
  out.commit();
  const double lane1_x = s.first_row_x_m + 0.5 * args.spacing_m;
  spdlog::info("wrote {}/grid.yaml, grid.pgm ({}x{} cells) and field.yaml ({} rows, {} lanes)", args.out_dir,
               v.grid.width, v.grid.height, args.rows, args.rows + 1);
  std::printf("start_first_inner_lane: %.3f,%.3f,%.6f\ninner_lanes: 1..%d\n", lane1_x,
              args.headland_m - config.planner.field.lane_extension_m, M_PI / 2.0, args.rows - 1);
  return 0;
}

int run_rows(const AppConfig& config, const std::string& map_path, const std::string& out_path) {
  const auto site_grid = load_site_grid(config, map_path);
  if (!site_grid) return 1;
  const common::OccupancyGrid& grid = *site_grid;
  const auto rows = rows_for(config, "", grid);
  if (!rows) return 1;
  io::write_field_yaml(out_path, *rows, config.datum);
  spdlog::info("wrote {} rows to {}", rows->size(), out_path);
  return 0;
}

}  // namespace orchard::planner::app
