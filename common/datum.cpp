#include "common/datum.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace orchard::common {

bool datum_is_zero(const Datum& d) {
  return d.latitude_deg == 0.0 && d.longitude_deg == 0.0 && d.height_m == 0.0;
}

std::string datum_line(const Datum& d) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), "datum latitude_deg=%.9f longitude_deg=%.9f height_m=%.4f",
                d.latitude_deg, d.longitude_deg, d.height_m);
  return buf;
}

namespace {

/// The number after `key=` at or after `from`; advances `from` past it.
std::optional<double> number_after(std::string_view line, std::string_view key, std::size_t& from) {
  const std::size_t at = line.find(key, from);
  if (at == std::string_view::npos) return std::nullopt;
  const std::string rest(line.substr(at + key.size()));
  char* end = nullptr;
  const double v = std::strtod(rest.c_str(), &end);
  if (end == rest.c_str() || !std::isfinite(v)) return std::nullopt;
  from = at + key.size() + static_cast<std::size_t>(end - rest.c_str());
  return v;
}

}  // namespace

std::optional<Datum> parse_datum_line(std::string_view line) {
  const std::size_t start = line.find("datum ");
  if (start == std::string_view::npos) return std::nullopt;
  std::size_t at = start;
  const auto lat = number_after(line, "latitude_deg=", at);
  const auto lon = lat ? number_after(line, "longitude_deg=", at) : std::nullopt;
  const auto h = lon ? number_after(line, "height_m=", at) : std::nullopt;
  if (!h || std::abs(*lat) > 90.0 || std::abs(*lon) > 180.0) return std::nullopt;
  return Datum{*lat, *lon, *h};
}

Eigen::Vector3d convert_enu(const Eigen::Vector3d& p_from_m, const Datum& from, const Datum& to) {
  return LocalEnu(to).to_enu(LocalEnu(from).to_geodetic(p_from_m));
}

DatumOffset datum_offset(const Datum& from, const Datum& to) {
  const LocalEnu f(from), t(to);
  DatumOffset o;
  o.origin_in_to_m = t.to_enu(f.to_geodetic(Eigen::Vector3d::Zero()));
  // The east axis over 100 m: long enough to resolve microradians, short enough that the
  // curvature of the frames does not enter.
  const Eigen::Vector3d east = t.to_enu(f.to_geodetic(Eigen::Vector3d(100.0, 0.0, 0.0)));
  const Eigen::Vector3d d = east - o.origin_in_to_m;
  o.yaw_rad = std::atan2(d.y(), d.x());
  return o;
}

}  // namespace orchard::common
