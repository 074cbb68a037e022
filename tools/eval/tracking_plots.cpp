#include "tools/eval/tracking_plots.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "common/plot.hpp"

namespace orchard::eval {

void plot_lateral_deviation(const std::string& png, const TrackingStats& stats,
                            const std::string& title) {
  common::PlotConfig cfg;
  cfg.title = title;
  cfg.x_label = "arc length s [m]";
  cfg.y_label = "lateral deviation [m] (left +)";
  common::Plot plot(cfg);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> xr, yr, xt, yt;  // NaN separates runs of the other kind
  for (const EvalPoint& p : stats.points) {
    const bool turn = p.kind == common::SegmentKind::kHeadlandTurn;
    (turn ? xt : xr).push_back(p.s_m);
    (turn ? yt : yr).push_back(p.lateral_m);
    (turn ? xr : xt).push_back(nan);
    (turn ? yr : yt).push_back(nan);
  }
  plot.add_line(xr, yr, {30, 90, 200}, "straight rows");
  plot.add_line(xt, yt, {220, 60, 40}, "headland U-turn");
  plot.add_hline(0.04, {120, 120, 120}, "row target ±0.04 m");
  plot.add_hline(-0.04, {120, 120, 120});
  plot.add_hline(0.10, {200, 140, 40}, "turn target ±0.10 m");
  plot.add_hline(-0.10, {200, 140, 40});
  plot.save(png);
}

void plot_trajectory(const std::string& png, const common::Path& path,
                     std::span<const TrajectorySample> trajectory, const std::string& title) {
  common::PlotConfig cfg;
  cfg.title = title;
  cfg.x_label = "east x [m]";
  cfg.y_label = "north y [m]";
  cfg.equal_aspect = true;
  cfg.height_px = 500;
  cfg.width_px = 1200;
  common::Plot plot(cfg);
  std::vector<double> px, py, tx, ty;
  for (const auto& s : path.samples()) {
    px.push_back(s.x_m);
    py.push_back(s.y_m);
  }
  for (const auto& s : trajectory) {
    tx.push_back(s.x_m);
    ty.push_back(s.y_m);
  }
  plot.add_line(px, py, {160, 160, 160}, "path", 3);
  plot.add_line(tx, ty, {30, 90, 200}, "driven (truth)", 1);
  plot.save(png);
}

}  // namespace orchard::eval
