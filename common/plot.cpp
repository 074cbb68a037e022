#include "common/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace orchard::common {
namespace {

constexpr int kLeft = 80, kRight = 20, kTop = 40, kBottom = 50;
constexpr Rgb kBlack{0, 0, 0}, kGrid{225, 225, 225};

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  bool valid() const { return lo <= hi; }
  void pad() {
    const double span = hi - lo;
    const double m = span > 0.0 ? 0.05 * span : std::max(1.0, std::abs(lo)) * 0.05;
    lo -= m;
    hi += m;
  }
};

std::string tick_text(double v, double step) {
  const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 6);
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
  return buf;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || target < 1) return {};
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step) {
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  }
  return ticks;
}

Plot::Plot(PlotConfig config) : config_(std::move(config)) {
  if (config_.width_px < kLeft + kRight + 50 || config_.height_px < kTop + kBottom + 50) {
    throw std::invalid_argument("Plot: image too small");
  }
}

void Plot::add_line(std::vector<double> x, std::vector<double> y, Rgb color, std::string label,
                    int thickness) {
  if (x.size() != y.size()) throw std::invalid_argument("Plot::add_line: x and y sizes differ");
  series_.push_back({std::move(x), std::move(y), color, std::move(label), thickness, true});
}

void Plot::add_scatter(std::vector<double> x, std::vector<double> y, Rgb color,
                       std::string label, int radius) {
  if (x.size() != y.size()) throw std::invalid_argument("Plot::add_scatter: sizes differ");
  series_.push_back({std::move(x), std::move(y), color, std::move(label), radius, false});
}

void Plot::add_hline(double y, Rgb color, std::string label) {
  hlines_.push_back({y, color, std::move(label)});
}

RgbImage Plot::render() const {
  Range rx, ry;
  for (const Series& s : series_) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        rx.add(s.x[i]);
        ry.add(s.y[i]);
      }
    }
  }
  for (const HLine& h : hlines_) ry.add(h.y);
  if (!rx.valid() || !ry.valid()) throw std::invalid_argument("Plot::render: no finite data");
  rx.pad();
  ry.pad();
  if (config_.x_min) rx.lo = *config_.x_min;
  if (config_.x_max) rx.hi = *config_.x_max;
  if (config_.y_min) ry.lo = *config_.y_min;
  if (config_.y_max) ry.hi = *config_.y_max;
  const int pw = config_.width_px - kLeft - kRight, ph = config_.height_px - kTop - kBottom;
  if (config_.equal_aspect) {  // widen the tighter axis about its centre
    const double scale = std::max((rx.hi - rx.lo) / pw, (ry.hi - ry.lo) / ph);
    const double cx = 0.5 * (rx.lo + rx.hi), cy = 0.5 * (ry.lo + ry.hi);
    rx = {cx - 0.5 * scale * pw, cx + 0.5 * scale * pw};
    ry = {cy - 0.5 * scale * ph, cy + 0.5 * scale * ph};
  }
  const auto col = [&](double x) {
    return kLeft + static_cast<int>(std::lround((x - rx.lo) / (rx.hi - rx.lo) * pw));
  };
  const auto row = [&](double y) {
    return kTop + ph - static_cast<int>(std::lround((y - ry.lo) / (ry.hi - ry.lo) * ph));
  };

  RgbImage img(config_.width_px, config_.height_px);
  const auto xt = nice_ticks(rx.lo, rx.hi, std::max(2, pw / 100));
  const auto yt = nice_ticks(ry.lo, ry.hi, std::max(2, ph / 70));
  for (double t : xt) img.draw_line(col(t), kTop, col(t), kTop + ph, kGrid);
  for (double t : yt) img.draw_line(kLeft, row(t), kLeft + pw, row(t), kGrid);
  for (const HLine& h : hlines_) {
    for (int c = kLeft; c < kLeft + pw; c += 12) img.draw_line(c, row(h.y), c + 6, row(h.y), h.color);
  }
  for (const Series& s : series_) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      if (!s.line) {
        img.fill_circle(col(s.x[i]), row(s.y[i]), s.size, s.color);
      } else if (i > 0 && std::isfinite(s.x[i - 1]) && std::isfinite(s.y[i - 1])) {
        img.draw_line(col(s.x[i - 1]), row(s.y[i - 1]), col(s.x[i]), row(s.y[i]), s.color, s.size);
      }
    }
  }
  // Clear whatever spilled into the margins, then draw the frame, ticks and labels there.
  const Rgb white{255, 255, 255};
  const int w = config_.width_px, h = config_.height_px;
  img.fill_rect(0, 0, w - 1, kTop - 1, white);
  img.fill_rect(0, kTop + ph + 1, w - 1, h - 1, white);
  img.fill_rect(0, 0, kLeft - 1, h - 1, white);
  img.fill_rect(kLeft + pw + 1, 0, w - 1, h - 1, white);
  img.draw_line(kLeft, kTop, kLeft + pw, kTop, kBlack);
  img.draw_line(kLeft, kTop + ph, kLeft + pw, kTop + ph, kBlack);
  img.draw_line(kLeft, kTop, kLeft, kTop + ph, kBlack);
  img.draw_line(kLeft + pw, kTop, kLeft + pw, kTop + ph, kBlack);
  for (double t : xt) {
    const std::string s = tick_text(t, xt.size() > 1 ? xt[1] - xt[0] : 1.0);
    img.draw_line(col(t), kTop + ph, col(t), kTop + ph + 5, kBlack);
    img.draw_text(col(t) - 3 * static_cast<int>(s.size()), kTop + ph + 9, s, kBlack);
  }
  for (double t : yt) {
    const std::string s = tick_text(t, yt.size() > 1 ? yt[1] - yt[0] : 1.0);
    img.draw_line(kLeft - 5, row(t), kLeft, row(t), kBlack);
    img.draw_text(kLeft - 8 - 6 * static_cast<int>(s.size()), row(t) - 4, s, kBlack);
  }

  img.draw_text(kLeft, 12, config_.title, kBlack, 2);
  img.draw_text(kLeft + pw / 2 - 3 * static_cast<int>(config_.x_label.size()),
                config_.height_px - 18, config_.x_label, kBlack);
  img.draw_text(4, kTop - 12, config_.y_label, kBlack);

  // Legend, top right inside the plot.
  int ly = kTop + 8;
  std::size_t longest = 0;
  for (const Series& s : series_) longest = std::max(longest, s.label.size());
  for (const HLine& h : hlines_) longest = std::max(longest, h.label.size());
  const int lx = kLeft + pw - 30 - 6 * static_cast<int>(longest) - 8;
  const auto entry = [&](const std::string& label, Rgb c) {
    if (label.empty()) return;
    img.fill_rect(lx - 4, ly - 3, kLeft + pw - 4, ly + 10, {255, 255, 255});
    img.draw_line(lx, ly + 3, lx + 20, ly + 3, c, 3);
    img.draw_text(lx + 28, ly, label, kBlack);
    ly += 14;
  };
  for (const Series& s : series_) entry(s.label, s.color);
  for (const HLine& h : hlines_) entry(h.label, h.color);
  return img;
}

}  // namespace orchard::common
