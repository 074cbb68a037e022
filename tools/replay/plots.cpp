// PNG + SVG plots of the replay (common::Plot: lines, trajectories and the sweep's heat map).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/image.hpp"
#include "common/plot.hpp"
#include "tools/replay/report.hpp"

namespace orchard::replay {
namespace {

constexpr common::Rgb kBaseline{200, 60, 50}, kTuned{30, 110, 200}, kRecorded{120, 120, 120},
    kPath{0, 0, 0};

void lateral_series(common::Plot& plot, const eval::TrackingStats& s, common::Rgb c,
                    const std::string& label) {
  std::vector<double> x, y;
  for (const auto& p : s.points) x.push_back(p.s_m), y.push_back(p.lateral_m);
  if (!x.empty()) plot.add_line(std::move(x), std::move(y), c, label, 2);
}

void trajectory_series(common::Plot& plot, const std::vector<eval::TrajectorySample>& t,
                       common::Rgb c, const std::string& label) {
  std::vector<double> x, y;
  for (const auto& p : t) x.push_back(p.x_m), y.push_back(p.y_m);
  if (!x.empty()) plot.add_line(std::move(x), std::move(y), c, label, 2);
}

std::string short_num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

}  // namespace

void plot_lateral(const std::string& png, const eval::TrackingStats& baseline,
                  const eval::TrackingStats& tuned, const eval::TrackingStats* recorded) {
  common::PlotConfig cfg;
  cfg.width_px = 1200;
  cfg.title = "Lateral deviation along the path (left positive)";
  cfg.x_label = "arc length s [m]";
  cfg.y_label = "lateral deviation [m]";
  common::Plot plot(cfg);
  if (recorded != nullptr) lateral_series(plot, *recorded, kRecorded, "recorded run");
  lateral_series(plot, baseline, kBaseline, "re-sim, recorded gains");
  lateral_series(plot, tuned, kTuned, "re-sim, tuned gains");
  plot.add_hline(0.0, kPath);
  plot.save(png);
}

void plot_paths(const std::string& png, const common::Path& path,
                const std::vector<eval::TrajectorySample>& baseline,
                const std::vector<eval::TrajectorySample>& tuned,
                const std::vector<eval::TrajectorySample>* recorded) {
  common::PlotConfig cfg;
  cfg.width_px = 1000;
  cfg.height_px = 800;
  cfg.title = "Path and driven trajectories (map frame)";
  cfg.x_label = "east [m]";
  cfg.y_label = "north [m]";
  cfg.equal_aspect = true;
  common::Plot plot(cfg);
  std::vector<double> x, y;
  for (const auto& s : path.samples()) x.push_back(s.x_m), y.push_back(s.y_m);
  plot.add_line(std::move(x), std::move(y), kPath, "path", 1);
  if (recorded != nullptr) trajectory_series(plot, *recorded, kRecorded, "recorded run");
  trajectory_series(plot, baseline, kBaseline, "re-sim, recorded gains");
  trajectory_series(plot, tuned, kTuned, "re-sim, tuned gains");
  plot.save(png);
}

void plot_heatmap(const std::string& png, const SweepResult& sweep, const SweepGrid& grid) {
  const auto& ld = grid.lookahead_base_m;
  const auto& kv = grid.lookahead_gain_s;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cell(ld.size() * kv.size(), inf);
  for (const Candidate& c : sweep.ranked) {
    if (c.from_refinement) continue;
    const auto i = std::find(ld.begin(), ld.end(), c.gains.lookahead_base_m) - ld.begin();
    const auto j = std::find(kv.begin(), kv.end(), c.gains.lookahead_gain_s) - kv.begin();
    if (i >= static_cast<long>(ld.size()) || j >= static_cast<long>(kv.size())) continue;
    double& v = cell[static_cast<std::size_t>(i) * kv.size() + static_cast<std::size_t>(j)];
    v = std::min(v, c.result.objective);
  }
  common::PlotConfig cfg;
  cfg.width_px = std::max(640, 140 * static_cast<int>(kv.size()) + 260);
  cfg.height_px = std::max(420, 80 * static_cast<int>(ld.size()) + 170);
  cfg.title = "Objective J over Ld0 x Kv";
  cfg.caption = {"each cell: the best J over the other swept gains (lower is better)"};
  cfg.x_label = "look-ahead speed gain Kv [s]";
  cfg.y_label = "look-ahead base Ld0 [m]";
  std::vector<double> x, y, v;
  for (std::size_t i = 0; i < ld.size(); ++i) {
    cfg.y_ticks.emplace_back(static_cast<double>(i), short_num(ld[i]));
    for (std::size_t j = 0; j < kv.size(); ++j) {
      x.push_back(static_cast<double>(j));
      y.push_back(static_cast<double>(i));
      const double c = cell[i * kv.size() + j];
      v.push_back(std::isfinite(c) ? c : std::numeric_limits<double>::quiet_NaN());
    }
  }
  for (std::size_t j = 0; j < kv.size(); ++j) {
    cfg.x_ticks.emplace_back(static_cast<double>(j), short_num(kv[j]));
  }
  common::Plot plot(cfg);
  plot.add_cells(std::move(x), std::move(y), std::move(v), 1.0, 1.0, "objective J [m]");
  plot.save(png);
}

}  // namespace orchard::replay
