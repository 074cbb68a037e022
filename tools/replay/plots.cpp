// PNG plots of the replay (common::Plot for lines, an RgbImage heat map for the sweep).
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

/// Blue (low) to yellow to red (high).
common::Rgb colormap(double f) {
  f = std::clamp(f, 0.0, 1.0);
  const auto ch = [](double v) { return static_cast<uint8_t>(std::clamp(v, 0.0, 1.0) * 255.0); };
  if (f < 0.5) return {ch(2 * f), ch(0.3 + 1.4 * f), ch(1.0 - 2 * f)};
  return {ch(1.0), ch(1.0 - 2 * (f - 0.5)), ch(0.0)};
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
  common::write_png(png, plot.render());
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
  common::write_png(png, plot.render());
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
  double lo = inf, hi = -inf;
  for (double v : cell) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  const int cw = 110, chh = 70, left = 90, top = 60;
  const std::string title = "Objective J over Ld0 x Kv (best over the other gains)";
  const int w = std::max(left + cw * static_cast<int>(kv.size()) + 40,
                         20 + 6 * static_cast<int>(title.size()));
  const int h = top + chh * static_cast<int>(ld.size()) + 70;
  common::RgbImage img(w, h);
  img.draw_text(10, 10, title, {0, 0, 0}, 1);
  for (std::size_t i = 0; i < ld.size(); ++i) {
    const int r0 = top + chh * static_cast<int>(i);
    img.draw_text(10, r0 + chh / 2 - 4, "Ld0 " + short_num(ld[i]), {0, 0, 0}, 1);
    for (std::size_t j = 0; j < kv.size(); ++j) {
      const int c0 = left + cw * static_cast<int>(j);
      const double v = cell[i * kv.size() + j];
      const double f = hi > lo ? (v - lo) / (hi - lo) : 0.0;
      img.fill_rect(c0, r0, c0 + cw - 2, r0 + chh - 2,
                    std::isfinite(v) ? colormap(f) : common::Rgb{200, 200, 200});
      img.draw_text(c0 + 8, r0 + chh / 2 - 4, std::isfinite(v) ? short_num(v) : "-", {0, 0, 0}, 2);
    }
  }
  for (std::size_t j = 0; j < kv.size(); ++j) {
    img.draw_text(left + cw * static_cast<int>(j) + 10, top + chh * static_cast<int>(ld.size()) + 8,
                  "Kv " + short_num(kv[j]), {0, 0, 0}, 1);
  }
  img.draw_text(10, h - 24, "low J = blue, high J = red", {0, 0, 0}, 1);
  common::write_png(png, img);
}

}  // namespace orchard::replay
