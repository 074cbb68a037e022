#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "mapping/io/kitti_source.hpp"
#include "mapping/io/pcd_io.hpp"
#include "mapping/io/trajectory_io.hpp"
#include "tests/support/error_of.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::mapping::io {
namespace {

namespace fs = std::filesystem;
using test_support::error_of;

fs::path fresh_dir(const test_support::TestDir& dir, const std::string& name) {
  const fs::path d = dir / name;
  fs::create_directories(d);
  return d;
}

void write_bin(const fs::path& p, const std::vector<float>& v) {
  std::ofstream out(p, std::ios::binary);
  out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * 4));
}

// A KITTI-layout sequence `name` with velodyne/ and the per-point folder `per_point` (point_times
// or point_info), whose first frame holds two points: (1, 2, 3) reflectance 0.5 and (4, 5, 6)
// reflectance 0.25.
fs::path two_point_sequence(const test_support::TestDir& dir, const std::string& name,
                            const std::string& per_point) {
  const fs::path d = fresh_dir(dir, name);
  fs::create_directories(d / "velodyne");
  fs::create_directories(d / per_point);
  write_bin(d / "velodyne/000000.bin", {1, 2, 3, 0.5f, 4, 5, 6, 0.25f});
  return d;
}

TEST(Kitti, RealSequence00FramesReadWhole) {
  const std::string dir = std::string(ORCHARD_TEST_DATA_DIR) + "/lidar/kitti00";
  if (!fs::exists(dir + "/000000.bin")) GTEST_SKIP() << "KITTI frames not found in " << dir;
  KittiSource src(dir);
  EXPECT_EQ(src.frame_count(), 6u);
  int n = 0;
  while (auto f = src.next()) {
    const auto bytes = fs::file_size(dir + "/00000" + std::to_string(n) + ".bin");
    EXPECT_EQ(f->size() * 16, bytes);
    EXPECT_EQ(f->utime_us, n * 100000);  // no times.txt: 10 Hz
    // HDL-64E on a car: nearly all returns within 120 m, reflectance in [0, 1].
    std::size_t far = 0;
    for (std::size_t i = 0; i < f->size(); ++i) {
      far += f->points_m[i].norm() > 120.0f;
      ASSERT_GE(f->intensity[i], 0.0f);
      ASSERT_LE(f->intensity[i], 1.0f);
    }
    EXPECT_LT(far, f->size() / 100);
    ++n;
  }
  EXPECT_EQ(n, 6);
  EXPECT_DOUBLE_EQ(src.progress(), 1.0);
}

TEST(Kitti, BadFramesAreSkippedAndCounted) {
  const test_support::TestDir test_dir;
  const fs::path d = two_point_sequence(test_dir, "kitti_bad", "point_times");
  write_bin(d / "point_times/000000.bin", {0.0f, 0.05f});
  write_bin(d / "velodyne/000001.bin", {});                       // empty scan
  write_bin(d / "velodyne/000002.bin", {1, 2, 3});                // truncated point
  write_bin(d / "velodyne/000003.bin", {std::numeric_limits<float>::quiet_NaN(), 0, 0, 0});
  std::ofstream(d / "times.txt") << "0.0\n0.1\n0.2\n0.3\n";
  std::ofstream(d / "poses.txt") << "1 0 0 5 0 1 0 6 0 0 1 7\n";
  KittiSource src(d.string());
  auto f0 = src.next();
  ASSERT_TRUE(f0);
  EXPECT_EQ(f0->size(), 2u);
  EXPECT_FLOAT_EQ(f0->time_offset_s[1], 0.05f);
  ASSERT_TRUE(f0->T_map_sensor);
  EXPECT_DOUBLE_EQ(f0->T_map_sensor->translation().y(), 6.0);
  auto f3 = src.next();  // the NaN point is kept for sanitize(); the frame is delivered
  ASSERT_TRUE(f3);
  EXPECT_EQ(f3->index, 3);
  EXPECT_EQ(f3->utime_us, 300000);
  EXPECT_FALSE(src.next());
  EXPECT_EQ(src.stats().frames, 2);
  EXPECT_EQ(src.stats().skipped.at("empty_scan"), 1);
  EXPECT_EQ(src.stats().skipped.at("unreadable_frame"), 1);
  const auto w = src.take_warnings();
  ASSERT_FALSE(w.empty());
  fs::remove_all(d);
}

TEST(Kitti, VineyardPointInfoAndSequenceYaml) {
  const test_support::TestDir test_dir;
  const fs::path d = two_point_sequence(test_dir, "kitti_vineyard", "point_info");
  {
    std::ofstream out(d / "point_info/000000.bin", std::ios::binary);
    const float t[2] = {0.001f, 0.05f};
    const std::uint16_t ring[2] = {3, 63}, col[2] = {10, 1023};
    for (int i = 0; i < 2; ++i) {
      char rec[12] = {};
      std::memcpy(rec, &t[i], 4);
      std::memcpy(rec + 4, &ring[i], 2);
      std::memcpy(rec + 6, &col[i], 2);
      rec[8] = 5;  // material
      out.write(rec, 12);
    }
  }
  write_bin(d / "velodyne/000001.bin", {1, 2, 3, 0.5f});
  write_bin(d / "point_info/000001.bin", {0.0f});  // 4 bytes for 1 point: ignored with a warning
  std::ofstream(d / "sequence.yaml")
      << "sensor: os1-64\nmetadata: /x/meta.json\nrows: 64\ncols: 1024\nsweep_period_s: 0.1\n"
         "T_base_sensor: [1, 0, 0, 0.2, 0, 1, 0, 0, 0, 0, 1, 1.1]\nvelodyne: text\n";
  KittiSource src(d.string());
  EXPECT_EQ(src.sequence().metadata_path, "/x/meta.json");
  ASSERT_TRUE(src.sequence().T_base_sensor);
  EXPECT_DOUBLE_EQ(src.sequence().T_base_sensor->translation().z(), 1.1);
  auto f = src.next();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->rows, 64);
  EXPECT_EQ(f->cols, 1024);
  EXPECT_EQ(f->ring, (std::vector<std::int16_t>{3, 63}));
  EXPECT_EQ(f->col, (std::vector<std::int32_t>{10, 1023}));
  EXPECT_FLOAT_EQ(f->time_offset_s[1], 0.05f);
  auto g = src.next();
  ASSERT_TRUE(g);
  EXPECT_TRUE(g->ring.empty());
  EXPECT_FALSE(src.take_warnings().empty());
  fs::remove_all(d);
}

TEST(Kitti, MalformedTimesNameTheLine) {
  const test_support::TestDir test_dir;
  const fs::path d = fresh_dir(test_dir, "kitti_times");
  write_bin(d / "000000.bin", {1, 2, 3, 0});
  std::ofstream(d / "times.txt") << "0.0\nabc\n";
  const std::string m = error_of<std::runtime_error>([&] { KittiSource src(d.string()); });
  EXPECT_NE(m.find("times.txt:2"), std::string::npos) << m;
  EXPECT_THROW(KittiSource(fresh_dir(test_dir, "kitti_empty").string()), std::runtime_error);
  fs::remove_all(d);
}

TEST(Pcd, WriteThenReadRoundTripsAndFolderSourceSkipsJunk) {
  const test_support::TestDir test_dir;
  const fs::path d = fresh_dir(test_dir, "pcd");
  const std::vector<Eigen::Vector3f> pts{{1, 2, 3}, {-4, 5.5f, 6}, {0, 0, 0.25f}};
  write_pcd((d / "a.pcd").string(), pts, {10, 20, 30});
  std::ofstream(d / "b.pcd") << "not a pcd\n";
  std::ofstream(d / "b2.pcd") << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                                 "COUNT 1 1 1\nWIDTH 1000\nHEIGHT 1\nPOINTS 1000\nDATA binary\n1234";
  std::ofstream(d / "b3.pcd") << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                                 "COUNT 1 1 1\nWIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA ascii\n";
  write_pcd((d / "c.pcd").string(), pts);
  EXPECT_FALSE(fs::exists(d / "a.pcd.tmp"));
  PcdSource src(d.string());
  auto a = src.next();
  ASSERT_TRUE(a);
  ASSERT_EQ(a->size(), 3u);
  EXPECT_EQ(a->points_m[1], pts[1]);
  EXPECT_FLOAT_EQ(a->intensity[2], 30.0f);
  auto c = src.next();
  ASSERT_TRUE(c);
  EXPECT_EQ(c->index, 4);  // a, b, b2, b3, c
  EXPECT_FALSE(src.next());
  EXPECT_EQ(src.stats().skipped.at("unreadable_frame"), 2);
  EXPECT_EQ(src.stats().skipped.at("empty_scan"), 1);
  fs::remove_all(d);
}

// Found by tests/fuzz/fuzz_pcd: fields of SIZE 0 made PCL's conversion read past its buffer.
TEST(Pcd, AnInconsistentLayoutIsAnErrorNotAnOverflow) {
  const fs::path d = fs::temp_directory_path() / ("orchard_pcd_layout_" + std::to_string(::getpid()));
  fs::create_directories(d);
  std::ofstream(d / "size0.pcd") << "VERSION 0.7\nFIELDS x y z intensity\nSIZE 4 0 0 0\n"
                                    "TYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\n"
                                    "DATA ascii\n1 2 3 0.5\n4 5 6 0.1\n-1 0 0.2 1\n";
  const std::string m = error_of<std::runtime_error>([&] { (void)read_pcd((d / "size0.pcd").string()); });
  EXPECT_NE(m.find("size0.pcd"), std::string::npos) << m;
  fs::remove_all(d);
}

TEST(Trajectory, KittiAndTumFormats) {
  const test_support::TestDir test_dir;
  const fs::path d = fresh_dir(test_dir, "traj");
  StampedPose p;
  p.stamp_s = 12.5;
  p.T = Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  write_kitti_trajectory((d / "k.txt").string(), {p, p});
  write_tum_trajectory((d / "t.txt").string(), {p});
  std::ifstream k(d / "k.txt");
  std::vector<double> row(12);
  for (double& v : row) k >> v;
  EXPECT_NEAR(row[0], std::cos(0.3), 1e-8);
  EXPECT_NEAR(row[1], -std::sin(0.3), 1e-8);
  EXPECT_NEAR(row[3], 1.0, 1e-8);
  EXPECT_NEAR(row[11], 3.0, 1e-8);
  const auto back = read_tum_trajectory((d / "t.txt").string());
  ASSERT_EQ(back.size(), 1u);
  EXPECT_NEAR(back[0].stamp_s, 12.5, 1e-6);
  EXPECT_TRUE(back[0].T.isApprox(p.T, 1e-6));
  const auto kitti = read_kitti_poses((d / "k.txt").string());
  ASSERT_EQ(kitti.size(), 2u);
  EXPECT_TRUE(kitti[1].isApprox(p.T, 1e-6));
  fs::remove_all(d);
}

// The one reader of the number files (poses, trajectories, times): blank lines and '#'
// comments are skipped, extra numbers ignored, a short line named by file and line.
TEST(Trajectory, NumberRowsSkipCommentsAndNameTheBadLine) {
  const test_support::TestDir test_dir;
  const std::string path = test_dir.file("rows.txt");
  std::ofstream(path) << "# header\n1 2\n\n   \t\n  # indented comment\n3 4 5\n";
  const auto rows = read_number_rows(path, 2, "two numbers");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], (std::vector<double>{1, 2}));
  EXPECT_EQ(rows[1], (std::vector<double>{3, 4}));
  for (const char* bad : {"1 2\n3\n", "1 2\n3 x\n"}) {
    std::ofstream(path) << bad;
    const std::string m = error_of<std::runtime_error>([&] { (void)read_number_rows(path, 2, "two numbers"); });
    EXPECT_NE(m.find("rows.txt:2: expected two numbers"), std::string::npos) << bad << m;
  }
  EXPECT_THROW((void)read_number_rows(test_dir.file("none.txt"), 1, "a number"), std::runtime_error);
}

}  // namespace
}  // namespace orchard::mapping::io
