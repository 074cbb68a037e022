#include "tools/sim/nmea_capture.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace orchard::sim {
namespace {

TEST(NmeaCapture, UtcOfTheTimedSentences) {
  EXPECT_DOUBLE_EQ(nmea_utc_seconds("$GPGGA,130711.25,5012.7908,N,00806.8796,W,2,,,,,,,*6A"),
                   13 * 3600 + 7 * 60 + 11.25);
  EXPECT_DOUBLE_EQ(nmea_utc_seconds("$GNRMC,235959,A,4134.4,N,09345.0,W,0.1,1.0,180320,,,D*3F"),
                   86399.0);
  EXPECT_DOUBLE_EQ(nmea_utc_seconds("$GPGLL,4916.45,N,12311.12,W,225444,A*31"), 22 * 3600 + 54 * 60 + 44);
  EXPECT_LT(nmea_utc_seconds("$GPHDT,274.07,T*03"), 0.0);       // no time
  EXPECT_LT(nmea_utc_seconds("$GPGGA,,,,,,0,,,,,,,,*66"), 0.0);  // empty time
  EXPECT_LT(nmea_utc_seconds("# a comment 120000"), 0.0);
}

TEST(NmeaCapture, LinesAreDueAtTheirRecordedTimesAndKeptVerbatim) {
  const std::string capture =
      "# header\n"
      "$GPGGA,235959.50,1,N,1,E,4,,,,,,,*00\r\n"
      "$GPHDT,1.0,T*00\r\n"
      "\x01\x02junk\n"
      "$GPGGA,000000.00,1,N,1,E,4,,,,,,,*00\r\n"  // past midnight
      "$GPRMC,235959.90,A*00\r\n"                  // late, out of order: not back in time
      "$GPGGA,000001.50,1,N,1,E,4,,,,,,,*00";      // no line end at the end of the file
  const std::vector<CaptureLine> lines = pace_capture(capture);
  ASSERT_EQ(lines.size(), 7u);
  std::string joined;
  for (const auto& l : lines) joined += l.bytes;
  EXPECT_EQ(joined, capture);
  const double expect[] = {0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 2.0};
  for (std::size_t i = 0; i < lines.size(); ++i) EXPECT_NEAR(lines[i].due_s, expect[i], 1e-9) << i;
}

TEST(NmeaCapture, RealCaptureSpansItsRecordedTime) {
  const std::filesystem::path f =
      std::filesystem::path(ORCHARD_TEST_DATA_DIR) / "nmea" / "skytraq-PX1172RH_DS.log";
  if (!std::filesystem::exists(f)) GTEST_SKIP() << f << " not present";
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::vector<CaptureLine> lines = pace_capture(ss.str());
  std::string joined;
  for (const auto& l : lines) joined += l.bytes;
  EXPECT_EQ(joined, ss.str());
  EXPECT_NEAR(lines.back().due_s, 8.0, 1e-9);  // 00:38:32 .. 00:38:40 in the GGA/RMC times
}

}  // namespace
}  // namespace orchard::sim
