#include "tools/eval/tracking_plots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/plot.hpp"

namespace orchard::eval {

void plot_lateral_deviation(const std::string& png, const TrackingStats& stats,
                            const std::string& title) {
  common::PlotConfig cfg;
  cfg.title = "Lateral deviation of the true position from the path: " + title;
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
  cfg.title = "Path and driven trajectory (map frame): " + title;
  cfg.x_label = "east x [m]";
  cfg.y_label = "north y [m]";
  cfg.equal_aspect = true;
  cfg.map_decorations = true;
  // Size the figure to the path's shape so the drawing fills it.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : path.samples()) {
    x0 = std::min(x0, s.x_m), x1 = std::max(x1, s.x_m);
    y0 = std::min(y0, s.y_m), y1 = std::max(y1, s.y_m);
  }
  const double aspect = (x1 > x0 && y1 > y0) ? (x1 - x0) / (y1 - y0) : 1.0;
  cfg.height_px = 800;
  cfg.width_px = std::clamp(static_cast<int>(std::lround(650 * aspect)) + 260, 560, 1400);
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
  plot.add_line(px, py, {170, 170, 170}, "path", 5);
  plot.add_line(tx, ty, {30, 90, 200}, "driven (truth)", 2);
  plot.save(png);
}

}  // namespace orchard::eval
