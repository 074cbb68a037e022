#pragma once
/// Line and scatter plots with axes, ticks, labels and a legend, drawn on an RgbImage.

#include <optional>
#include <string>
#include <vector>

#include "common/image.hpp"

namespace orchard::common {

struct PlotConfig {
  int width_px = 900;
  int height_px = 600;
  std::string title;
  std::string x_label;
  std::string y_label;
  /// Same metres per pixel on both axes (maps and trajectories).
  bool equal_aspect = false;
  /// Fixed axis ranges; absent: the data range with a 5 % margin.
  std::optional<double> x_min, x_max, y_min, y_max;
};

/// "Nice" tick positions (steps of 1, 2 or 5 times a power of ten) covering [lo, hi],
/// about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

class Plot {
 public:
  explicit Plot(PlotConfig config);

  /// A polyline through (x[i], y[i]); NaN points break the line.
  void add_line(std::vector<double> x, std::vector<double> y, Rgb color, std::string label = {},
                int thickness = 2);
  /// Filled dots of `radius` pixels.
  void add_scatter(std::vector<double> x, std::vector<double> y, Rgb color,
                   std::string label = {}, int radius = 2);
  /// A horizontal reference line at y (e.g. a target), dashed.
  void add_hline(double y, Rgb color, std::string label = {});

  /// Draws everything. Throws std::invalid_argument when there is nothing to plot.
  RgbImage render() const;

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
  PlotConfig config_;
  std::vector<Series> series_;
  std::vector<HLine> hlines_;
};

}  // namespace orchard::common
