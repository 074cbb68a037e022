// NLopt (BOBYQA, SBPLX) beside the old clamped Nelder-Mead as the refinement of
// `orchard-replay tune`, on the same recorded runs: each run (controller core on the
// simulator's plant, recorded as an LCM log) goes through the tune pipeline (decode, plant
// identification, grid sweep), then each optimiser refines from the best grid point inside
// the grid's box with the same budget. Prints the objective after 10/20/40 evaluations and
// the evaluations each needed to reach Nelder-Mead's 20-evaluation objective.
//   orchard_tuner_compare [BUDGET]   (default 40)
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "tools/replay/identify.hpp"
#include "tools/replay/lcm_decode.hpp"
#include "tools/replay/sweep.hpp"
#include "tools/replay/tests/synthetic_run.hpp"
#include "tools/sim/test_paths.hpp"

namespace {

using namespace orchard;
using namespace orchard::replay;

struct Scenario {
  std::string name;
  common::Path path;
  GainSet recorded_gains;
  std::string surface;
  uint64_t seed;
};

ResimConfig recorded_plant(const std::string& surface) {
  ResimConfig c;
  c.plant.speed_lag_s = 0.15;
  c.plant.yaw_rate_lag_s = 0.12;
  c.plant.delay_s = 0.06;
  c.plant.surface = sim::surface_preset(surface);
  c.rate_hz = 50.0;
  c.noise_seeds = 1;
  return c;
}

std::string at(const std::vector<double>& trace, std::size_t n) {
  if (trace.empty()) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", trace[std::min(n, trace.size()) - 1]);
  return b;
}

int evals_to_reach(const std::vector<double>& trace, double target) {
  for (std::size_t i = 0; i < trace.size(); ++i) {
    if (trace[i] <= target + 1e-12) return static_cast<int>(i + 1);
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  const int budget = argc > 1 ? std::atoi(argv[1]) : 40;
  const std::vector<Scenario> runs{
      {"smooth path, poor gains, loose soil", sim::make_smooth_path(), {2.0, 1.5, 0.0, 0.5, 0.0},
       "loose_soil", 9},
      {"comb path, paper gains, grass", sim::make_comb_path(), {1.0, 1.0, 0.5, 0.5, 0.0},
       "grass", 4},
      {"smooth path, short look-ahead, grass", sim::make_smooth_path(), {0.6, 0.3, 1.0, 0.5, 0.5},
       "grass", 11},
  };
  std::printf("| run | optimiser | J grid best | J@10 | J@20 | J@%d | evals to NM@20 | stop |\n",
              budget);
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const Scenario& s : runs) {
    // The recorded run, through the tune pipeline as orchard-replay does it.
    const auto rec = testing::record_synthetic_run(s.path, s.recorded_gains,
                                                   recorded_plant(s.surface), s.seed);
    const RunLog run = decode_run(parse_event_log(rec.log_bytes));
    const PlantIdentification id = identify_plant(run);
    ResimConfig rc;
    rc.plant = to_plant_config(id, rc.plant);
    rc.receiver = receiver_for(id.gnss, rc.receiver);
    rc.rate_hz = 50.0;
    const common::Path& path = *run.tracked_path();
    const common::Se2 start{run.truth[0].x_m, run.truth[0].y_m, run.truth[0].yaw_rad};
    double nm20 = 0.0;
    for (BoundedMethod m :
         {BoundedMethod::kNelderMead, BoundedMethod::kBobyqa, BoundedMethod::kSbplx}) {
      SweepConfig sc;
      sc.threads = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
      sc.refine_evaluations = budget;
      sc.refine_method = m;
      const SweepResult r = sweep_gains(path, start, s.recorded_gains, SweepGrid{}, rc, sc);
      double grid_best = 1e300;
      for (const Candidate& c : r.ranked) {
        if (!c.from_refinement) grid_best = std::min(grid_best, c.result.objective);
      }
      const auto& t = r.refine_best_so_far;
      if (m == BoundedMethod::kNelderMead && !t.empty()) nm20 = t[std::min<std::size_t>(20, t.size()) - 1];
      const int reach = evals_to_reach(t, nm20);
      std::printf("| %s | %s | %.4f | %s | %s | %s | %s | %s |\n", s.name.c_str(), method_name(m),
                  grid_best, at(t, 10).c_str(), at(t, 20).c_str(),
                  at(t, static_cast<std::size_t>(budget)).c_str(),
                  reach > 0 ? std::to_string(reach).c_str() : "not reached",
                  r.refine_stop_reason.c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}
