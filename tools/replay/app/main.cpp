// orchard-replay: LCM log playback for tuning gains (check, score, identify, tune).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <filesystem>

#include "common/config.hpp"
#include "common/logging.hpp"
#include "tools/replay/app/commands.hpp"

namespace {

using namespace orchard::replay::app;

struct Subcommands {
  CLI::App *check, *score, *identify, *tune, *export_mcap;
};

/// check, score, identify and tune: they read one log into `o`.
Subcommands add_log_subcommands(CLI::App& cli, Options& o) {
  auto add_log = [&o](CLI::App* c) {
    c->add_option("log", o.log_path, "LCM event log (lcm-logger / tools/record.sh)")
        ->required()
        ->check(CLI::ExistingFile);
  };
  Subcommands sub{};
  sub.check = cli.add_subcommand("check", "Read the log: damage, channels, replay speed");
  add_log(sub.check);
  sub.score = cli.add_subcommand("score", "Table 2 statistics and controller loop timing");
  add_log(sub.score);
  sub.score->add_option("--out", o.out_dir, "Write score.md and PNG plots into this folder");
  sub.identify = cli.add_subcommand("identify", "Identify delay, lag and slip of the chassis");
  add_log(sub.identify);
  sub.identify->add_option("--out", o.out_dir, "Write identification.md and plant.yaml here");
  sub.identify->add_option("--config", o.config_path, "replay.yaml")->check(CLI::ExistingFile);
  sub.tune = cli.add_subcommand("tune", "Identify, re-simulate and sweep the gains");
  add_log(sub.tune);
  sub.tune->add_option("--out", o.out_dir, "Write report.md, sweep.csv, best_gains.yaml, PNGs here");
  sub.tune->add_option("--config", o.config_path, "replay.yaml (default: the built-in values)")
      ->check(CLI::ExistingFile);
  sub.tune->add_option("--threads", o.threads, "Worker threads (0 = all cores)");
  sub.tune->add_option("--controller-config", o.controller_config_path,
                       "the recorded run's controller.yaml (settings and baseline gains)")
      ->check(CLI::ExistingFile);
  return sub;
}

CLI::App* add_export_mcap(CLI::App& cli, ExportMcapOptions& mcap) {
  CLI::App* exp = cli.add_subcommand(
      "export-mcap", "Write the log as MCAP for Foxglove (well-known schemas, JSON; indexed)");
  exp->add_option("log", mcap.log_path, "LCM event log")->required()->check(CLI::ExistingFile);
  exp->add_option("out", mcap.out_path, "output .mcap file")->required();
  exp->add_option("--map", mcap.map_yaml_path,
                  "map_server YAML of the grid the run used, added on GRID_MAP")
      ->check(CLI::ExistingFile);
  exp->add_option("--compression", mcap.compression, "chunk compression")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}))
      ->capture_default_str();
  exp->add_option("--chunk-size", mcap.chunk_size_bytes, "uncompressed chunk size [bytes]")
      ->check(CLI::Range(std::size_t{4096}, std::size_t{1} << 30))
      ->capture_default_str();
  return exp;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "orchard-replay: read an lcm-logger log of a run (deterministically, faster than real "
      "time), re-score it (Table 2, loop timing), identify the chassis (delay, lag, slip) and "
      "tune Ld0/Kv/Ki/a_lat by closed-loop re-simulation with the controller core, and export "
      "it as MCAP for Foxglove.\n"
      "Exit codes: 0 ok, 1 error, 2 damaged log (good part used), 3 channels missing."};
  Options o;
  std::string level = "info";
  cli.add_option("--log-level", level, "trace, debug, info, warn, error, off");
  cli.add_option("--robot", o.description.robot, "robot description (config/robot.yaml)")
      ->check(CLI::ExistingFile);
  cli.add_option("--site", o.description.site, "site description (config/site.yaml)")
      ->check(CLI::ExistingFile);
  cli.add_option("--set", o.overrides,
                 "override any key: --set replay.resim.seed=3, --set robot.limits.max_speed_mps=1");
  cli.fallthrough();
  cli.require_subcommand(1);
  Subcommands sub = add_log_subcommands(cli, o);
  ExportMcapOptions mcap;
  sub.export_mcap = add_export_mcap(cli, mcap);
  CLI11_PARSE(cli, argc, argv);
  try {
    orchard::common::setup_logging("orchard-replay", level);
    if (!o.out_dir.empty()) std::filesystem::create_directories(o.out_dir);
    if (sub.check->parsed()) return run_check(o);
    if (sub.score->parsed()) return run_score(o);
    if (sub.identify->parsed()) return run_identify(o);
    if (sub.export_mcap->parsed()) return run_export_mcap(mcap);
    return run_tune(o);
  } catch (const orchard::common::ConfigError& e) {
    spdlog::error("{}", e.what());
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
  }
  return kExitError;
}
