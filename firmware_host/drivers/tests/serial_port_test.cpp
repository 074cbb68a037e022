#include "firmware_host/drivers/serial_port.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "firmware_host/drivers/gnss_fix.hpp"
#include "firmware_host/drivers/nmea_parser.hpp"

namespace orchard::firmware {
namespace {

struct Pty {
  Pty() {
    char name[128];
    EXPECT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
    slave_name = name;
  }
  ~Pty() {
    if (master >= 0) ::close(master);
    if (slave >= 0) ::close(slave);
  }
  void write(const std::string& s) const { ASSERT_EQ(::write(master, s.data(), s.size()), static_cast<ssize_t>(s.size())); }
  int master = -1, slave = -1;
  std::string slave_name;
};

std::string read_for(SerialPort& port, int ms) {
  std::string out;
  char buf[256];
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (std::chrono::steady_clock::now() < end) out.append(buf, port.read(buf, sizeof(buf), 20));
  return out;
}

TEST(SerialPort, RejectsBadConfig) {
  EXPECT_THROW(SerialPort({"/dev/null", 12345, 100}), std::invalid_argument);
  EXPECT_THROW(SerialPort({"", 115200, 100}), std::invalid_argument);
  SerialPort absent({"/dev/orchard-no-such-tty", 115200, 100});
  EXPECT_FALSE(absent.is_open());
  EXPECT_NE(absent.last_error().find("orchard-no-such-tty"), std::string::npos);
  SerialPort not_tty({"/dev/null", 115200, 100});
  EXPECT_FALSE(not_tty.is_open());  // tcgetattr fails: not a terminal
}

TEST(SerialPort, PtyEndToEndIntoParserAndFix) {
  Pty pty;
  SerialPort port({pty.slave_name, 115200, 50});
  ASSERT_TRUE(port.is_open()) << port.last_error();
  pty.write("garbage\r\n$GNGGA,003832.000,3704.4520000,N,11755.0662000,E,4,14,0.8,10.0,M,-5.0,M,1.0,0000*");
  // checksum computed below to keep the line honest
  const std::string body = "GNGGA,003832.000,3704.4520000,N,11755.0662000,E,4,14,0.8,10.0,M,-5.0,M,1.0,0000";
  uint8_t sum = 0;
  for (const char c : body) sum ^= static_cast<uint8_t>(c);
  char hex[8];
  std::snprintf(hex, sizeof(hex), "%02X\r\n", sum);
  pty.write(hex);
  pty.write("$GNHDT,90.00,T*");
  uint8_t s2 = 0;
  for (const char c : std::string("GNHDT,90.00,T")) s2 ^= static_cast<uint8_t>(c);
  std::snprintf(hex, sizeof(hex), "%02X\r\n", s2);
  pty.write(hex);
  const std::string bytes = read_for(port, 300);
  NmeaStreamParser parser;
  GnssFixBuilder builder(common::Datum{37.07420, 117.91777, 0.0});
  int published = 0;
  parser.feed(bytes, [&](const NmeaSentence& s) { published += builder.apply(s, 1) ? 1 : 0; });
  EXPECT_EQ(published, 2);
  const GnssFix& f = builder.fix();
  EXPECT_EQ(f.quality, 4);
  EXPECT_TRUE(f.heading_valid);
  EXPECT_NEAR(f.latitude_deg, 37 + 4.452 / 60, 1e-12);
  EXPECT_NEAR(f.height_m, 5.0, 1e-9);
  // 37.0742 N, 117.91777 E is the datum itself: (0, 0) within a millimetre.
  EXPECT_NEAR(f.east_m, 0.0, 1e-3);
  EXPECT_NEAR(f.north_m, 0.0, 1e-3);
  EXPECT_NEAR(f.up_m, 5.0, 1e-3);
}

TEST(SerialPort, ReopensWhenTheDeviceComesBack) {
  const std::string link = "/tmp/orchard_serial_test_" + std::to_string(::getpid());
  std::filesystem::remove(link);
  SerialPort port({link, 115200, 30});
  EXPECT_FALSE(port.is_open());
  for (int round = 0; round < 2; ++round) {
    auto pty = std::make_unique<Pty>();
    std::filesystem::create_symlink(pty->slave_name, link);
    ::close(pty->slave);  // only the port holds the slave
    pty->slave = -1;
    read_for(port, 100);  // reopens
    ASSERT_TRUE(port.is_open()) << port.last_error();
    pty->write("$GNHDT,1.0,T*00\r\n");
    EXPECT_NE(read_for(port, 100).find("GNHDT"), std::string::npos);
    pty.reset();  // the USB receiver is unplugged
    std::filesystem::remove(link);
    read_for(port, 100);
    EXPECT_FALSE(port.is_open()) << "round " << round;
  }
  EXPECT_EQ(port.opens(), 2);
}

}  // namespace
}  // namespace orchard::firmware
