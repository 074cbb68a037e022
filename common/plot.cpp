#include "common/plot.hpp"

#include "common/atomic_file.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <utility>
#include <stdexcept>

namespace orchard::common {
namespace {

constexpr const char* kFont = "DejaVu Sans";
constexpr double kTickFont = 12, kLabelFont = 14, kTitleFont = 17, kCaptionFont = 12,
                 kLegendFont = 13, kPad = 10, kTickLen = 5;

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

using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;
using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;

void font(cairo_t* cr, double size, bool bold = false) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

double text_width(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

void rgb(cairo_t* cr, Rgb c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, alpha);
}

/// Text with its left end at x and baseline at y (align: 0 left, 0.5 centre, 1 right).
void text(cairo_t* cr, double x, double y, const std::string& s, double align = 0.0) {
  cairo_move_to(cr, x - align * text_width(cr, s), y);
  cairo_show_text(cr, s.c_str());
}

std::string label_of(const std::vector<std::pair<double, std::string>>& explicit_ticks, double t,
                     double step) {
  for (const auto& [pos, label] : explicit_ticks) {
    if (pos == t) return label;
  }
  return tick_text(t, step);
}

/// Perceptually ordered dark blue -> teal -> yellow (viridis-like), f in [0, 1].
Rgb colormap(double f) {
  f = std::clamp(f, 0.0, 1.0);
  constexpr double k[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98},
                              {253, 231, 37}};
  const double u = f * 4.0;
  const int i = std::min(3, static_cast<int>(u));
  const double t = u - i;
  auto mix = [&](int ch) { return static_cast<uint8_t>(k[i][ch] + t * (k[i + 1][ch] - k[i][ch])); };
  return {mix(0), mix(1), mix(2)};
}

std::string value_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

/// A "nice" scale bar length (1, 2 or 5 x 10^k) close to `target_m`.
double nice_length(double target_m) {
  const double mag = std::pow(10.0, std::floor(std::log10(target_m)));
  double best = mag;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * mag <= target_m) best = m * mag;
  }
  return best;
}

std::string metres_text(double m) {
  char b[32];
  if (m >= 1000.0) {
    std::snprintf(b, sizeof b, "%g km", m / 1000.0);
  } else if (m >= 1.0) {
    std::snprintf(b, sizeof b, "%g m", m);
  } else {
    std::snprintf(b, sizeof b, "%g cm", m * 100.0);
  }
  return b;
}

}  // namespace

/// Lays out and draws a Plot on any Cairo surface (image for PNG, SVG).
struct PlotPainter {
  const Plot& p;

  struct Layout {
    PlotFrame f;
    std::vector<double> xt, yt;
  };

  Layout layout(cairo_t* cr) const {
    auto [rx, ry] = axis_ranges();
    Layout L;
    PlotFrame& f = L.f;
    place_frame(cr, ry, f);
    if (p.config_.equal_aspect) {  // widen the tighter axis about its centre
      const double scale = std::max((rx.hi - rx.lo) / f.width_px, (ry.hi - ry.lo) / f.height_px);
      const double cx = 0.5 * (rx.lo + rx.hi), cy = 0.5 * (ry.lo + ry.hi);
      rx = {cx - 0.5 * scale * f.width_px, cx + 0.5 * scale * f.width_px};
      ry = {cy - 0.5 * scale * f.height_px, cy + 0.5 * scale * f.height_px};
    }
    f.x_lo = rx.lo;
    f.x_hi = rx.hi;
    f.y_lo = ry.lo;
    f.y_hi = ry.hi;
    place_ticks(L);
    return L;
  }

  /// The extent of everything drawn (padded for series alone), then the configured limits.
  std::pair<Range, Range> axis_ranges() const {
    const PlotConfig& c = p.config_;
    Range rx, ry;
    for (const Plot::Series& s : p.series_) {
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
          rx.add(s.x[i]);
          ry.add(s.y[i]);
        }
      }
    }
    for (const Plot::HLine& h : p.hlines_) ry.add(h.y);
    if (p.grid_) {
      rx.add(p.grid_->origin_x_m);
      rx.add(p.grid_->origin_x_m + p.grid_->width_m());
      ry.add(p.grid_->origin_y_m);
      ry.add(p.grid_->origin_y_m + p.grid_->height_m());
    }
    if (p.cells_) {
      for (std::size_t i = 0; i < p.cells_->x.size(); ++i) {
        rx.add(p.cells_->x[i] - 0.5 * p.cells_->w);
        rx.add(p.cells_->x[i] + 0.5 * p.cells_->w);
        ry.add(p.cells_->y[i] - 0.5 * p.cells_->h);
        ry.add(p.cells_->y[i] + 0.5 * p.cells_->h);
      }
    }
    if (!rx.valid() || !ry.valid()) throw std::invalid_argument("Plot::render: no finite data");
    if (!p.grid_ && !p.cells_) {
      rx.pad();
      ry.pad();
    }
    if (c.x_min) rx.lo = *c.x_min;
    if (c.x_max) rx.hi = *c.x_max;
    if (c.y_min) ry.lo = *c.y_min;
    if (c.y_max) ry.hi = *c.y_max;
    if (!(rx.hi > rx.lo) || !(ry.hi > ry.lo)) {
      throw std::invalid_argument("Plot::render: empty axis range");
    }
    return {rx, ry};
  }

  /// The frame's pixel rectangle inside margins measured from the real text sizes: y tick
  /// labels + rotated y label on the left; title and caption on top; x tick labels and x
  /// label below; the colour bar on the right.
  void place_frame(cairo_t* cr, const Range& ry, PlotFrame& f) const {
    const PlotConfig& c = p.config_;
    font(cr, kTickFont);
    double ytick_w = 0.0;
    for (double t : nice_ticks(ry.lo, ry.hi, 6)) {
      ytick_w = std::max(ytick_w, text_width(cr, tick_text(t, (ry.hi - ry.lo) / 6)));
    }
    for (const auto& [pos, label] : c.y_ticks) ytick_w = std::max(ytick_w, text_width(cr, label));
    const double left = kPad + (c.y_label.empty() ? 0 : kLabelFont + kPad) + ytick_w + kTickLen + 6;
    const double top = kPad + (c.title.empty() ? 0 : kTitleFont + 8) +
                       static_cast<double>(c.caption.size()) * (kCaptionFont + 4) + kPad;
    const double bottom =
        kTickLen + kTickFont + 8 + (c.x_label.empty() ? 0 : kLabelFont + 8) + kPad;
    const double right = p.cells_ ? 110.0 : 24.0;  // room for the colour bar
    f.left_px = std::round(left) + 0.5;
    f.top_px = std::round(top) + 0.5;
    f.width_px = std::round(c.width_px - left - right);
    f.height_px = std::round(c.height_px - top - bottom);
    if (f.width_px < 50 || f.height_px < 50) throw std::invalid_argument("Plot: image too small");
  }

  /// Tick positions: the configured ones, else nice values about every 110 px (x) / 70 px (y).
  void place_ticks(Layout& L) const {
    const PlotConfig& c = p.config_;
    const PlotFrame& f = L.f;
    L.xt = nice_ticks(f.x_lo, f.x_hi, std::max(2, static_cast<int>(f.width_px / 110)));
    L.yt = nice_ticks(f.y_lo, f.y_hi, std::max(2, static_cast<int>(f.height_px / 70)));
    if (!c.x_ticks.empty()) {
      L.xt.clear();
      for (const auto& t : c.x_ticks) L.xt.push_back(t.first);
    }
    if (!c.y_ticks.empty()) {
      L.yt.clear();
      for (const auto& t : c.y_ticks) L.yt.push_back(t.first);
    }
  }

  void draw_grid_image(cairo_t* cr, const PlotFrame& f) const {
    const OccupancyGrid& g = *p.grid_;
    Surface img(cairo_image_surface_create(CAIRO_FORMAT_RGB24, g.width, g.height),
                cairo_surface_destroy);
    cairo_surface_flush(img.get());
    unsigned char* data = cairo_image_surface_get_data(img.get());
    const int stride = cairo_image_surface_get_stride(img.get());
    for (int cy = 0; cy < g.height; ++cy) {
      auto* row = reinterpret_cast<uint32_t*>(data + (g.height - 1 - cy) * stride);
      for (int cx = 0; cx < g.width; ++cx) {
        const int8_t v = g.at(cx, cy);
        const uint32_t k =
            v < 0 ? 200u : static_cast<uint32_t>(255 - 230 * std::min<int>(v, 100) / 100);
        row[cx] = (k << 16) | (k << 8) | k;
      }
    }
    cairo_surface_mark_dirty(img.get());
    cairo_save(cr);
    cairo_translate(cr, f.col(g.origin_x_m), f.row(g.origin_y_m + g.height_m()));
    cairo_scale(cr, g.resolution_m * f.width_px / (f.x_hi - f.x_lo),
                g.resolution_m * f.height_px / (f.y_hi - f.y_lo));
    cairo_set_source_surface(cr, img.get(), 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_paint(cr);
    cairo_restore(cr);
  }

  void draw_cells(cairo_t* cr, const PlotFrame& f) const {
    const Plot::Cells& c = *p.cells_;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double v : c.value) {
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
    font(cr, kLegendFont);
    for (std::size_t i = 0; i < c.x.size(); ++i) {
      const double v = c.value[i];
      const double fr = hi > lo ? (v - lo) / (hi - lo) : 0.0;
      const Rgb col = std::isfinite(v) ? colormap(fr) : Rgb{200, 200, 200};
      const double x0 = f.col(c.x[i] - 0.5 * c.w), x1 = f.col(c.x[i] + 0.5 * c.w);
      const double y0 = f.row(c.y[i] + 0.5 * c.h), y1 = f.row(c.y[i] - 0.5 * c.h);
      rgb(cr, col);
      cairo_rectangle(cr, x0 + 1, y0 + 1, x1 - x0 - 2, y1 - y0 - 2);
      cairo_fill(cr);
      const bool dark = std::isfinite(v) && fr < 0.6;
      cairo_set_source_rgb(cr, dark ? 1 : 0, dark ? 1 : 0, dark ? 1 : 0);
      text(cr, 0.5 * (x0 + x1), 0.5 * (y0 + y1) + 0.35 * kLegendFont,
           std::isfinite(v) ? value_text(v) : "-", 0.5);
    }
    if (!(hi >= lo)) return;
    // Colour bar right of the data area.
    const double bx = f.left_px + f.width_px + 20, bw = 18, by = f.top_px, bh = f.height_px;
    for (int k = 0; k < 100; ++k) {
      rgb(cr, colormap(1.0 - (k + 0.5) / 100.0));
      cairo_rectangle(cr, bx, by + k * bh / 100.0, bw, bh / 100.0 + 0.5);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.0);
    cairo_rectangle(cr, bx, by, bw, bh);
    cairo_stroke(cr);
    font(cr, kTickFont);
    text(cr, bx + bw + 4, by + kTickFont, value_text(hi));
    text(cr, bx + bw + 4, by + bh, value_text(lo));
    cairo_save(cr);
    cairo_translate(cr, bx + bw + 4 + kTickFont + 6, by + 0.5 * bh);
    cairo_rotate(cr, -M_PI / 2);
    font(cr, kLabelFont);
    text(cr, 0, 0, c.label, 0.5);
    cairo_restore(cr);
  }

  void draw_series(cairo_t* cr, const PlotFrame& f) const {
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (const Plot::HLine& h : p.hlines_) {
      const double dash[] = {8.0, 5.0};
      cairo_set_dash(cr, dash, 2, 0);
      rgb(cr, h.color);
      cairo_set_line_width(cr, 1.5);
      cairo_move_to(cr, f.left_px, f.row(h.y));
      cairo_line_to(cr, f.left_px + f.width_px, f.row(h.y));
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    for (const Plot::Series& s : p.series_) {
      rgb(cr, s.color);
      if (!s.line) {
        for (std::size_t i = 0; i < s.x.size(); ++i) {
          if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
          cairo_new_sub_path(cr);
          cairo_arc(cr, f.col(s.x[i]), f.row(s.y[i]), s.size, 0, 2 * M_PI);
        }
        cairo_fill(cr);
        continue;
      }
      cairo_set_line_width(cr, s.size);
      bool open = false;
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
          open = false;
          continue;
        }
        if (open) {
          cairo_line_to(cr, f.col(s.x[i]), f.row(s.y[i]));
        } else {
          cairo_move_to(cr, f.col(s.x[i]), f.row(s.y[i]));
          open = true;
        }
      }
      cairo_stroke(cr);
    }
  }

  void draw_axes(cairo_t* cr, const Layout& L) const {
    const PlotFrame& f = L.f;
    const PlotConfig& c = p.config_;
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.0);
    cairo_rectangle(cr, f.left_px, f.top_px, f.width_px, f.height_px);
    cairo_stroke(cr);
    font(cr, kTickFont);
    const double xstep = L.xt.size() > 1 ? L.xt[1] - L.xt[0] : 1.0;
    const double ystep = L.yt.size() > 1 ? L.yt[1] - L.yt[0] : 1.0;
    const double bottom = f.top_px + f.height_px;
    for (double t : L.xt) {
      const double x = std::round(f.col(t)) + 0.5;
      cairo_move_to(cr, x, bottom);
      cairo_line_to(cr, x, bottom + kTickLen);
      cairo_stroke(cr);
      text(cr, x, bottom + kTickLen + kTickFont + 2, label_of(c.x_ticks, t, xstep), 0.5);
    }
    for (double t : L.yt) {
      const double y = std::round(f.row(t)) + 0.5;
      cairo_move_to(cr, f.left_px - kTickLen, y);
      cairo_line_to(cr, f.left_px, y);
      cairo_stroke(cr);
      text(cr, f.left_px - kTickLen - 4, y + 0.35 * kTickFont, label_of(c.y_ticks, t, ystep), 1.0);
    }
    font(cr, kLabelFont);
    if (!c.x_label.empty()) {
      text(cr, f.left_px + 0.5 * f.width_px, c.height_px - kPad - 2, c.x_label, 0.5);
    }
    if (!c.y_label.empty()) {
      cairo_save(cr);
      cairo_translate(cr, kPad + kLabelFont, f.top_px + 0.5 * f.height_px);
      cairo_rotate(cr, -M_PI / 2);
      text(cr, 0, 0, c.y_label, 0.5);
      cairo_restore(cr);
    }
    double y = kPad + kTitleFont;
    if (!c.title.empty()) {
      font(cr, kTitleFont, true);
      text(cr, f.left_px, y, c.title);
      y += 8;
    }
    font(cr, kCaptionFont);
    cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
    for (const std::string& line : c.caption) {
      y += kCaptionFont + 4;
      text(cr, f.left_px, y - kCaptionFont + 2, line);
    }
  }

  void draw_tick_grid(cairo_t* cr, const Layout& L) const {
    const PlotFrame& f = L.f;
    if (p.grid_) {
      cairo_set_source_rgba(cr, 0.3, 0.45, 0.8, 0.25);  // visible on black and on white cells
    } else {
      cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    }
    cairo_set_line_width(cr, 1.0);
    for (double t : L.xt) {
      const double x = std::round(f.col(t)) + 0.5;
      cairo_move_to(cr, x, f.top_px);
      cairo_line_to(cr, x, f.top_px + f.height_px);
    }
    for (double t : L.yt) {
      const double y = std::round(f.row(t)) + 0.5;
      cairo_move_to(cr, f.left_px, y);
      cairo_line_to(cr, f.left_px + f.width_px, y);
    }
    cairo_stroke(cr);
  }

  void draw_legend(cairo_t* cr, const PlotFrame& f) const {
    struct Entry { std::string label; Rgb color; bool dashed, dot; };
    std::vector<Entry> entries;
    for (const Plot::Series& s : p.series_) {
      if (!s.label.empty()) entries.push_back({s.label, s.color, false, !s.line});
    }
    for (const Plot::HLine& h : p.hlines_) {
      if (!h.label.empty()) entries.push_back({h.label, h.color, true, false});
    }
    if (entries.empty()) return;
    font(cr, kLegendFont);
    double w = 0;
    for (const Entry& e : entries) w = std::max(w, text_width(cr, e.label));
    const double line_h = kLegendFont + 7, box_w = w + 48, box_h = entries.size() * line_h + 8;
    const double x0 = f.left_px + f.width_px - box_w - 8, y0 = f.top_px + 8;
    cairo_set_source_rgba(cr, 1, 1, 1, 0.88);
    cairo_rectangle(cr, x0, y0, box_w, box_h);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    double y = y0 + 4 + 0.5 * line_h;
    for (const Entry& e : entries) {
      rgb(cr, e.color);
      if (e.dot) {
        cairo_arc(cr, x0 + 20, y, 4, 0, 2 * M_PI);
        cairo_fill(cr);
      } else {
        const double dash[] = {6.0, 4.0};
        if (e.dashed) cairo_set_dash(cr, dash, 2, 0);
        cairo_set_line_width(cr, 3.0);
        cairo_move_to(cr, x0 + 8, y);
        cairo_line_to(cr, x0 + 32, y);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
      }
      cairo_set_source_rgb(cr, 0, 0, 0);
      text(cr, x0 + 40, y + 0.35 * kLegendFont, e.label);
      y += line_h;
    }
  }

  /// Scale bar (lower left) and north arrow (upper left) inside the data area; the map
  /// frame is ENU, so north is +y.
  void draw_map_decorations(cairo_t* cr, const PlotFrame& f) const {
    const double px_per_m = f.width_px / (f.x_hi - f.x_lo);
    const double len_m = nice_length(0.2 * (f.x_hi - f.x_lo));
    const double len_px = len_m * px_per_m;
    const double x0 = f.left_px + 16, y0 = f.top_px + f.height_px - 22;
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_rectangle(cr, x0 - 8, y0 - 24, len_px + 16 + 60, 38);
    cairo_fill(cr);
    for (int k = 0; k < 4; ++k) {  // alternating black/white quarters
      cairo_rectangle(cr, x0 + k * len_px / 4, y0, len_px / 4, 6);
      if (k % 2 == 0) {
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_fill(cr);
      } else {
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_line_width(cr, 1.0);
        cairo_stroke(cr);
      }
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    font(cr, kTickFont);
    text(cr, x0, y0 - 6, "0");
    text(cr, x0 + len_px, y0 - 6, metres_text(len_m), 0.5);
    // North arrow
    const double ax = f.left_px + 30, ay = f.top_px + 18, ah = 34;
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_rectangle(cr, ax - 18, ay - 6, 36, ah + 30);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, ax, ay + 16);
    cairo_line_to(cr, ax + 9, ay + 16 + ah);
    cairo_line_to(cr, ax, ay + 16 + 0.7 * ah);
    cairo_line_to(cr, ax - 9, ay + 16 + ah);
    cairo_close_path(cr);
    cairo_fill(cr);
    font(cr, kLabelFont, true);
    text(cr, ax, ay + 12, "N", 0.5);
  }

  void paint(cairo_t* cr) const {
    const Layout L = layout(cr);
    const PlotFrame& f = L.f;
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_save(cr);
    cairo_rectangle(cr, f.left_px, f.top_px, f.width_px, f.height_px);
    cairo_clip(cr);
    if (p.grid_) {  // outside the map reads as unknown
      cairo_set_source_rgb(cr, 200 / 255.0, 200 / 255.0, 200 / 255.0);
      cairo_paint(cr);
      draw_grid_image(cr, f);
    }
    if (!p.cells_) draw_tick_grid(cr, L);
    draw_series(cr, f);
    cairo_restore(cr);
    if (p.cells_) draw_cells(cr, f);
    draw_axes(cr, L);
    draw_legend(cr, f);
    if (p.config_.map_decorations) draw_map_decorations(cr, f);
  }
};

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
  if (config_.width_px < 200 || config_.height_px < 150 || config_.width_px > 16000 ||
      config_.height_px > 16000) {
    throw std::invalid_argument("Plot: image size must be 200..16000 x 150..16000 pixels");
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

void Plot::add_grid(OccupancyGrid grid) {
  validate_grid(grid);
  grid_ = std::move(grid);
}

void Plot::add_cells(std::vector<double> x, std::vector<double> y, std::vector<double> value,
                     double cell_w, double cell_h, std::string value_label) {
  if (x.size() != y.size() || x.size() != value.size() || x.empty()) {
    throw std::invalid_argument("Plot::add_cells: x, y and value need one non-zero size");
  }
  if (!(cell_w > 0.0) || !(cell_h > 0.0)) {
    throw std::invalid_argument("Plot::add_cells: cell size must be positive");
  }
  cells_ = Cells{std::move(x), std::move(y), std::move(value), cell_w, cell_h,
                 std::move(value_label)};
}

PlotFrame Plot::frame() const {
  Surface s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1), cairo_surface_destroy);
  Context cr(cairo_create(s.get()), cairo_destroy);
  return PlotPainter{*this}.layout(cr.get()).f;
}

RgbImage Plot::render() const {
  Surface s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, config_.width_px, config_.height_px),
            cairo_surface_destroy);
  {
    Context cr(cairo_create(s.get()), cairo_destroy);
    PlotPainter{*this}.paint(cr.get());
  }
  cairo_surface_flush(s.get());
  const unsigned char* data = cairo_image_surface_get_data(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  RgbImage img(config_.width_px, config_.height_px);
  for (int r = 0; r < config_.height_px; ++r) {
    const auto* row = reinterpret_cast<const uint32_t*>(data + r * stride);
    for (int c = 0; c < config_.width_px; ++c) {
      const uint32_t v = row[c];
      img.set(c, r, {static_cast<uint8_t>(v >> 16), static_cast<uint8_t>(v >> 8),
                     static_cast<uint8_t>(v)});
    }
  }
  return img;
}

std::string Plot::save(const std::string& png_path) const {
  write_png(png_path, render());
  const std::string svg = std::filesystem::path(png_path).replace_extension(".svg").string();
  write_file_atomically_via(svg, [this](const std::string& tmp) {
    Surface s(cairo_svg_surface_create(tmp.c_str(), config_.width_px, config_.height_px),
              cairo_surface_destroy);
    {
      Context cr(cairo_create(s.get()), cairo_destroy);
      PlotPainter{*this}.paint(cr.get());
    }
    cairo_surface_finish(s.get());
    if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error("cannot write " + tmp + ": " +
                               cairo_status_to_string(cairo_surface_status(s.get())));
    }
  });
  return svg;
}

}  // namespace orchard::common
