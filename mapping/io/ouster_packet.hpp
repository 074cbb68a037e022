#pragma once
/// Ouster LiDAR packet layouts (sensor user manual, "Lidar Data Format") and the per-pixel
/// Cartesian lookup table (the SDK's make_xyz_lut: beam-to-lidar origin offset, then
/// lidar_to_sensor_transform). Pure byte decoding: no files, no sockets.

#include "common/ouster_metadata.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace orchard::mapping::io {

/// Byte layout of one lidar packet for a profile, beam count and columns per packet.
struct OusterPacketFormat {
  common::OusterUdpProfile profile = common::OusterUdpProfile::kLegacy;
  int pixels_per_column = 64;
  int columns_per_packet = 16;
  std::size_t packet_header_bytes = 0;
  std::size_t column_header_bytes = 16;
  std::size_t pixel_bytes = 12;
  std::size_t column_footer_bytes = 4;
  std::size_t packet_footer_bytes = 0;
  double range_unit_mm = 1.0;      ///< millimetres per range count
  std::uint32_t range_mask = 0xfffff;

  std::size_t column_bytes() const {
    return column_header_bytes + pixel_bytes * static_cast<std::size_t>(pixels_per_column) +
           column_footer_bytes;
  }
  std::size_t packet_bytes() const {
    return packet_header_bytes + column_bytes() * static_cast<std::size_t>(columns_per_packet) +
           packet_footer_bytes;
  }
  /// "LEGACY, 64 beams, 16 columns per packet: 12608 bytes".
  std::string describe() const;
};

/// The layout the metadata describes; throws std::invalid_argument for a profile this decoder
/// does not read (the dual-return profile) or a non-positive beam or column count.
OusterPacketFormat packet_format(const common::OusterMetadata& meta);

/// One measurement column as found in a packet.
struct OusterColumnHeader {
  std::uint64_t timestamp_ns = 0;
  std::uint16_t measurement_id = 0;
  std::uint16_t frame_id = 0;
  bool valid = false;
};

/// One pixel's channels (range already in millimetres).
struct OusterPixel {
  std::uint32_t range_mm = 0;
  std::uint16_t reflectivity = 0;
  std::uint16_t signal = 0;
  std::uint16_t nir = 0;
};

/// Reads column `c` of a packet whose size the caller checked against fmt.packet_bytes().
OusterColumnHeader read_column_header(const OusterPacketFormat& fmt, const std::uint8_t* packet,
                                      int c);
/// Reads pixel `row` of column `c`.
OusterPixel read_pixel(const OusterPacketFormat& fmt, const std::uint8_t* packet, int c, int row);

/// Per pixel (row-major over beams x measurement columns): xyz = range_m * direction + offset.
struct OusterXyzLut {
  int rows = 0;
  int cols = 0;
  std::vector<Eigen::Vector3f> direction;  ///< unit vectors in the sensor frame
  std::vector<Eigen::Vector3f> offset_m;   ///< beam origin in the sensor frame [m]
};

/// Builds the lookup table from the beam angles, lidar_origin_to_beam_origin_mm and
/// lidar_to_sensor_transform; throws std::invalid_argument if the angle lists do not have
/// pixels_per_column entries.
OusterXyzLut make_xyz_lut(const common::OusterMetadata& meta, int rows, int cols);

}  // namespace orchard::mapping::io
