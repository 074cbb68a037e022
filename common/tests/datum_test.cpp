#include "common/datum.hpp"

#include <GeographicLib/LocalCartesian.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace orchard::common {
namespace {

TEST(DatumLine, RoundTripsToATenthOfAMillimetre) {
  const Datum d{-33.8688123456, 151.2092987654, 42.1234};
  const std::string line = datum_line(d);
  const auto back = parse_datum_line("# " + line + " (site.yaml)");
  ASSERT_TRUE(back.has_value()) << line;
  EXPECT_NEAR(back->latitude_deg, d.latitude_deg, 1e-9);
  EXPECT_NEAR(back->longitude_deg, d.longitude_deg, 1e-9);
  EXPECT_NEAR(back->height_m, d.height_m, 1e-4);
}

TEST(DatumLine, RefusesWhatIsNotOne) {
  EXPECT_FALSE(parse_datum_line("# .PCD v0.7 - Point Cloud Data file format"));
  EXPECT_FALSE(parse_datum_line("datum latitude_deg=37.0 longitude_deg=117.9"));  // no height
  EXPECT_FALSE(parse_datum_line("datum latitude_deg=97.0 longitude_deg=117.9 height_m=0"));
  EXPECT_FALSE(parse_datum_line("datum latitude_deg=nan longitude_deg=117.9 height_m=0"));
  EXPECT_FALSE(parse_datum_line("datum longitude_deg=1 latitude_deg=2 height_m=0"));  // order
}

TEST(DatumZero, OnlyAllZeroIsNotStated) {
  EXPECT_TRUE(datum_is_zero({0.0, 0.0, 0.0}));
  EXPECT_FALSE(datum_is_zero({0.0, 0.0, 1.0}));
  EXPECT_FALSE(datum_is_zero(Datum{}));
}

// Independent: GeographicLib's LocalCartesian used directly, forward and reverse.
TEST(DatumOffset, AgreesWithGeographicLib) {
  const Datum to{37.07420, 117.91777, 10.0};
  const Datum from{37.07520, 117.91577, 12.5};  // about 111 m north, 178 m west
  const DatumOffset o = datum_offset(from, to);
  const GeographicLib::LocalCartesian lc(to.latitude_deg, to.longitude_deg, to.height_m);
  double x = 0, y = 0, z = 0;
  lc.Forward(from.latitude_deg, from.longitude_deg, from.height_m, x, y, z);
  EXPECT_NEAR(o.origin_in_to_m.x(), x, 1e-6);
  EXPECT_NEAR(o.origin_in_to_m.y(), y, 1e-6);
  EXPECT_NEAR(o.origin_in_to_m.z(), z, 1e-6);
  EXPECT_NEAR(o.horizontal_m(), std::hypot(x, y), 1e-6);
  // Meridian convergence over 0.002 deg of longitude: about dlon * sin(lat) = 2.1e-5 rad.
  EXPECT_NEAR(o.yaw_rad, (from.longitude_deg - to.longitude_deg) * M_PI / 180.0 *
                             std::sin(to.latitude_deg * M_PI / 180.0), 2e-6);

  // A point 50 m east, 30 m north in `from`: convert_enu against Reverse then Forward.
  const GeographicLib::LocalCartesian lf(from.latitude_deg, from.longitude_deg, from.height_m);
  double lat = 0, lon = 0, h = 0;
  lf.Reverse(50.0, 30.0, 0.0, lat, lon, h);
  lc.Forward(lat, lon, h, x, y, z);
  const Eigen::Vector3d p = convert_enu({50.0, 30.0, 0.0}, from, to);
  EXPECT_NEAR(p.x(), x, 1e-6);
  EXPECT_NEAR(p.y(), y, 1e-6);
  // The rigid 2D shift + yaw reproduces it to a millimetre over this extent.
  const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
  EXPECT_NEAR(o.origin_in_to_m.x() + c * 50.0 - s * 30.0, x, 1e-3);
  EXPECT_NEAR(o.origin_in_to_m.y() + s * 50.0 + c * 30.0, y, 1e-3);
}

TEST(DatumOffset, SameDatumIsIdentity) {
  const Datum d{37.07420, 117.91777, 0.0};
  const DatumOffset o = datum_offset(d, d);
  EXPECT_LT(o.origin_in_to_m.norm(), 1e-6);  // the geodetic round trip: nanometres
  EXPECT_NEAR(o.yaw_rad, 0.0, 1e-9);
}

}  // namespace
}  // namespace orchard::common
