#pragma once
/// A small RGB raster for maps and plots, written as PNG (libpng).

#include <cstdint>
#include <string>
#include <vector>

namespace orchard::common {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

class RgbImage {
 public:
  RgbImage(int width, int height, Rgb fill = {255, 255, 255});
  int width() const { return width_; }
  int height() const { return height_; }
  /// Pixel (col, row), row 0 at the top; out-of-range writes are ignored.
  void set(int col, int row, Rgb c);
  Rgb get(int col, int row) const;
  /// Line with a square pen of `thickness` pixels (Bresenham).
  void draw_line(int c0, int r0, int c1, int r1, Rgb c, int thickness = 1);
  void fill_rect(int c0, int r0, int c1, int r1, Rgb c);
  void fill_circle(int cc, int rc, int radius, Rgb c);
  /// Text in a built-in 5x7 font (printable ASCII), `scale` pixels per font pixel.
  void draw_text(int col, int row, const std::string& text, Rgb c, int scale = 1);
  const std::vector<uint8_t>& data() const { return data_; }

 private:
  int width_, height_;
  std::vector<uint8_t> data_;
};

/// Writes an RGB image as PNG via a temporary file renamed into place (never a partial
/// file). Throws std::runtime_error naming the path on failure.
void write_png(const std::string& path, const RgbImage& image);

/// Reads an 8-bit RGB/RGBA/grey PNG; throws std::runtime_error naming the path.
RgbImage read_png(const std::string& path);

}  // namespace orchard::common
