#include "common/ouster_metadata.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "common/enum_names.hpp"

namespace orchard::common {
namespace {

using nlohmann::json;

class Reader {
 public:
  Reader(const json& root, std::string source) : root_(root), source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw OusterMetadataError(source_ + ": key '" + key + "': " + what);
  }

  /// The node at a '/'-separated path, or nullptr when any part is missing.
  const json* find(const std::string& path) const {
    const json* node = &root_;
    std::size_t start = 0;
    while (start <= path.size()) {
      const std::size_t end = std::min(path.find('/', start), path.size());
      const std::string part = path.substr(start, end - start);
      if (!node->is_object() || !node->contains(part)) return nullptr;
      node = &(*node)[part];
      start = end + 1;
    }
    return node;
  }
  /// The first present path among the candidates (nested layout first, then flat).
  std::pair<const json*, std::string> first(std::initializer_list<const char*> paths) const {
    for (const char* p : paths) {
      if (const json* n = find(p)) return {n, p};
    }
    return {nullptr, *paths.begin()};
  }

  std::vector<double> numbers(const json& n, const std::string& key) const {
    if (!n.is_array()) fail(key, "expected a list of numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!n[i].is_number()) fail(key + "[" + std::to_string(i) + "]", "expected a number");
      const double v = n[i].get<double>();
      if (!std::isfinite(v)) fail(key + "[" + std::to_string(i) + "]", "not finite");
      out.push_back(v);
    }
    return out;
  }
  double number(const json& n, const std::string& key) const {
    if (!n.is_number()) fail(key, "expected a number");
    return n.get<double>();
  }
  int integer(const json& n, const std::string& key) const {
    if (!n.is_number_integer()) fail(key, "expected an integer");
    return n.get<int>();
  }
  std::string text(const json& n, const std::string& key) const {
    if (!n.is_string()) fail(key, "expected a string");
    return n.get<std::string>();
  }

 private:
  const json& root_;
  std::string source_;
};

void parse_mode(const Reader& r, const std::string& key, OusterMetadata& m) {
  const std::size_t x = m.lidar_mode.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("no 'x'");
    m.columns_per_frame = std::stoi(m.lidar_mode.substr(0, x));
    m.frequency_hz = std::stoi(m.lidar_mode.substr(x + 1));
  } catch (const std::exception&) {
    r.fail(key, "expected '<columns>x<rate>' such as 1024x10, got '" + m.lidar_mode + "'");
  }
  if (m.columns_per_frame != 512 && m.columns_per_frame != 1024 && m.columns_per_frame != 2048) {
    r.fail(key, "columns must be 512, 1024 or 2048, got " + std::to_string(m.columns_per_frame));
  }
}

/// Ouster SDK's default staggering for firmware that does not report it.
std::vector<int> default_pixel_shift(int rows, int columns) {
  const int step = columns / 512 * 3;  // 3 per 512 columns: 512 -> 9,6,3,0; 1024 -> 18,12,6,0
  std::vector<int> out;
  for (int i = 0; i < rows; ++i) out.push_back(step * (3 - i % 4));
  return out;
}

void parse_beams(const Reader& r, OusterMetadata& m) {
  auto [alt, alt_key] =
      r.first({"beam_intrinsics/beam_altitude_angles", "beam_altitude_angles"});
  if (!alt) r.fail("beam_altitude_angles", "missing");
  m.beam_altitude_deg = r.numbers(*alt, alt_key);
  auto [az, az_key] = r.first({"beam_intrinsics/beam_azimuth_angles", "beam_azimuth_angles"});
  if (!az) r.fail("beam_azimuth_angles", "missing");
  m.beam_azimuth_deg = r.numbers(*az, az_key);
  if (m.beam_altitude_deg.empty()) r.fail(alt_key, "empty");
  if (m.beam_azimuth_deg.size() != m.beam_altitude_deg.size()) {
    r.fail(az_key, "has " + std::to_string(m.beam_azimuth_deg.size()) + " entries but " +
                       alt_key + " has " + std::to_string(m.beam_altitude_deg.size()));
  }
  auto [origin, origin_key] = r.first(
      {"beam_intrinsics/lidar_origin_to_beam_origin_mm", "lidar_origin_to_beam_origin_mm"});
  if (origin) m.lidar_origin_to_beam_origin_mm = r.number(*origin, origin_key);
  else m.defaulted_keys.push_back("lidar_origin_to_beam_origin_mm");
  auto [tf, tf_key] =
      r.first({"lidar_intrinsics/lidar_to_sensor_transform", "lidar_to_sensor_transform"});
  if (tf) {
    const std::vector<double> v = r.numbers(*tf, tf_key);
    if (v.size() != 16) r.fail(tf_key, "expected 16 numbers, got " + std::to_string(v.size()));
    std::copy(v.begin(), v.end(), m.lidar_to_sensor_transform.begin());
  } else {
    m.defaulted_keys.push_back("lidar_to_sensor_transform");
  }
}

void parse_format(const Reader& r, OusterMetadata& m) {
  const int rows = static_cast<int>(m.beam_altitude_deg.size());
  auto [mode, mode_key] = r.first({"config_params/lidar_mode", "lidar_mode"});
  if (mode) {
    m.lidar_mode = r.text(*mode, mode_key);
    parse_mode(r, mode_key, m);
  } else {
    m.defaulted_keys.push_back("lidar_mode");
  }
  auto [fmt, fmt_key] = r.first({"lidar_data_format", "data_format"});
  m.pixels_per_column = rows;
  if (!fmt) {
    m.defaulted_keys.push_back("data_format");
    m.column_window = {0, m.columns_per_frame - 1};
    m.pixel_shift_by_row = default_pixel_shift(rows, m.columns_per_frame);
  } else {
    const json* format = fmt;  // a plain variable: clang 14 cannot capture a structured binding
    auto get = [format](const char* k) -> const json* {
      return format->contains(k) ? &(*format)[k] : nullptr;
    };
    const std::string p = fmt_key + ".";
    auto get_int = [&](const char* k, int& value) {
      if (const json* n = get(k)) value = r.integer(*n, p + k);
    };
    get_int("pixels_per_column", m.pixels_per_column);
    get_int("columns_per_packet", m.columns_per_packet);
    get_int("columns_per_frame", m.columns_per_frame);
    m.column_window = {0, m.columns_per_frame - 1};
    if (const json* n = get("column_window")) {
      const auto w = r.numbers(*n, p + "column_window");
      if (w.size() != 2) r.fail(p + "column_window", "expected [first, last]");
      m.column_window = {static_cast<int>(w[0]), static_cast<int>(w[1])};
    }
    if (const json* n = get("pixel_shift_by_row")) {
      for (double v : r.numbers(*n, p + "pixel_shift_by_row")) {
        m.pixel_shift_by_row.push_back(static_cast<int>(v));
      }
    } else {
      r.fail(p + "pixel_shift_by_row", "missing");
    }
    if (const json* n = get("udp_profile_lidar")) {
      try {
        m.udp_profile_lidar = parse_udp_profile(r.text(*n, p + "udp_profile_lidar"));
      } catch (const std::invalid_argument& e) {
        r.fail(p + "udp_profile_lidar", e.what());
      }
    }
  }
  if (auto [prof, prof_key] = r.first({"config_params/udp_profile_lidar"}); prof) {
    try {
      m.udp_profile_lidar = parse_udp_profile(r.text(*prof, prof_key));
    } catch (const std::invalid_argument& e) {
      r.fail(prof_key, e.what());
    }
  }
  if (m.pixels_per_column != rows) {
    r.fail("pixels_per_column", std::to_string(m.pixels_per_column) + " but there are " +
                                    std::to_string(rows) + " beam angles");
  }
  if (static_cast<int>(m.pixel_shift_by_row.size()) != rows) {
    r.fail("pixel_shift_by_row", "has " + std::to_string(m.pixel_shift_by_row.size()) +
                                     " entries for " + std::to_string(rows) + " beams");
  }
  if (m.columns_per_packet <= 0 || m.columns_per_frame % m.columns_per_packet != 0) {
    r.fail("columns_per_packet", "must divide columns_per_frame");
  }
}

}  // namespace

OusterUdpProfile parse_udp_profile(const std::string& name) {
  using P = OusterUdpProfile;
  const auto p = value_named(name, {P::kLegacy, P::kRng19Rfl8Sig16Nir16, P::kRng15Rfl8Nir8,
                                    P::kRng19Rfl8Sig16Nir16Dual});
  if (!p) throw std::invalid_argument("unknown udp_profile_lidar '" + name + "'");
  return *p;
}

std::string to_string(OusterUdpProfile profile) {
  switch (profile) {
    case OusterUdpProfile::kLegacy: return "LEGACY";
    case OusterUdpProfile::kRng19Rfl8Sig16Nir16: return "RNG19_RFL8_SIG16_NIR16";
    case OusterUdpProfile::kRng15Rfl8Nir8: return "RNG15_RFL8_NIR8";
    case OusterUdpProfile::kRng19Rfl8Sig16Nir16Dual: return "RNG19_RFL8_SIG16_NIR16_DUAL";
  }
  return "?";
}

double OusterMetadata::altitude_rad(int i) const {
  return beam_altitude_deg.at(static_cast<std::size_t>(i)) * std::numbers::pi / 180.0;
}
double OusterMetadata::azimuth_rad(int i) const {
  return beam_azimuth_deg.at(static_cast<std::size_t>(i)) * std::numbers::pi / 180.0;
}

Eigen::Isometry3d OusterMetadata::T_sensor_lidar() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = lidar_to_sensor_transform[4 * r + c];
    T.translation()(r) = lidar_to_sensor_transform[4 * r + 3] * 1e-3;
  }
  return T;
}

OusterMetadata parse_ouster_metadata(const std::string& json_text, const std::string& source_name) {
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::parse_error& e) {
    throw OusterMetadataError(source_name + ": not valid JSON (byte " + std::to_string(e.byte) +
                              "): " + e.what());
  } catch (const json::exception& e) {
    // A number too large for a double (e.g. 1E99999999) is json::out_of_range, not parse_error;
    // fuzz_ouster found it escaping as an uncaught exception.
    throw OusterMetadataError(source_name + ": not valid JSON: " + e.what());
  }
  if (!root.is_object()) throw OusterMetadataError(source_name + ": expected a JSON object");
  const Reader r(root, source_name);
  OusterMetadata m;
  m.source = source_name;
  if (auto [n, k] = r.first({"sensor_info/prod_line", "prod_line"}); n) m.prod_line = r.text(*n, k);
  parse_beams(r, m);
  parse_format(r, m);
  return m;
}

OusterMetadata read_ouster_metadata(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw OusterMetadataError(path + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_ouster_metadata(text.str(), path);
}

}  // namespace orchard::common
