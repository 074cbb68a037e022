#include "tools/sim/nmea_writer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace orchard::sim;

namespace {

std::vector<std::string> fields(const std::string& sentence) {
  const std::string body = sentence.substr(1, sentence.find('*') - 1);
  std::vector<std::string> out;
  std::stringstream ss(body);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  if (!body.empty() && body.back() == ',') out.push_back("");
  return out;
}

bool valid_frame(const std::string& s) {
  const auto star = s.find('*');
  if (s.empty() || s[0] != '$' || star == std::string::npos || s.size() < star + 5) return false;
  const unsigned cs = std::strtoul(s.substr(star + 1, 2).c_str(), nullptr, 16);
  return cs == nmea_checksum(s.substr(1, star - 1)) && s.substr(star + 3, 2) == "\r\n";
}

double ddmm_to_deg(const std::string& v, int deg_digits) {
  return std::stod(v.substr(0, deg_digits)) + std::stod(v.substr(deg_digits)) / 60.0;
}

RtkEpoch sample_epoch() {
  return {.quality = 4, .position = {37.0742012345, 117.9177765432, 12.3456}, .std_east_m = 0.01,
          .std_north_m = 0.01, .std_up_m = 0.02, .heading_deg = 271.25, .speed_mps = 1.0,
          .course_deg = 270.5, .satellites = 24, .hdop = 0.7, .age_s = 1.0};
}

}  // namespace

TEST(NmeaWriter, ChecksumAgreesWithARealReceiverCapture) {
  const std::filesystem::path log = std::filesystem::path(ORCHARD_TEST_DATA_DIR) / "nmea" / "nmea-rtk.log";
  if (!std::filesystem::exists(log)) GTEST_SKIP() << "no " << log;
  std::ifstream in(log);
  std::string line;
  int checked = 0;
  while (std::getline(in, line) && checked < 50) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("$GN", 0) != 0 || line.find('*') == std::string::npos) continue;
    EXPECT_TRUE(valid_frame(line + "\r\n")) << line;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

// South and west, and a minute that would round to 60.0000000: it carries into the degrees
// (as a receiver prints it), for latitude (2 degree digits) and longitude (3) alike.
TEST(NmeaWriter, SouthWestAndTheMinuteCarry) {
  RtkEpoch e = sample_epoch();
  e.position = {-33.9999999999, -5.9999999999, 0.0};
  const auto gga = fields(nmea_sentences(e, 1'765'540'800'000'000, NmeaOptions{"GN", 0.0, 7})[0]);
  EXPECT_EQ(gga[2], "3400.0000000");
  EXPECT_EQ(gga[3], "S");
  EXPECT_EQ(gga[4], "00600.0000000");
  EXPECT_EQ(gga[5], "W");
  e.position = {-0.5, -179.25, 0.0};
  const auto g2 = fields(nmea_sentences(e, 1'765'540'800'000'000, NmeaOptions{"GN", 0.0, 7})[0]);
  EXPECT_EQ(g2[2], "0030.0000000");
  EXPECT_EQ(g2[4], "17915.0000000");
}

TEST(NmeaWriter, FixedEpochSentencesDecodeBack) {
  const int64_t utc_us = 1'765'540'800'000'000 + 45'670'000;  // 2025-12-12 12:00:45.67 UTC
  const auto s = nmea_sentences(sample_epoch(), utc_us, NmeaOptions{"GN", -10.0, 7});
  ASSERT_EQ(s.size(), 5u);
  for (const auto& x : s) EXPECT_TRUE(valid_frame(x)) << x;
  const auto gga = fields(s[0]);
  EXPECT_EQ(gga[0], "GNGGA");
  EXPECT_EQ(gga[1], "120045.67");
  EXPECT_NEAR(ddmm_to_deg(gga[2], 2), 37.0742012345, 1e-8);
  EXPECT_EQ(gga[3], "N");
  EXPECT_NEAR(ddmm_to_deg(gga[4], 3), 117.9177765432, 1e-8);
  EXPECT_EQ(gga[6], "4");
  EXPECT_NEAR(std::stod(gga[9]) + std::stod(gga[11]), 12.3456, 1e-4);  // ellipsoidal height
  const auto rmc = fields(s[1]);
  EXPECT_EQ(rmc[2], "A");
  EXPECT_NEAR(std::stod(rmc[7]), 1.0 * 3600 / 1852, 1e-3);
  EXPECT_EQ(rmc[9], "121225");
  EXPECT_EQ(fields(s[2])[0], "GNVTG");
  EXPECT_NEAR(std::stod(fields(s[3])[6]), 0.01, 1e-6);
  const auto hdt = fields(s[4]);
  EXPECT_NEAR(std::stod(hdt[1]), 271.25, 1e-3);
}

TEST(NmeaWriter, NoFixAndFloat) {
  RtkEpoch e = sample_epoch();
  e.quality = 5;
  EXPECT_EQ(fields(nmea_sentences(e, 0)[0])[6], "5");
  e.quality = 0;
  e.heading_valid = false;
  const auto s = nmea_sentences(e, 0);
  for (const auto& x : s) EXPECT_TRUE(valid_frame(x)) << x;
  EXPECT_EQ(fields(s[0])[2], "");
  EXPECT_EQ(fields(s[0])[6], "0");
  EXPECT_EQ(fields(s[1])[2], "V");
  EXPECT_EQ(fields(s.back())[1], "");
}

TEST(NmeaWriter, GarbageNeverHoldsAValidSentence) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 500; ++i) {
    const std::string g = garbage_burst(rng);
    std::size_t pos = 0;
    while ((pos = g.find('$', pos)) != std::string::npos) {
      const auto end = g.find("\r\n", pos);
      if (end != std::string::npos) {
        EXPECT_FALSE(valid_frame(g.substr(pos, end + 2 - pos)));
      }
      ++pos;
    }
  }
}
