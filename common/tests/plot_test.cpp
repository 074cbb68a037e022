#include "common/plot.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace orchard::common;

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
  c.x_min = 0.0;
  c.x_max = 10.0;
  c.y_min = 0.0;
  c.y_max = 10.0;
  c.title = "t";
  Plot p(c);
  const Rgb red{255, 0, 0};
  p.add_scatter({5.0}, {5.0}, red, "", 3);
  p.add_line({0.0, 10.0}, {10.0, 10.0}, {0, 0, 255}, "top", 1);
  const RgbImage img = p.render();
  // Plot area: columns 80..380, rows 40..250; (5, 5) maps to its centre.
  const Rgb centre = img.get(80 + 150, 40 + 105);
  EXPECT_EQ(centre.r, 255);
  EXPECT_EQ(centre.g, 0);
  // The frame is black at the corners of the plot area.
  EXPECT_EQ(img.get(80, 250).r, 0);
  EXPECT_EQ(img.get(380, 40).g, 0);
  // Nothing red in the margins.
  for (int col = 0; col < 75; ++col) {
    for (int row = 0; row < img.height(); ++row) {
      const Rgb px = img.get(col, row);
      ASSERT_FALSE(px.r == 255 && px.g == 0 && px.b == 0) << col << "," << row;
    }
  }
}

TEST(Plot, EqualAspectAndErrors) {
  PlotConfig c;
  c.equal_aspect = true;
  Plot p(c);
  EXPECT_THROW(p.render(), std::invalid_argument);
  p.add_line({0.0, 1.0}, {0.0, 1.0}, {0, 0, 0});
  EXPECT_NO_THROW(p.render());
  EXPECT_THROW(p.add_line({0.0}, {0.0, 1.0}, {0, 0, 0}), std::invalid_argument);
}
