#include "common/geodesy.hpp"

#include <GeographicLib/Geocentric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace orchard::common {
namespace {

TEST(Geodesy, RoundTripIsSubMillimetreAtTheVineyardDatum) {
  const LocalEnu enu(Datum{});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-500.0, 500.0), h(-20.0, 50.0);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), h(rng));
    const Eigen::Vector3d back = enu.to_enu(enu.to_geodetic(p));
    EXPECT_LT((back - p).norm(), 1e-4);
  }
  const Eigen::Vector3d origin = enu.to_enu({37.07420, 117.91777, 0.0});
  EXPECT_LT(origin.norm(), 1e-9);
}

// Independent check: ENU from ECEF differences rotated by the textbook matrix.
TEST(Geodesy, AgreesWithGeocentricAndTheEnuRotation) {
  const Datum d{37.07420, 117.91777, 12.0};
  const LocalEnu enu(d);
  const GeographicLib::Geocentric& wgs = GeographicLib::Geocentric::WGS84();
  double x0, y0, z0;
  wgs.Forward(d.latitude_deg, d.longitude_deg, d.height_m, x0, y0, z0);
  const double lat = d.latitude_deg * M_PI / 180.0, lon = d.longitude_deg * M_PI / 180.0;
  Eigen::Matrix3d R;
  R << -std::sin(lon), std::cos(lon), 0.0,
       -std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat),
       std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> dl(-0.002, 0.002), dh(-10.0, 10.0);
  for (int i = 0; i < 200; ++i) {
    const Geodetic g{d.latitude_deg + dl(rng), d.longitude_deg + dl(rng), d.height_m + dh(rng)};
    double x, y, z;
    wgs.Forward(g.latitude_deg, g.longitude_deg, g.height_m, x, y, z);
    const Eigen::Vector3d expected = R * Eigen::Vector3d(x - x0, y - y0, z - z0);
    EXPECT_LT((enu.to_enu(g) - expected).norm(), 1e-6);
  }
  // 0.001 deg of latitude is about 111 m north at this latitude.
  const Eigen::Vector3d north = enu.to_enu({d.latitude_deg + 0.001, d.longitude_deg, d.height_m});
  EXPECT_NEAR(north.y(), 110.99, 0.05);
  EXPECT_NEAR(north.x(), 0.0, 1e-6);
}

TEST(Geodesy, RejectsImpossibleDatum) {
  EXPECT_THROW(LocalEnu(Datum{91.0, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(LocalEnu(Datum{0.0, 181.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(LocalEnu(Datum{std::nan(""), 0.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace orchard::common
