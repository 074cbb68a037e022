#include "common/path_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "tests/support/error_of.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::common {
namespace {

namespace fs = std::filesystem;
using test_support::error_of;

/// A row along y = 0, a half circle of radius 2 m (the headland turn) and a transit back: the
/// three kinds and a curvature other than zero.
Path three_kinds() {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= 40; ++i) pts.emplace_back(0.1 * i, 0.0);
  for (int i = 1; i <= 60; ++i) {
    const double a = -M_PI / 2 + M_PI * i / 60.0;
    pts.emplace_back(4.0 + 2.0 * std::cos(a), 2.0 + 2.0 * std::sin(a));
  }
  for (int i = 1; i <= 40; ++i) pts.emplace_back(4.0 - 0.1 * i, 4.0);
  Path p = Path::from_points(pts, 1.2);
  for (std::size_t i = 41; i <= 100; ++i) p.mutable_samples()[i].kind = SegmentKind::kHeadlandTurn;
  for (std::size_t i = 101; i < p.size(); ++i) p.mutable_samples()[i].kind = SegmentKind::kTransit;
  return p;
}

void write_text(const fs::path& f, const std::string& text) { std::ofstream(f) << text; }

TEST(PathCsv, RoundTripKeepsEverySampleAndKind) {
  const test_support::TestDir dir;
  const std::string f = (dir.path() / "path.csv").string();
  const Path p = three_kinds();
  ASSERT_GT(std::abs(p[70].curvature_radpm), 0.3);  // the turn has a curvature to carry
  write_path_csv(f, p);
  EXPECT_FALSE(fs::exists(f + ".tmp"));
  std::ifstream in(f);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "s_m,x_m,y_m,yaw_rad,curvature_radpm,speed_mps,segment");
  const Path back = read_path_csv(f);
  ASSERT_EQ(back.size(), p.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_NEAR(back[i].s_m, p[i].s_m, 1e-7);
    EXPECT_NEAR(back[i].x_m, p[i].x_m, 1e-7);
    EXPECT_NEAR(back[i].y_m, p[i].y_m, 1e-7);
    EXPECT_NEAR(back[i].yaw_rad, p[i].yaw_rad, 1e-7);
    EXPECT_NEAR(back[i].curvature_radpm, p[i].curvature_radpm, 1e-7);
    EXPECT_NEAR(back[i].speed_mps, p[i].speed_mps, 1e-7);
    EXPECT_EQ(back[i].kind, p[i].kind) << i;
  }
}

TEST(PathCsv, ReadsTheShortHeaderColumnsInAnyOrderAndKindNumbers) {
  const test_support::TestDir dir;
  const fs::path f = dir.path() / "short.csv";
  write_text(f, "# a comment\nsegment,v,kappa,yaw,y,x,s\nrow,0.2,0,1.57,7.2,7.5,0\n\n"
                "1,0.3,0.5,1.57,7.25,7.5,0.05\n");
  const Path r = read_path_csv(f.string());
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r[1].x_m, 7.5);
  EXPECT_DOUBLE_EQ(r[1].y_m, 7.25);
  EXPECT_DOUBLE_EQ(r[1].curvature_radpm, 0.5);
  EXPECT_DOUBLE_EQ(r[1].speed_mps, 0.3);
  EXPECT_DOUBLE_EQ(r[1].s_m, 0.05);
  EXPECT_EQ(r[0].kind, SegmentKind::kRow);
  EXPECT_EQ(r[1].kind, SegmentKind::kHeadlandTurn);
}

TEST(PathCsv, ErrorsNameTheFileLineAndColumn) {
  const test_support::TestDir dir;
  const fs::path f = dir.path() / "bad.csv";
  const auto error = [&](const std::string& text) {
    write_text(f, text);
    return error_of<std::runtime_error>([&] { read_path_csv(f.string()); });
  };
  const std::string units = "s_m,x_m,y_m,yaw_rad,curvature_radpm,speed_mps,segment\n";
  std::string what = error(units + "0,0,0,0,0,1,row\n0.05,0,0,0,0,1,flying\n");
  EXPECT_NE(what.find(f.string() + ":3: column 'segment': 'flying'"), std::string::npos) << what;
  what = error("s,x,y,yaw,kappa,v,segment\n0,0,0,0,0,1,row\n0.1,0.1,zz,0,0,1,row\n");
  EXPECT_NE(what.find(":3: column 'y': 'zz' is not a number"), std::string::npos) << what;
  what = error("s_m,x_m,yaw_rad,curvature_radpm,speed_mps,segment\n0,0,0,0,1,row\n");
  EXPECT_NE(what.find(":1: header lacks column 'y_m'"), std::string::npos) << what;
  what = error(units + "0,0,0,0,0,1,row\n");
  EXPECT_NE(what.find("fewer than 2 samples"), std::string::npos) << what;
  what = error(units + "0,0,0,0,0,1,row\n0.05,9,0,0,0,1,row\n");  // validate_path: a 9 m jump
  EXPECT_NE(what.find("jump"), std::string::npos) << what;
  EXPECT_NE(error_of<std::runtime_error>([&] { read_path_csv((dir.path() / "none.csv").string()); })
                .find("none.csv: cannot open"),
            std::string::npos);
}

TEST(PathCsv, UnwritableTargetThrowsAndLeavesNothing) {
  const test_support::TestDir dir;
  EXPECT_THROW(write_path_csv((dir.path() / "missing_dir" / "p.csv").string(), three_kinds()),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(dir.path() / "missing_dir"));
}

}  // namespace
}  // namespace orchard::common
