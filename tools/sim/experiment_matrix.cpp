#include "tools/sim/experiment_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tools/eval/table2_report.hpp"

namespace orchard::sim {
namespace {

std::string fmt(const char* format, double a, double b) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, a, b);
  return buf;
}

std::string summary_row(const char* name, const SeedSummary& s) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), "  %-26s %.4f  %.4f  |  %.4f  %.4f  |  %.4f  %.4f  |  %2d / %-2d%s\n",
                name, s.row_mean(), s.row_max_m, s.turn_mean(), s.turn_max_m, s.overall_mean(),
                s.overall_max_m, s.met, s.n,
                s.not_finished ? ("  (" + std::to_string(s.not_finished) + " not finished)").c_str()
                               : "");
  return buf;
}

}  // namespace

void SeedSummary::add(const eval::TrackingStats& s, bool finished) {
  ++n;
  met += eval::meets_targets(s);
  not_finished += !finished;
  row_mean_m += s.row.mean_abs_lateral_m;
  turn_mean_m += s.turn.mean_abs_lateral_m;
  overall_mean_m += s.overall.mean_abs_lateral_m;
  row_max_m = std::max(row_max_m, s.row.max_abs_lateral_m);
  turn_max_m = std::max(turn_max_m, s.turn.max_abs_lateral_m);
  overall_max_m = std::max(overall_max_m, s.overall.max_abs_lateral_m);
}

std::string SeedSummary::text(bool targets) const {
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "straight %.4f / %.4f, U-turn %.4f / %.4f, overall %.4f / %.4f m (mean / worst max)",
                row_mean(), row_max_m, turn_mean(), turn_max_m, overall_mean(), overall_max_m);
  std::string out = buf;
  if (targets) out += ", all targets met in " + std::to_string(met) + " of " + std::to_string(n);
  return out;
}

bool CellResult::worse_than_paper() const {
  // Ties within 0.1 mm are ties (the figures are printed to 0.1 mm).
  constexpr double kTie = 1e-4;
  return ours.row_mean() > paper.row_mean() + kTie || ours.row_max_m > paper.row_max_m + kTie ||
         ours.turn_mean() > paper.turn_mean() + kTie || ours.turn_max_m > paper.turn_max_m + kTie;
}

eval::TrackingStats run_cell_seed(const MatrixConfig& mc, const MatrixCell& cell,
                                  const firmware::ControllerConfig& controller, int64_t seed,
                                  bool* finished) {
  TwoRowConfig rows = mc.rows;
  rows.speed_mps = cell.speed_mps;
  const common::Path path = mc.style == "comb" ? make_comb_path(rows) : make_smooth_path(rows);
  ClosedLoopConfig cfg = mc.base;
  cfg.controller = controller;
  cfg.controller.antenna = antenna_for(cfg.sim.rtk);
  cfg.sim.events.clear();
  cfg.sim.plant.surface = surface_preset(cell.surface);
  cfg.sim.start = {path[0].x_m, path[0].y_m, path[0].yaw_rad};
  cfg.sim.plant.seed = static_cast<uint64_t>(seed);
  cfg.sim.rtk.seed = static_cast<uint64_t>(seed) + 1;
  cfg.sim.seed = static_cast<uint64_t>(seed);
  cfg.sim.rtk.rate_hz = cell.rtk_rate_hz;
  cfg.control_rate_hz = mc.control_rate_hz;
  const ClosedLoopResult res = run_closed_loop(cfg, path);
  if (finished) *finished = res.finish_t_s >= 0.0;
  return eval::evaluate_tracking(path, res.truth);
}

std::vector<CellResult> run_matrix(const MatrixConfig& mc,
                                   const std::function<void(const CellResult&)>& progress) {
  std::vector<CellResult> results;
  for (const std::string& surface : mc.surfaces) {
    for (double speed : mc.speeds_mps) {
      for (double rtk : mc.rtk_rates_hz) {
        CellResult r;
        r.cell = {speed, surface, rtk};
        for (int k = 0; k < mc.seeds; ++k) {
          const int64_t seed = mc.first_seed + k;
          bool done = false;
          r.paper.add(run_cell_seed(mc, r.cell, mc.paper, seed, &done), done);
          r.ours.add(run_cell_seed(mc, r.cell, mc.base.controller, seed, &done), done);
        }
        if (progress) progress(r);
        results.push_back(std::move(r));
      }
    }
  }
  return results;
}

std::string format_cell(const CellResult& r, const MatrixConfig& mc) {
  std::string out;
  char head[256];
  std::snprintf(head, sizeof(head),
                "%s path %.1f m/s, %s, RTK %.0f Hz, control %.0f Hz, seeds %lld-%lld\n",
                mc.style.c_str(), r.cell.speed_mps, r.cell.surface.c_str(), r.cell.rtk_rate_hz,
                mc.control_rate_hz, static_cast<long long>(mc.first_seed),
                static_cast<long long>(mc.first_seed + mc.seeds - 1));
  out += head;
  out += "  lateral deviation [m]      straight rows   |  headland U-turn |  overall         |  "
         "runs meeting\n";
  out += "                             mean    max     |  mean    max     |  mean    max     |  "
         "the targets\n";
  out += summary_row("paper (pure pursuit, raw)", r.paper);
  out += summary_row("ours (default)", r.ours);
  out += "  paper's field figures      0.0157  0.0457  |  0.1081  0.1768  |\n";
  out += std::string("  ours vs the paper's law:   ") + (r.worse_than_paper() ? "WORSE" : "not worse") +
         fmt(" (straight mean %.0f%%, max %.0f%% of the paper's law)\n",
             100.0 * r.ours.row_mean() / std::max(r.paper.row_mean(), 1e-9),
             100.0 * r.ours.row_max_m / std::max(r.paper.row_max_m, 1e-9));
  return out;
}

std::string format_summary(const std::vector<CellResult>& results, const MatrixConfig& mc) {
  std::string out = "summary over " + std::to_string(results.size()) + " cells, " +
                    std::to_string(mc.seeds) + " seeds each (" + std::to_string(mc.first_seed) +
                    "-" + std::to_string(mc.first_seed + mc.seeds - 1) + ")\n";
  out += "  cell                          paper straight      ours straight       paper U-turn"
         "        ours U-turn         met p/o\n";
  int worse = 0;
  for (const CellResult& r : results) {
    char buf[256];
    std::snprintf(buf, sizeof(buf),
                  "  %.1f m/s %-10s RTK %2.0f Hz   %.4f / %.4f     %.4f / %.4f     %.4f / %.4f     "
                  "%.4f / %.4f     %2d/%-2d %2d/%-2d%s\n",
                  r.cell.speed_mps, r.cell.surface.c_str(), r.cell.rtk_rate_hz, r.paper.row_mean(),
                  r.paper.row_max_m, r.ours.row_mean(), r.ours.row_max_m, r.paper.turn_mean(),
                  r.paper.turn_max_m, r.ours.turn_mean(), r.ours.turn_max_m, r.paper.met, r.paper.n,
                  r.ours.met, r.ours.n, r.worse_than_paper() ? "  WORSE" : "");
    out += buf;
    worse += r.worse_than_paper();
  }
  out += "  cells where ours is worse than the paper's law: " + std::to_string(worse) + " of " +
         std::to_string(results.size()) + "\n";
  for (const CellResult& r : results) {
    if (r.cell.surface != "grass" || std::abs(r.cell.speed_mps - 1.0) > 1e-9) continue;
    const bool ok = r.ours.row_mean() <= 0.010 && r.ours.row_max_m <= 0.04 &&
                    r.ours.turn_mean() <= 0.05 && r.ours.turn_max_m <= 0.10;
    char buf[200];
    std::snprintf(buf, sizeof(buf),
                  "  targets, grass 1 m/s RTK %.0f Hz (straight <= 0.010 / 0.04, U-turn <= 0.05 / "
                  "0.10): %s\n",
                  r.cell.rtk_rate_hz, ok ? "met" : "MISSED");
    out += buf;
  }
  return out;
}

}  // namespace orchard::sim
