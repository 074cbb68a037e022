#include "firmware_host/drivers/nmea_parser.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace orchard::firmware {
namespace {

namespace fs = std::filesystem;
const fs::path kNmeaDir = fs::path(ORCHARD_TEST_DATA_DIR) / "nmea";

std::string with_checksum(const std::string& body) {
  uint8_t sum = 0;
  for (const char c : body) sum ^= static_cast<uint8_t>(c);
  char hex[4];
  std::snprintf(hex, sizeof(hex), "%02X", sum);
  return "$" + body + "*" + hex;
}

TEST(NmeaParser, GgaHandDecoded) {
  const auto r = parse_nmea_line(
      "$GNGGA,132819.60,4134.49795459,N,09345.03431408,W,2,10,0.9,278.161,M,-31.442,M,6.6,0133*6A");
  ASSERT_TRUE(r.sentence.has_value());
  const auto& g = std::get<GgaSentence>(*r.sentence);
  EXPECT_NEAR(g.latitude_deg, 41 + 34.49795459 / 60, 1e-12);
  EXPECT_NEAR(g.longitude_deg, -(93 + 45.03431408 / 60), 1e-12);
  EXPECT_EQ(g.quality, 2);
  EXPECT_EQ(g.satellites, 10);
  EXPECT_DOUBLE_EQ(g.hdop, 0.9);
  EXPECT_NEAR(g.height_m(), 278.161 - 31.442, 1e-9);
  EXPECT_DOUBLE_EQ(g.age_of_corrections_s, 6.6);
  EXPECT_NEAR(g.time.seconds_of_day, 13 * 3600 + 28 * 60 + 19.6, 1e-9);
}

TEST(NmeaParser, HeadingThsGnsAndTalkers) {
  const auto h = parse_nmea_line("$GNHDT,244.28,T*13");
  ASSERT_TRUE(h.sentence);
  EXPECT_DOUBLE_EQ(std::get<HeadingSentence>(*h.sentence).heading_true_deg, 244.28);
  const auto t = parse_nmea_line("$GNTHS,244.28,A*11");
  ASSERT_TRUE(t.sentence);
  EXPECT_TRUE(std::get<HeadingSentence>(*t.sentence).valid);
  EXPECT_EQ(type_of(*t.sentence), NmeaType::kThs);
  const auto tv = parse_nmea_line(with_checksum("GPTHS,12.5,V"));
  ASSERT_TRUE(tv.sentence);
  EXPECT_FALSE(std::get<HeadingSentence>(*tv.sentence).valid);  // mode V: not valid
  const auto gns = parse_nmea_line(
      with_checksum("GNGNS,112257.00,3844.24011,N,00908.43828,W,RF,15,0.7,51.2,48.9,1.2,0000,V"));
  ASSERT_TRUE(gns.sentence);
  const auto& n = std::get<GnsSentence>(*gns.sentence);
  EXPECT_EQ(n.quality, 4);  // best of R (RTK fixed) and F (float)
  EXPECT_NEAR(n.latitude_deg, 38 + 44.24011 / 60, 1e-12);
  EXPECT_NEAR(n.height_m(), 100.1, 1e-9);
  EXPECT_DOUBLE_EQ(n.age_of_corrections_s, 1.2);
  const auto bd = parse_nmea_line(with_checksum("BDHDT,90.0,T"));
  ASSERT_TRUE(bd.sentence);
  const auto vtg = parse_nmea_line("$GNVTG,171.0,T,,M,000.5,N,000.9,K,D*1B");
  EXPECT_EQ(vtg.error, NmeaError::kBadChecksum);
  const auto vtg2 = parse_nmea_line(with_checksum("GNVTG,171.0,T,,M,001.0,N,001.9,K,D"));
  ASSERT_TRUE(vtg2.sentence);
  EXPECT_NEAR(std::get<VtgSentence>(*vtg2.sentence).speed_mps, 1852.0 / 3600.0, 1e-12);
}

TEST(NmeaParser, RejectsBadInput) {
  EXPECT_EQ(parse_nmea_line("$GNHDT,244.28,T*14").error, NmeaError::kBadChecksum);
  EXPECT_EQ(parse_nmea_line("$GNHDT,244.28,T").error, NmeaError::kNoChecksum);
  EXPECT_EQ(parse_nmea_line(with_checksum("GNHDT,abc,T")).error, NmeaError::kMalformed);
  EXPECT_EQ(parse_nmea_line(with_checksum("GNHDT,400,T")).error, NmeaError::kMalformed);
  EXPECT_EQ(parse_nmea_line(with_checksum("GPGGA,1,2")).error, NmeaError::kMalformed);
  EXPECT_EQ(parse_nmea_line(with_checksum("GPGGA,132819.60,4199.0,N,09345.0,W,4,10,0.9,1,M,1,M,,"))
                .error,
            NmeaError::kMalformed);  // 99 minutes
  EXPECT_EQ(parse_nmea_line(with_checksum("GPGSV,3,1,12")).error, NmeaError::kUnsupported);
  EXPECT_EQ(parse_nmea_line(with_checksum("PSTI,030,1")).error, NmeaError::kUnsupported);
}

TEST(NmeaStreamParser, FramingGarbagePartialAndOverlong) {
  NmeaStreamParser p;
  std::vector<NmeaType> got;
  const auto on = [&](const NmeaSentence& s) { got.push_back(type_of(s)); };
  p.feed("\x01\xff garbage $GNHDT,24", on);          // garbage, then a partial line
  p.feed("$GNHDT,244.28,T*13\r\n", on);               // the partial one is truncated
  p.feed("$GNTHS,244.", on);
  p.feed("28,A*11\n", on);                            // split across reads
  p.feed("$" + std::string(400, 'A') + "\r\n", on);   // overlong
  p.feed("$GNHDT,244.28,T*13\r\n", on);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0], NmeaType::kHdt);
  EXPECT_EQ(got[1], NmeaType::kThs);
  const auto& c = p.counters();
  EXPECT_EQ(c.errors[static_cast<int>(NmeaError::kTruncated)], 1);
  EXPECT_EQ(c.errors[static_cast<int>(NmeaError::kOverlong)], 1);
  EXPECT_GT(c.garbage_bytes, 5);
  EXPECT_EQ(c.total_ok(), 3);
}

TEST(NmeaStreamParser, RandomBytesAndMutationsNeverFalselyAccept) {
  // A valid sentence with one byte changed must never decode to the original's values
  // unless the change kept the checksum (impossible for a single printable substitution).
  const std::string good =
      "$GNGGA,132819.60,4134.49795459,N,09345.03431408,W,4,10,0.9,278.161,M,-31.442,M,6.6,0133";
  const std::string line = with_checksum(good.substr(1));
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pos(1, static_cast<int>(line.size()) - 1);
  std::uniform_int_distribution<int> byte(0, 255);
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string m = line;
    const int k = pos(rng);
    const char c = static_cast<char>(byte(rng));
    if (m[k] == c) continue;
    // A lower-case checksum digit is the same checksum: not a mutation.
    if (k > static_cast<int>(line.size()) - 3 && std::toupper(static_cast<unsigned char>(c)) == m[k]) {
      continue;
    }
    m[k] = c;
    if (parse_nmea_line(m).sentence) ++accepted;
  }
  EXPECT_EQ(accepted, 0);
  // Truncations at every length: none accepted (the checksum is at the end).
  for (std::size_t n = 0; n + 1 < line.size(); ++n) {
    EXPECT_FALSE(parse_nmea_line(line.substr(0, n)).sentence) << n;
  }
  // Pure noise through the stream parser: no crash, counters move.
  NmeaStreamParser p;
  std::string noise(200000, '\0');
  for (auto& ch : noise) ch = static_cast<char>(byte(rng) % 4 == 0 ? "$,*\n"[byte(rng) % 4] : byte(rng));
  int n_ok = 0;
  p.feed(noise, [&](const NmeaSentence&) { ++n_ok; });
  EXPECT_EQ(n_ok, 0);
  EXPECT_GT(p.counters().total_bad(), 0);
}

/// Pairs each sentence of a gpsd .chk file with the JSON reports gpsd printed right after it.
struct ChkEntry {
  std::string sentence;
  std::vector<nlohmann::json> reports;
};

std::vector<ChkEntry> read_chk(const fs::path& p) {
  std::ifstream in(p);
  std::vector<ChkEntry> out;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("$", 0) == 0) {
      out.push_back({line, {}});
    } else if (line.rfind("{", 0) == 0 && !out.empty()) {
      out.back().reports.push_back(nlohmann::json::parse(line, nullptr, false));
    }
  }
  return out;
}

/// gpsd's TPV "status" for a GGA quality.
int gpsd_status(int quality) {
  switch (quality) {
    case 4: return 3;  // RTK fixed
    case 5: return 4;  // RTK float
    case 6: return 5;  // dead reckoning
    default: return quality;
  }
}

std::string type_of_line(const std::string& s) { return s.size() > 6 ? s.substr(3, 3) : s; }

/// gpsd reports at the end of a receiver cycle: the first report of class `cls` after entry
/// i and before the next sentence of the same type describes sentence i's epoch.
const nlohmann::json* find_report(const std::vector<ChkEntry>& entries, std::size_t i,
                                  const char* cls) {
  const std::string type = type_of_line(entries[i].sentence);
  for (std::size_t j = i; j < entries.size(); ++j) {
    if (j > i && type_of_line(entries[j].sentence) == type) break;
    for (const auto& r : entries[j].reports) {
      if (r.is_object() && r.value("class", "") == cls) return &r;
    }
  }
  return nullptr;
}

class GpsdCapture : public ::testing::TestWithParam<const char*> {};

TEST_P(GpsdCapture, AgreesWithGpsdDecode) {
  const fs::path log = kNmeaDir / GetParam();
  if (!fs::exists(log)) GTEST_SKIP() << "missing " << log << " (shared data absent)";
  const auto entries = read_chk(fs::path(log.string() + ".chk"));
  ASSERT_FALSE(entries.empty());
  int compared = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const ChkEntry& e = entries[i];
    const ParseResult r = parse_nmea_line(e.sentence);
    ASSERT_NE(r.error, NmeaError::kBadChecksum) << e.sentence;
    ASSERT_NE(r.error, NmeaError::kMalformed) << e.sentence;
    if (!r.sentence) continue;
    const nlohmann::json* tpv = find_report(entries, i, "TPV");
    if (const auto* g = std::get_if<GgaSentence>(&*r.sentence); g && tpv && g->quality > 0) {
      // gpsd prints 9 decimals of degrees and 4 of metres.
      EXPECT_NEAR(g->latitude_deg, (*tpv)["lat"].get<double>(), 0.6e-9) << e.sentence;
      EXPECT_NEAR(g->longitude_deg, (*tpv)["lon"].get<double>(), 0.6e-9) << e.sentence;
      EXPECT_NEAR(g->height_m(), (*tpv)["altHAE"].get<double>(), 0.6e-4) << e.sentence;
      if (tpv->contains("status")) {
        EXPECT_EQ(gpsd_status(g->quality), (*tpv)["status"].get<int>()) << e.sentence;
      }
      ++compared;
    }
    if (const auto* m = std::get_if<RmcSentence>(&*r.sentence); m && tpv && m->valid) {
      if (m->speed_valid && tpv->contains("speed")) {
        EXPECT_NEAR(m->speed_mps, (*tpv)["speed"].get<double>(), 0.6e-3) << e.sentence;
      }
      if (m->course_valid && tpv->contains("track")) {
        EXPECT_NEAR(m->course_true_deg, (*tpv)["track"].get<double>(), 0.6e-4) << e.sentence;
      }
      EXPECT_NEAR(m->latitude_deg, (*tpv)["lat"].get<double>(), 0.6e-9) << e.sentence;
      ++compared;
    }
    const nlohmann::json* gst = find_report(entries, i, "GST");
    if (const auto* s = std::get_if<GstSentence>(&*r.sentence); s && gst) {
      EXPECT_NEAR(s->std_latitude_m, (*gst)["lat"].get<double>(), 0.6e-3);
      EXPECT_NEAR(s->std_longitude_m, (*gst)["lon"].get<double>(), 0.6e-3);
      EXPECT_NEAR(s->std_altitude_m, (*gst)["alt"].get<double>(), 0.6e-3);
      ++compared;
    }
    const nlohmann::json* att = find_report(entries, i, "ATT");
    if (const auto* h = std::get_if<HeadingSentence>(&*r.sentence); h && att && h->valid) {
      EXPECT_NEAR(h->heading_true_deg, (*att)["heading"].get<double>(), 0.6e-3);
      ++compared;
    }
  }
  EXPECT_GT(compared, 10);
}

/// The raw .log through the stream parser: every sentence counted, none rejected as bad.
TEST_P(GpsdCapture, StreamCountsMatchLines) {
  const fs::path log = kNmeaDir / GetParam();
  if (!fs::exists(log)) GTEST_SKIP() << "missing " << log << " (shared data absent)";
  std::ifstream in(log, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::map<std::string, int64_t> expected;  // type -> lines
  std::istringstream lines(bytes);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("$", 0) == 0 && line.size() > 6 && line[1] != 'P') ++expected[line.substr(3, 3)];
  }
  NmeaStreamParser p;
  p.feed(bytes, [](const NmeaSentence&) {});
  const auto& c = p.counters();
  const auto ok = [&](NmeaType t) { return c.ok[static_cast<int>(t)]; };
  EXPECT_EQ(ok(NmeaType::kGga), expected["GGA"]);
  EXPECT_EQ(ok(NmeaType::kRmc), expected["RMC"]);
  EXPECT_EQ(ok(NmeaType::kVtg), expected["VTG"]);
  EXPECT_EQ(ok(NmeaType::kGst), expected["GST"]);
  EXPECT_EQ(ok(NmeaType::kHdt), expected["HDT"]);
  EXPECT_EQ(ok(NmeaType::kThs), expected["THS"]);
  EXPECT_EQ(c.errors[static_cast<int>(NmeaError::kBadChecksum)], 0);
  EXPECT_EQ(c.errors[static_cast<int>(NmeaError::kMalformed)], 0);
}

INSTANTIATE_TEST_SUITE_P(Captures, GpsdCapture,
                         ::testing::Values("nmea-rtk.log", "skytraq-PX1172RH_DS.log",
                                           "ublox-zed-f9p-nmea.log"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (auto& ch : n) if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace orchard::firmware
