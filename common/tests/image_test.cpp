#include "common/image.hpp"
#include "tests/support/error_of.hpp"
#include "tests/support/test_dir.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace orchard::common {
namespace {

TEST(Image, PngRoundTripKeepsEveryPixel) {
  const test_support::TestDir test_dir;
  RgbImage img(37, 21);
  img.draw_line(0, 0, 36, 20, {255, 0, 0});
  img.fill_circle(10, 10, 3, {0, 0, 255});
  img.draw_text(2, 2, "Ab1", {0, 128, 0});
  const std::string path = test_dir.file("image_test.png");
  write_png(path, img);
  const RgbImage back = read_png(path);
  ASSERT_EQ(back.width(), 37);
  ASSERT_EQ(back.height(), 21);
  EXPECT_EQ(back.data(), img.data());
  EXPECT_EQ(back.get(36, 20).r, 255);  // line reaches its end point
  EXPECT_EQ(back.get(10, 10).b, 255);
  std::remove(path.c_str());
}

TEST(Image, UnwritableAndCorruptFilesGiveErrorsNamingThePath) {
  const test_support::TestDir test_dir;
  RgbImage img(2, 2);
  EXPECT_THROW(write_png("/nonexistent/dir/x.png", img), std::runtime_error);
  const std::string path = test_dir.file("corrupt.png");
  { std::ofstream(path) << "not a png"; }
  const std::string what = test_support::error_of<std::runtime_error>([&] { read_png(path); });
  EXPECT_NE(what.find(path), std::string::npos) << what;
  std::remove(path.c_str());
}

}  // namespace
}  // namespace orchard::common
