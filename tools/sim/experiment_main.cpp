// orchard-sim-experiment: the paper's Fig. 16 / Table 2 experiment in-process (controller core
// against the simulated robot on simulated time): comb and smooth two-row paths, 10 and 50 Hz;
// with --matrix, issue 17's matrix (speeds x surfaces x RTK rates, paper vs the new default).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "common/config.hpp"
#include "common/atomic_file.hpp"
#include "common/logging.hpp"
#include "common/path_csv.hpp"
#include "tools/eval/table2_report.hpp"
#include "tools/eval/tracking_plots.hpp"
#include "tools/sim/closed_loop.hpp"
#include "tools/sim/experiment_matrix.hpp"
#include "tools/sim/test_paths.hpp"

namespace {

struct Options {
  std::string sim_config, out_dir, comb_csv, smooth_csv, surface;
  std::vector<double> rates{10.0, 50.0};
  std::vector<std::string> styles{"comb", "smooth"};
  double rtk_rate_slow = 10.0, rtk_rate_fast = 20.0;
  orchard::sim::TwoRowConfig rows;
  int64_t seed = 1;
  int seeds = 1;
  double lat_accel = -1.0;
  std::optional<double> ki, ld0, kv;
  bool noise_free = false;
  std::string law = "lqr";
  bool no_estimator = false, paper = false, matrix = false;
  orchard::sim::MatrixConfig m;
};

int run_matrix(Options& o, const orchard::sim::ClosedLoopConfig& base) {
  o.m.base = base;
  o.m.paper = orchard::firmware::paper_controller_config(base.controller);
  o.m.first_seed = o.seed;
  o.m.seeds = o.seeds;
  o.m.control_rate_hz = o.rates.empty() ? 50.0 : o.rates.front();
  o.m.rows = o.rows;
  std::string all;
  const auto results = orchard::sim::run_matrix(o.m, [&](const orchard::sim::CellResult& r) {
    const std::string cell = orchard::sim::format_cell(r, o.m);
    std::printf("%s\n", cell.c_str());
    std::fflush(stdout);
    all += cell + "\n";
  });
  const std::string summary = orchard::sim::format_summary(results, o.m);
  std::printf("%s", summary.c_str());
  if (!o.out_dir.empty()) {
    orchard::common::write_file_atomically(o.out_dir + "/matrix.txt", all + summary);
  }
  return 0;
}

orchard::common::Path path_for(const Options& o, const std::string& style) {
  const std::string& csv = style == "comb" ? o.comb_csv : o.smooth_csv;
  if (!csv.empty()) return orchard::common::read_path_csv(csv);
  return style == "comb" ? orchard::sim::make_comb_path(o.rows) : orchard::sim::make_smooth_path(o.rows);
}

void add_options(CLI::App& app, Options& o) {
  app.add_option("-c,--config", o.sim_config, "simulator YAML (config/sim.yaml)")->check(CLI::ExistingFile);
  app.add_option("--rates", o.rates, "controller rates [Hz]")->delimiter(',');
  app.add_option("--paths", o.styles, "comb and/or smooth")->delimiter(',');
  app.add_option("--comb-csv", o.comb_csv, "planner comb path CSV instead of the built-in one")->check(CLI::ExistingFile);
  app.add_option("--smooth-csv", o.smooth_csv, "planner smooth path CSV instead of the built-in one")->check(CLI::ExistingFile);
  app.add_option("--row-length", o.rows.row_length_m, "row length [m]");
  app.add_option("--row-spacing", o.rows.row_spacing_m, "row spacing [m]");
  app.add_option("--speed", o.rows.speed_mps, "path speed [m/s]");
  app.add_option("--ramp-fraction", o.rows.smooth_ramp_fraction, "smooth U-turn: share of curvature ramps (0, 1]");
  app.add_option("--turn-lat-accel", o.rows.turn_lateral_accel_mps2,
                 "smooth path speed profile: lateral acceleration in the turn [m/s^2] (0: constant speed)");
  app.add_option("--rtk-rate-slow", o.rtk_rate_slow, "receiver rate for controller rates <= 10 Hz");
  app.add_option("--rtk-rate-fast", o.rtk_rate_fast, "receiver rate for faster controller rates");
  app.add_option("--surface", o.surface, "ideal | concrete | grass | loose_soil");
  app.add_option("--seed", o.seed, "random seed (first of --seeds)");
  app.add_option("--seeds", o.seeds, "repeat every run with this many seeds and summarise")->check(CLI::Range(1, 100));
  app.add_option("--lat-accel", o.lat_accel, "controller lateral acceleration limit [m/s^2] (default: the controller's)");
  app.add_option("--ki", o.ki, "override the integral gain Ki (paper 0.5) for a diagnosis");
  app.add_option("--ld0", o.ld0, "override the look-ahead base Ld0 (paper 1 m)");
  app.add_option("--kv", o.kv, "override the look-ahead gain Kv (paper 1 s)");
  app.add_flag("--noise-free", o.noise_free, "perfect RTK and terrain (to separate noise from control)");
  app.add_option("--law", o.law, "tracking law: lqr (default) | pure_pursuit (the paper's)")
      ->check(CLI::IsMember({"lqr", "pure_pursuit"}));
  app.add_flag("--no-estimator", o.no_estimator,
               "run the loop on the raw fix dead-reckoned by its age (the paper's set-up)");
  app.add_flag("--paper", o.paper, "the paper's controller: --law pure_pursuit --no-estimator");
  app.add_flag("--matrix", o.matrix,
               "issue 17's matrix: every speed x surface x RTK rate, paper vs the default, "
               "--seeds each from --seed, control at the first of --rates (use --rates 50)");
  app.add_option("--matrix-speeds", o.m.speeds_mps, "matrix path speeds [m/s]")->delimiter(',');
  app.add_option("--matrix-surfaces", o.m.surfaces, "matrix surfaces")->delimiter(',');
  app.add_option("--matrix-rtk-rates", o.m.rtk_rates_hz, "matrix receiver rates [Hz]")->delimiter(',');
  app.add_option("--matrix-path", o.m.style, "matrix path: smooth | comb")
      ->check(CLI::IsMember({"smooth", "comb"}));
  app.add_option("--out", o.out_dir, "write table.txt (matrix.txt), paths and PNG plots here");
}

/// The closed loop every run starts from: the simulator config, then the command line's
/// surface, seed, gains, law and noise choices.
orchard::sim::ClosedLoopConfig base_config(const Options& o) {
  orchard::sim::ClosedLoopConfig base;
  if (!o.sim_config.empty()) {
    const auto reader = orchard::common::ConfigReader::from_file(o.sim_config);
    base.sim = orchard::sim::load_sim_config(reader);
    reader.reject_unknown_keys();
  }
  base.sim.events.clear();
  if (!o.surface.empty()) base.sim.plant.surface = orchard::sim::surface_preset(o.surface);
  base.sim.plant.seed = static_cast<uint64_t>(o.seed);
  base.sim.rtk.seed = static_cast<uint64_t>(o.seed) + 1;
  base.controller.antenna = orchard::sim::antenna_for(base.sim.rtk);
  if (o.lat_accel > 0.0) base.controller.speed.lateral_accel_max_mps2 = o.lat_accel;
  if (o.ki) base.controller.pure_pursuit.integral_gain = *o.ki;
  if (o.ld0) base.controller.pure_pursuit.lookahead_base_m = *o.ld0;
  if (o.kv) base.controller.pure_pursuit.lookahead_gain_s = *o.kv;
  base.controller.law = *orchard::firmware::tracking_law_from_string(o.law);
  base.controller.estimator_enabled = !o.no_estimator;
  if (o.paper) base.controller = orchard::firmware::paper_controller_config(base.controller);
  if (o.noise_free) {
    base.sim.rtk.fixed = orchard::sim::RtkNoiseConfig{0.0, 0.0, 0.0, 1.0, 0.0};
    base.sim.rtk.speed_sigma_mps = 0.0;
    base.sim.plant.surface.roughness_lateral_sigma_mps = 0.0;
    base.sim.plant.surface.roughness_yaw_rate_sigma_radps = 0.0;
  }
  return base;
}

/// One Table 2 run: `path` at control `rate` Hz with seed `o.seed + k`; the first seed's
/// plots go to --out.
orchard::eval::Table2Run run_one(const Options& o, const orchard::sim::ClosedLoopConfig& base,
                                 const orchard::common::Path& path, const std::string& style,
                                 double rate, int k, orchard::sim::SeedSummary& sum) {
  orchard::sim::ClosedLoopConfig cfg = base;
  cfg.sim.start = {path[0].x_m, path[0].y_m, path[0].yaw_rad};  // on the path's start
  const auto seed = static_cast<uint64_t>(o.seed + k);
  cfg.sim.plant.seed = seed;
  cfg.sim.rtk.seed = seed + 1;
  cfg.sim.seed = seed;
  cfg.control_rate_hz = rate;
  cfg.sim.rtk.rate_hz = rate <= 10.0 ? o.rtk_rate_slow : o.rtk_rate_fast;
  const orchard::sim::ClosedLoopResult res = orchard::sim::run_closed_loop(cfg, path);
  std::ostringstream label;
  label << style << " path, control " << rate << " Hz, RTK " << cfg.sim.rtk.rate_hz
        << " Hz, in-process, " << cfg.sim.plant.surface.name << ", seed " << seed << "  ["
        << orchard::firmware::to_string(res.final_state) << " at " << res.end_t_s << " s]";
  orchard::eval::Table2Run run{label.str(), orchard::eval::path_style_from_string(style), {}};
  run.stats = orchard::eval::evaluate_tracking(path, res.truth);
  sum.add(run.stats, res.finish_t_s >= 0.0);
  if (!o.out_dir.empty() && k == 0) {
    std::ostringstream stem;
    stem << o.out_dir << "/" << style << "_" << static_cast<int>(rate) << "hz";
    orchard::eval::plot_lateral_deviation(stem.str() + "_lateral.png", run.stats, label.str());
    orchard::eval::plot_trajectory(stem.str() + "_xy.png", path, res.truth, label.str());
  }
  return run;
}

/// The paper's Table 2 over --paths x --rates x --seeds, printed (and written to --out).
int run_table2(const Options& o, const orchard::sim::ClosedLoopConfig& base) {
  std::vector<orchard::eval::Table2Run> runs;
  std::vector<std::string> summaries;
  for (const std::string& style : o.styles) {
    const orchard::common::Path path = path_for(o, style);
    if (!o.out_dir.empty()) orchard::common::write_path_csv(o.out_dir + "/path_" + style + ".csv", path);
    for (double rate : o.rates) {
      orchard::sim::SeedSummary sum;
      for (int k = 0; k < o.seeds; ++k) runs.push_back(run_one(o, base, path, style, rate, k, sum));
      if (o.seeds > 1) {
        std::ostringstream line;
        line << style << " " << rate << " Hz over " << o.seeds << " seeds: " << sum.text(style == "smooth");
        summaries.push_back(line.str());
      }
    }
  }
  const std::string table = orchard::eval::format_table2(runs);
  std::printf("%s", table.c_str());
  for (const std::string& line : summaries) std::printf("%s\n", line.c_str());
  if (!o.out_dir.empty()) {
    orchard::common::write_file_atomically(o.out_dir + "/table2.txt", table);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"orchard-sim-experiment: the paper's Table 2, controller core in-process against the simulated robot"};
  Options o;
  add_options(app, o);
  CLI11_PARSE(app, argc, argv);
  orchard::common::setup_logging("orchard-sim-experiment", "info");
  try {
    const orchard::sim::ClosedLoopConfig base = base_config(o);
    if (!o.out_dir.empty()) std::filesystem::create_directories(o.out_dir);
    return o.matrix ? run_matrix(o, base) : run_table2(o, base);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
