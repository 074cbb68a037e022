// The Ouster decoder on the real captures in shared/data/lidar/ouster and on synthetic packets
// written from the user manual's layouts (RNG19_RFL8_SIG16_NIR16, RNG15_RFL8_NIR8).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "mapping/io/ouster_pcap_source.hpp"
#include "pcap_writer.hpp"
#include "tests/support/error_of.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::mapping::io {
namespace {

namespace fs = std::filesystem;
using test_support::error_of;
using testing::Bytes;
using testing::PcapWriter;
using testing::put_le;

const std::string kDir = std::string(ORCHARD_TEST_DATA_DIR) + "/lidar/ouster/";
const std::string kPcap64 = kDir + "OS-1-64_1024x10_fw20.pcap";
const std::string kMeta64 = kDir + "OS-1-64_sensor_config_reduced.json";
const std::string kPcap32 = kDir + "OS-1-32-G_v2.1.1_1024x10.pcap";
const std::string kMeta32 = kDir + "OS-1-32-G_v2.1.1_1024x10.json";

#define SKIP_WITHOUT_DATA()                                                    \
  if (!fs::exists(kPcap64) || !fs::exists(kPcap32)) {                          \
    GTEST_SKIP() << "Ouster captures not found in " << kDir;                   \
  }

std::string temp_path(const test_support::TestDir& dir, const std::string& name) {
  return dir.file(name);
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// The first frame of a real capture (skipped without the captures).
class OusterRealFrame : public ::testing::Test {
 protected:
  void SetUp() override { SKIP_WITHOUT_DATA(); }
  /// Opens the capture with its metadata and decodes the first frame (fatal when there is none).
  void open(const std::string& pcap, const std::string& meta) {
    src.emplace(pcap, meta);
    f = src->next_frame();
    ASSERT_TRUE(f.has_value());
  }
  std::optional<OusterPcapSource> src;
  std::optional<OusterFrame> f;
};

TEST_F(OusterRealFrame, Os1_64HasTheDocumentedReturns) {
  ASSERT_NO_FATAL_FAILURE(open(kPcap64, kMeta64));
  EXPECT_EQ(f->rows, 64);
  EXPECT_EQ(f->cols, 1024);
  EXPECT_EQ(f->range_mm.size(), 65536u);
  EXPECT_EQ(f->returning_pixels(), 16749);
  EXPECT_TRUE(f->complete());
  EXPECT_EQ(f->packets_received, 64);
  std::vector<double> ranges;
  for (std::uint32_t r : f->range_mm) {
    if (r > 0) ranges.push_back(r * 1e-3);
  }
  EXPECT_NEAR(median(ranges), 2.1, 0.15);
  EXPECT_FALSE(src->next_frame().has_value());
  EXPECT_TRUE(src->reader().error().empty());
  EXPECT_EQ(src->assembler().stats().packets, 64);  // the IMU packets on 7503 are ignored
}

TEST_F(OusterRealFrame, Os1_64PointsLieAtTheirRangeFromTheBeamOrigin) {
  ASSERT_NO_FATAL_FAILURE(open(kPcap64, kMeta64));
  const LidarFrame scan = src->assembler().to_scan(*f);
  ASSERT_EQ(scan.size(), 16749u);
  EXPECT_EQ(scan.rows, 64);
  EXPECT_EQ(scan.cols, 1024);
  const common::OusterMetadata& meta = src->assembler().metadata();
  const Eigen::Isometry3d T = meta.T_sensor_lidar();
  // Each point sits on its beam's cone: the altitude angle seen from the lidar origin matches
  // the beam's (to within the beam-origin offset over a ~2 m range).
  std::size_t checked = 0;
  for (std::size_t i = 0; i < scan.size(); i += 37) {
    ASSERT_TRUE(scan.points_m[i].allFinite());
    const Eigen::Vector3d p_lidar = T.inverse() * scan.points_m[i].cast<double>();
    const int u = scan.ring[i];
    const Eigen::Vector3d dir_guess = p_lidar.normalized();
    const double alt = std::asin(std::clamp(dir_guess.z(), -1.0, 1.0));
    EXPECT_NEAR(alt, meta.altitude_rad(u), 0.02) << "point " << i;
    ++checked;
  }
  EXPECT_GT(checked, 400u);
  // Time offsets grow with the column and stay inside one 0.1 s revolution.
  const auto [tmin, tmax] = std::minmax_element(scan.time_offset_s.begin(), scan.time_offset_s.end());
  EXPECT_GE(*tmin, 0.0f);
  EXPECT_LT(*tmax, 0.101f);
}

TEST_F(OusterRealFrame, Os1_32UsesTheMetadataPixelShift) {
  ASSERT_NO_FATAL_FAILURE(open(kPcap32, kMeta32));
  EXPECT_EQ(f->rows, 32);
  EXPECT_TRUE(f->complete());
  EXPECT_EQ(f->returning_pixels(), 27310);
  const common::OusterMetadata& meta = src->assembler().metadata();
  const LidarFrame scan = src->assembler().to_scan(*f);
  const std::vector<int>& shift = meta.pixel_shift_by_row;
  ASSERT_EQ(shift.size(), 32u);
  // Every point's destaggered column is its measurement column plus the row's shift: the
  // measurement column follows from the azimuth of the point in the lidar frame.
  const Eigen::Isometry3d T_lidar_sensor = meta.T_sensor_lidar().inverse();
  int agree = 0;
  int total = 0;
  for (std::size_t i = 0; i < scan.size(); i += 11) {
    const Eigen::Vector3d p = T_lidar_sensor * scan.points_m[i].cast<double>();
    if (std::hypot(p.x(), p.y()) < 1.0) continue;  // near points: offset dominates the angle
    const int u = scan.ring[i];
    const double az = std::atan2(p.y(), p.x()) + meta.azimuth_rad(u);  // remove the beam offset
    double frac = 1.0 - az / (2 * std::numbers::pi);
    frac -= std::floor(frac);
    const int v = static_cast<int>(std::lround(frac * 1024)) % 1024;
    const int expect_col = (v + shift[static_cast<std::size_t>(u)]) % 1024;
    const int diff = std::abs(expect_col - scan.col[i]);
    agree += (std::min(diff, 1024 - diff) <= 1) ? 1 : 0;
    ++total;
  }
  ASSERT_GT(total, 100);
  EXPECT_GT(agree, total * 95 / 100);
}

TEST(OusterPcap, TruncatedCaptureGivesAPartialFrameAndAnError) {
  const test_support::TestDir test_dir;
  SKIP_WITHOUT_DATA();
  std::ifstream in(kPcap64, std::ios::binary);
  Bytes all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = temp_path(test_dir, "truncated.pcap");
  {
    std::ofstream out(cut, std::ios::binary);
    out.write(reinterpret_cast<const char*>(all.data()), static_cast<std::streamsize>(all.size() / 2 + 100));
  }
  OusterPcapSource src(cut, kMeta64);
  std::optional<LidarFrame> scan = src.next();
  ASSERT_TRUE(scan.has_value());  // about half the columns: still used
  EXPECT_EQ(src.stats().frames_incomplete, 1);
  EXPECT_FALSE(src.reader().error().empty());
  EXPECT_NE(src.reader().error().find("truncated"), std::string::npos) << src.reader().error();
  const std::vector<std::string> w = src.take_warnings();
  EXPECT_GE(w.size(), 2u);  // the read error and the incomplete frame
  EXPECT_FALSE(src.next().has_value());

  const std::string header_only = temp_path(test_dir, "header_only.pcap");
  {
    std::ofstream out(header_only, std::ios::binary);
    out.write(reinterpret_cast<const char*>(all.data()), 10);
  }
  EXPECT_THROW(OusterPcapSource(header_only, kMeta64), std::runtime_error);
  fs::remove(cut);
  fs::remove(header_only);
}

TEST(OusterPcap, MetadataOfAnotherSensorIsAClearError) {
  SKIP_WITHOUT_DATA();
  OusterPcapSource src(kPcap64, kMeta32);  // 32-beam metadata, 64-beam packets
  const std::string m = error_of<std::runtime_error>([&] { (void)src.next(); });
  EXPECT_NE(m.find("does not match"), std::string::npos) << m;
  EXPECT_NE(m.find("12608"), std::string::npos) << m;
}

TEST(OusterPcap, NotAPcapIsAClearError) {
  const test_support::TestDir test_dir;
  const std::string junk = temp_path(test_dir, "junk.pcap");
  {
    std::ofstream out(junk);
    out << "this is not a capture file, just text\n";
  }
  common::OusterMetadata meta;
  meta.beam_altitude_deg.assign(16, 0.0);
  meta.beam_azimuth_deg.assign(16, 0.0);
  meta.pixels_per_column = 16;
  EXPECT_THROW(OusterPcapSource(junk, meta), std::runtime_error);
  EXPECT_THROW(OusterPcapSource(temp_path(test_dir, "missing.pcap"), meta), std::runtime_error);
  fs::remove(junk);
}

// Synthetic packets ---------------------------------------------------------------------------

common::OusterMetadata synthetic_meta(common::OusterUdpProfile profile) {
  common::OusterMetadata m;
  m.source = "synthetic";
  m.udp_profile_lidar = profile;
  m.pixels_per_column = 8;
  m.columns_per_packet = 16;
  m.columns_per_frame = 512;
  m.column_window = {0, 511};
  for (int u = 0; u < 8; ++u) {
    m.beam_altitude_deg.push_back(7.0 - 2.0 * u);
    m.beam_azimuth_deg.push_back(u % 2 ? -1.5 : 1.5);
    m.pixel_shift_by_row.push_back(u % 2 ? 0 : 4);
  }
  m.lidar_to_sensor_transform = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  m.lidar_origin_to_beam_origin_mm = 0.0;
  return m;
}

std::uint32_t synthetic_range_mm(int row, int col) { return 1000u + 8u * (17u * col + 131u * row) % 20000u; }

Bytes synthetic_packet(common::OusterUdpProfile profile, int frame_id, int first_col) {
  const bool low = profile == common::OusterUdpProfile::kRng15Rfl8Nir8;
  Bytes p;
  put_le(p, 1, 2);          // packet type
  put_le(p, frame_id, 2);
  put_le(p, 0x123456, 3);   // init id
  put_le(p, 992101000280ull, 5);
  while (p.size() < 32) p.push_back(0);
  for (int c = 0; c < 16; ++c) {
    const int col = first_col + c;
    put_le(p, 1'000'000'000ull + 97'656ull * col, 8);
    put_le(p, col, 2);
    put_le(p, 1, 2);        // status: valid
    for (int u = 0; u < 8; ++u) {
      const std::uint32_t r = synthetic_range_mm(u, col);
      if (low) {
        put_le(p, r / 8, 2);
        p.push_back(static_cast<std::uint8_t>(u + 10));
        p.push_back(static_cast<std::uint8_t>(col % 200));
      } else {
        put_le(p, r | 0xfff80000u, 4);  // bits above the 19-bit range must be ignored
        p.push_back(static_cast<std::uint8_t>(u + 10));
        p.push_back(0xab);
        put_le(p, 300 + u, 2);
        put_le(p, col, 2);
        put_le(p, 0, 2);
      }
    }
  }
  for (int i = 0; i < 32; ++i) p.push_back(0);
  return p;
}

class OusterProfile : public ::testing::TestWithParam<common::OusterUdpProfile> {};

TEST_P(OusterProfile, DecodesFramesAndReportsMissingPackets) {
  const test_support::TestDir test_dir;
  const common::OusterMetadata meta = synthetic_meta(GetParam());
  PcapWriter w;
  for (int frame = 7; frame <= 8; ++frame) {
    for (int first = 0; first < 512; first += 16) {
      if (frame == 8 && first == 256) continue;  // a lost packet in the second frame
      w.udp(7502, synthetic_packet(GetParam(), frame, first), frame == 7 ? 1480 : 0);
    }
  }
  w.udp(7503, Bytes(48, 0));  // an IMU packet
  const std::string path = temp_path(test_dir, "synthetic.pcap");
  w.save(path);
  OusterPcapSource src(path, meta);
  std::optional<OusterFrame> f7 = src.next_frame();
  std::optional<OusterFrame> f8 = src.next_frame();
  ASSERT_TRUE(f7 && f8);
  EXPECT_FALSE(src.next_frame().has_value());
  EXPECT_EQ(f7->frame_id, 7);
  EXPECT_TRUE(f7->complete());  // reassembled from IPv4 fragments
  EXPECT_EQ(f8->frame_id, 8);
  EXPECT_FALSE(f8->complete());
  EXPECT_EQ(f8->packets_received, 31);
  EXPECT_EQ(f8->packets_expected, 32);
  EXPECT_EQ(f8->columns_received, 496);
  for (int u = 0; u < 8; ++u) {
    for (int v = 0; v < 512; v += 5) {
      EXPECT_EQ(f7->range_mm[static_cast<std::size_t>(u * 512 + v)], synthetic_range_mm(u, v));
    }
  }
  const std::size_t in_gap = 3 * 512 + 260;
  EXPECT_EQ(f8->range_mm[in_gap], 0u);
  EXPECT_EQ(f7->reflectivity[3 * 512 + 9], 13);
  // The point of pixel (row 2, col 100): range along the beam direction (no offsets here).
  const LidarFrame scan = src.assembler().to_scan(*f7);
  ASSERT_EQ(scan.size(), 8u * 512u);
  const int row = 2, col = 100;
  const int dcol = (col + 4) % 512;  // row 2 shifts by 4
  const auto it = std::find_if(scan.col.begin(), scan.col.end(), [&, k = std::size_t{0}](int c) mutable {
    return scan.ring[k++] == row && c == dcol;
  });
  ASSERT_NE(it, scan.col.end());
  const std::size_t k = static_cast<std::size_t>(it - scan.col.begin());
  const double r = synthetic_range_mm(row, col) * 1e-3;
  const double enc = 2 * std::numbers::pi * (1.0 - col / 512.0);
  const double az = enc - 1.5 * std::numbers::pi / 180.0;
  const double alt = 3.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d expect(r * std::cos(az) * std::cos(alt), r * std::sin(az) * std::cos(alt),
                               r * std::sin(alt));
  EXPECT_LT((scan.points_m[k].cast<double>() - expect).norm(), 1e-4);
  EXPECT_NEAR(scan.time_offset_s[k], 97'656e-9 * col, 1e-6);
  fs::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Profiles, OusterProfile,
                         ::testing::Values(common::OusterUdpProfile::kRng19Rfl8Sig16Nir16,
                                           common::OusterUdpProfile::kRng15Rfl8Nir8));

TEST(OusterLut, BeamOriginOffsetAndTransformFollowTheManual) {
  common::OusterMetadata m = synthetic_meta(common::OusterUdpProfile::kLegacy);
  m.lidar_origin_to_beam_origin_mm = 15.806;
  m.lidar_to_sensor_transform = {-1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 36.18, 0, 0, 0, 1};
  const OusterXyzLut lut = make_xyz_lut(m, 8, 512);
  for (int u : {0, 5}) {
    for (int v : {0, 77, 300}) {
      const std::size_t i = static_cast<std::size_t>(u * 512 + v);
      const double r = 5.0;
      const Eigen::Vector3d p_sensor = (lut.direction[i] * r + lut.offset_m[i]).cast<double>();
      // Back to the lidar frame: rotate by pi about z and drop 36.18 mm.
      const Eigen::Vector3d p(-p_sensor.x(), -p_sensor.y(), p_sensor.z() - 0.03618);
      const double enc = 2 * std::numbers::pi * (1.0 - v / 512.0);
      const Eigen::Vector3d origin(0.015806 * std::cos(enc), 0.015806 * std::sin(enc), 0.0);
      // The measured range runs from the lidar origin through the beam origin offset: the
      // point lies (r - n) along the beam from its origin.
      EXPECT_NEAR((p - origin).norm(), r - 0.015806, 1e-5);
      EXPECT_NEAR(std::asin((p - origin).normalized().z()), m.altitude_rad(u), 1e-5);
    }
  }
}

TEST(OusterDestagger, ShiftsEachRowCyclically) {
  const std::vector<std::uint16_t> img{1, 2, 3, 4, 5, 6, 7, 8};
  const std::vector<std::uint16_t> out = destagger(img, 2, 4, {1, -1});
  EXPECT_EQ(out, (std::vector<std::uint16_t>{4, 1, 2, 3, 6, 7, 8, 5}));
  EXPECT_THROW(destagger(img, 2, 4, {1}), std::invalid_argument);
}

TEST(OusterFormat, PacketSizesMatchTheManual) {
  common::OusterMetadata m = synthetic_meta(common::OusterUdpProfile::kLegacy);
  m.pixels_per_column = 64;
  EXPECT_EQ(packet_format(m).packet_bytes(), 12608u);
  m.udp_profile_lidar = common::OusterUdpProfile::kRng19Rfl8Sig16Nir16;
  EXPECT_EQ(packet_format(m).packet_bytes(), 32u + 16u * (12u + 64u * 12u) + 32u);
  m.udp_profile_lidar = common::OusterUdpProfile::kRng15Rfl8Nir8;
  EXPECT_EQ(packet_format(m).packet_bytes(), 32u + 16u * (12u + 64u * 4u) + 32u);
  m.udp_profile_lidar = common::OusterUdpProfile::kRng19Rfl8Sig16Nir16Dual;
  EXPECT_THROW(packet_format(m), std::invalid_argument);
}

}  // namespace
}  // namespace orchard::mapping::io
