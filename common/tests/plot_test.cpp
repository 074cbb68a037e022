#include "common/plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace orchard::common;

namespace {

bool close_to(Rgb a, Rgb b, int tol = 8) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

/// XML well-formedness: every tag closed in order, one root element named `root`.
bool well_formed_xml(const std::string& s, const std::string& root, std::string& why) {
  std::vector<std::string> stack;
  std::size_t pos = 0, roots = 0;
  while ((pos = s.find('<', pos)) != std::string::npos) {
    const std::size_t end = s.find('>', pos);
    if (end == std::string::npos) return why = "unterminated tag", false;
    std::string tag = s.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      const std::string name = tag.substr(1, tag.find_first_of(" \t\n") - 1);
      if (stack.empty() || stack.back() != name) return why = "mismatched </" + name + ">", false;
      stack.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (stack.empty()) {
      ++roots;
      if (name != root) return why = "root is <" + name + ">", false;
    }
    if (tag.back() != '/') stack.push_back(name);
  }
  if (!stack.empty()) return why = "<" + stack.back() + "> not closed", false;
  if (roots != 1) return why = "not one root", false;
  return true;
}

}  // namespace

TEST(NiceTicks, StepsOfOneTwoFive) {
  const auto t = nice_ticks(0.0, 1.0, 5);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_DOUBLE_EQ(t[1], 0.2);
  const auto u = nice_ticks(-0.013, 0.047, 6);
  EXPECT_NEAR(u[1] - u[0], 0.01, 1e-12);
  EXPECT_LE(-0.013, u.front());
  EXPECT_GE(0.047, u.back());
  EXPECT_TRUE(nice_ticks(1.0, 1.0).empty());
}

TEST(Plot, DrawsSeriesInsideTheFrameAtTheRightPlace) {
  PlotConfig c;
  c.width_px = 400;
  c.height_px = 300;
  c.x_min = c.y_min = 0.0;  // both axes 0..10
  c.x_max = c.y_max = 10.0;
  c.title = "t";
  c.x_label = "x [m]";
  c.y_label = "y [m]";
  Plot p(c);
  const Rgb red{255, 0, 0}, blue{0, 0, 255};
  p.add_scatter({5.0}, {5.0}, red, "", 4);
  p.add_line({0.0, 10.0}, {2.0, 2.0}, blue, "low", 4);
  const RgbImage img = p.render();
  ASSERT_EQ(img.width(), 400);
  ASSERT_EQ(img.height(), 300);
  const PlotFrame f = p.frame();
  EXPECT_GT(f.left_px, 20.0);  // room for tick labels and the y label
  EXPECT_LT(f.left_px + f.width_px, 400.0);
  // (5, 5) is red; the line at y = 2 is blue at x = 3; the frame corner is dark.
  EXPECT_TRUE(close_to(img.get(static_cast<int>(f.col(5.0)), static_cast<int>(f.row(5.0))), red));
  EXPECT_TRUE(close_to(img.get(static_cast<int>(f.col(3.0)), static_cast<int>(f.row(2.0))), blue));
  const Rgb corner = img.get(static_cast<int>(f.left_px), static_cast<int>(f.top_px + f.height_px));
  EXPECT_LT(corner.r + corner.g + corner.b, 3 * 90);
  // Nothing red or blue outside the data area (clipped), except the legend's sample line.
  for (int col = 0; col < static_cast<int>(f.left_px) - 2; ++col) {
    for (int row = 0; row < img.height(); ++row) {
      const Rgb px = img.get(col, row);
      ASSERT_FALSE(close_to(px, red, 40) || close_to(px, blue, 40)) << col << "," << row;
    }
  }
  // Text was drawn (tick labels under the axis): dark pixels below the frame.
  int dark = 0;
  for (int row = static_cast<int>(f.top_px + f.height_px) + 8; row < img.height(); ++row) {
    for (int col = 0; col < img.width(); ++col) dark += img.get(col, row).r < 100;
  }
  EXPECT_GT(dark, 50);
}

TEST(Plot, EqualAspectAndErrors) {
  PlotConfig c;
  c.equal_aspect = true;
  Plot p(c);
  EXPECT_THROW(p.render(), std::invalid_argument);
  p.add_line({0.0, 1.0}, {0.0, 1.0}, {0, 0, 0});
  const PlotFrame f = p.frame();
  EXPECT_NEAR((f.x_hi - f.x_lo) / f.width_px, (f.y_hi - f.y_lo) / f.height_px, 1e-12);
  EXPECT_THROW(p.add_line({0.0}, {0.0, 1.0}, {0, 0, 0}), std::invalid_argument);
  PlotConfig tiny;
  tiny.width_px = 10;
  EXPECT_THROW(Plot{tiny}, std::invalid_argument);
}

TEST(Plot, MapWithGridScaleBarAndNorthArrowSavesPngAndSvg) {
  OccupancyGrid g(40, 20, 0.5, 10.0, -5.0, OccupancyGrid::kFree);
  g.fill_rect_m(15.0, -5.0, 16.0, 5.0, OccupancyGrid::kOccupied);  // a wall at x 15..16
  PlotConfig c;
  c.width_px = 800;
  c.height_px = 500;
  c.title = "map";
  c.equal_aspect = true;
  c.map_decorations = true;
  c.caption = {"datum 48.0 N 11.0 E (WGS84)", "grid 0.50 m/cell"};
  c.x_label = "east [m]";
  c.y_label = "north [m]";
  Plot p(c);
  p.add_grid(g);
  p.add_line({20.0, 28.0}, {0.0, 0.0}, {230, 40, 40}, "driven", 4);
  const PlotFrame f = p.frame();
  const RgbImage img = p.render();
  // The occupied wall is near black, free space white, the line red.
  const Rgb wall = img.get(static_cast<int>(f.col(15.5)), static_cast<int>(f.row(2.0)));
  EXPECT_LT(wall.r, 60);
  const Rgb free = img.get(static_cast<int>(f.col(24.0)), static_cast<int>(f.row(3.0)));
  EXPECT_GT(free.r, 240);
  EXPECT_TRUE(close_to(img.get(static_cast<int>(f.col(24.0)), static_cast<int>(f.row(0.0))),
                       {230, 40, 40}));

  const auto dir = std::filesystem::temp_directory_path() /
                   ("orchard_plot_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string png = (dir / "map.png").string();
  const std::string svg = p.save(png);
  EXPECT_EQ(svg, (dir / "map.svg").string());
  const RgbImage back = read_png(png);
  EXPECT_EQ(back.width(), 800);
  EXPECT_EQ(back.height(), 500);
  EXPECT_TRUE(close_to(back.get(static_cast<int>(f.col(24.0)), static_cast<int>(f.row(0.0))),
                       {230, 40, 40}));
  std::ifstream in(svg);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string why;
  EXPECT_TRUE(well_formed_xml(ss.str(), "svg", why)) << why;
  EXPECT_NE(ss.str().find("width=\"800"), std::string::npos);
  std::size_t files = 0;  // exactly the PNG and the SVG: no temporary left behind
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 2u);
  std::filesystem::remove_all(dir);
}

TEST(Plot, HeatMapCellsTakeTheColourOfTheirValue) {
  PlotConfig c;
  c.width_px = 600;
  c.height_px = 400;
  c.x_ticks = {{0.0, "a"}, {1.0, "b"}};
  c.y_ticks = {{0.0, "low"}, {1.0, "high"}};
  Plot p(c);
  const double nan = std::nan("");
  p.add_cells({0, 1, 0, 1}, {0, 0, 1, 1}, {1.0, 2.0, 3.0, nan}, 1.0, 1.0, "J [m]");
  const PlotFrame f = p.frame();
  const RgbImage img = p.render();
  // Sample near a cell's corner (away from its printed value).
  auto at = [&](double x, double y) {
    return img.get(static_cast<int>(f.col(x - 0.4)), static_cast<int>(f.row(y + 0.4)));
  };
  EXPECT_TRUE(close_to(at(0, 0), {68, 1, 84}, 3));     // lowest: dark end of the colour map
  EXPECT_TRUE(close_to(at(0, 1), {253, 231, 37}, 3));  // highest: bright end
  EXPECT_TRUE(close_to(at(1, 1), {200, 200, 200}, 3)); // NaN: grey
  EXPECT_THROW(p.add_cells({0}, {0, 1}, {1}, 1, 1, ""), std::invalid_argument);
}
