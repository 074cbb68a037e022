#include "firmware_host/drivers/nmea_parser.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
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
const fs::path kDialectDir = fs::path(ORCHARD_NMEA_DIALECT_DIR);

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

/// One receiver capture with gpsd's decode beside it.
struct Capture {
  const char* dialect;
  const char* file;
  bool shared;  ///< in ORCHARD_TEST_DATA_DIR/nmea (else committed under tests/data/gpsd)
};

fs::path capture_path(const Capture& c) {
  return c.shared ? kNmeaDir / c.file : kDialectDir / "gpsd" / c.file;
}

/// Our decode against gpsd's, sentence by sentence.
struct Agreement {
  int position_sentences = 0;  ///< GGA/GNS/RMC lines in the capture
  int decoded = 0;             ///< of those, decoded by us (not rejected)
  int with_position = 0;       ///< we report a position (GGA/GNS quality > 0, RMC status A)
  int gpsd_with_position = 0;  ///< of those, gpsd's TPV has lat/lon too
  int latlon_agree = 0;        ///< and agrees to gpsd's printed precision
  int heights_compared = 0;    ///< altitude present: altHAE (separation given) or altMSL
  int heights_agree = 0;
  int other_compared = 0;      ///< RMC speed/course, GST, HDT/THS heading values compared
  int other_agree = 0;
};

bool near(double a, double b, double tol) { return std::abs(a - b) <= tol; }

Agreement compare_with_gpsd(const std::vector<ChkEntry>& entries) {
  Agreement a;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const ChkEntry& e = entries[i];
    const std::string type = type_of_line(e.sentence);
    const bool position_type = type == "GGA" || type == "GNS" || type == "RMC";
    if (position_type) ++a.position_sentences;
    const ParseResult r = parse_nmea_line(e.sentence);
    if (!r.sentence) continue;
    if (position_type) ++a.decoded;
    const nlohmann::json* tpv = find_report(entries, i, "TPV");
    const auto gpsd_has_position = [&] { return tpv && tpv->contains("lat") && tpv->contains("lon"); };
    const auto latlon = [&](double lat, double lon) {
      ++a.with_position;
      if (!gpsd_has_position()) return;
      ++a.gpsd_with_position;
      // gpsd prints 9 decimals of degrees.
      if (near(lat, (*tpv)["lat"].get<double>(), 0.6e-9) &&
          near(lon, (*tpv)["lon"].get<double>(), 0.6e-9)) {
        ++a.latlon_agree;
      }
    };
    const GgaSentence* g = std::get_if<GgaSentence>(&*r.sentence);
    if (!g) g = std::get_if<GnsSentence>(&*r.sentence);
    if (g && g->position_valid && g->quality > 0) {
      latlon(g->latitude_deg, g->longitude_deg);
      if (type == "GGA" && tpv && tpv->contains("status")) {
        ++a.other_compared;
        if (gpsd_status(g->quality) == (*tpv)["status"].get<int>()) ++a.other_agree;
      }
      if (g->altitude_valid && tpv) {
        // gpsd fills a missing separation from its own geoid model: compare what the sentence
        // carries (HAE when the separation is given, MSL otherwise), to gpsd's 4 decimals.
        const char* key = g->geoid_separation_valid ? "altHAE" : "altMSL";
        const double ours = g->geoid_separation_valid ? g->height_m() : g->altitude_msl_m;
        if (tpv->contains(key)) {
          ++a.heights_compared;
          if (near(ours, (*tpv)[key].get<double>(), 0.6e-4)) ++a.heights_agree;
        }
      }
      if (!g->geoid_separation_valid && g->altitude_valid) {
        EXPECT_TRUE(!tpv || !tpv->contains("geoidSep") || tpv->contains("altMSL")) << e.sentence;
      }
    }
    if (const auto* m = std::get_if<RmcSentence>(&*r.sentence); m && m->valid && m->position_valid) {
      latlon(m->latitude_deg, m->longitude_deg);
      if (tpv && m->speed_valid && tpv->contains("speed")) {
        ++a.other_compared;
        if (near(m->speed_mps, (*tpv)["speed"].get<double>(), 0.6e-3)) ++a.other_agree;
      }
      if (tpv && m->course_valid && tpv->contains("track")) {
        ++a.other_compared;
        if (near(m->course_true_deg, (*tpv)["track"].get<double>(), 0.6e-4)) ++a.other_agree;
      }
    }
    if (const auto* s = std::get_if<GstSentence>(&*r.sentence); s && s->std_valid) {
      if (const nlohmann::json* gst = find_report(entries, i, "GST"); gst && gst->contains("lat")) {
        ++a.other_compared;
        if (near(s->std_latitude_m, (*gst)["lat"].get<double>(), 0.6e-3) &&
            near(s->std_longitude_m, (*gst)["lon"].get<double>(), 0.6e-3)) {
          ++a.other_agree;
        }
      }
    }
    if (const auto* h = std::get_if<HeadingSentence>(&*r.sentence); h && h->valid) {
      if (const nlohmann::json* att = find_report(entries, i, "ATT"); att && att->contains("heading")) {
        ++a.other_compared;
        if (near(h->heading_true_deg, (*att)["heading"].get<double>(), 0.6e-3)) ++a.other_agree;
      }
    }
  }
  return a;
}

class GpsdCapture : public ::testing::TestWithParam<Capture> {};

TEST_P(GpsdCapture, AgreesWithGpsdDecode) {
  const fs::path log = capture_path(GetParam());
  if (!fs::exists(log)) GTEST_SKIP() << "missing " << log << " (shared data absent)";
  const auto entries = read_chk(fs::path(log.string() + ".chk"));
  ASSERT_FALSE(entries.empty());
  for (const ChkEntry& e : entries) {
    const ParseResult r = parse_nmea_line(e.sentence);
    EXPECT_NE(r.error, NmeaError::kBadChecksum) << e.sentence;
    EXPECT_NE(r.error, NmeaError::kMalformed) << e.sentence;
  }
  const Agreement a = compare_with_gpsd(entries);
  // The figures the issue asks for, per receiver dialect.
  std::printf("[dialect] %-10s %-26s position sentences %3d, decoded %3d, with a fix %3d; "
              "gpsd gives a position for %3d, lat/lon agree %3d; heights agree %d/%d; "
              "quality/speed/course/GST/heading agree %d/%d\n",
              GetParam().dialect, GetParam().file, a.position_sentences, a.decoded,
              a.with_position, a.gpsd_with_position, a.latlon_agree, a.heights_agree,
              a.heights_compared, a.other_agree, a.other_compared);
  EXPECT_EQ(a.decoded, a.position_sentences);
  EXPECT_EQ(a.latlon_agree, a.gpsd_with_position);
  EXPECT_EQ(a.heights_agree, a.heights_compared);
  EXPECT_EQ(a.other_agree, a.other_compared);
}

/// The raw .log through the stream parser: every sentence counted, none rejected as bad.
TEST_P(GpsdCapture, StreamCountsMatchLines) {
  const fs::path log = capture_path(GetParam());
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
  EXPECT_EQ(ok(NmeaType::kGns), expected["GNS"]);
  EXPECT_EQ(ok(NmeaType::kRmc), expected["RMC"]);
  EXPECT_EQ(ok(NmeaType::kVtg), expected["VTG"]);
  EXPECT_EQ(ok(NmeaType::kGst), expected["GST"]);
  EXPECT_EQ(ok(NmeaType::kHdt), expected["HDT"]);
  EXPECT_EQ(ok(NmeaType::kThs), expected["THS"]);
  EXPECT_EQ(c.errors[static_cast<int>(NmeaError::kBadChecksum)], 0);
  EXPECT_EQ(c.errors[static_cast<int>(NmeaError::kMalformed)], 0);
}

INSTANTIATE_TEST_SUITE_P(
    Captures, GpsdCapture,
    ::testing::Values(Capture{"Trimble", "nmea-rtk.log", true},
                      Capture{"Skytraq", "skytraq-PX1172RH_DS.log", true},
                      Capture{"u-blox", "ublox-zed-f9p-nmea.log", true},
                      Capture{"u-blox", "ublox-zed-f9r.log", false},
                      Capture{"u-blox", "ublox-f9p-hpnmea.log", false},
                      Capture{"u-blox", "ublox-neo-m9n-nmea.log", false},
                      Capture{"Septentrio", "polarx2.log", false},
                      Capture{"Unicore", "unicore-um621.log", false},
                      Capture{"Hemisphere", "hemi.log", false},
                      Capture{"SAAB", "saab-r4.log", false}),
    [](const auto& info) {
      std::string n = info.param.file;
      for (auto& ch : n) if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

/// Sentences of a committed capture without a gpsd decode (comment lines skipped).
std::vector<std::string> sentences_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("$", 0) == 0) out.push_back(line);
  }
  return out;
}

double dm(double degrees, double minutes) { return degrees + minutes / 60.0; }

TEST(NmeaDialects, HemisphereVs100HandDecoded) {
  const auto lines = sentences_of(kDialectDir / "hemisphere-vs100.log");
  ASSERT_EQ(lines.size(), 49u);
  const auto line_with = [&](const std::string& text) {
    for (const auto& l : lines) {
      if (l.find(text) != std::string::npos) return l;
    }
    return std::string();
  };
  std::map<NmeaType, int> n;
  for (const auto& l : lines) {
    const ParseResult r = parse_nmea_line(l);
    ASSERT_NE(r.error, NmeaError::kBadChecksum) << l;
    ASSERT_NE(r.error, NmeaError::kMalformed) << l;
    if (r.sentence) ++n[type_of(*r.sentence)];
  }
  EXPECT_EQ(n[NmeaType::kGga], 6);
  EXPECT_EQ(n[NmeaType::kHdt], 6);
  EXPECT_EQ(n[NmeaType::kRmc], 6);
  EXPECT_EQ(n[NmeaType::kGst], 4);
  const auto g = std::get<GgaSentence>(*parse_nmea_line(lines[1]).sentence);
  EXPECT_NEAR(g.latitude_deg, dm(15, 41.31258893), 1e-12);
  EXPECT_NEAR(g.longitude_deg, -dm(51, 30.51204125), 1e-12);
  EXPECT_EQ(g.quality, 2);
  EXPECT_NEAR(g.height_m(), 9.2 - 37.6, 1e-9);
  const auto low = std::get<GgaSentence>(*parse_nmea_line(line_with("GPGGA,070000.00")).sentence);
  EXPECT_NEAR(low.altitude_msl_m, -0.4, 1e-12);  // a negative altitude at sea
  const auto h = std::get<HeadingSentence>(*parse_nmea_line(lines[0]).sentence);
  EXPECT_TRUE(h.valid);
  EXPECT_DOUBLE_EQ(h.heading_true_deg, 74.20);
  const auto s = std::get<GstSentence>(*parse_nmea_line(line_with("GPGST,195959.00")).sentence);
  EXPECT_DOUBLE_EQ(s.std_latitude_m, 0.26);
  EXPECT_DOUBLE_EQ(s.std_longitude_m, 0.36);
}

TEST(NmeaDialects, NovatelHandDecoded) {
  const auto lines = sentences_of(kDialectDir / "novatel-oem.log");
  ASSERT_EQ(lines.size(), 3u);
  const auto g = std::get<GgaSentence>(*parse_nmea_line(lines[0]).sentence);
  EXPECT_NEAR(g.latitude_deg, dm(51, 6.9792), 1e-12);
  EXPECT_NEAR(g.longitude_deg, -dm(114, 2.3003), 1e-12);
  EXPECT_EQ(g.quality, 2);
  EXPECT_EQ(g.satellites, 9);
  EXPECT_NEAR(g.height_m(), 1048.47 - 16.27, 1e-9);
  EXPECT_DOUBLE_EQ(g.age_of_corrections_s, 8.0);
  const auto invalid = std::get<GgaSentence>(*parse_nmea_line(lines[1]).sentence);
  EXPECT_EQ(invalid.quality, 0);
  EXPECT_DOUBLE_EQ(std::get<HeadingSentence>(*parse_nmea_line(lines[2]).sentence).heading_true_deg,
                   275.432);
}

/// The three sentences issue 14 quotes from receivers in use.
TEST(NmeaDialects, IssueExamplesParse) {
  // SAAB R4: quality, then every later field empty.
  const auto a = parse_nmea_line("$GPGGA,130711,5012.790800,N,00806.879600,W,2,,,,,,,*6A");
  ASSERT_TRUE(a.sentence) << static_cast<int>(a.error);
  const auto& ga = std::get<GgaSentence>(*a.sentence);
  EXPECT_TRUE(ga.position_valid);
  EXPECT_EQ(ga.quality, 2);
  EXPECT_NEAR(ga.latitude_deg, dm(50, 12.7908), 1e-12);
  EXPECT_NEAR(ga.longitude_deg, -dm(8, 6.8796), 1e-12);
  EXPECT_FALSE(ga.altitude_valid);
  EXPECT_EQ(ga.satellites, 0);
  // u-blox ZED-F9R: no station id field at all.
  const auto b = parse_nmea_line(
      "$GPGGA,231409.00,4503.9463100,N,00739.5437000,E,5,38,0.87,257.40,M,47.200,M,*4B");
  ASSERT_TRUE(b.sentence) << static_cast<int>(b.error);
  const auto& gb = std::get<GgaSentence>(*b.sentence);
  EXPECT_EQ(gb.quality, 5);
  EXPECT_EQ(gb.satellites, 38);
  EXPECT_TRUE(gb.geoid_separation_valid);
  EXPECT_NEAR(gb.height_m(), 257.40 + 47.200, 1e-9);
  EXPECT_DOUBLE_EQ(gb.age_of_corrections_s, -1.0);
  // Empty geoid separation: an altitude, no separation (not a silent 0).
  const auto c = parse_nmea_line(
      "$GPGGA,204132.20,4205.733946,N,08802.040837,W,2,08,1.0,221.912,M,,,3,0138*14");
  ASSERT_TRUE(c.sentence) << static_cast<int>(c.error);
  const auto& gc = std::get<GgaSentence>(*c.sentence);
  EXPECT_TRUE(gc.altitude_valid);
  EXPECT_DOUBLE_EQ(gc.altitude_msl_m, 221.912);
  EXPECT_FALSE(gc.geoid_separation_valid);
  EXPECT_DOUBLE_EQ(gc.age_of_corrections_s, 3.0);
}

/// Tolerance stops where the data stops being sound.
TEST(NmeaDialects, StrictWhereUnsound) {
  const char* const malformed[] = {
      // Fields up to the quality are required.
      "GPGGA,130711,5012.7908,N,00806.8796,W",
      "GPRMC,130711.00,A,5012.7908,N,00806.8796",
      // A latitude without a hemisphere, or a bad quality, stays an error even with nothing after.
      "GPGGA,130711,5012.7908,,00806.8796,W,2",
      "GPGGA,130711,5012.7908,N,00806.8796,W,X",
      "GPGGA,130711,5012.7908,N,00806.8796,W,12",
      // A present field that is not a number is not "empty".
      "GPGGA,130711,5012.7908,N,00806.8796,W,4,1x",
      "GPGGA,130711,5012.7908,N,00806.8796,W,4,12,0.8,25.x,M",
      // Altitude in feet is not metres.
      "GPGGA,130711,5012.7908,N,00806.8796,W,4,12,0.8,25,F",
      "GNGNS,130711,5012.7908,N,00806.8796,W,QQ",
      "GPRMC,130711,Z,5012.7908,N,00806.8796,W",
  };
  for (const char* body : malformed) {
    EXPECT_EQ(parse_nmea_line(with_checksum(body)).error, NmeaError::kMalformed) << body;
  }
  // The shortest sound forms decode.
  const auto gga = parse_nmea_line(with_checksum("GPGGA,130711,5012.7908,N,00806.8796,W,4"));
  ASSERT_TRUE(gga.sentence);
  EXPECT_EQ(std::get<GgaSentence>(*gga.sentence).quality, 4);
  const auto rmc = parse_nmea_line(with_checksum("GPRMC,130711,A,5012.7908,N,00806.8796,W"));
  ASSERT_TRUE(rmc.sentence);
  EXPECT_TRUE(std::get<RmcSentence>(*rmc.sentence).valid);
  const auto gns = parse_nmea_line(with_checksum("GNGNS,130711,5012.7908,N,00806.8796,W,ER"));
  ASSERT_TRUE(gns.sentence);
  EXPECT_EQ(std::get<GnsSentence>(*gns.sentence).quality, 4);  // R beats E (dead reckoning)
}

/// The no-false-accept property holds for the short dialect forms too.
TEST(NmeaDialects, ShortFormsNeverFalselyAccept) {
  for (const std::string body : {"GPGGA,130711,5012.790800,N,00806.879600,W,2,,,,,,,",
                                 "GPGGA,231409.00,4503.9463100,N,00739.5437000,E,5,38,0.87,257.40,M,47.200,M,"}) {
    const std::string line = with_checksum(body);
    const auto original = std::get<GgaSentence>(*parse_nmea_line(line).sentence);
    for (std::size_t k = 1; k + 3 < line.size(); ++k) {
      for (int c = 0x20; c < 0x7F; ++c) {
        if (line[k] == c) continue;
        std::string m = line;
        m[k] = static_cast<char>(c);
        const ParseResult r = parse_nmea_line(m);
        EXPECT_FALSE(r.sentence.has_value()) << m;  // one substitution always breaks the XOR sum
      }
    }
    for (std::size_t n = 0; n + 1 < line.size(); ++n) {
      EXPECT_FALSE(parse_nmea_line(line.substr(0, n)).sentence) << n;
    }
    EXPECT_TRUE(original.position_valid);
  }
}

}  // namespace
}  // namespace orchard::firmware
