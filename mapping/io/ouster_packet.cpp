#include "mapping/io/ouster_packet.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace orchard::mapping::io {
namespace {

std::uint16_t le16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | p[1] << 8); }
std::uint32_t le32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}
std::uint64_t le64(const std::uint8_t* p) {
  return static_cast<std::uint64_t>(le32(p)) | static_cast<std::uint64_t>(le32(p + 4)) << 32;
}

const std::uint8_t* column_ptr(const OusterPacketFormat& fmt, const std::uint8_t* packet, int c) {
  return packet + fmt.packet_header_bytes + fmt.column_bytes() * static_cast<std::size_t>(c);
}

// The framing of the firmware 2.x single-return profiles (RNG19_RFL8_SIG16_NIR16 and
// RNG15_RFL8_NIR8 alike): a 32-byte packet header and footer, a 12-byte column header
// (timestamp, measurement id, status), no column footer. Only the pixel differs.
void set_profile_framing(OusterPacketFormat& f) {
  f.packet_header_bytes = 32;
  f.column_header_bytes = 12;
  f.column_footer_bytes = 0;
  f.packet_footer_bytes = 32;
}

}  // namespace

std::string OusterPacketFormat::describe() const {
  return common::to_string(profile) + ", " + std::to_string(pixels_per_column) + " beams, " +
         std::to_string(columns_per_packet) + " columns per packet: " +
         std::to_string(packet_bytes()) + " bytes";
}

OusterPacketFormat packet_format(const common::OusterMetadata& meta) {
  OusterPacketFormat f;
  f.profile = meta.udp_profile_lidar;
  f.pixels_per_column = meta.pixels_per_column > 0
                            ? meta.pixels_per_column
                            : static_cast<int>(meta.beam_altitude_deg.size());
  f.columns_per_packet = meta.columns_per_packet;
  if (f.pixels_per_column <= 0 || f.columns_per_packet <= 0) {
    throw std::invalid_argument(meta.source + ": Ouster metadata gives " +
                                std::to_string(f.pixels_per_column) + " beams and " +
                                std::to_string(f.columns_per_packet) + " columns per packet");
  }
  switch (meta.udp_profile_lidar) {
    case common::OusterUdpProfile::kLegacy:
      // 16-byte column header (timestamp, measurement id, frame id, encoder), 12-byte pixels,
      // 4-byte status word (0xffffffff when the column is valid).
      break;
    case common::OusterUdpProfile::kRng19Rfl8Sig16Nir16:
      set_profile_framing(f);
      f.pixel_bytes = 12;
      f.range_mask = 0x7ffff;
      break;
    case common::OusterUdpProfile::kRng15Rfl8Nir8:
      set_profile_framing(f);
      f.pixel_bytes = 4;
      f.range_mask = 0x7fff;
      f.range_unit_mm = 8.0;  // low-data-rate profile counts range in 8 mm steps
      break;
    default:
      throw std::invalid_argument(meta.source + ": udp_profile_lidar " +
                                  common::to_string(meta.udp_profile_lidar) +
                                  " is not supported by the pcap decoder");
  }
  return f;
}

OusterColumnHeader read_column_header(const OusterPacketFormat& fmt, const std::uint8_t* packet,
                                      int c) {
  const std::uint8_t* col = column_ptr(fmt, packet, c);
  OusterColumnHeader h;
  h.timestamp_ns = le64(col);
  h.measurement_id = le16(col + 8);
  if (fmt.profile == common::OusterUdpProfile::kLegacy) {
    h.frame_id = le16(col + 10);
    const std::uint8_t* footer = col + fmt.column_header_bytes +
                                 fmt.pixel_bytes * static_cast<std::size_t>(fmt.pixels_per_column);
    h.valid = le32(footer) == 0xffffffffu;
  } else {
    h.frame_id = le16(packet + 2);
    h.valid = (le16(col + 10) & 0x1) != 0;
  }
  return h;
}

OusterPixel read_pixel(const OusterPacketFormat& fmt, const std::uint8_t* packet, int c, int row) {
  const std::uint8_t* px = column_ptr(fmt, packet, c) + fmt.column_header_bytes +
                           fmt.pixel_bytes * static_cast<std::size_t>(row);
  OusterPixel p;
  switch (fmt.profile) {
    case common::OusterUdpProfile::kLegacy:
      p.range_mm = le32(px) & fmt.range_mask;
      p.reflectivity = le16(px + 4);
      p.signal = le16(px + 6);
      p.nir = le16(px + 8);
      break;
    case common::OusterUdpProfile::kRng19Rfl8Sig16Nir16:
      p.range_mm = le32(px) & fmt.range_mask;
      p.reflectivity = px[4];
      p.signal = le16(px + 6);
      p.nir = le16(px + 8);
      break;
    default:  // kRng15Rfl8Nir8
      p.range_mm = static_cast<std::uint32_t>((le16(px) & fmt.range_mask) * fmt.range_unit_mm);
      p.reflectivity = px[2];
      p.nir = px[3];
      break;
  }
  return p;
}

OusterXyzLut make_xyz_lut(const common::OusterMetadata& meta, int rows, int cols) {
  if (static_cast<int>(meta.beam_altitude_deg.size()) != rows ||
      static_cast<int>(meta.beam_azimuth_deg.size()) != rows || cols <= 0) {
    throw std::invalid_argument(
        meta.source + ": beam_altitude_angles has " +
        std::to_string(meta.beam_altitude_deg.size()) + " and beam_azimuth_angles " +
        std::to_string(meta.beam_azimuth_deg.size()) + " entries, expected " +
        std::to_string(rows) + " (pixels_per_column)");
  }
  const Eigen::Isometry3d T = meta.T_sensor_lidar();  // metres
  const Eigen::Matrix3d R = T.linear();
  const Eigen::Vector3d t = T.translation();
  const double n_m = meta.lidar_origin_to_beam_origin_mm * 1e-3;
  OusterXyzLut lut;
  lut.rows = rows;
  lut.cols = cols;
  lut.direction.resize(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  lut.offset_m.resize(lut.direction.size());
  for (int u = 0; u < rows; ++u) {
    const double azimuth = -meta.azimuth_rad(u);
    const double altitude = meta.altitude_rad(u);
    for (int v = 0; v < cols; ++v) {
      // The encoder angle runs clockwise from 2*pi as the measurement id increases.
      const double encoder = 2.0 * std::numbers::pi * (1.0 - static_cast<double>(v) / cols);
      const Eigen::Vector3d dir(std::cos(encoder + azimuth) * std::cos(altitude),
                                std::sin(encoder + azimuth) * std::cos(altitude),
                                std::sin(altitude));
      // The beam leaves the lidar n metres off the axis, along the encoder direction.
      const Eigen::Vector3d beam_origin(std::cos(encoder) * n_m, std::sin(encoder) * n_m, 0.0);
      const Eigen::Vector3d offset = beam_origin - dir * n_m;
      const std::size_t i = static_cast<std::size_t>(u) * static_cast<std::size_t>(cols) +
                            static_cast<std::size_t>(v);
      lut.direction[i] = (R * dir).cast<float>();
      lut.offset_m[i] = (R * offset + t).cast<float>();
    }
  }
  return lut;
}

}  // namespace orchard::mapping::io
