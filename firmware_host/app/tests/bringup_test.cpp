// The bring-up checks' statistics against independent references: NmeaStreamParser's own
// counters over real receiver captures, hand-made sentences with their checksums computed here,
// AgileX frames from the protocol encoder over a socketpair, and the e-stop test double.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "firmware_host/app/bringup_checks.hpp"
#include "firmware_host/drivers/agilex_protocol.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::firmware {
namespace {

namespace fs = std::filesystem;

std::string with_checksum(const std::string& body) {
  unsigned x = 0;
  for (const char c : body) x ^= static_cast<unsigned char>(c);
  char buf[8];
  std::snprintf(buf, sizeof(buf), "*%02X", x);
  return "$" + body + buf + "\r\n";
}

std::string gga(double t, int quality) {
  char body[160];
  const int hh = static_cast<int>(t / 3600), mm = static_cast<int>(t / 60) % 60;
  std::snprintf(body, sizeof(body), "GPGGA,%02d%02d%05.2f,3704.452000,N,11755.066200,E,%d,12,0.8,"
                "50.0,M,-7.1,M,1.0,0001", hh, mm, t - hh * 3600 - mm * 60, quality);
  return with_checksum(body);
}

std::string hdt(double deg) {
  char body[64];
  std::snprintf(body, sizeof(body), "GPHDT,%.2f,T", deg);
  return with_checksum(body);
}

std::vector<fs::path> captures() {
  std::vector<fs::path> out;
  for (const fs::path& dir : {fs::path(ORCHARD_TEST_DATA_DIR) / "nmea",
                             fs::path(ORCHARD_SOURCE_DIR) / "firmware_host/drivers/tests/data/gpsd"}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (e.path().extension() == ".log") out.push_back(e.path());
    }
  }
  return out;
}


// Real receivers' output, fed in random pieces: the counts equal NmeaStreamParser's.
TEST(GnssCheck, CountsEqualTheStreamParserOnRealCaptures) {
  const auto files = captures();
  if (files.empty()) GTEST_SKIP() << "no NMEA captures in " << ORCHARD_TEST_DATA_DIR;
  std::mt19937 rng(14);
  for (const fs::path& f : files) {
    const std::string bytes = test_support::read_text(f);
    NmeaStreamParser reference;
    reference.feed(bytes, [](const NmeaSentence&) {});
    GnssCheck check{SafetyConfig{}};
    for (std::size_t at = 0; at < bytes.size();) {
      const std::size_t n = std::uniform_int_distribution<std::size_t>(1, 300)(rng);
      check.feed(std::string_view(bytes).substr(at, n), static_cast<double>(at) * 1e-4);
      at += n;
    }
    const GnssReport r = check.report(0.0, static_cast<double>(bytes.size()) * 1e-4);
    EXPECT_EQ(r.counters.ok, reference.counters().ok) << f;
    EXPECT_EQ(r.counters.errors, reference.counters().errors) << f;
    EXPECT_EQ(r.garbage_bytes, reference.counters().garbage_bytes) << f;
    int64_t decoded = 0;
    for (const auto& [type, a] : r.sentences) decoded += a.count;
    EXPECT_EQ(decoded, reference.counters().total_ok()) << f;
  }
}

TEST(GnssCheck, AnRtkFixedReceiverWithHeadingWouldRun) {
  GnssCheck check{SafetyConfig{}};
  for (int i = 0; i < 50; ++i) {  // 10 Hz for 5 s
    const double t = 0.1 * i;
    check.feed(gga(43200.0 + t, 4) + hdt(90.0), t);
  }
  const GnssReport r = check.report(0.0, 5.0);
  EXPECT_TRUE(r.would_run) << format_gnss_report(r);
  EXPECT_EQ(r.sentences.at("GGA").count, 50);
  EXPECT_EQ(r.sentences.at("HDT").count, 50);
  EXPECT_NEAR(r.sentences.at("GGA").rate_hz(r.duration_s), 10.0, 1e-9);
  EXPECT_EQ(r.quality_histogram.at(4), 50);
  EXPECT_NEAR(r.position_age_s, 0.1, 1e-9);
  EXPECT_NE(format_gnss_report(r).find("would run"), std::string::npos);
}

TEST(GnssCheck, FloatNoHeadingGapsAndBadLinesAreNamed) {
  GnssCheck check{SafetyConfig{}};
  std::string bad = gga(43200.0, 4);
  bad[bad.size() - 3] = bad[bad.size() - 3] == '0' ? '1' : '0';  // checksum off by one digit
  check.feed(bad, 0.0);
  check.feed(with_checksum("GPGSV,3,1,11,03,03,111,00"), 0.0);  // well-formed, not used
  for (int i = 0; i < 10; ++i) check.feed(gga(43201.0 + 0.1 * i, 5), 1.0 + 0.1 * i);
  check.feed(gga(43203.0, 5), 3.0);  // a 1.1 s gap
  const GnssReport r = check.report(0.0, 3.05);
  EXPECT_FALSE(r.would_run);
  ASSERT_EQ(r.errors.count("bad checksum"), 1u);
  EXPECT_EQ(r.errors.at("bad checksum").example, bad.substr(0, bad.size() - 2));
  EXPECT_EQ(r.not_decoded.at("GSV"), 1);
  const std::string text = format_gnss_report(r);
  EXPECT_NE(text.find("fix quality 5 is below"), std::string::npos) << text;
  EXPECT_NE(text.find("no heading"), std::string::npos) << text;
  EXPECT_NE(text.find("a gap of 1.10 s"), std::string::npos) << text;
  SafetyConfig float_ok;
  float_ok.allow_rtk_float = true;
  GnssCheck lenient(float_ok);
  for (int i = 0; i < 10; ++i) lenient.feed(gga(43201.0 + 0.1 * i, 5) + hdt(1.0), 0.1 * i);
  EXPECT_TRUE(lenient.report(0.0, 1.0).would_run) << format_gnss_report(lenient.report(0.0, 1.0));
}

TEST(CanCheck, FeedbackRatesAndUndecodableFrames) {
  CanCheck check{SafetyConfig{}};
  for (int i = 0; i < 100; ++i) {  // 50 Hz for 2 s
    const double t = 0.02 * i;
    check.add(encode_system_state({0, 1, 25.3, 0x0004, static_cast<uint8_t>(i)}), t);
    check.add(encode_motion_state({0.5, 0.1, 0.0, 0.0}), t);
  }
  can_frame odd{};
  odd.can_id = 0x7ff;
  odd.can_dlc = 8;
  check.add(odd, 1.0);
  CanReport r = check.report(0.0, 2.0);
  EXPECT_TRUE(r.feedback_ok) << format_can_report(r);
  EXPECT_EQ(r.frames.at(agilex::kSystemStateId).count, 100);
  EXPECT_NEAR(r.frames.at(agilex::kMotionStateId).rate_hz(r.duration_s), 50.0, 1e-9);
  EXPECT_EQ(r.errors.at("unknown id").example, "id 0x7ff dlc 8");
  EXPECT_EQ(r.error_bits_seen, 0x0004);
  EXPECT_NEAR(r.battery_v, 25.3, 0.05);
  // A chassis in e-stop, and a feedback stall longer than the timeout, are not OK.
  check.add(encode_system_state({1, 1, 25.3, 0, 0}), 2.0);
  r = check.report(0.0, 3.0);
  EXPECT_FALSE(r.feedback_ok);
  EXPECT_NE(format_can_report(r).find("e-stop"), std::string::npos);
  EXPECT_NE(format_can_report(r).find("0x221 (motion state): a gap"), std::string::npos);
}

// The unix-CAN double: a socketpair carrying struct can_frame; check-can sends nothing.
TEST(ListenCan, OverASocketpairAndNothingIsSent) {
  int sv[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, sv), 0);
  FdCanTransport can(sv[0], "socketpair");
  std::thread chassis([fd = sv[1]] {
    for (int i = 0; i < 40; ++i) {
      const can_frame f = encode_system_state({0, 1, 24.0, 0, static_cast<uint8_t>(i)});
      const can_frame m = encode_motion_state({0.0, 0.0, 0.0, 0.0});
      (void)!::send(fd, &f, sizeof(f), 0);
      (void)!::send(fd, &m, sizeof(m), 0);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  const CanReport r = listen_can(can, 1.0, SafetyConfig{}, steady_seconds());
  chassis.join();
  EXPECT_GE(r.frames.at(agilex::kSystemStateId).count, 20);
  EXPECT_GE(r.frames.at(agilex::kMotionStateId).count, 20);
  can_frame back{};
  EXPECT_LT(::recv(sv[1], &back, sizeof(back), MSG_DONTWAIT), 0);  // nothing was written
  EXPECT_EQ(errno, EAGAIN);
  EXPECT_EQ(can.counters().frames_tx, 0);
  ::close(sv[1]);
}

TEST(EstopCheck, SamplesTheLineThroughTheTestDouble) {
  FakeEstop line;
  std::thread press([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    line.set_pressed(true);
  });
  const EstopReport r = sample_estop(line, 0.4, 0.005, steady_seconds());
  press.join();
  EXPECT_FALSE(r.first_pressed);
  EXPECT_TRUE(r.last_pressed);
  EXPECT_EQ(r.changes, 1);
  EXPECT_GT(r.pressed_samples, 0);
  EXPECT_LT(r.pressed_samples, r.samples);
  EXPECT_NE(format_estop_report(r, "fake").find("PRESSED"), std::string::npos);
}

}  // namespace
}  // namespace orchard::firmware
