// orchard-vineyard: generates the vineyard world, its true grid and field, and a simulated
// OS1-64 + RTK drive (KITTI-style sequence and LCM log). Thin: config, wiring, progress.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <exception>
#include <filesystem>

#include "common/config.hpp"
#include "common/logging.hpp"
#include "common/ouster_metadata.hpp"
#include "tools/vineyard/generator.hpp"

#ifndef ORCHARD_DEFAULT_OUSTER_METADATA
#define ORCHARD_DEFAULT_OUSTER_METADATA ""
#endif

namespace {

using namespace orchard::vineyard;

struct Args {
  std::string config, out, route, meta, log_level = "info";
  orchard::description::DescriptionFiles description;
  std::vector<std::string> overrides;
  bool small = false, force = false, no_kitti = false, no_lcm = false, no_sweeps = false;
  int threads = 0;
  int64_t max_scans = 0;
  uint64_t seed = 0;
  double max_duration_s = 0.0;
};

GeneratorConfig make_config(const Args& a) {
  GeneratorConfig c = load_vineyard_config({a.config, a.description}, a.overrides,
                                           ORCHARD_DEFAULT_OUSTER_METADATA);
  if (a.small) apply_small_world(c);
  if (!a.route.empty()) c.drive.route = route_kind_from_string(a.route);
  if (!a.meta.empty()) c.lidar_metadata_path = a.meta;
  if (c.lidar_metadata_path != "nominal" && !c.lidar_metadata_path.empty() &&
      c.lidar_metadata_path != ORCHARD_DEFAULT_OUSTER_METADATA &&
      !std::filesystem::exists(c.lidar_metadata_path)) {
    throw std::invalid_argument("Ouster metadata " + c.lidar_metadata_path + " does not exist");
  }
  if (a.threads > 0) c.lidar.threads = a.threads;
  if (a.seed > 0) {  // one seed for everything random: world, sensor noise, RTK noise, plant
    c.world.seed = a.seed;
    c.lidar.seed = a.seed + 1;
    c.gnss.seed = a.seed + 2;
    c.drive.plant_seed = a.seed + 3;
  }
  if (a.max_duration_s > 0) c.drive.max_duration_s = a.max_duration_s;
  if (a.no_kitti) c.output.kitti = false;
  if (a.no_lcm) c.output.lcm_log = false;
  const bool is_default = c.lidar_metadata_path == ORCHARD_DEFAULT_OUSTER_METADATA;
  if (c.lidar_metadata_path.empty() ||
      (is_default && !std::filesystem::exists(c.lidar_metadata_path))) {
    // The build's default points into ../shared/data, which a fresh machine may not have.
    spdlog::warn("Ouster metadata '{}' not found: using the nominal OS1-64 beam geometry "
                 "(set lidar.metadata or --meta for a real sensor's)",
                 c.lidar_metadata_path);
    c.lidar_metadata_path = "nominal";
  }
  return c;
}

int run(const Args& a) {
  const GeneratorConfig c = make_config(a);
  spdlog::info("world {:.0f} m x {:.0f} m, rows {:.1f} m apart; route {}; metadata {}",
               c.world.field.width_m, c.world.field.length_m, c.world.field.row_spacing_m,
               to_string(c.drive.route), c.lidar_metadata_path);
  GenerateOptions o;
  o.out_dir = a.out;
  o.force = a.force;
  o.max_scans = a.max_scans;
  o.sweeps = !a.no_sweeps;
  const auto t0 = std::chrono::steady_clock::now();
  auto last = t0;
  const GenerateSummary s = generate(c, o, [&](int64_t done, int64_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (done != total && now - last < std::chrono::seconds(2)) return;
    last = now;
    const double el = std::chrono::duration<double>(now - t0).count();
    const double rate = done / std::max(el, 1e-9);
    spdlog::info("sweep {}/{} ({:.0f}%), {:.1f} scans/s, ETA {:.0f} s", done, total,
                 100.0 * done / total, rate, (total - done) / std::max(rate, 1e-9));
  });
  spdlog::info("wrote {}: {} sweeps ({:.1f} scans/s ray casting), {} GNSS fixes, {} LCM events, "
               "drive {:.1f} m in {:.1f} s, {} rows, {} primitives, {:.1f} s total",
               a.out, s.scans, s.sweep_wall_s > 0 ? s.scans / s.sweep_wall_s : 0.0, s.gnss_fixes,
               s.lcm_events, s.drive_length_m, s.drive_duration_s, s.rows, s.primitives,
               s.total_wall_s);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"orchard-vineyard: a seeded vineyard world (the paper's 132 m x 144 m plot by "
               "default) with a simulated Ouster OS1-64 and dual-antenna RTK drive.\nWrites "
               "OUT/{field.yaml, grid/truth_grid.{yaml,pgm}, route.csv, truth_base_tum.txt, "
               "kitti/, drive.lcmlog, summary.json}."};
  Args a;
  app.add_option("-c,--config", a.config, "vineyard YAML (default: built-in defaults)")
      ->check(CLI::ExistingFile);
  app.add_option("--robot", a.description.robot, "robot description: LiDAR mount, antennas (config/robot.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--site", a.description.site, "site description: datum (config/site.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--set", a.overrides, "override any key: --set drive.speed_mps=0.8");
  app.add_option("-o,--out", a.out, "output folder (written as OUT.partial, renamed when done)")
      ->required();
  app.add_flag("--small", a.small, "a small world (8 rows, 30 m) for quick end-to-end runs");
  app.add_option("--route", a.route, "inspection_loop (default) or coverage")
      ->check(CLI::IsMember({"inspection_loop", "coverage"}));
  app.add_option("--meta", a.meta,
                 "Ouster metadata JSON (overrides lidar.metadata); 'nominal' for a generic OS1-64");
  app.add_option("-j,--threads", a.threads, "ray-casting threads (default: lidar.threads)")
      ->check(CLI::Range(1, 256));
  app.add_option("--max-scans", a.max_scans, "stop after this many sweeps")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--max-duration", a.max_duration_s, "drive at most this long [s]")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--seed", a.seed, "seed for world, sensor, RTK and plant (default: config)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--force", a.force, "replace OUT if it exists");
  app.add_flag("--no-kitti", a.no_kitti, "skip the KITTI-style sequence");
  app.add_flag("--no-lcm", a.no_lcm, "skip the LCM log");
  app.add_flag("--no-sweeps", a.no_sweeps, "world, grid, field and trajectory only");
  app.add_option("--log-level", a.log_level, "trace, debug, info, warn, error");
  CLI11_PARSE(app, argc, argv);
  try {
    orchard::common::setup_logging("orchard-vineyard", a.log_level);
    return run(a);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
