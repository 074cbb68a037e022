#include "lcm_log/event_log.hpp"
#include "lcm_log/testing/drive_log.hpp"
#include "tests/support/test_dir.hpp"

#include <gtest/gtest.h>
#include <orchard/drive_cmd_t.hpp>
#include <orchard_lcm/channels.hpp>

#include <filesystem>
#include <lcm/lcm-cpp.hpp>

namespace orchard::lcm_log {
namespace {

using lcm_log::testing::drive_log;

TEST(EventLog, ReadsWhatLcmsOwnLogWriterWrote) {
  const test_support::TestDir test_dir;
  // Independent writer: LCM's own lcm::LogFile.
  const std::string path = test_dir.file("lcm_logfile.lcm");
  {
    lcm::LogFile log(path, "w");
    ASSERT_TRUE(log.good());
    for (int i = 0; i < 5; ++i) {
      std::vector<uint8_t> data(static_cast<std::size_t>(i + 3), static_cast<uint8_t>(i));
      lcm::LogEvent ev;
      ev.eventnum = i;
      ev.timestamp = 42 + i;
      ev.channel = "CH" + std::to_string(i);
      ev.datalen = static_cast<int32_t>(data.size());
      ev.data = data.data();
      ASSERT_EQ(log.writeEvent(&ev), 0);
    }
  }
  const EventLog log = read_event_log(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(log.ok());
  ASSERT_EQ(log.events.size(), 5u);
  EXPECT_EQ(log.events[3].channel, "CH3");
  EXPECT_EQ(log.events[3].timestamp_us, 45);
  EXPECT_EQ(log.events[3].data.size(), 6u);
  EXPECT_EQ(log.events[3].data[0], 3);
  EXPECT_EQ(log.events[0].offset_bytes, 0u);
}

TEST(EventLog, TruncatedLogKeepsGoodEventsAndNamesTheByte) {
  std::vector<std::size_t> offsets;
  std::vector<uint8_t> bytes = drive_log(10, &offsets);
  bytes.resize(offsets[7] + 31);  // cut inside event 7
  const EventLog log = parse_event_log(bytes);
  EXPECT_EQ(log.events.size(), 7u);
  ASSERT_EQ(log.errors.size(), 1u);
  EXPECT_TRUE(log.truncated);
  EXPECT_EQ(log.errors[0].offset_bytes, offsets[7]);
  EXPECT_NE(log.errors[0].message.find("at byte " + std::to_string(offsets[7])),
            std::string::npos);
  EXPECT_NE(log.errors[0].message.find("truncated"), std::string::npos);
}

TEST(EventLog, CorruptedSyncWordResynchronisesAtTheNextEvent) {
  std::vector<std::size_t> offsets;
  std::vector<uint8_t> bytes = drive_log(10, &offsets);
  bytes[offsets[4]] ^= 0xFF;      // break event 4's sync word
  bytes[offsets[6] + 23] = 0x7F;  // event 6: absurd channel length
  const EventLog log = parse_event_log(bytes);
  ASSERT_EQ(log.errors.size(), 2u);
  EXPECT_EQ(log.errors[0].offset_bytes, offsets[4]);
  EXPECT_NE(log.errors[0].message.find("bad sync word"), std::string::npos);
  EXPECT_EQ(log.errors[1].offset_bytes, offsets[6]);
  EXPECT_EQ(log.events.size(), 8u);
  EXPECT_EQ(log.events[4].event_number, 5);
  EXPECT_EQ(log.events[5].event_number, 7);
  EXPECT_FALSE(log.truncated);
  EXPECT_EQ(log.bytes_skipped, (offsets[5] - offsets[4]) + (offsets[7] - offsets[6]));
}

TEST(EventLog, WithoutResyncStopsAtTheFirstError) {
  std::vector<std::size_t> offsets;
  std::vector<uint8_t> bytes = drive_log(6, &offsets);
  bytes[offsets[2] + 1] = 0;
  const EventLog log = parse_event_log(bytes, {.resync = false});
  EXPECT_EQ(log.events.size(), 2u);
  ASSERT_EQ(log.errors.size(), 1u);
  EXPECT_EQ(log.errors[0].offset_bytes, offsets[2]);
}

TEST(EventLog, MissingFileThrowsNamingIt) {
  try {
    read_event_log("/nonexistent/run.lcm");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/run.lcm"), std::string::npos);
  }
}

}  // namespace
}  // namespace orchard::lcm_log
