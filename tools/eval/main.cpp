// orchard-eval: Table 2 statistics and PNG plots from an LCM log of a run (PATH + SIM_TRUTH),
// printed beside the paper's numbers and the targets.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <string>

#include "common/logging.hpp"
#include "common/path_csv.hpp"
#include "tools/eval/lcm_run_log.hpp"
#include "tools/eval/table2_report.hpp"
#include "tools/eval/tracking_plots.hpp"

int main(int argc, char** argv) {
  CLI::App app{"orchard-eval: lateral deviation per segment (the paper's Table 2) from an LCM log"};
  std::string log_file, path_csv, style = "other", label, out_prefix, log_level = "warn";
  int64_t path_id = 0;
  double min_speed = 0.05;
  bool require_targets = false;
  app.add_option("log", log_file, "LCM log with SIM_TRUTH (and PATH)")->required()->check(CLI::ExistingFile);
  app.add_option("--path-csv", path_csv, "path file (s,x,y,yaw,kappa,v,segment) instead of the logged PATH")
      ->check(CLI::ExistingFile);
  app.add_option("--path-id", path_id, "PATH message to use (0: the last)");
  app.add_option("--style", style, "comb | smooth | other: which paper row to print beside");
  app.add_option("--label", label, "name of the run in the table");
  app.add_option("--plots", out_prefix, "write PREFIX_lateral.png and PREFIX_xy.png");
  app.add_option("--min-speed", min_speed, "ignore truth samples slower than this [m/s]");
  app.add_flag("--require-targets", require_targets, "exit 3 when a smooth run misses a target");
  bool accept_damaged = false;
  app.add_flag("--accept-damaged-log", accept_damaged,
               "score a truncated or corrupted log's readable part and exit 0 (default: exit 2)");
  app.add_option("--log-level", log_level, "trace..off");
  CLI11_PARSE(app, argc, argv);
  orchard::common::setup_logging("orchard-eval", log_level);
  try {
    orchard::eval::RunLogOptions opt;
    opt.path_id = path_id;
    opt.truth_after_path = path_csv.empty();
    orchard::eval::RunLog run = orchard::eval::read_run_log(log_file, opt);
    for (const std::string& e : run.log_errors) spdlog::warn("{}", e);
    if (!path_csv.empty()) run.path = orchard::common::read_path_csv(path_csv);
    if (run.path.size() < 2) throw std::runtime_error(log_file + ": no PATH in the log (give --path-csv)");
    if (run.truth.empty()) throw std::runtime_error(log_file + ": no SIM_TRUTH in the log");
    orchard::eval::TrackingStatsConfig cfg;
    cfg.min_speed_mps = min_speed;
    orchard::eval::Table2Run row{label.empty() ? log_file : label,
                                 orchard::eval::path_style_from_string(style), {}};
    row.stats = orchard::eval::evaluate_tracking(run.path, run.truth, cfg);
    std::printf("%s", orchard::eval::format_table2({row}).c_str());
    std::printf("  %lld events, %d PATH, %zu SIM_TRUTH, %lld undecodable\n",
                static_cast<long long>(run.events), run.paths_seen, run.truth.size(),
                static_cast<long long>(run.decode_errors));
    if (run.decode_errors > 0) {
      std::string by_channel;
      for (const auto& [channel, n] : run.rejects_by_channel) {
        by_channel += (by_channel.empty() ? "" : ", ") + channel + " " + std::to_string(n);
      }
      spdlog::warn("{}: {} message(s) did not decode and were skipped ({}); last: {}", log_file,
                   run.decode_errors, by_channel, run.last_reject);
    }
    if (run.damaged()) {
      std::printf("  LOG DAMAGED: %zu error(s)%s, %llu bytes unreadable; the score covers the "
                  "readable part only\n",
                  run.log_errors.size(), run.truncated ? " (truncated)" : "",
                  static_cast<unsigned long long>(run.bytes_skipped));
    }
    if (!out_prefix.empty()) {
      orchard::eval::plot_lateral_deviation(out_prefix + "_lateral.png", row.stats, row.label);
      orchard::eval::plot_trajectory(out_prefix + "_xy.png", run.path, run.truth, row.label);
      std::printf("  plots: %s_lateral.png %s_xy.png\n", out_prefix.c_str(), out_prefix.c_str());
    }
    if (!row.stats.ok) return 4;
    if (require_targets && !orchard::eval::meets_targets(row.stats)) return 3;
    if (run.damaged() && !accept_damaged) return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
