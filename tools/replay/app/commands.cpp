#include "tools/replay/app/commands.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <thread>

#include "common/atomic_file.hpp"
#include "firmware_host/app/controller_config.hpp"
#include "tools/replay/infer_gains.hpp"
#include "tools/replay/lcm_decode.hpp"
#include "tools/replay/replay_config.hpp"
#include "tools/replay/report.hpp"

namespace orchard::replay::app {
namespace {

struct Loaded {
  EventLog log;
  RunLog run;
  bool damaged = false;
};

/// Reads and decodes the log, reporting damage (with byte offsets) and the replay speed.
Loaded load(const std::string& path) {
  Loaded l;
  const auto t0 = std::chrono::steady_clock::now();
  l.log = read_event_log(path);
  l.run = decode_run(l.log);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  spdlog::info("{}: {} events, {} bytes, read and decoded in {:.3f} s ({:.0f} events/s, {:.0f}x "
               "real time over {:.1f} s)",
               path, l.log.events.size(), l.log.bytes.size(), s,
               static_cast<double>(l.log.events.size()) / std::max(s, 1e-9),
               l.run.duration_s() / std::max(s, 1e-9), l.run.duration_s());
  for (const lcm_log::LogError& e : l.log.errors) spdlog::error("{}: {}", path, e.message);
  for (const std::string& e : l.run.decode_errors) spdlog::error("{}: {}", path, e);
  l.damaged = !l.log.ok() || !l.run.decode_errors.empty();
  if (l.damaged) {
    spdlog::warn("{}: damaged log; the results below use the {} good events", path,
                 l.log.events.size());
  }
  return l;
}

bool require_channels(const RunLog& run, Task task, const char* what) {
  const auto missing = missing_channels(run, task);
  for (const std::string& m : missing) {
    spdlog::error("{} needs channel {} (not in the log)", what, m);
  }
  return missing.empty();
}

void write(const Options& o, const std::string& name, const std::string& text) {
  if (o.out_dir.empty()) return;
  const std::string path = (std::filesystem::path(o.out_dir) / name).string();
  common::write_file_atomically(path, text);
  spdlog::info("wrote {}", path);
}

std::string out_path(const Options& o, const std::string& name) {
  return (std::filesystem::path(o.out_dir) / name).string();
}

int exit_code(const Loaded& l) { return l.damaged ? kExitDamaged : kExitOk; }

/// Where the robot started: the first true (else estimated) pose, else the path start.
common::Se2 start_pose(const RunLog& run, const common::Path& path) {
  if (!run.truth.empty()) return {run.truth[0].x_m, run.truth[0].y_m, run.truth[0].yaw_rad};
  if (!run.robot_pose.empty()) {
    return {run.robot_pose[0].x_m, run.robot_pose[0].y_m, run.robot_pose[0].yaw_rad};
  }
  return {path[0].x_m, path[0].y_m, path[0].yaw_rad};
}

double recorded_rate_hz(const LoopTiming& t) {
  if (t.loop.rate_hz > 0.0) return t.loop.rate_hz;
  if (t.command_period_p50_ms > 0.0) return 1000.0 / t.command_period_p50_ms;
  return 50.0;
}

/// The recorded run's controller.yaml: every controller setting, the datum, the antenna and
/// the gains it ran with.
void apply_controller_config(const std::string& path, const description::DescriptionFiles& d,
                             ResimConfig& rc, GainSet& baseline) {
  const firmware::AppConfig app = firmware::load_controller_config({path, d}, {});
  rc.controller = app.controller;
  rc.datum = app.datum;
  rc.receiver.primary_antenna_base_m.x() = app.controller.antenna.primary_x_m;
  rc.receiver.primary_antenna_base_m.y() = app.controller.antenna.primary_y_m;
  const double yaw = app.controller.antenna.heading_offset_rad;
  rc.receiver.secondary_antenna_base_m.x() = app.controller.antenna.primary_x_m + std::cos(yaw);
  rc.receiver.secondary_antenna_base_m.y() = app.controller.antenna.primary_y_m + std::sin(yaw);
  baseline.lookahead_base_m = app.controller.pure_pursuit.lookahead_base_m;
  baseline.lookahead_gain_s = app.controller.pure_pursuit.lookahead_gain_s;
  baseline.integral_gain = app.controller.pure_pursuit.integral_gain;
  baseline.lateral_accel_max_mps2 = app.controller.speed.lateral_accel_max_mps2;
  baseline.lookahead_curvature_ratio = app.controller.pure_pursuit.lookahead_curvature_ratio;
  spdlog::info("controller settings from {}", path);
}

/// The re-simulation of a tune: the identified plant and receiver, the recorded loop rate
/// unless one is configured.
ResimConfig resim_config_for(const ReplayConfig& cfg, const PlantIdentification& id,
                             const RunScore& recorded) {
  ResimConfig rc = cfg.resim;
  rc.plant = to_plant_config(id, cfg.resim.plant);
  rc.receiver = receiver_for(id.gnss, cfg.resim.receiver);
  if (rc.rate_hz <= 0.0) rc.rate_hz = recorded_rate_hz(recorded.timing);
  return rc;
}

/// The gains the sweep must beat: the recorded controller.yaml's when given (which also sets
/// the controller in `rc`), else those inferred from the log when asked, else the configured.
GainSet baseline_gains(const Options& o, const ReplayConfig& cfg, const RunLog& run,
                       const PlantIdentification& id, ResimConfig& rc) {
  GainSet baseline = cfg.baseline;
  if (!o.controller_config_path.empty()) {
    apply_controller_config(o.controller_config_path, o.description, rc, baseline);
  }
  rc.controller.estimator = estimator_for(id, rc.controller.estimator);
  const InferredGains ig = infer_gains(run, baseline);
  spdlog::info("gains seen in the log: Ld0 {:.3f} Kv {:.3f} Ki {:.3f} ({})",
               ig.gains.lookahead_base_m, ig.gains.lookahead_gain_s, ig.gains.integral_gain,
               ig.message);
  if (cfg.baseline_from_log && o.controller_config_path.empty()) baseline = ig.gains;
  spdlog::info("baseline gains: Ld0 {:.3f} Kv {:.3f} Ki {:.3f} a_lat {:.3f} Ld ratio {:.3f}",
               baseline.lookahead_base_m, baseline.lookahead_gain_s, baseline.integral_gain,
               baseline.lateral_accel_max_mps2, baseline.lookahead_curvature_ratio);
  return baseline;
}

/// The swept gains are pure pursuit's: say so when the controller runs another law and the
/// grid sweeps nothing of it.
void warn_if_gains_unused(const ResimConfig& rc, const SweepGrid& grid) {
  if (rc.controller.law != firmware::TrackingLaw::kPurePursuit && grid.law.empty() &&
      grid.lqr_weight_lateral.empty() && grid.lqr_weight_heading.empty() &&
      grid.lqr_weight_omega.empty() && grid.lqr_weight_integral.empty()) {
    spdlog::warn("tune: the controller runs the {} law, which does not use the swept "
                 "pure-pursuit gains; list sweep.control_law or the sweep.lqr_weight_* keys to "
                 "tune it", firmware::to_string(rc.controller.law));
  }
}

/// The gain sweep on `threads` threads (0: all cores), logging every tenth of the candidates.
SweepResult sweep_with_progress(const common::Path& path, const common::Se2& start,
                                const GainSet& baseline, const ReplayConfig& cfg,
                                const ResimConfig& rc, unsigned threads) {
  SweepConfig sc = cfg.sweep;
  sc.threads = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  spdlog::info("sweep: {} grid points + baseline{} on {} threads, {} Hz, {} noise seeds",
               cfg.grid.size(), sc.refine ? std::string(" + ") + method_name(sc.refine_method) : "",
               sc.threads, rc.rate_hz,
               rc.noise_seeds);
  std::mutex m;
  std::size_t last_decile = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto progress = [&](std::size_t done, std::size_t total) {
    std::lock_guard<std::mutex> lock(m);
    const std::size_t decile = 10 * done / std::max<std::size_t>(total, 1);
    if (decile > last_decile) {
      last_decile = decile;
      spdlog::info("sweep: {}/{} candidates", done, total);
    }
  };
  const SweepResult sw = sweep_gains(path, start, baseline, cfg.grid, rc, sc, progress);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  spdlog::info("sweep: {} candidates in {:.1f} s", sw.ranked.size() + 1, secs);
  return sw;
}

/// Lateral deviation, driven paths and the objective heat map of baseline vs best gains.
void write_tune_plots(const Options& o, const RunLog& run, const RunScore& recorded,
                      const common::Path& path, const common::Se2& start, const SweepResult& sw,
                      const ResimConfig& rc, const SweepGrid& grid) {
  const ResimResult base = evaluate_gains(path, start, sw.baseline.gains, rc, true);
  const ResimResult best = evaluate_gains(path, start, sw.best().gains, rc, true);
  TrajectorySource src;
  const std::vector<eval::TrajectorySample> rec = trajectory_of(run, src);
  plot_lateral(out_path(o, "lateral_deviation.png"), base.stats, best.stats,
               recorded.stats.ok ? &recorded.stats : nullptr);
  plot_paths(out_path(o, "driven_path.png"), path, base.trajectory, best.trajectory, &rec);
  plot_heatmap(out_path(o, "objective_heatmap.png"), sw, grid);
  spdlog::info("wrote the plots to {}", o.out_dir);
}

}  // namespace

int run_check(const Options& o) {
  const Loaded l = load(o.log_path);
  for (const auto& [ch, n] : l.run.events_per_channel) spdlog::info("  {:<20} {:>8} events", ch, n);
  for (const auto& [task, name] : {std::pair{Task::kScore, "score"}, {Task::kIdentify, "identify"},
                                   {Task::kTune, "tune"}}) {
    const auto missing = missing_channels(l.run, task);
    if (missing.empty()) {
      spdlog::info("{}: all needed channels present", name);
    } else {
      for (const auto& m : missing) spdlog::warn("{}: missing channel {}", name, m);
    }
  }
  return exit_code(l);
}

int run_score(const Options& o) {
  const Loaded l = load(o.log_path);
  if (!require_channels(l.run, Task::kScore, "score")) return kExitMissing;
  const RunScore sc = score_run(l.run);
  const std::string md = score_markdown(sc, "Recorded run: " + o.log_path);
  std::printf("%s", md.c_str());
  write(o, "score.md", md);
  if (!o.out_dir.empty() && sc.stats.ok) {
    std::vector<eval::TrajectorySample> traj;
    TrajectorySource src;
    traj = trajectory_of(l.run, src);
    plot_lateral(out_path(o, "lateral_recorded.png"), sc.stats, sc.stats, nullptr);
    plot_paths(out_path(o, "path_recorded.png"), *l.run.tracked_path(), traj, traj, nullptr);
  }
  return exit_code(l);
}

int run_identify(const Options& o) {
  const ReplayConfig cfg = load_replay_config({o.config_path, o.description}, o.overrides);
  const Loaded l = load(o.log_path);
  if (!require_channels(l.run, Task::kIdentify, "identify")) return kExitMissing;
  const PlantIdentification id = identify_plant(l.run, cfg.identify);
  const std::string md = identification_markdown(id);
  std::printf("%s", md.c_str());
  write(o, "identification.md", md);
  write(o, "plant.yaml", plant_yaml(id, to_plant_config(id, cfg.resim.plant)));
  return id.ok() ? exit_code(l) : kExitError;
}

int run_tune(const Options& o) {
  ReplayConfig cfg = load_replay_config({o.config_path, o.description}, o.overrides);
  const Loaded l = load(o.log_path);
  if (!require_channels(l.run, Task::kTune, "tune")) return kExitMissing;
  const RunScore recorded = score_run(l.run);
  const PlantIdentification id = identify_plant(l.run, cfg.identify);
  std::printf("%s%s", score_markdown(recorded, "Recorded run").c_str(),
              identification_markdown(id).c_str());
  if (!id.ok()) {
    spdlog::error("tune: the plant could not be identified; nothing to re-simulate");
    return kExitError;
  }
  ResimConfig rc = resim_config_for(cfg, id, recorded);
  const GainSet baseline = baseline_gains(o, cfg, l.run, id, rc);
  warn_if_gains_unused(rc, cfg.grid);
  const common::Path& path = *l.run.tracked_path();
  if (const auto why = common::validate_path(path)) {
    spdlog::error("tune: the recorded PATH cannot be followed: {}", *why);
    return kExitError;
  }
  const common::Se2 start = start_pose(l.run, path);
  const SweepResult sw = sweep_with_progress(path, start, baseline, cfg, rc, o.threads);
  const std::string md = sweep_markdown(sw, rc.weights);
  const std::string yaml = gains_yaml(sw.best(), sw.baseline);
  std::printf("%s\n%s", md.c_str(), yaml.c_str());
  if (!o.out_dir.empty()) {
    std::filesystem::create_directories(o.out_dir);
    write(o, "report.md", score_markdown(recorded, "Recorded run: " + o.log_path) +
                              identification_markdown(id) + md + "```yaml\n" + yaml + "```\n");
    write(o, "sweep.csv", sweep_csv(sw));
    write(o, "best_gains.yaml", yaml);
    write(o, "plant.yaml", plant_yaml(id, rc.plant));
    write_tune_plots(o, l.run, recorded, path, start, sw, rc, cfg.grid);
  }
  return exit_code(l);
}

}  // namespace orchard::replay::app
