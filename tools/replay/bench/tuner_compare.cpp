// NLopt (BOBYQA, SBPLX) beside the old clamped Nelder-Mead as the refinement of
// `orchard-replay tune`, on the same recorded runs: each run (controller core on the
// simulator's plant, recorded as an LCM log) goes through the tune pipeline (decode, plant
// identification, grid sweep), then each optimiser refines from the best grid point inside
// the grid's box with the same budget. Prints the objective after 10/20/40 evaluations and
// the evaluations each needed to reach today's Nelder-Mead's 20-evaluation objective. "Today"
// is the refinement sweep.cpp ran before NLopt: raw units, all five gains (two of them fixed by
// one-value grids), points clamped into the box, which flattens the simplex.
//   orchard_tuner_compare [BUDGET]   (default 40)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "tools/replay/bounded_minimize.hpp"
#include "tools/replay/identify.hpp"
#include "tools/replay/lcm_decode.hpp"
#include "tools/replay/nelder_mead.hpp"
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

/// A recorded run through the tune pipeline as orchard-replay does it, and the grid's box.
struct Prepared {
  ResimConfig rc;
  common::Path path;
  common::Se2 start;
  SweepResult grid_result;
  std::vector<double> lo, hi, x0;  ///< the grid's box and its best point (five gains)
};

Prepared prepare(const Scenario& s) {
  const auto rec = testing::record_synthetic_run(s.path, s.recorded_gains,
                                                 recorded_plant(s.surface), s.seed);
  const RunLog run = decode_run(lcm_log::parse_event_log(rec.log_bytes));
  const PlantIdentification id = identify_plant(run);
  Prepared p;
  p.rc.plant = to_plant_config(id, p.rc.plant);
  p.rc.receiver = receiver_for(id.gnss, p.rc.receiver);
  p.rc.rate_hz = 50.0;
  p.path = *run.tracked_path();
  p.start = {run.truth[0].x_m, run.truth[0].y_m, run.truth[0].yaw_rad};
  // The grid once; every optimiser refines from its best point inside its box.
  SweepConfig grid_only;
  grid_only.threads = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  grid_only.refine = false;
  const SweepGrid grid;
  p.grid_result = sweep_gains(p.path, p.start, s.recorded_gains, grid, p.rc, grid_only);
  for (const std::vector<double>* v :
       {&grid.lookahead_base_m, &grid.lookahead_gain_s, &grid.integral_gain,
        &grid.lateral_accel_max_mps2, &grid.lookahead_curvature_ratio}) {
    const auto [a, b] = std::minmax_element(v->begin(), v->end());
    p.lo.push_back(*a);
    p.hi.push_back(*b);
  }
  const GainSet best = p.grid_result.best().gains;
  p.x0 = {best.lookahead_base_m, best.lookahead_gain_s, best.integral_gain,
          best.lateral_accel_max_mps2, best.lookahead_curvature_ratio};
  return p;
}

struct Refinement {
  std::string name;
  std::vector<double> trace;  ///< best objective after each evaluation
  std::string stop;
};

/// Today's clamped Nelder-Mead, then bounded_minimize with each method, `budget` evaluations.
std::vector<Refinement> refine_all(const Prepared& p, int budget) {
  const GainSet best = p.grid_result.best().gains;
  std::vector<double> trace;
  auto cost = [&](const std::vector<double>& x) {
    GainSet gs = best;
    gs.lookahead_base_m = x[0];
    gs.lookahead_gain_s = x[1];
    gs.integral_gain = x[2];
    gs.lateral_accel_max_mps2 = x[3];
    gs.lookahead_curvature_ratio = x[4];
    const double j = evaluate_gains(p.path, p.start, gs, p.rc).objective;
    trace.push_back(trace.empty() ? j : std::min(trace.back(), j));
    return j;
  };
  std::vector<Refinement> out;
  {  // today's refinement, as sweep.cpp did it: raw units, all five gains, points clamped
    std::vector<double> step;
    for (std::size_t d = 0; d < p.lo.size(); ++d) {
      step.push_back(std::max(0.05, 0.25 * (p.hi[d] - p.lo[d])));
    }
    const NelderMeadResult r = nelder_mead(cost, p.x0, step, p.lo, p.hi, {budget, 1e-5});
    out.push_back({"nelder-mead, today (clamped, raw units)", trace,
                   r.converged ? "simplex converged" : "evaluation budget used"});
  }
  for (BoundedMethod m :
       {BoundedMethod::kNelderMead, BoundedMethod::kBobyqa, BoundedMethod::kSbplx}) {
    trace.clear();
    BoundedMinimizeConfig bc;
    bc.method = m;
    bc.max_evaluations = budget;
    const BoundedMinimizeResult r = bounded_minimize(cost, p.x0, p.lo, p.hi, bc);
    out.push_back({std::string(method_name(m)) +
                       (m == BoundedMethod::kNelderMead ? " (box units, free gains)" : ""),
                   trace, r.stop_reason});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const int budget = argc > 1 ? std::atoi(argv[1]) : 40;
  const std::vector<Scenario> runs{
      {"smooth path, poor gains, loose soil", sim::make_smooth_path(),
       pure_pursuit_gains(2.0, 1.5, 0.0, 0.5, 0.0),
       "loose_soil", 9},
      {"comb path, paper gains, grass", sim::make_comb_path(),
       pure_pursuit_gains(1.0, 1.0, 0.5, 0.5, 0.0),
       "grass", 4},
      {"smooth path, short look-ahead, grass", sim::make_smooth_path(),
       pure_pursuit_gains(0.6, 0.3, 1.0, 0.5, 0.5),
       "grass", 11},
  };
  std::printf("| run | optimiser | J grid best | J@10 | J@20 | J@%d | evals to today's J@20 "
              "| evals to today's J@%d | stop |\n", budget, budget);
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const Scenario& s : runs) {
    const Prepared p = prepare(s);
    const std::vector<Refinement> out = refine_all(p, budget);
    const auto& today = out.front().trace;
    const double nm20 = today.empty() ? 0.0 : today[std::min<std::size_t>(20, today.size()) - 1];
    const double nm_end = today.empty() ? 0.0 : today.back();
    auto reach_text = [](int n) { return n > 0 ? std::to_string(n) : std::string("not reached"); };
    for (const Refinement& r : out) {
      std::printf("| %s | %s | %.4f | %s | %s | %s | %s | %s | %s |\n", s.name.c_str(),
                  r.name.c_str(), p.grid_result.best().result.objective, at(r.trace, 10).c_str(),
                  at(r.trace, 20).c_str(), at(r.trace, static_cast<std::size_t>(budget)).c_str(),
                  reach_text(evals_to_reach(r.trace, nm20)).c_str(),
                  reach_text(evals_to_reach(r.trace, nm_end)).c_str(), r.stop.c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}
