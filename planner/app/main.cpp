// orchard-planner: full-coverage and point-to-point planning over the orchard grid, as a CLI
// (plan, goal, rows) or as an LCM service (serve).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>

#include "common/config.hpp"
#include "common/logging.hpp"
#include "planner/app/commands.hpp"
#include "planner/app/service.hpp"
#include "planner/io/field_io.hpp"
#include "planner/io/grid_io.hpp"

using namespace orchard::planner;

namespace {

// The one process-wide flag: a signal handler can reach nothing else, and libraries linked in
// (MRPT) start threads before main, so blocking signals for a waiter thread is not reliable.
std::atomic<bool> g_stop_requested{false};  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)

extern "C" void on_stop_signal(int) { g_stop_requested.store(true); }

int serve(const app::AppConfig& config, const std::string& map_path, const std::string& field_path,
          const std::string& url, bool sim_clock, bool insecure) {
  app::ServiceSecurity security;
  security.insecure = insecure;
  security.verifier.window_s = config.service.signature_window_s;
  if (!insecure) {
    const orchard::lcm_adapt::KeyLoad key = orchard::lcm_adapt::load_key_file(config.service.key_file);
    security.key = key.key;
    security.key_error = key.error;
    if (key.ok()) spdlog::info("signatures: {} (link {})", config.service.key_file,
                               int{orchard::lcm_adapt::kLinkPlanner});
  }
  std::vector<Row> rows;
  if (!field_path.empty()) rows = io::read_field_yaml(field_path).rows;
  app::PlannerService service(config, rows);
  if (!map_path.empty()) {
    if (const auto err = service.set_map(io::load_grid(map_path))) {
      spdlog::error("{}: {}", map_path, *err);
      return 1;
    }
    spdlog::info("map {} loaded; {}", map_path, service.field_report());
  }
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  const int rc = app::run_service(service, url.empty() ? config.service.lcm_url : url,
                                  config.service.republish_period_s, g_stop_requested, sim_clock,
                                  security);
  spdlog::info("stopped");
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"orchard-planner: comb-type full coverage with smooth headland turns over a grid map"};
  cli.require_subcommand(1);
  std::string config_path, log_level = "info";
  cli.add_option("--config", config_path, "planner YAML (default: built-in defaults)")->check(CLI::ExistingFile);
  orchard::description::DescriptionFiles description;
  std::vector<std::string> overrides;
  cli.add_option("--robot", description.robot, "robot description: footprint, R_min (config/robot.yaml)")->check(CLI::ExistingFile);
  cli.add_option("--site", description.site, "site description: datum, field file (config/site.yaml)")->check(CLI::ExistingFile);
  cli.add_option("--set", overrides, "override any key: --set coverage.turn_policy=bulb, --set robot.footprint.r_min_m=1.2");
  cli.add_option("--log-level", log_level, "trace, debug, info, warn, error");
  app::PlanArgs args;
  std::string url, rows_out;
  auto* plan = cli.add_subcommand("plan", "full coverage of the field's lanes from a start pose");
  auto* goal = cli.add_subcommand("goal", "point-to-point plan from a start pose to a goal pose");
  auto* rows = cli.add_subcommand("rows", "detect rows in a grid and write them as a field YAML");
  auto* synth = cli.add_subcommand("synth", "write a synthetic vineyard grid and field (e.g. the Table 2 two-lane test)");
  app::SynthArgs sa;
  synth->add_option("--out", sa.out_dir, "output folder for grid.yaml, grid.pgm, field.yaml")->required();
  synth->add_option("--rows", sa.rows, "vine rows (lanes = rows + 1)");
  synth->add_option("--spacing", sa.spacing_m, "row spacing [m]");
  synth->add_option("--row-length", sa.row_length_m, "row length [m]");
  synth->add_option("--headland", sa.headland_m, "headland depth at each end [m]");
  synth->add_option("--resolution", sa.resolution_m, "cell size [m]");
  auto* srv = cli.add_subcommand("serve", "LCM service: GRID_CHUNK/GRID_MAP, PLAN_REQUEST in; PATH_CHUNK, PLANNER_STATUS out");
  for (auto* sc : {plan, goal, rows}) sc->add_option("--map", args.map_path, "grid: map_server .yaml or MRPT .gridmap")->required()->check(CLI::ExistingFile);
  srv->add_option("--map", args.map_path, "initial grid (else wait for GRID_CHUNK)")->check(CLI::ExistingFile);
  for (auto* sc : {plan, srv}) sc->add_option("--field", args.field_path, "field YAML with the rows (default: detect rows)")->check(CLI::ExistingFile);
  for (auto* sc : {plan, goal}) {
    sc->add_option("--start", args.start, "start pose x,y,yaw (m, m, rad)")->required();
    sc->add_option("--out", args.out_dir, "output folder for path.csv, path.geojson, plan.png")->required();
    sc->add_flag("--comb", args.comb, "plain comb path: straight lanes, sharp turns, no smoothing");
  }
  plan->add_option("--first-lane", args.first_lane, "first lane to cover (default all)");
  plan->add_option("--last-lane", args.last_lane, "last lane to cover (default all)");
  goal->add_option("--goal", args.goal, "goal pose x,y,yaw (m, m, rad)")->required();
  rows->add_option("--out", rows_out, "field YAML to write")->required();
  srv->add_option("--lcm-url", url, "LCM URL (default from config)");
  bool sim_clock = false;
  srv->add_flag("--sim-clock", sim_clock,
                "stamp replies with the simulator's SIM_CLOCK time (orchard-mission --fast; "
                "simulation on one host only, never on the robot)");
  std::string key_file;
  bool insecure = false;
  srv->add_option("--key", key_file, "LCM signing key file, mode 0600 (overrides security.key_file)");
  srv->add_flag("--insecure", insecure,
                "accept unsigned GRID_MAP/PLAN_REQUEST and send unsigned paths (bench and "
                "simulation only; never in the systemd units)");
  CLI11_PARSE(cli, argc, argv);
  orchard::common::setup_logging("orchard-planner", log_level);
  if (!key_file.empty()) overrides.push_back("security.key_file=" + key_file);
  try {
    const app::AppConfig config = app::load_planner_config({config_path, description}, overrides);
    if (args.field_path.empty() && !config.field_file.empty()) args.field_path = config.field_file;
    if (plan->parsed()) return app::run_plan(config, args);
    if (goal->parsed()) return app::run_goal(config, args);
    if (rows->parsed()) return app::run_rows(config, args.map_path, rows_out);
    if (synth->parsed()) return app::run_synth(config, sa);
    return serve(config, args.map_path, args.field_path, url, sim_clock, insecure);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
