// orchard-mission: the whole simulated orchard mission in one command. Generates the
// vineyard, records a mapping drive, maps it, then runs simulator, controller and planner as
// separate processes over LCM, plans a coverage route on the mapped grid, drives it, records
// everything with lcm-logger and writes a report (Markdown + PNGs).
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <signal.h>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <unistd.h>

#include "tools/mission/mission_steps.hpp"

namespace {
std::atomic<bool> g_stop{false};  // set by SIGINT/SIGTERM; the only global: signal handlers need one
void on_signal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  orchard::mission::MissionOptions opt;
  CLI::App cli{"orchard-mission: the simulated orchard mission end to end (world, mapping, "
               "planning, tracking, report)"};
  cli.add_option("--build", opt.build_dir, "build tree with the orchard executables")
      ->check(CLI::ExistingDirectory);
  cli.add_option("--source", opt.source_dir, "source tree (for config/)")
      ->check(CLI::ExistingDirectory);
  cli.add_option("--out", opt.out_dir,
                 "report folder (default: report); written as OUT.partial and renamed to OUT "
                 "once the report is complete");
  bool paper_plot = false;
  cli.add_flag("--paper-plot", paper_plot,
               "the paper's full 132 m x 144 m plot (default: an 8-row, 30 m world so the "
               "mission fits in 5 minutes; the full plot takes far longer: use --fast)");
  cli.add_flag("--whole-field", opt.whole_field, "cover every lane instead of --lanes");
  cli.add_option("--lanes", opt.lanes, "lanes to cover, starting at the mapping drive's start")->check(CLI::Range(1, 200));
  cli.add_option("--rate", opt.rate_hz, "controller rate [Hz]")->check(CLI::Range(10.0, 500.0));
  cli.add_option("--speed", opt.speed_mps, "cruise speed [m/s]")->check(CLI::Range(0.1, 1.5));
  cli.add_option("--max-scans", opt.max_scans, "limit the mapping drive to this many sweeps (0: all)");
  cli.add_option("--drive-timeout", opt.drive_timeout_s,
                 "give up driving after this much simulated time [s] (0: 300 s + 3x the path's "
                 "length at --speed)");
  cli.add_option("--seed", opt.seed, "simulator seed");
  cli.add_option("--controller-set", opt.controller_set,
                 "extra controller overrides key=value (repeatable), e.g. "
                 "safety.gnss_timeout_s=1.0 on a heavily loaded machine");
  cli.add_flag("--reuse", opt.reuse, "reuse the world and map already in OUT/work (skip steps 1-2)");
  cli.add_flag("--fast", opt.fast,
               "lockstep simulated time: the simulator publishes SIM_CLOCK, the controller runs "
               "on it and the planner stamps its replies with it (orchard-sim --lockstep, "
               "orchard-controller --sim-clock, orchard-planner serve --sim-clock), as fast as "
               "the CPU allows, on the same code paths as in real time");
  cli.add_option("--lcm-port", opt.lcm_port,
                 "multicast port of the mission's LCM bus (default: 7700 + pid % 200)")
      ->check(CLI::Range(1024, 65535));
  CLI11_PARSE(cli, argc, argv);

  opt.small_world = !paper_plot;
  if (opt.source_dir.empty()) {
    opt.source_dir = std::filesystem::absolute(std::filesystem::path(argv[0])).parent_path()
                         .parent_path().parent_path().string();
  }
  if (opt.build_dir.empty()) opt.build_dir = opt.source_dir + "/build";
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
  try {
    return orchard::mission::run_mission(opt, [] { return g_stop.load(); });
  } catch (const std::exception& e) {
    std::cerr << "orchard-mission: " << e.what() << "\n";
    return 1;
  }
}
