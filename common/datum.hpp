#pragma once
/// A map frame's datum as files and messages carry it: one text line for file headers
/// ("datum latitude_deg=.. longitude_deg=.. height_m=.."), "not stated" for older inputs
/// (all zero in LCM), and how two datums' ENU frames sit relative to each other.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

#include "common/geodesy.hpp"

namespace orchard::common {

/// All three numbers zero: the LCM encoding of "not stated" (older senders and logs).
bool datum_is_zero(const Datum& d);

/// "datum latitude_deg=37.074200000 longitude_deg=117.917770000 height_m=0.0000" (0.1 mm).
std::string datum_line(const Datum& d);
/// Parses datum_line's text anywhere in `line` (e.g. after "# "); nullopt when absent or
/// malformed (the three keys in order, finite numbers, latitude/longitude in range).
std::optional<Datum> parse_datum_line(std::string_view line);

/// Where frame `from` sits in frame `to`: the ENU position of `from`'s origin and the angle of
/// `from`'s east axis in `to` (meridian convergence and the small tilt of the verticals folded
/// into one yaw), both through GeographicLib LocalCartesian.
struct DatumOffset {
  Eigen::Vector3d origin_in_to_m = Eigen::Vector3d::Zero();  ///< [m] ENU of `to`
  double yaw_rad = 0.0;             ///< rotation of `from`'s x axis about `to`'s up [rad]
  double horizontal_m() const { return origin_in_to_m.head<2>().norm(); }
};
DatumOffset datum_offset(const Datum& from, const Datum& to);

/// A point of frame `from` expressed in frame `to` (exact: via geodetic coordinates).
Eigen::Vector3d convert_enu(const Eigen::Vector3d& p_from_m, const Datum& from, const Datum& to);

}  // namespace orchard::common
