#include "common/map_server_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/config.hpp"
#include "common/image.hpp"

namespace orchard::common {
namespace {

namespace fs = std::filesystem;

struct GreyImage {
  int width = 0, height = 0, maxval = 255;
  std::vector<int> pixels;  // row-major, row 0 at the top
};

/// Sequential PGM header/body reader that knows its byte offset and line for errors.
class PgmScanner {
 public:
  PgmScanner(const std::string& path, std::string bytes) : path_(path), bytes_(std::move(bytes)) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw MapIoError(path_ + ": byte " + std::to_string(pos_) + " (line " +
                     std::to_string(line_) + "): " + what);
  }
  void skip_space_and_comments() {
    while (pos_ < bytes_.size()) {
      const char c = bytes_[pos_];
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        if (c == '\n') ++line_;
        ++pos_;
      } else {
        return;
      }
    }
  }
  long read_number(const char* what, long max) {
    skip_space_and_comments();
    if (pos_ >= bytes_.size()) fail(std::string("file ends before ") + what);
    long v = 0;
    std::size_t digits = 0;
    while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
      v = v * 10 + (bytes_[pos_] - '0');
      if (v > max) fail(std::string(what) + " is larger than " + std::to_string(max));
      ++pos_;
      ++digits;
    }
    if (digits == 0) fail(std::string("expected ") + what + ", found '" + bytes_[pos_] + "'");
    return v;
  }
  std::string magic() {
    if (bytes_.size() < 2) fail("file too short for a PGM header");
    pos_ = 2;
    return bytes_.substr(0, 2);
  }
  /// After maxval, a single whitespace byte separates header and binary data.
  void end_binary_header() {
    if (pos_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
      fail("expected one whitespace byte after maxval");
    }
    ++pos_;
  }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  unsigned char byte() { return static_cast<unsigned char>(bytes_[pos_++]); }
  std::size_t pos() const { return pos_; }

 private:
  std::string path_;
  std::string bytes_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapIoError(path + ": cannot open image file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

GreyImage read_pgm(const std::string& path) {
  PgmScanner sc(path, slurp(path));
  const std::string magic = sc.magic();
  if (magic != "P5" && magic != "P2") sc.fail("not a PGM file (magic '" + magic + "', expected P5 or P2)");
  GreyImage img;
  img.width = static_cast<int>(sc.read_number("width", 1 << 16));
  img.height = static_cast<int>(sc.read_number("height", 1 << 16));
  img.maxval = static_cast<int>(sc.read_number("maxval", 65535));
  if (img.width <= 0 || img.height <= 0) sc.fail("width and height must be positive");
  if (img.maxval <= 0) sc.fail("maxval must be positive");
  const std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  // The header is outside input: check that the file can hold the pixels it claims before
  // allocating them (a 30000x30000 header on a few bytes would otherwise take 3.6 GB).
  if (magic == "P5") sc.end_binary_header();
  const std::size_t bpp = img.maxval > 255 ? 2 : 1;
  const std::size_t min_bytes = magic == "P5" ? n * bpp : 2 * n - 1;  // P2: digit + separator
  if (sc.remaining() < min_bytes) {
    sc.fail("truncated pixel data: " + std::to_string(sc.remaining()) + " bytes for the " +
            std::to_string(img.width) + "x" + std::to_string(img.height) + " pixels the header " +
            "claims (at least " + std::to_string(min_bytes) + " bytes)");
  }
  img.pixels.resize(n);
  if (magic == "P5") {
    for (std::size_t i = 0; i < n; ++i) {
      int v = sc.byte();
      if (bpp == 2) v = (v << 8) | sc.byte();
      img.pixels[i] = v;
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      img.pixels[i] = static_cast<int>(sc.read_number("pixel value", img.maxval));
    }
  }
  for (int v : img.pixels) {
    if (v > img.maxval) sc.fail("pixel value " + std::to_string(v) + " exceeds maxval");
  }
  return img;
}

GreyImage read_png_grey(const std::string& path) {
  RgbImage rgb(1, 1);
  try {
    rgb = read_png(path);
  } catch (const std::exception& e) {
    throw MapIoError(e.what());
  }
  GreyImage img;
  img.width = rgb.width();
  img.height = rgb.height();
  img.pixels.resize(static_cast<std::size_t>(img.width) * img.height);
  for (int r = 0; r < img.height; ++r) {
    for (int c = 0; c < img.width; ++c) {
      const Rgb p = rgb.get(c, r);
      img.pixels[static_cast<std::size_t>(r) * img.width + c] = (p.r + p.g + p.b) / 3;
    }
  }
  return img;
}

MapMode parse_mode(const ConfigReader& cfg) {
  std::string mode = "trinary";
  cfg.read("mode", mode);
  if (mode == "trinary") return MapMode::kTrinary;
  if (mode == "scale") return MapMode::kScale;
  if (mode == "raw") return MapMode::kRaw;
  cfg.fail("mode", "expected trinary, scale or raw, got '" + mode + "'");
}

int8_t pixel_to_occupancy(int v, int maxval, const MapServerMeta& m) {
  if (m.mode == MapMode::kRaw) return static_cast<int8_t>(v <= 100 ? v : -1);
  const double frac = static_cast<double>(v) / maxval;
  const double p = m.negate ? frac : 1.0 - frac;  // map_server: occupancy probability
  if (p > m.occupied_thresh) return OccupancyGrid::kOccupied;
  if (p < m.free_thresh) return OccupancyGrid::kFree;
  if (m.mode == MapMode::kTrinary) return OccupancyGrid::kUnknown;
  const double scaled = 99.0 * (p - m.free_thresh) / (m.occupied_thresh - m.free_thresh);
  return static_cast<int8_t>(std::clamp(static_cast<int>(std::lround(scaled)), 1, 99));
}

void write_file_atomic(const fs::path& target, const std::string& bytes) {
  try {
    write_file_atomically(target.string(), bytes);
  } catch (const std::runtime_error& e) {
    throw MapIoError(e.what());
  }
}

int occupancy_to_pixel(int8_t v, const MapWriteOptions& o) {
  if (v < 0) return 205;
  if (o.mode == MapMode::kRaw) return v;
  if (o.mode == MapMode::kScale) {
    if (v == 0) return 254;
    if (v >= 100) return 0;
    const double p = o.free_thresh + (o.occupied_thresh - o.free_thresh) * v / 99.0;
    return std::clamp(static_cast<int>(std::lround(255.0 * (1.0 - p))), 1, 253);
  }
  const double p = v / 100.0;
  if (p > o.occupied_thresh) return 0;
  if (p < o.free_thresh) return 254;
  return 205;
}

}  // namespace

MapServerMeta read_map_server_meta(const std::string& yaml_path) {
  const ConfigReader cfg = ConfigReader::from_file(yaml_path);
  MapServerMeta m;
  m.image = cfg.require<std::string>("image");
  m.resolution_m = cfg.require<double>("resolution");
  if (!(m.resolution_m > 0.0) || !std::isfinite(m.resolution_m)) {
    cfg.fail("resolution", "must be a positive number of metres per cell");
  }
  if (!cfg.has("origin")) cfg.fail("origin", "missing: expected [x, y, yaw]");
  std::vector<double> origin;
  cfg.read_list("origin", origin);
  if (origin.size() != 3) cfg.fail("origin", "expected 3 numbers [x, y, yaw]");
  for (double v : origin) {
    if (!std::isfinite(v)) cfg.fail("origin", "values must be finite");
  }
  m.origin_x_m = origin[0];
  m.origin_y_m = origin[1];
  m.origin_yaw_rad = origin[2];
  if (std::abs(m.origin_yaw_rad) > 1e-9) cfg.fail("origin", "a rotated map (yaw != 0) is not supported");
  int negate = 0;
  cfg.read("negate", negate, 0, 1);
  m.negate = negate == 1;
  m.occupied_thresh = cfg.require<double>("occupied_thresh");
  m.free_thresh = cfg.require<double>("free_thresh");
  if (m.occupied_thresh < 0.0 || m.occupied_thresh > 1.0) cfg.fail("occupied_thresh", "must be in [0, 1]");
  if (m.free_thresh < 0.0 || m.free_thresh > 1.0) cfg.fail("free_thresh", "must be in [0, 1]");
  if (m.free_thresh >= m.occupied_thresh) cfg.fail("free_thresh", "must be below occupied_thresh");
  m.mode = parse_mode(cfg);
  if (cfg.has("datum")) {
    Datum d;
    cfg.read("datum.latitude_deg", d.latitude_deg, -90.0, 90.0);
    cfg.read("datum.longitude_deg", d.longitude_deg, -180.0, 180.0);
    cfg.read("datum.height_m", d.height_m, -1000.0, 10000.0);
    for (const char* k : {"datum.latitude_deg", "datum.longitude_deg", "datum.height_m"}) {
      if (!cfg.has(k)) cfg.fail(k, "missing: a datum needs latitude_deg, longitude_deg, height_m");
    }
    m.datum = d;
  }
  const fs::path img(m.image);
  m.image_path = img.is_absolute() ? img.string() : (fs::path(yaml_path).parent_path() / img).string();
  return m;
}

OccupancyGrid read_map_server(const std::string& yaml_path) {
  MapServerMeta m;
  try {
    m = read_map_server_meta(yaml_path);
  } catch (const ConfigError& e) {
    throw MapIoError(e.what());
  }
  const std::string ext = fs::path(m.image_path).extension().string();
  const GreyImage img = (ext == ".png" || ext == ".PNG") ? read_png_grey(m.image_path)
                                                         : read_pgm(m.image_path);
  OccupancyGrid grid(img.width, img.height, m.resolution_m, m.origin_x_m, m.origin_y_m);
  grid.datum = m.datum;
  const int maxval = ext == ".png" || ext == ".PNG" ? 255 : img.maxval;
  for (int r = 0; r < img.height; ++r) {
    const int cy = img.height - 1 - r;  // image top row is the largest y
    for (int cx = 0; cx < img.width; ++cx) {
      grid.at(cx, cy) = pixel_to_occupancy(img.pixels[static_cast<std::size_t>(r) * img.width + cx],
                                           maxval, m);
    }
  }
  return grid;
}

void write_map_server(const std::string& yaml_path, const OccupancyGrid& grid,
                      const MapWriteOptions& options) {
  validate_grid(grid);
  if (!(options.free_thresh < options.occupied_thresh)) {
    throw std::invalid_argument("write_map_server: free_thresh must be below occupied_thresh");
  }
  const fs::path yaml(yaml_path);
  fs::path pgm = yaml;
  pgm.replace_extension(".pgm");
  std::ostringstream img;
  img << (options.binary ? "P5" : "P2") << "\n# orchard OccupancyGrid\n"
      << grid.width << " " << grid.height << "\n255\n";
  for (int r = 0; r < grid.height; ++r) {
    const int cy = grid.height - 1 - r;
    for (int cx = 0; cx < grid.width; ++cx) {
      const int px = occupancy_to_pixel(grid.at(cx, cy), options);
      if (options.binary) {
        img.put(static_cast<char>(px));
      } else {
        img << px << (cx + 1 == grid.width ? '\n' : ' ');
      }
    }
  }
  write_file_atomic(pgm, img.str());
  std::ostringstream y;
  y << std::setprecision(17);
  y << "image: " << pgm.filename().string() << "\n"
    << "resolution: " << grid.resolution_m << "\n"
    << "origin: [" << grid.origin_x_m << ", " << grid.origin_y_m << ", 0.0]\n"
    << "negate: 0\n"
    << "occupied_thresh: " << options.occupied_thresh << "\n"
    << "free_thresh: " << options.free_thresh << "\n"
    << "mode: "
    << (options.mode == MapMode::kTrinary ? "trinary" : options.mode == MapMode::kScale ? "scale" : "raw")
    << "\n";
  if (grid.datum) {
    // 15 significant digits: 1e-12 deg and well under a micrometre of height, and 48.1 reads 48.1.
    y << std::setprecision(15) << "datum: {latitude_deg: " << grid.datum->latitude_deg
      << ", longitude_deg: " << grid.datum->longitude_deg
      << ", height_m: " << grid.datum->height_m << "}\n";
  }
  write_file_atomic(yaml, y.str());
}

}  // namespace orchard::common
