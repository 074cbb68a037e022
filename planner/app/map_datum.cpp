#include "planner/app/map_datum.hpp"

#include <cmath>
#include <cstdio>

#include "common/datum.hpp"

namespace orchard::planner::app {
namespace {

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[192];
  std::snprintf(buf, sizeof(buf), f, a, b, c, d);
  return buf;
}

/// The grid's diagonal [m]: the lever of a rotation left out about the origin corner, which
/// itself is converted exactly.
double far_corner_m(const common::OccupancyGrid& g) { return std::hypot(g.width_m(), g.height_m()); }

}  // namespace

MapDatumResult reconcile_map_datum(common::OccupancyGrid grid, const common::Datum& site,
                                   const MapDatumConfig& config, const std::string& source) {
  MapDatumResult r;
  if (!grid.datum) {
    r.warning = true;
    r.message = source + ": datum not stated (an older map); taken to be the site datum (" +
                common::datum_line(site) + ")";
    grid.datum = site;
    r.grid = std::move(grid);
    return r;
  }
  const common::Datum from = *grid.datum;
  const common::DatumOffset off = common::datum_offset(from, site);
  const double dist_m = off.origin_in_to_m.norm();
  if (dist_m <= config.tolerance_m) {
    r.grid = std::move(grid);
    return r;
  }
  const std::string what = source + ": map datum (" + common::datum_line(from) +
                           ") is not the site datum (" + common::datum_line(site) + "): " +
                           fmt("its origin lies %.3f m away (east %.3f, north %.3f, up %.3f m)",
                               dist_m, off.origin_in_to_m.x(), off.origin_in_to_m.y(),
                               off.origin_in_to_m.z());
  if (!config.convert) {
    r.message = what + "; refused (map_datum.convert: false)";
    return r;
  }
  const double lever_m = far_corner_m(grid);
  const double moved_m = std::abs(off.yaw_rad) * lever_m;
  if (moved_m > 0.25 * grid.resolution_m) {
    r.message = what + fmt("; refused: the frames differ by a rotation of %.5f deg, which moves "
                           "the far corner (%.1f m out) by %.3f m, more than a quarter cell "
                           "(%.3f m); remap in the site datum",
                           off.yaw_rad * 180.0 / M_PI, lever_m, moved_m, 0.25 * grid.resolution_m);
    return r;
  }
  // The origin corner goes exactly where it lies in the site frame; the rest follows rigidly.
  const Eigen::Vector3d o =
      common::convert_enu({grid.origin_x_m, grid.origin_y_m, 0.0}, from, site);
  r.shift_x_m = o.x() - grid.origin_x_m;
  r.shift_y_m = o.y() - grid.origin_y_m;
  r.yaw_ignored_rad = off.yaw_rad;
  grid.origin_x_m = o.x();
  grid.origin_y_m = o.y();
  grid.datum = site;
  r.converted = true;
  r.warning = true;
  r.message = what + fmt("; converted: origin shifted by (%.3f, %.3f) m, a rotation of %.5f deg "
                         "left out (at most %.4f m at the far corner)",
                         r.shift_x_m, r.shift_y_m, off.yaw_rad * 180.0 / M_PI, moved_m);
  r.grid = std::move(grid);
  return r;
}

}  // namespace orchard::planner::app
