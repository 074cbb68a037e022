// The streaming reader against the in-memory parser (same file, same events, same errors) and
// against the hostile logs: a header whose data length is INT_MIN (liblcm 1.3.1 does
// calloc(INT_MIN) and writes through it), a truncated tail, random damage.
#include <gtest/gtest.h>
#include <unistd.h>

#include <climits>
#include <filesystem>
#include <fstream>
#include <random>

#include "lcm_log/event_log.hpp"

namespace orchard::lcm_log {
namespace {
namespace fs = std::filesystem;

std::vector<uint8_t> make_log(int n, std::size_t data_bytes, std::vector<std::size_t>* offsets) {
  std::vector<uint8_t> out;
  for (int i = 0; i < n; ++i) {
    std::vector<uint8_t> data(data_bytes + static_cast<std::size_t>(i % 7));
    for (std::size_t k = 0; k < data.size(); ++k) data[k] = static_cast<uint8_t>(k * 31 + i);
    if (offsets) offsets->push_back(out.size());
    append_event(out, i, 1'000'000 + 20'000 * i, "CHANNEL_" + std::to_string(i % 3), data);
  }
  return out;
}

class ReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("orchard_lcm_log_reader_" + std::to_string(::getpid()) +
                                        "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::vector<uint8_t>& bytes) {
    const std::string path = (dir_ / "run.lcm").string();
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return path;
  }
  fs::path dir_;
};

struct Streamed {
  std::vector<EventView> events;  // channel/data checked while valid, then cleared
  std::vector<std::string> payload_digests;
  std::vector<LogError> errors;
  bool truncated = false;
  uint64_t skipped = 0;
};

std::string digest(const EventView& ev) {
  return std::string(ev.channel) + ":" + std::to_string(ev.data.size()) + ":" +
         std::to_string(ev.data.empty() ? -1 : ev.data.back());
}

Streamed stream(const std::string& path, const EventLogLimits& limits = {}) {
  EventLogReader reader(path, limits);
  Streamed s;
  while (auto ev = reader.next()) {
    s.payload_digests.push_back(digest(*ev));
    s.events.push_back(*ev);
  }
  s.errors = reader.errors();
  s.truncated = reader.truncated();
  s.skipped = reader.bytes_skipped();
  return s;
}

void expect_same(const Streamed& s, const EventLog& log) {
  ASSERT_EQ(s.events.size(), log.events.size());
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    EXPECT_EQ(s.events[i].offset_bytes, log.events[i].offset_bytes) << i;
    EXPECT_EQ(s.events[i].event_number, log.events[i].event_number) << i;
    EXPECT_EQ(s.events[i].timestamp_us, log.events[i].timestamp_us) << i;
    EXPECT_EQ(s.payload_digests[i], digest(log.events[i])) << i;
  }
  ASSERT_EQ(s.errors.size(), log.errors.size());
  for (std::size_t i = 0; i < s.errors.size(); ++i) {
    EXPECT_EQ(s.errors[i].offset_bytes, log.errors[i].offset_bytes) << i;
    EXPECT_EQ(s.errors[i].message, log.errors[i].message) << i;
  }
  EXPECT_EQ(s.truncated, log.truncated);
  EXPECT_EQ(s.skipped, log.bytes_skipped);
}

TEST_F(ReaderTest, StreamsEventsLargerThanItsBuffer) {
  std::vector<std::size_t> offsets;
  const std::vector<uint8_t> bytes = make_log(40, 150'000, &offsets);  // > the 64 KiB chunk
  const std::string path = write(bytes);
  const Streamed s = stream(path);
  expect_same(s, parse_event_log(bytes));
  EXPECT_EQ(s.events.size(), 40u);
  EXPECT_TRUE(s.errors.empty());
  const EventLog whole = read_event_log(path);
  ASSERT_EQ(whole.events.size(), 40u);
  EXPECT_EQ(whole.events[39].offset_bytes, offsets[39]);
  EXPECT_EQ(whole.events[39].channel, "CHANNEL_0");
  EXPECT_EQ(whole.events[39].data.size(), 150'000u + 39 % 7);
  EXPECT_LT(whole.bytes.size(), bytes.size());  // only channels and data are kept
}

TEST_F(ReaderTest, AnIntMinDataLengthIsAnErrorAtItsByteNotAnAllocation) {
  std::vector<std::size_t> offsets;
  std::vector<uint8_t> bytes = make_log(8, 40, &offsets);
  // Event 3's data length := INT_MIN (0x80000000), the probe that crashed orchard-eval.
  for (int k = 0; k < 4; ++k) bytes[offsets[3] + 24 + k] = k == 0 ? 0x80 : 0x00;
  const Streamed s = stream(write(bytes));
  expect_same(s, parse_event_log(bytes));
  ASSERT_EQ(s.errors.size(), 1u);
  EXPECT_EQ(s.errors[0].offset_bytes, offsets[3]);
  EXPECT_EQ(s.errors[0].message,
            "at byte " + std::to_string(offsets[3]) +
                ": implausible data length -2147483648; skipped " +
                std::to_string(offsets[4] - offsets[3]) + " bytes, resynchronised at byte " +
                std::to_string(offsets[4]));
  EXPECT_EQ(s.events.size(), 7u);
  EXPECT_FALSE(s.truncated);
}

TEST_F(ReaderTest, ATruncatedTailIsFlagged) {
  std::vector<std::size_t> offsets;
  std::vector<uint8_t> bytes = make_log(10, 100, &offsets);
  for (const std::size_t cut : {offsets[6] + 3, offsets[6] + 30, offsets[7] - 1}) {
    const std::vector<uint8_t> head(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(cut));
    const Streamed s = stream(write(head));
    expect_same(s, parse_event_log(head));
    EXPECT_TRUE(s.truncated) << cut;
    EXPECT_EQ(s.events.size(), 6u);
    ASSERT_EQ(s.errors.size(), 1u);
    EXPECT_EQ(s.errors[0].offset_bytes, offsets[6]);
    EXPECT_NE(s.errors[0].message.find("truncated"), std::string::npos) << s.errors[0].message;
  }
}

TEST_F(ReaderTest, RandomDamageGivesTheSameResultAsTheInMemoryParser) {
  std::mt19937 rng(15);
  const std::vector<uint8_t> good = make_log(30, 90, nullptr);
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<uint8_t> bytes = good;
    std::uniform_int_distribution<std::size_t> where(0, bytes.size() - 1);
    const int hits = 1 + trial % 6;
    for (int h = 0; h < hits; ++h) bytes[where(rng)] = static_cast<uint8_t>(rng());
    if (trial % 3 == 0) bytes.resize(where(rng));
    const EventLogLimits limits{.resync = trial % 5 != 0};
    expect_same(stream(write(bytes), limits), parse_event_log(bytes, limits));
  }
}

TEST_F(ReaderTest, WithoutResyncTheRestIsSkipped) {
  std::vector<std::size_t> offsets;
  std::vector<uint8_t> bytes = make_log(6, 20, &offsets);
  bytes[offsets[2] + 1] = 0;
  const Streamed s = stream(write(bytes), {.resync = false});
  expect_same(s, parse_event_log(bytes, {.resync = false}));
  EXPECT_EQ(s.events.size(), 2u);
  EXPECT_EQ(s.skipped, bytes.size() - offsets[2]);
}

TEST_F(ReaderTest, MissingDirectoryAndEmptyPaths) {
  EXPECT_THROW(EventLogReader((dir_ / "absent.lcm").string()), std::runtime_error);
  try {
    EventLogReader r(dir_.string());
    FAIL() << "a directory opened as a log";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("it is a directory"), std::string::npos) << e.what();
  }
  const Streamed empty = stream(write({}));
  EXPECT_TRUE(empty.events.empty());
  EXPECT_TRUE(empty.errors.empty());
  EXPECT_FALSE(empty.truncated);
}

}  // namespace
}  // namespace orchard::lcm_log
