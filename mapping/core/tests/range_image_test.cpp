#include "mapping/core/range_image.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace orchard::mapping {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// A point at `range` along azimuth `az` and elevation `el` (the sensor's spherical frame).
Eigen::Vector3f spherical(double range, double az, double el) {
  return Eigen::Vector3f(static_cast<float>(range * std::cos(el) * std::cos(az)),
                         static_cast<float>(range * std::cos(el) * std::sin(az)),
                         static_cast<float>(range * std::sin(el)));
}

SensorModel small_model() { return SensorModel::uniform(8, 10 * kDeg, -25 * kDeg, 360); }

TEST(RangeImage, PixelOfAPointFollowsAzimuthAndElevation) {
  // Each point is put at the centre of a pixel chosen at random; the pixel the projection
  // picks must be the one the spherical angles name (row 0 = lowest beam, column 0 at -pi).
  const SensorModel sensor = small_model();
  const double beam_step = 35.0 / 7.0 * kDeg, col_step = 2 * M_PI / 360;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> row_of(0, 7), col_of(0, 359);
  std::uniform_real_distribution<double> range_of(1.0, 80.0);
  for (int i = 0; i < 500; ++i) {
    const int row = row_of(rng), col = col_of(rng);
    const double el = -25 * kDeg + row * beam_step;
    const double az = -M_PI + (col + 0.5) * col_step;
    Scan scan;
    scan.points_lidar.push_back(spherical(range_of(rng), az, el));
    const RangeImage img = project_to_range_image(scan, sensor);
    ASSERT_EQ(img.valid_pixels, 1);
    ASSERT_TRUE(img.valid(row, col)) << "row " << row << " col " << col;
    EXPECT_NEAR(img.range_m[static_cast<size_t>(img.index(row, col))],
                scan.points_lidar[0].norm(), 1e-5);
  }
}

TEST(RangeImage, RowsAscendEvenForAnUnorderedModel) {
  SensorModel sensor = small_model();
  sensor.beam_altitudes_rad = {0.1, -0.3, 0.05, -0.1, 0.2, -0.2, 0.0, -0.05};
  Scan scan;
  scan.points_lidar.push_back(spherical(10.0, 0.3, -0.3));  // ring 1: the lowest beam
  scan.ring.push_back(1);
  scan.points_lidar.push_back(spherical(10.0, 0.3, 0.2));   // ring 4: the highest
  scan.ring.push_back(4);
  const RangeImage img = project_to_range_image(scan, sensor);
  ASSERT_EQ(img.rows, 8);
  for (int r = 1; r < img.rows; ++r)
    EXPECT_LT(img.row_altitude_rad[static_cast<size_t>(r - 1)],
              img.row_altitude_rad[static_cast<size_t>(r)]);
  const int col = static_cast<int>((0.3 + M_PI) / img.column_step_rad());
  EXPECT_TRUE(img.valid(0, col));
  EXPECT_TRUE(img.valid(7, col));
  EXPECT_EQ(img.valid_pixels, 2);
  EXPECT_NEAR(img.column_step_rad(), 2 * M_PI / 360, 1e-15);
}

TEST(RangeImage, KeepsTheNearestReturnWithItsTimeAndIntensity) {
  const SensorModel sensor = small_model();
  Scan scan;
  const double az = 1.0, el = -25 * kDeg;
  for (double r : {12.0, 4.0, 9.0}) {
    scan.points_lidar.push_back(spherical(r, az, el));
    scan.time_s.push_back(static_cast<float>(r / 100.0));
    scan.intensity.push_back(static_cast<float>(r));
  }
  const RangeImage img = project_to_range_image(scan, sensor);
  ASSERT_EQ(img.valid_pixels, 1);
  const int col = static_cast<int>((az + M_PI) / img.column_step_rad());
  const auto k = static_cast<size_t>(img.index(0, col));
  EXPECT_NEAR(img.range_m[k], 4.0, 1e-5);
  EXPECT_NEAR(img.time_s[k], 0.04, 1e-6);
  EXPECT_NEAR(img.intensity[k], 4.0, 1e-6);
  EXPECT_TRUE(img.points[k].isApprox(scan.points_lidar[1]));
}

TEST(RangeImage, DropsAndCountsInvalidPoints) {
  SensorModel sensor = small_model();
  sensor.min_range_m = 1.0;
  sensor.max_range_m = 50.0;
  Scan scan;
  scan.points_lidar = {spherical(5.0, 0.0, 0.0), Eigen::Vector3f(NAN, 1, 1),
                       Eigen::Vector3f(INFINITY, 0, 0), spherical(0.5, 0.0, 0.0),
                       spherical(60.0, 0.0, 0.0)};
  const RangeImage img = project_to_range_image(scan, sensor);
  EXPECT_EQ(img.invalid_points, 4);
  EXPECT_EQ(img.valid_pixels, 1);
  EXPECT_TRUE(img.time_s.empty());  // the scan has no times
}

TEST(RangeImage, BadRingsAndModelsThrow) {
  const SensorModel sensor = small_model();
  Scan scan;
  scan.points_lidar = {spherical(5.0, 0.0, 0.0), spherical(6.0, 0.1, 0.0)};
  scan.ring = {0};
  EXPECT_THROW(project_to_range_image(scan, sensor), std::invalid_argument);
  scan.ring = {0, 8};
  EXPECT_THROW(project_to_range_image(scan, sensor), std::invalid_argument);
  SensorModel bad = sensor;
  bad.columns = 4;
  scan.ring.clear();
  EXPECT_THROW(project_to_range_image(scan, bad), std::invalid_argument);
}

}  // namespace
}  // namespace orchard::mapping
