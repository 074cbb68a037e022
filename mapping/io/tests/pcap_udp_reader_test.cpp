#include <gtest/gtest.h>

#include <filesystem>

#include "mapping/io/pcap_udp_reader.hpp"
#include "pcap_writer.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::mapping::io {
namespace {

namespace fs = std::filesystem;
using testing::Bytes;
using testing::PcapWriter;

std::string temp_path(const test_support::TestDir& dir, const std::string& name) {
  return dir.file(name);
}

Bytes pattern(std::size_t n, int seed) {
  Bytes b(n);
  for (std::size_t i = 0; i < n; ++i) b[i] = static_cast<std::uint8_t>((i * 31 + seed) & 0xff);
  return b;
}

TEST(PcapUdpReader, ReassemblesFragmentsAndSkipsOtherTraffic) {
  const test_support::TestDir test_dir;
  PcapWriter w;
  w.udp(7502, pattern(3000, 1), 1480);
  Bytes arp(42, 0);
  arp[12] = 0x08;
  arp[13] = 0x06;
  w.record(arp);
  w.udp(7503, pattern(48, 2));
  Bytes broken(20, 0);  // Ethernet with an IPv4 header cut short
  broken[12] = 0x08;
  broken[14] = 0x45;
  w.record(broken);
  const std::string path = temp_path(test_dir, "mixed.pcap");
  w.save(path);

  PcapUdpReader r(path);
  auto a = r.next();
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->dst_port, 7502);
  EXPECT_EQ(a->payload, pattern(3000, 1));
  auto b = r.next();
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->dst_port, 7503);
  EXPECT_EQ(b->payload.size(), 48u);
  EXPECT_FALSE(r.next().has_value());
  EXPECT_TRUE(r.error().empty());
  EXPECT_EQ(r.stats().fragments, 3);
  EXPECT_EQ(r.stats().non_udp, 1);
  EXPECT_EQ(r.stats().malformed, 1);
  fs::remove(path);
}

TEST(PcapUdpReader, TruncatedRecordEndsTheStreamWithAnError) {
  const test_support::TestDir test_dir;
  PcapWriter w;
  w.udp(7502, pattern(500, 3));
  w.udp(7502, pattern(500, 4));
  const std::string path = temp_path(test_dir, "cut.pcap");
  w.save(path, w.bytes().size() - 100);
  PcapUdpReader r(path);
  EXPECT_TRUE(r.next().has_value());
  EXPECT_FALSE(r.next().has_value());
  EXPECT_NE(r.error().find("truncated"), std::string::npos) << r.error();
  EXPECT_FALSE(r.next().has_value());  // stays ended, no crash
  fs::remove(path);
}

TEST(PcapUdpReader, LostFragmentIsCountedNotDelivered) {
  const test_support::TestDir test_dir;
  PcapWriter w;
  w.udp(7502, pattern(3000, 5), 1480);
  const std::string path = temp_path(test_dir, "lost.pcap");
  // Drop the last fragment by cutting the file at the record boundary before it.
  const std::size_t last_record = 24 + 2 * (16 + 14 + 20 + 1480);
  w.save(path, last_record);
  PcapUdpReader r(path);
  EXPECT_FALSE(r.next().has_value());
  EXPECT_TRUE(r.error().empty());
  EXPECT_EQ(r.stats().incomplete_fragments, 1);
  fs::remove(path);
}

}  // namespace
}  // namespace orchard::mapping::io
