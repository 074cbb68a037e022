// The mapper's files name their datum: PCD header comment, TUM header comment, KITTI sidecar;
// and the datum a GNSS_FIX was computed in is recovered from the fix itself.
#include <GeographicLib/LocalCartesian.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mapping/io/lcm_convert.hpp"
#include "mapping/io/pcd_io.hpp"
#include "mapping/io/trajectory_io.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::mapping::io {
namespace {

const common::Datum kDatum{42.0956123, -88.0340456, 190.25};

std::string text_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(DatumFiles, PcdHeaderNamesTheDatumAndPclStillReadsIt) {
  const test_support::TestDir dir;
  const std::vector<Eigen::Vector3f> pts{{1, 2, 3}, {-4, 5.5f, 6}};
  write_pcd(dir.file("map.pcd"), pts, {}, kDatum);
  const std::string text = text_of(dir.file("map.pcd"));
  EXPECT_EQ(text.rfind("# .PCD", 0), 0u) << "PCL's first line stays first";
  EXPECT_NE(text.find("\n# datum latitude_deg=42.095612300 longitude_deg=-88.034045600 "
                      "height_m=190.2500\n"), std::string::npos);
  const LidarFrame f = read_pcd(dir.file("map.pcd"));
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f.points_m[1], pts[1]);
  const auto d = read_pcd_datum(dir.file("map.pcd"));
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->latitude_deg, kDatum.latitude_deg, 1e-9);
  EXPECT_NEAR(d->height_m, kDatum.height_m, 1e-4);
  write_pcd(dir.file("old.pcd"), pts);  // no datum: not stated
  EXPECT_FALSE(read_pcd_datum(dir.file("old.pcd")));
}

TEST(DatumFiles, TrajectoriesNameTheDatum) {
  const test_support::TestDir dir;
  std::vector<StampedPose> poses(3);
  for (int i = 0; i < 3; ++i) {
    poses[i].stamp_s = i * 0.1;
    poses[i].T.translation() = Eigen::Vector3d(i, 2.0 * i, 0.5);
  }
  write_tum_trajectory(dir.file("t.txt"), poses, kDatum);
  EXPECT_EQ(read_tum_trajectory(dir.file("t.txt")).size(), 3u);  // the comment is skipped
  const auto tum = read_trajectory_datum(dir.file("t.txt"));
  ASSERT_TRUE(tum);
  EXPECT_NEAR(tum->longitude_deg, kDatum.longitude_deg, 1e-9);

  write_kitti_trajectory(dir.file("k.txt"), poses, kDatum);
  // KITTI has no comments: the file holds 12 numbers a line only, the datum sits beside it.
  std::istringstream k(text_of(dir.file("k.txt")));
  std::string line;
  int lines = 0;
  while (std::getline(k, line)) {
    std::istringstream is(line);
    double v = 0;
    int n = 0;
    while (is >> v) ++n;
    EXPECT_EQ(n, 12) << line;
    ++lines;
  }
  EXPECT_EQ(lines, 3);
  const auto kitti = read_trajectory_datum(dir.file("k.txt"));
  ASSERT_TRUE(kitti);
  EXPECT_NEAR(kitti->height_m, kDatum.height_m, 1e-4);

  write_tum_trajectory(dir.file("old.txt"), poses);
  EXPECT_FALSE(read_trajectory_datum(dir.file("old.txt")));
}

// Independent: the fix is made with GeographicLib's LocalCartesian at a known datum.
TEST(DatumOfFix, RecoversTheDatumTheControllerUsed) {
  const GeographicLib::LocalCartesian lc(kDatum.latitude_deg, kDatum.longitude_deg, kDatum.height_m);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(30.0, -40.0, 2.0),
                                   Eigen::Vector3d(-120.5, 133.2, -0.4),
                                   Eigen::Vector3d(0.0, 0.0, 0.0)}) {
    orchard::gnss_fix_t fix{};
    lc.Reverse(p.x(), p.y(), p.z(), fix.latitude_deg, fix.longitude_deg, fix.height_m);
    fix.east_m = p.x();
    fix.north_m = p.y();
    fix.up_m = p.z();
    fix.height_source = orchard::gnss_fix_t::HEIGHT_ELLIPSOIDAL;
    fix.fix_quality = 0;  // no fix: nothing to recover from
    EXPECT_FALSE(datum_of_fix(fix));
    fix.fix_quality = 4;
    const auto d = datum_of_fix(fix);
    ASSERT_TRUE(d) << p.transpose();
    EXPECT_NEAR(d->latitude_deg, kDatum.latitude_deg, 1e-9);   // 0.1 mm
    EXPECT_NEAR(d->longitude_deg, kDatum.longitude_deg, 1e-9);
    EXPECT_NEAR(d->height_m, kDatum.height_m, 1e-3);
    fix.height_source = orchard::gnss_fix_t::HEIGHT_NONE;  // up not tied to the datum height
    EXPECT_FALSE(datum_of_fix(fix));
  }
}

}  // namespace
}  // namespace orchard::mapping::io
