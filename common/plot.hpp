#pragma once
/// Line, scatter and map plots drawn with Cairo: real fonts (DejaVu Sans through
/// fontconfig), axes with "nice" ticks and the units in the labels, a legend, and for maps an
/// occupancy-grid background, a scale bar, a north arrow and caption lines (datum, grid
/// resolution). save() writes a PNG and an SVG beside it.

#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "common/grid_map.hpp"
#include "common/image.hpp"

namespace orchard::common {

struct PlotConfig {
  int width_px = 900;
  int height_px = 600;
  std::string title;
  std::string x_label;   ///< with its unit, e.g. "arc length s [m]"
  std::string y_label;
  /// Same metres per pixel on both axes (maps and trajectories).
  bool equal_aspect = false;
  /// Fixed axis ranges; absent: the data range with a 5 % margin.
  std::optional<double> x_min, x_max, y_min, y_max;
  /// Map frame (x east, y north, metres): draw a scale bar and a north arrow.
  bool map_decorations = false;
  /// Lines under the title, e.g. "datum 48.1 N 11.5 E, h 520 m (WGS84), ENU" and
  /// "grid 0.10 m/cell".
  std::vector<std::string> caption;
  /// Explicit ticks (position, label); empty: "nice" automatic ticks.
  std::vector<std::pair<double, std::string>> x_ticks, y_ticks;
};

/// "Nice" tick positions (steps of 1, 2 or 5 times a power of ten) covering [lo, hi],
/// about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

/// Where the data area lies in the picture and how data maps to pixels.
struct PlotFrame {
  double left_px = 0, top_px = 0, width_px = 0, height_px = 0;  ///< the data area
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;                ///< its data range
  double col(double x) const { return left_px + (x - x_lo) / (x_hi - x_lo) * width_px; }
  double row(double y) const { return top_px + (y_hi - y) / (y_hi - y_lo) * height_px; }
};

class Plot {
 public:
  explicit Plot(PlotConfig config);

  /// A polyline through (x[i], y[i]); NaN points break the line. `thickness` in pixels.
  void add_line(std::vector<double> x, std::vector<double> y, Rgb color, std::string label = {},
                int thickness = 2);
  /// Filled dots of `radius` pixels.
  void add_scatter(std::vector<double> x, std::vector<double> y, Rgb color,
                   std::string label = {}, int radius = 2);
  /// A horizontal reference line at y (e.g. a target), dashed.
  void add_hline(double y, Rgb color, std::string label = {});
  /// An occupancy grid under the series (unknown grey, free white, occupied black, shades
  /// between), placed by its origin and resolution. Only one; a later call replaces it.
  void add_grid(OccupancyGrid grid);
  /// A heat map: a cell of `cell_w` x `cell_h` (data units) centred on each (x[i], y[i]),
  /// coloured by value[i] (NaN: grey, "-"), the value printed in it, and a colour bar
  /// titled `value_label` on the right.
  void add_cells(std::vector<double> x, std::vector<double> y, std::vector<double> value,
                 double cell_w, double cell_h, std::string value_label);

  /// The layout render() uses. Throws std::invalid_argument when there is nothing to plot.
  PlotFrame frame() const;
  /// Draws everything into an RGB raster. Throws std::invalid_argument when there is
  /// nothing to plot.
  RgbImage render() const;
  /// Writes `png_path` and an SVG beside it (the same path with .svg), each through a
  /// temporary file renamed into place. Returns the SVG path. Throws std::runtime_error
  /// naming the file on failure.
  std::string save(const std::string& png_path) const;

 private:
  struct Series {
    std::vector<double> x, y;
    Rgb color;
    std::string label;
    int size;
    bool line;
  };
  struct HLine {
    double y;
    Rgb color;
    std::string label;
  };
  friend struct PlotPainter;
  PlotConfig config_;
  std::vector<Series> series_;
  std::vector<HLine> hlines_;
  std::optional<OccupancyGrid> grid_;
  struct Cells {
    std::vector<double> x, y, value;
    double w = 1, h = 1;
    std::string label;
  };
  std::optional<Cells> cells_;
};

}  // namespace orchard::common
