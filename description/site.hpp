#pragma once
/// The site, described once (config/site.yaml, installed as /etc/orchard/site.yaml): the map
/// frame's datum, the geoid separation there, the field file. Defaults equal the shipped file.

#include <optional>
#include <string>

#include "common/config.hpp"
#include "common/geodesy.hpp"

namespace orchard::description {

struct SiteDescription {
  common::Datum datum{37.07420, 117.91777, 0.0};  ///< map frame origin (ENU); the paper's vineyard
  /// Ellipsoid minus geoid [m] over the field (constant to centimetres there); used when a
  /// receiver leaves the GGA separation empty. nullopt: unknown (heights stay orthometric).
  std::optional<double> geoid_separation_m;
  std::string field_file;  ///< field YAML (rows, boundary) for the planner; "" = detect rows
};

void read_site(const common::ConfigReader& reader, SiteDescription& site);

/// True when two datums are the same point (to 1e-9 deg and 1 mm).
bool same_datum(const common::Datum& a, const common::Datum& b);
/// "lat 37.07420000, lon 117.91777000, h 0.000 m" (for messages and files).
std::string datum_text(const common::Datum& d);

}  // namespace orchard::description
