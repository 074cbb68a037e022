#include "description/site.hpp"

#include <cmath>
#include <cstdio>

namespace orchard::description {

void read_site(const common::ConfigReader& r, SiteDescription& s) {
  r.read("datum.latitude_deg", s.datum.latitude_deg, -90.0, 90.0);
  r.read("datum.longitude_deg", s.datum.longitude_deg, -180.0, 180.0);
  r.read("datum.height_m", s.datum.height_m, -1000.0, 10000.0);
  if (r.has("geoid_separation_m")) {  // absent: unknown
    double v = 0.0;
    r.read("geoid_separation_m", v, -150.0, 150.0);
    s.geoid_separation_m = v;
  }
  r.read("field_file", s.field_file);
}

bool same_datum(const common::Datum& a, const common::Datum& b) {
  return std::abs(a.latitude_deg - b.latitude_deg) < 1e-9 &&
         std::abs(a.longitude_deg - b.longitude_deg) < 1e-9 &&
         std::abs(a.height_m - b.height_m) < 1e-3;
}

std::string datum_text(const common::Datum& d) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "lat %.8f, lon %.8f, h %.3f m", d.latitude_deg, d.longitude_deg,
                d.height_m);
  return buf;
}

}  // namespace orchard::description
