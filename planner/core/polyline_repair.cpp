#include "planner/core/polyline_repair.hpp"

#include <cmath>
#include <optional>
#include <sstream>

#include "planner/core/bezier.hpp"
#include "planner/core/line_of_sight.hpp"

namespace orchard::planner {
namespace {

double tangent_at(const std::vector<Waypoint>& w, std::size_t i, const SmoothingConfig& c) {
  if (i == 0 || i + 1 >= w.size()) return 0.0;
  const Eigen::Vector2d a = (w[i].p_m - w[i - 1].p_m).normalized();
  const Eigen::Vector2d b = (w[i + 1].p_m - w[i].p_m).normalized();
  const double defl = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  return corner_tangent_m(defl, c);
}

// Intersection of the line through w[i-1], w[i] (beyond w[i]) with the line through
// w[i+1], w[i+2] (before w[i+1]).
std::optional<Eigen::Vector2d> merge_point(const std::vector<Waypoint>& w, std::size_t i) {
  const Eigen::Vector2d p = w[i].p_m, u = (w[i].p_m - w[i - 1].p_m).normalized();
  const Eigen::Vector2d q = w[i + 1].p_m, v = (w[i + 2].p_m - w[i + 1].p_m).normalized();
  const double den = u.x() * v.y() - u.y() * v.x();
  if (std::abs(den) < 1e-9) return std::nullopt;
  const Eigen::Vector2d d = q - p;
  const double a = (d.x() * v.y() - d.y() * v.x()) / den;  // p + a u = q + b v
  const double b = (d.x() * u.y() - d.y() * u.x()) / den;
  if (a < 0.0 || b > 0.0) return std::nullopt;
  return p + a * u;
}

}  // namespace

RepairResult repair_for_smoothing(const CostMap& map, const std::vector<Waypoint>& polyline,
                                  const SmoothingConfig& config) {
  RepairResult r;
  std::vector<Waypoint> w = simplify_polyline(polyline);
  for (std::size_t guard = 0; guard < 4 * polyline.size() + 8; ++guard) {
    std::size_t bad = w.size();
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
      if (tangent_at(w, i, config) + tangent_at(w, i + 1, config) > (w[i + 1].p_m - w[i].p_m).norm()) {
        bad = i;
        break;
      }
    }
    if (bad == w.size()) {
      r.ok = true;
      r.waypoints = std::move(w);
      return r;
    }
    const std::size_t i = bad;
    const bool inner_i = i > 0, inner_j = i + 2 < w.size();
    const bool fixed_i = w[i].fixed, fixed_j = w[i + 1].fixed;
    if (inner_i && inner_j && !fixed_i && !fixed_j) {
      const auto m = merge_point(w, i);
      if (m && segment_free(map, w[i - 1].p_m, *m) && segment_free(map, *m, w[i + 2].p_m)) {
        w[i].p_m = *m;
        w.erase(w.begin() + static_cast<std::ptrdiff_t>(i + 1));
        w = simplify_polyline(w);
        continue;
      }
    }
    if (inner_j && !fixed_j && segment_free(map, w[i].p_m, w[i + 2].p_m)) {
      w.erase(w.begin() + static_cast<std::ptrdiff_t>(i + 1));
      w = simplify_polyline(w);
      continue;
    }
    if (inner_i && !fixed_i && segment_free(map, w[i - 1].p_m, w[i + 1].p_m)) {
      w.erase(w.begin() + static_cast<std::ptrdiff_t>(i));
      w = simplify_polyline(w);
      continue;
    }
    std::ostringstream os;
    os.precision(2);
    os << std::fixed << "no room to turn with R_min " << config.r_min_m << " m between (" << w[i].p_m.x()
       << ", " << w[i].p_m.y() << ") and (" << w[i + 1].p_m.x() << ", " << w[i + 1].p_m.y() << ")";
    r.reason = os.str();
    return r;
  }
  r.reason = "polyline repair did not converge";
  return r;
}

}  // namespace orchard::planner
