#include "common/geodesy.hpp"

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace orchard::common {

struct LocalEnu::Impl {
  GeographicLib::LocalCartesian proj;
};

void validate_datum(const Datum& d) {
  if (!std::isfinite(d.latitude_deg) || std::abs(d.latitude_deg) > 90.0) {
    throw std::invalid_argument("datum latitude " + std::to_string(d.latitude_deg) +
                                " deg is outside [-90, 90]");
  }
  if (!std::isfinite(d.longitude_deg) || std::abs(d.longitude_deg) > 180.0) {
    throw std::invalid_argument("datum longitude " + std::to_string(d.longitude_deg) +
                                " deg is outside [-180, 180]");
  }
  if (!std::isfinite(d.height_m)) throw std::invalid_argument("datum height is not finite");
}

LocalEnu::LocalEnu(const Datum& datum) : datum_(datum) {
  validate_datum(datum);
  impl_ = std::make_unique<Impl>(Impl{GeographicLib::LocalCartesian(
      datum.latitude_deg, datum.longitude_deg, datum.height_m, GeographicLib::Geocentric::WGS84())});
}

LocalEnu::~LocalEnu() = default;
LocalEnu::LocalEnu(const LocalEnu& o) : datum_(o.datum_), impl_(std::make_unique<Impl>(*o.impl_)) {}
LocalEnu& LocalEnu::operator=(const LocalEnu& o) {
  if (this != &o) {
    datum_ = o.datum_;
    impl_ = std::make_unique<Impl>(*o.impl_);
  }
  return *this;
}

Eigen::Vector3d LocalEnu::to_enu(const Geodetic& g) const {
  Eigen::Vector3d enu;
  impl_->proj.Forward(g.latitude_deg, g.longitude_deg, g.height_m, enu.x(), enu.y(), enu.z());
  return enu;
}

Geodetic LocalEnu::to_geodetic(const Eigen::Vector3d& enu_m) const {
  Geodetic g;
  impl_->proj.Reverse(enu_m.x(), enu_m.y(), enu_m.z(), g.latitude_deg, g.longitude_deg,
                      g.height_m);
  return g;
}

}  // namespace orchard::common
