#include "tools/mission/mission_report.hpp"

#include <algorithm>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/grid_map.hpp"
#include "common/image.hpp"
#include "common/map_server_io.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::mission {
namespace {

namespace fs = std::filesystem;

MissionFacts sample_facts(const test_support::TestDir& dir) {
  MissionFacts f;
  f.lcm_url = "udpm://239.255.76.67:7700?ttl=0";
  f.start = {1.5, 2.0, 0.5};
  f.plan.success = true;
  f.plan.path_id = 77;
  f.plan.length_m = 123.45;
  f.plan.lanes_covered = 3;
  f.plan.samples = 2470;
  f.plan.message = "coverage of 3 lanes";
  f.drive.finished = true;
  f.drive.last.state = 3;
  f.drive.last.s_m = 123.0;
  f.drive.last.path_length_m = 123.45;
  f.timing.rate_hz = 50.0;
  f.timing.cycles = 6000;
  f.timing.overruns = 2;
  f.eval_text = "overall 0.0100 0.0500\n";
  f.world_dir = (dir / "world").string();
  f.map_dir = (dir / "map").string();
  return f;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(MissionReport, FiguresOfEveryStageAreInTheText) {
  const test_support::TestDir dir;
  const MissionFacts f = sample_facts(dir);
  fs::create_directories(f.map_dir);
  std::ofstream(f.map_dir + "/summary.json") << R"({"frames": 250, "slam": {"ate_rmse_m": 0.125}})";
  const std::string md = write_report(dir.path().string(), f);
  EXPECT_EQ(read(dir / "report.md"), md);
  EXPECT_NE(md.find("- Drive: FINISHED, controller state FINISHED, s = 123.0 of 123.5 m"),
            std::string::npos) << md;
  EXPECT_NE(md.find("path 77, 123.5 m, 3 lanes, 2470 samples"), std::string::npos) << md;
  EXPECT_NE(md.find("| 50 | 6000 | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("overall 0.0100 0.0500"), std::string::npos);
  // Nested summary entries are flattened into table rows.
  EXPECT_NE(md.find("| frames | 250 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| slam.ate_rmse_m | 0.125000 |"), std::string::npos) << md;
  EXPECT_FALSE(fs::exists(dir / "report.md.tmp"));
}

TEST(MissionReport, MissingOrBadStageOutputsAreReportedNotFatal) {
  const test_support::TestDir dir;
  MissionFacts f = sample_facts(dir);
  f.drive.finished = false;
  f.drive.reason = "fault: gnss stale";
  f.drive.last.state = 5;
  fs::create_directories(f.world_dir);
  std::ofstream(f.world_dir + "/summary.json") << "{not json";
  const std::string md = write_report(dir.path().string(), f);
  EXPECT_NE(md.find("NOT FINISHED (fault: gnss stale), controller state FAULT"), std::string::npos);
  EXPECT_NE(md.find("(no summary: " + f.map_dir + "/summary.json is missing)"), std::string::npos);
  EXPECT_NE(md.find(f.world_dir + "/summary.json is not valid JSON"), std::string::npos) << md;
  EXPECT_NE(md.find("(no map picture: "), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "map.png"));
}

TEST(MissionReport, MapPictureShowsTheGridAndThePlannedPath) {
  const test_support::TestDir dir;
  MissionFacts f = sample_facts(dir);
  fs::create_directories(f.map_dir);
  common::OccupancyGrid g(100, 50, 0.2, 0.0, 0.0, common::OccupancyGrid::kFree);
  g.fill_rect_m(15.0, 0.0, 16.0, 10.0, common::OccupancyGrid::kOccupied);  // a wall at x 15..16
  common::write_map_server(f.map_dir + "/grid.yaml", g);
  f.planned_m = {{2.0, 5.0}, {12.0, 5.0}};
  const std::string md = write_report(dir.path().string(), f);
  ASSERT_NE(md.find("![map](map.png)"), std::string::npos) << md;
  const common::RgbImage img = common::read_png((dir / "map.png").string());
  EXPECT_TRUE(fs::exists(dir / "map.svg"));  // an SVG beside every PNG
  // The map is drawn through Plot (axes, legend, scale bar), so test what the picture must
  // show wherever the layout puts it. On the image row with the most planned-path blue
  // (the path at y = 5 m, x 2..12 m): white free ground right of the path, then the black
  // wall (x 15..16 m) at the distance the geometry gives: gap 3 m for 10 m of path.
  auto is_blue = [](common::Rgb p) { return p.r == 40 && p.g == 90 && p.b == 230; };
  auto is_dark = [](common::Rgb p) { return p.r < 60 && p.g < 60 && p.b < 60; };
  int path_row = -1, most = 0;
  for (int r = 0; r < img.height(); ++r) {
    int n = 0;
    for (int c = 0; c < img.width(); ++c) n += is_blue(img.get(c, r));
    if (n > most) most = n, path_row = r;
  }
  ASSERT_GT(most, 0) << "no planned-path pixels";
  int blue_min = img.width(), blue_max = -1;
  for (int c = 0; c < img.width(); ++c) {
    if (is_blue(img.get(c, path_row))) blue_min = std::min(blue_min, c), blue_max = std::max(blue_max, c);
  }
  int wall = -1, white = 0;
  for (int c = blue_max + 1; c < img.width() && wall < 0; ++c) {
    const common::Rgb p = img.get(c, path_row);
    if (is_dark(p)) wall = c;
    white += (p.r == 255 && p.g == 255 && p.b == 255);
  }
  ASSERT_GT(wall, 0) << "no wall right of the path";
  EXPECT_GT(white, 0) << "free ground between the path and the wall is white";
  const double ratio = static_cast<double>(wall - blue_max) / (blue_max - blue_min);
  EXPECT_GT(ratio, 0.2) << "gap/path " << ratio << " (geometry: 0.3, less the line's width)";
  EXPECT_LT(ratio, 0.4) << "gap/path " << ratio;
}

TEST(MissionReport, UnwritableFolderNamesTheFile) {
  const test_support::TestDir dir;
  const MissionFacts f = sample_facts(dir);
  const std::string out = (dir / "absent").string();
  try {
    write_report(out, f);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(out + "/report.md"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace orchard::mission
