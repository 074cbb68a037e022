#include "planner/core/field.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace orchard::planner {
namespace {

double polyline_length(const std::vector<Eigen::Vector2d>& pts) {
  double l = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) l += (pts[i] - pts[i - 1]).norm();
  return l;
}

double mean_offset(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& normal) {
  double s = 0.0;
  for (const auto& p : pts) s += p.dot(normal);
  return s / static_cast<double>(pts.size());
}

void extend_ends(std::vector<Eigen::Vector2d>& pts, double ext) {
  const Eigen::Vector2d d0 = (pts[0] - pts[1]).normalized();
  const Eigen::Vector2d d1 = (pts[pts.size() - 1] - pts[pts.size() - 2]).normalized();
  pts.front() += ext * d0;
  pts.back() += ext * d1;
}

}  // namespace

std::vector<Eigen::Vector2d> resample_polyline(const std::vector<Eigen::Vector2d>& pts, int n) {
  const double total = polyline_length(pts);
  std::vector<Eigen::Vector2d> out;
  std::size_t seg = 0;
  double seg_start = 0.0;
  for (int k = 0; k < n; ++k) {
    const double s = total * k / (n - 1);
    while (seg + 2 < pts.size() && seg_start + (pts[seg + 1] - pts[seg]).norm() < s) {
      seg_start += (pts[seg + 1] - pts[seg]).norm();
      ++seg;
    }
    const double len = (pts[seg + 1] - pts[seg]).norm();
    const double t = len > 0.0 ? std::clamp((s - seg_start) / len, 0.0, 1.0) : 0.0;
    out.push_back(pts[seg] + t * (pts[seg + 1] - pts[seg]));
  }
  return out;
}

FieldLayout make_field_layout(const std::vector<Row>& rows_in, const FieldConfig& config) {
  if (rows_in.size() < 2) throw std::invalid_argument("field: at least two rows are needed (got " + std::to_string(rows_in.size()) + ")");
  FieldLayout f;
  f.rows = rows_in;
  for (const Row& r : f.rows) {
    if (r.points_m.size() < 2 || polyline_length(r.points_m) < 1e-3) {
      throw std::invalid_argument("field: row '" + r.name + "' needs two or more distinct points");
    }
  }
  f.direction = (f.rows[0].points_m.back() - f.rows[0].points_m.front()).normalized();
  f.normal = Eigen::Vector2d(-f.direction.y(), f.direction.x());
  for (Row& r : f.rows) {
    if ((r.points_m.back() - r.points_m.front()).dot(f.direction) < 0.0) {
      std::reverse(r.points_m.begin(), r.points_m.end());
    }
  }
  std::sort(f.rows.begin(), f.rows.end(), [&](const Row& a, const Row& b) {
    return mean_offset(a.points_m, f.normal) < mean_offset(b.points_m, f.normal);
  });
  int n = config.resample_points;
  if (n <= 0) {
    n = 2;
    for (const Row& r : f.rows) n = std::max<int>(n, static_cast<int>(r.points_m.size()));
  }
  std::vector<std::vector<Eigen::Vector2d>> rs;
  for (const Row& r : f.rows) rs.push_back(resample_polyline(r.points_m, n));
  std::vector<double> gaps;
  for (std::size_t i = 1; i < rs.size(); ++i) {
    double gap_min = 1e300;
    for (int k = 0; k < n; ++k) gap_min = std::min(gap_min, (rs[i][k] - rs[i - 1][k]).dot(f.normal));
    if (gap_min < 0.1) {
      throw std::invalid_argument("field: rows '" + f.rows[i - 1].name + "' and '" + f.rows[i].name + "' cross or coincide");
    }
    gaps.push_back(mean_offset(rs[i], f.normal) - mean_offset(rs[i - 1], f.normal));
  }
  std::vector<double> sorted = gaps;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  f.spacing_m = sorted[sorted.size() / 2];
  auto add_lane = [&](std::vector<Eigen::Vector2d> pts) {
    extend_ends(pts, config.lane_extension_m);
    Lane l;
    l.index = static_cast<int>(f.lanes.size());
    l.offset_m = mean_offset(pts, f.normal);
    l.points_m = std::move(pts);
    f.lanes.push_back(std::move(l));
  };
  auto combine = [&](const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b, double wa) {
    std::vector<Eigen::Vector2d> out(a.size());
    for (std::size_t k = 0; k < a.size(); ++k) out[k] = wa * a[k] + (1.0 - wa) * b[k];
    return out;
  };
  add_lane(combine(rs[0], rs[1], 1.5));  // outer: half a spacing outside the first row
  for (std::size_t i = 1; i < rs.size(); ++i) add_lane(combine(rs[i - 1], rs[i], 0.5));
  add_lane(combine(rs.back(), rs[rs.size() - 2], 1.5));
  return f;
}

}  // namespace orchard::planner
