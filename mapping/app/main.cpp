// orchard-mapper: LiDAR SLAM to the orchard's 3D map and 2D navigation grid.
//   orchard-mapper map (--kitti DIR | --pcap F --meta J | --lcm-log F | --pcd DIR) --out DIR
//   orchard-mapper online [--out DIR]
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <unistd.h>

#include "common/logging.hpp"
#include "mapping/app/grid_run.hpp"
#include "mapping/app/mapper_config.hpp"
#include "mapping/app/offline.hpp"
#include "mapping/app/online.hpp"
#include "mapping/io/kitti_source.hpp"
#include "mapping/io/lcm_log_source.hpp"
#include "mapping/io/ouster_pcap_source.hpp"
#include "mapping/io/pcd_io.hpp"

namespace {
// How often a run whose stderr is not a terminal logs a progress line [s].
constexpr double kProgressLinePeriodS = 30.0;

using namespace orchard::mapping;

std::atomic<bool> g_stop{false};  // set by the signal handler only
void on_signal(int) { g_stop.store(true); }

struct Inputs {
  std::string kitti, pcap, meta, lcm_log, pcd;
};

/// A sequence written with its sensor description (orchard-vineyard) sets the beam model and
/// the mount, unless --meta is given.
void apply_sequence(const io::KittiSequenceInfo& seq, const std::string& meta_override,
                    app::MapperConfig& cfg) {
  const std::string meta = meta_override.empty() ? seq.metadata_path : meta_override;
  if (meta == "nominal") {
    // orchard-vineyard's built-in OS1-64 (no metadata file): 64 beams evenly over +-16.6 deg,
    // the configured sensor model's own geometry.
    cfg.slam.sensor.columns = seq.cols > 0 ? seq.cols : cfg.slam.sensor.columns;
    spdlog::info("sensor model: the sequence's nominal OS1-64 (sensor.model {}, {} beams)",
                 cfg.sensor.model, cfg.slam.sensor.beam_altitudes_rad.size());
  } else if (!meta.empty()) {
    const auto m = orchard::common::read_ouster_metadata(meta);
    cfg.slam.sensor = app::make_sensor_model(cfg.sensor, m.beam_altitude_deg);
    cfg.slam.sensor.columns = seq.cols > 0 ? seq.cols : m.columns_per_frame;
    spdlog::info("sensor model from {} ({} beams)", meta, m.beam_altitude_deg.size());
  }
  if (seq.T_base_sensor) {
    cfg.slam.T_base_lidar = *seq.T_base_sensor;
    cfg.grid.sensor_height_m = seq.T_base_sensor->translation().z();
  }
}

std::unique_ptr<io::ScanSource> open_source(const Inputs& in, app::MapperConfig& cfg) {
  if (!in.kitti.empty()) {
    auto src = std::make_unique<io::KittiSource>(in.kitti, cfg.kitti);
    apply_sequence(src->sequence(), in.meta, cfg);
    return src;
  }
  if (!in.pcd.empty()) return std::make_unique<io::PcdSource>(in.pcd);
  if (!in.lcm_log.empty()) return std::make_unique<io::LcmLogSource>(in.lcm_log);
  const auto meta = orchard::common::read_ouster_metadata(in.meta);
  cfg.slam.sensor = app::make_sensor_model(cfg.sensor, meta.beam_altitude_deg);
  cfg.slam.sensor.columns = meta.columns_per_frame;
  return std::make_unique<io::OusterPcapSource>(in.pcap, meta, cfg.ouster);
}

void print_summary(const nlohmann::json& s) {
  std::printf("frames %ld (skipped %ld), keyframes %d, loops %d accepted / %d rejected\n",
              s["frames"].get<long>(), s["frames_skipped"].get<long>(), s["keyframes"].get<int>(),
              s["loops"]["accepted"].get<int>(), s["loops"]["rejected"].get<int>());
  std::printf("frame time p50 %.1f ms, p99 %.1f ms; graph error %.4g -> %.4g\n",
              s["frame_time_ms"]["p50"].get<double>(), s["frame_time_ms"]["p99"].get<double>(),
              s["graph"]["initial_error"].get<double>(), s["graph"]["final_error"].get<double>());
  if (s["grid"].contains("truth")) {
    std::printf("grid obstacle IoU %.3f (within one cell %.3f)\n",
                s["grid"]["truth"]["obstacle_iou"].get<double>(),
                s["grid"]["truth"]["obstacle_iou_tol1"].get<double>());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"orchard-mapper: LiDAR SLAM to the orchard's 3D map and 2D navigation grid"};
  cli.require_subcommand(1);
  cli.fallthrough();  // --config and --log-level also after the subcommand
  std::string config_path, log_level = "info";
  orchard::description::DescriptionFiles description;
  std::vector<std::string> overrides;
  cli.add_option("-c,--config", config_path, "mapper YAML (default: built-in defaults)")
      ->check(CLI::ExistingFile);
  cli.add_option("--robot", description.robot,
                 "robot description: LiDAR mount, antenna (config/robot.yaml; default built in)")
      ->check(CLI::ExistingFile);
  cli.add_option("--site", description.site, "site description: datum (config/site.yaml)")
      ->check(CLI::ExistingFile);
  cli.add_option("--set", overrides,
                 "override any key: --set grid.resolution_m=0.05, --set robot.frames.T_base_lidar.xyz_m=[0,0,1.1]");
  cli.add_option("--log-level", log_level, "trace, debug, info, warn, error, off");

  CLI::App* map = cli.add_subcommand("map", "map a recording (batch)");
  Inputs in;
  app::OfflineOptions off;
  bool quiet = false;
  auto* g = map->add_option_group("input", "one input");
  g->add_option("--kitti", in.kitti, "KITTI folder (velodyne/*.bin, times.txt, poses.txt)");
  auto* pcap = g->add_option("--pcap", in.pcap, "Ouster pcap capture (needs --meta)");
  g->add_option("--lcm-log", in.lcm_log, "LCM log with LIDAR_POINTS (and GNSS_FIX)");
  g->add_option("--pcd", in.pcd, "folder of PCD frames");
  g->require_option(1);
  map->add_option("--meta", in.meta, "Ouster metadata JSON")->check(CLI::ExistingFile);
  pcap->needs(map->get_option("--meta"));  // --meta with --kitti overrides sequence.yaml's
  map->add_option("--out", off.out_dir, "output folder")->required();
  map->add_option("--truth-grid", off.truth_grid_yaml, "true grid (map_server YAML) for IoU")
      ->check(CLI::ExistingFile);
  map->add_option("--max-frames", off.max_frames, "stop after N frames");
  map->add_flag("!--no-anchor", off.anchor_to_truth,
                "keep the first LiDAR frame as the map origin even when frames carry truth "
                "poses (default: place the map by the first frame's known pose)");
  map->add_flag("-q,--quiet", quiet, "no progress (a bar on a terminal, else a line every 30 s)");
  map->add_flag("--frame-cpu-time", off.frame_cpu_time,
                "frame and back-end times in each thread's CPU time, not wall time (a bench on "
                "a shared machine: what the sweep thread itself spends)");

  CLI::App* gridcmd = cli.add_subcommand(
      "grid", "the 2D grid from frames with known poses (KITTI poses.txt, simulator truth)");
  Inputs gin;
  app::GridRunOptions gopt;
  auto* gg = gridcmd->add_option_group("input", "one input");
  gg->add_option("--kitti", gin.kitti, "KITTI folder with poses.txt");
  gg->add_option("--lcm-log", gin.lcm_log, "LCM log whose LIDAR_POINTS carry poses");
  gg->require_option(1);
  gridcmd->add_option("--out", gopt.out_dir, "output folder")->required();
  gridcmd->add_option("--truth-grid", gopt.truth_grid_yaml, "true grid (map_server YAML)")
      ->check(CLI::ExistingFile);
  gridcmd->add_option("--every", gopt.every, "use every n-th posed frame")
      ->check(CLI::PositiveNumber);

  CLI::App* online = cli.add_subcommand("online", "map live from LCM (LIDAR_POINTS, GNSS_FIX)");
  app::OnlineOptions on;
  std::string url;
  online->add_option("--lcm-url", url, "LCM URL (default from config)");
  online->add_option("--out", on.out_dir, "write the final map, trajectory and grid here");
  online->add_option("--max-frames", on.max_frames, "stop after N frames");
  online->add_option("--duration", on.duration_s, "stop after this many seconds");
  online->add_flag("--sim-clock", on.sim_clock,
                   "stamp MAPPER_STATUS and GRID_CHUNK with the simulator's SIM_CLOCK time "
                   "(orchard-mission --fast; simulation on one host only, never on the robot)");
  online->add_option("--key", on.key_file, "LCM signing key file, mode 0600 (GRID_CHUNK is signed)");
  online->add_flag("--insecure", on.insecure, "send GRID_CHUNK unsigned (bench and simulation only)");
  CLI11_PARSE(cli, argc, argv);

  try {
    orchard::common::setup_logging("orchard-mapper", log_level);
    app::MapperConfig cfg = app::load_mapper_config({config_path, description}, overrides);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    if (map->parsed()) {
      // Not a terminal (the mission's log files, the journal): a plain progress line every 30 s.
      off.progress = !quiet;
      off.progress_line_period_s = isatty(STDERR_FILENO) ? 0.0 : kProgressLinePeriodS;
      auto source = open_source(in, cfg);
      spdlog::info("mapping {} into {}", source->describe(), off.out_dir);
      print_summary(app::run_offline(*source, cfg, off));
      return 0;
    }
    if (gridcmd->parsed()) {
      gopt.progress_line_period_s = isatty(STDERR_FILENO) ? 0.0 : kProgressLinePeriodS;
      auto source = open_source(gin, cfg);
      const nlohmann::json j = app::run_grid_from_poses(*source, cfg, gopt);
      std::printf("grid from %ld posed frames: %s\n", j["frames_used"].get<long>(),
                  j.contains("truth") ? ("obstacle IoU " + j["truth"]["obstacle_iou"].dump() +
                                         ", within one cell " + j["truth"]["obstacle_iou_tol1"].dump())
                                            .c_str()
                                      : "");
      return 0;
    }
    if (!url.empty()) cfg.online.lcm_url = url;
    const app::OnlineResult r = app::run_online(cfg, on, g_stop);
    spdlog::info("online: {} frames, {} dropped, {} bad, {} poses, {} grids", r.frames,
                 r.frames_dropped, r.frames_bad, r.poses_published, r.grids_published);
    spdlog::info("online: frame wall ms p50 {:.1f} p99 {:.1f} max {:.1f}; lag ms p50 {:.1f} "
                 "p99 {:.1f} max {:.1f}",
                 r.frame_ms_p50, r.frame_ms_p99, r.frame_ms_max, r.lag_ms_p50, r.lag_ms_p99,
                 r.lag_ms_max);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
