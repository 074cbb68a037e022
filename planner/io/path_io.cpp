#include "planner/io/path_io.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/image.hpp"

namespace orchard::planner::io {
namespace {

common::Rgb colour_of(common::SegmentKind k) {
  switch (k) {
    case common::SegmentKind::kHeadlandTurn: return {240, 140, 0};
    case common::SegmentKind::kTransit: return {30, 90, 230};
    default: return {0, 170, 60};
  }
}

}  // namespace

void write_path_geojson(const std::string& path, const common::Path& p, const common::Datum& datum) {
  const common::LocalEnu enu(datum);
  nlohmann::json features = nlohmann::json::array();
  for (const auto& span : p.segments()) {
    nlohmann::json coords = nlohmann::json::array();
    for (std::size_t i = span.first; i <= span.last; ++i) {
      const auto g = enu.to_geodetic({p[i].x_m, p[i].y_m, 0.0});
      coords.push_back({g.longitude_deg, g.latitude_deg});
    }
    if (coords.size() == 1) coords.push_back(coords[0]);
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "LineString"}, {"coordinates", coords}}},
                        {"properties", {{"segment", common::to_string(span.kind)},
                                        {"s_begin_m", span.s_begin_m},
                                        {"s_end_m", span.s_end_m}}}});
  }
  const nlohmann::json doc = {{"type", "FeatureCollection"},
                              {"properties", {{"datum_latitude_deg", datum.latitude_deg},
                                              {"datum_longitude_deg", datum.longitude_deg},
                                              {"length_m", p.length_m()}}},
                              {"features", features}};
  std::ostringstream os;
  os << std::setprecision(12) << doc.dump(1) << "\n";
  common::write_file_atomically(path, os.str());
}

void write_plan_png(const std::string& path, const common::OccupancyGrid& grid,
                    const common::Path& p, const std::vector<Row>& rows,
                    const RenderOptions& options) {
  const int longest = std::max(grid.width, grid.height);
  double scale = 1.0;
  if (longest < options.min_size_px) scale = std::ceil(static_cast<double>(options.min_size_px) / longest);
  if (longest > options.max_size_px) scale = static_cast<double>(options.max_size_px) / longest;
  const int w = std::max(1, static_cast<int>(grid.width * scale));
  const int h = std::max(1, static_cast<int>(grid.height * scale));
  common::RgbImage img(w, h);
  for (int r = 0; r < h; ++r) {
    const int cy = std::min(grid.height - 1, static_cast<int>((h - 1 - r) / scale));
    for (int c = 0; c < w; ++c) {
      const int cx = std::min(grid.width - 1, static_cast<int>(c / scale));
      const int8_t v = grid.at(cx, cy);
      const uint8_t g = v < 0 ? 170 : static_cast<uint8_t>(255 - 255 * std::min<int>(v, 100) / 100);
      img.set(c, r, {g, g, g});
    }
  }
  const auto px = [&](double x, double y) {
    return Eigen::Vector2i(static_cast<int>((x - grid.origin_x_m) / grid.resolution_m * scale),
                           h - 1 - static_cast<int>((y - grid.origin_y_m) / grid.resolution_m * scale));
  };
  for (const Row& row : rows) {
    for (std::size_t i = 1; i < row.points_m.size(); ++i) {
      const auto a = px(row.points_m[i - 1].x(), row.points_m[i - 1].y());
      const auto b = px(row.points_m[i].x(), row.points_m[i].y());
      img.draw_line(a.x(), a.y(), b.x(), b.y(), {150, 60, 160}, 1);
    }
  }
  const int pen = std::max(1, static_cast<int>(std::lround(0.1 / grid.resolution_m * scale)));
  for (std::size_t i = 1; i < p.size(); ++i) {
    const auto a = px(p[i - 1].x_m, p[i - 1].y_m), b = px(p[i].x_m, p[i].y_m);
    img.draw_line(a.x(), a.y(), b.x(), b.y(), colour_of(p[i].kind), pen);
  }
  if (!p.empty()) {
    const auto s = px(p[0].x_m, p[0].y_m);
    img.fill_circle(s.x(), s.y(), 3 * pen + 2, {220, 0, 0});
  }
  if (!options.title.empty()) img.draw_text(4, 4, options.title, {200, 0, 0}, std::max(1, w / 400));
  common::write_png(path, img);
}

}  // namespace orchard::planner::io
