#pragma once
/// Ouster sensor metadata (the JSON the sensor serves as `get_sensor_info` / `metadata.json`).
///
/// Three layouts are read:
///  - flat, old firmware (1.x): `beam_altitude_angles`, `beam_azimuth_angles`, `lidar_mode`,
///    optional `lidar_origin_to_beam_origin_mm`, `lidar_to_sensor_transform`; no `data_format`
///    (the defaults of Ouster's SDK fill the rest: 16 columns per packet, pixel shift
///    18/12/6/0 repeating at 1024 columns, LEGACY packets).
///  - flat, 2.x firmware: as above plus `data_format` {pixels_per_column, columns_per_packet,
///    columns_per_frame, pixel_shift_by_row, column_window, udp_profile_lidar}.
///  - nested, 2.4+ firmware: `beam_intrinsics`, `lidar_intrinsics`, `lidar_data_format`,
///    `config_params`.
/// Angles are kept in degrees as in the file; helpers give radians.

#include <Eigen/Geometry>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace orchard::common {

/// Thrown for unreadable or malformed metadata; the message names the file and the key.
class OusterMetadataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The LiDAR packet profile (`udp_profile_lidar`).
enum class OusterUdpProfile {
  kLegacy,              ///< LEGACY: 20-bit range, 16-bit signal, reflectivity, NIR
  kRng19Rfl8Sig16Nir16, ///< RNG19_RFL8_SIG16_NIR16 (single return)
  kRng15Rfl8Nir8,       ///< RNG15_RFL8_NIR8 (low data rate)
  kRng19Rfl8Sig16Nir16Dual,  ///< RNG19_RFL8_SIG16_NIR16_DUAL
};

/// Parses a profile name as written by the sensor; throws std::invalid_argument if unknown.
OusterUdpProfile parse_udp_profile(const std::string& name);
/// The sensor's name for a profile.
std::string to_string(OusterUdpProfile profile);

struct OusterMetadata {
  std::string source;                      ///< file name (or the name given for text)
  std::string prod_line;                   ///< e.g. "OS-1-64" ("" when absent)
  std::vector<double> beam_altitude_deg;   ///< per beam, top first [deg]
  std::vector<double> beam_azimuth_deg;    ///< per beam offset [deg]
  double lidar_origin_to_beam_origin_mm = 12.163;  ///< beam origin radius [mm]
  /// Row-major 4x4, translation in millimetres (as in the file).
  std::array<double, 16> lidar_to_sensor_transform{-1, 0, 0, 0, 0, -1, 0, 0,
                                                    0, 0, 1, 36.18, 0, 0, 0, 1};
  std::string lidar_mode = "1024x10";      ///< "<columns>x<rate>"
  int columns_per_frame = 1024;
  int frequency_hz = 10;
  int pixels_per_column = 0;
  int columns_per_packet = 16;
  std::array<int, 2> column_window{0, 1023};
  std::vector<int> pixel_shift_by_row;     ///< destaggering offsets per beam [columns]
  OusterUdpProfile udp_profile_lidar = OusterUdpProfile::kLegacy;
  /// Keys the file did not have and that took Ouster's documented defaults.
  std::vector<std::string> defaulted_keys;

  /// Beam altitude of beam `i` [rad].
  double altitude_rad(int i) const;
  /// Beam azimuth offset of beam `i` [rad].
  double azimuth_rad(int i) const;
  /// lidar_to_sensor_transform as an isometry in metres.
  Eigen::Isometry3d T_sensor_lidar() const;
};

/// Reads metadata from a file; throws OusterMetadataError naming the file and the key.
OusterMetadata read_ouster_metadata(const std::string& path);
/// Parses metadata JSON text; `source_name` stands in for the file name in errors.
OusterMetadata parse_ouster_metadata(const std::string& json_text, const std::string& source_name);

}  // namespace orchard::common
