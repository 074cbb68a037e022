// The MCAP writer's record framing checked against the specification's layout
// (https://mcap.dev/spec) by an independent walk over the bytes: magic, opcode + uint64
// length framing, CRCs, chunk contents, message index offsets, summary offsets, footer.
#include "tools/foxglove/mcap_writer.hpp"

#include <gtest/gtest.h>
#include <lz4frame.h>
#include <zstd.h>

#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/crc32.hpp"

namespace orchard::foxglove {
namespace {

using Bytes = std::vector<uint8_t>;
using common::crc32;  // MCAP record CRCs (common/crc32.hpp)

struct Reader {  // little-endian cursor over a byte range
  const uint8_t* p;
  std::size_t n, pos = 0;
  uint64_t le(int bytes) {
    if (pos + bytes > n) throw std::out_of_range("read past the end");
    uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= uint64_t{p[pos + i]} << (8 * i);
    pos += bytes;
    return v;
  }
  std::string str() {
    const auto len = static_cast<std::size_t>(le(4));
    if (pos + len > n) throw std::out_of_range("string past the end");
    std::string s(reinterpret_cast<const char*>(p + pos), len);
    pos += len;
    return s;
  }
};

struct Record {
  uint8_t op;
  uint64_t offset;  ///< of the opcode byte
  Bytes content;
};

/// Splits a record sequence; fails the test if a length runs past the end.
std::vector<Record> split(const uint8_t* p, std::size_t n, uint64_t base) {
  std::vector<Record> out;
  std::size_t pos = 0;
  while (pos < n) {
    Reader r{p, n, pos};
    const auto op = static_cast<uint8_t>(r.le(1));
    const uint64_t len = r.le(8);
    EXPECT_LE(r.pos + len, n) << "record at " << base + pos << " overruns";
    if (r.pos + len > n) break;
    out.push_back({op, base + pos, Bytes(p + r.pos, p + r.pos + len)});
    pos = r.pos + len;
  }
  return out;
}

Bytes decompress(const std::string& kind, const Bytes& in, std::size_t size) {
  Bytes out(size);
  if (kind == "zstd") {
    EXPECT_EQ(ZSTD_decompress(out.data(), size, in.data(), in.size()), size);
  } else if (kind == "lz4") {
    LZ4F_dctx* ctx = nullptr;
    LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION);
    std::size_t dst = size, src = in.size();
    LZ4F_decompress(ctx, out.data(), &dst, in.data(), &src, nullptr);
    LZ4F_freeDecompressionContext(ctx);
    EXPECT_EQ(dst, size);
  } else {
    out = in;
  }
  return out;
}

/// A three-compression fixture: 60 messages on two channels written in several chunks, then
/// read back record by record against the MCAP specification.
class McapFraming : public ::testing::TestWithParam<ChunkCompression> {
 protected:
  void write_file() {
    std::ostringstream os;
    McapWriterConfig cfg;
    cfg.compression = GetParam();
    cfg.chunk_size_bytes = 600;  // several chunks
    McapWriter w(os, cfg);
    const uint16_t s = w.add_schema("test.Thing", "jsonschema", R"({"type":"object"})");
    a_ = w.add_channel(s, "A", "json", {{"k", "v"}});
    b_ = w.add_channel(0, "B", "lcm");
    for (int i = 0; i < 60; ++i) {
      const std::string msg = "{\"i\":" + std::to_string(i) + "}";
      const uint16_t c = i % 3 == 0 ? b_ : a_;
      const uint64_t t = 1'000'000'000ull + 10'000'000ull * i;
      w.write_message(c, t, t - 5, {reinterpret_cast<const uint8_t*>(msg.data()), msg.size()});
      times_[c].push_back(t);
    }
    stats_ = w.finish();
    file_ = os.str();
    p_ = reinterpret_cast<const uint8_t*>(file_.data());
  }

  /// Magic at both ends, Header first, Footer last, and the Footer's summary CRC over
  /// everything from the summary start up to the crc field.
  void check_framing_and_footer() {
    ASSERT_EQ(stats_.bytes_written, file_.size());
    ASSERT_GT(file_.size(), 16u);
    EXPECT_EQ(std::memcmp(p_, kMcapMagic, 8), 0);
    EXPECT_EQ(std::memcmp(p_ + file_.size() - 8, kMcapMagic, 8), 0);
    recs_ = split(p_ + 8, file_.size() - 16, 8);
    ASSERT_GE(recs_.size(), 5u);
    EXPECT_EQ(recs_.front().op, 0x01);  // Header
    EXPECT_EQ(recs_.back().op, 0x02);   // Footer
    Reader f{recs_.back().content.data(), recs_.back().content.size()};
    summary_start_ = f.le(8);
    summary_offset_start_ = f.le(8);
    const auto summary_crc = static_cast<uint32_t>(f.le(4));
    const uint64_t crc_end = recs_.back().offset + 1 + 8 + 16;
    EXPECT_EQ(crc32({p_ + summary_start_, crc_end - summary_start_}), summary_crc);
  }

  /// The data section: Data End's CRC, every chunk's CRC of its decompressed records, and the
  /// messages inside each chunk within its time range.
  void check_data_section() {
    uint64_t messages = 0;
    std::map<uint16_t, uint64_t> per_channel;
    bool data_end_seen = false;
    for (const Record& r : recs_) {
      if (r.offset >= summary_start_) break;
      if (r.op == 0x0F) {  // Data End: CRC of every byte before it
        Reader d{r.content.data(), r.content.size()};
        EXPECT_EQ(static_cast<uint32_t>(d.le(4)), crc32({p_, r.offset}));
        data_end_seen = true;
      }
      if (r.op != 0x06) continue;
      ++chunks_;
      Reader c{r.content.data(), r.content.size()};
      const uint64_t t0 = c.le(8), t1 = c.le(8), size = c.le(8);
      const auto crc = static_cast<uint32_t>(c.le(4));
      const std::string kind = c.str();
      EXPECT_EQ(kind, compression_name(GetParam()));
      const uint64_t packed_len = c.le(8);
      ASSERT_EQ(c.pos + packed_len, r.content.size());
      const Bytes packed(r.content.begin() + static_cast<long>(c.pos), r.content.end());
      const Bytes plain = decompress(kind, packed, size);
      EXPECT_EQ(crc32(plain), crc);
      plain_of_chunk_[r.offset] = plain;
      for (const Record& m : split(plain.data(), plain.size(), 0)) {
        if (m.op != 0x05) continue;
        Reader mr{m.content.data(), m.content.size()};
        const auto ch = static_cast<uint16_t>(mr.le(2));
        mr.le(4);
        const uint64_t t = mr.le(8);
        EXPECT_GE(t, t0);
        EXPECT_LE(t, t1);
        EXPECT_EQ(mr.le(8), t - 5);  // publish time
        ++messages;
        ++per_channel[ch];
      }
    }
    EXPECT_TRUE(data_end_seen);
    EXPECT_EQ(messages, 60u);
    EXPECT_EQ(per_channel[a_], 40u);
    EXPECT_EQ(per_channel[b_], 20u);
    EXPECT_EQ(chunks_, stats_.chunk_count);
    EXPECT_GT(chunks_, 2u);
  }

  /// Summary offsets point at groups of records of the named opcode.
  void check_summary_offsets() {
    std::map<uint8_t, int> groups;
    for (const Record& r : split(p_ + summary_offset_start_,
                                 recs_.back().offset - summary_offset_start_,
                                 summary_offset_start_)) {
      ASSERT_EQ(r.op, 0x0E);
      Reader so{r.content.data(), r.content.size()};
      const auto op = static_cast<uint8_t>(so.le(1));
      const uint64_t start = so.le(8), len = so.le(8);
      for (const Record& g : split(p_ + start, len, start)) EXPECT_EQ(g.op, op);
      ++groups[op];
    }
    EXPECT_EQ(groups[0x03], 1);
    EXPECT_EQ(groups[0x04], 1);
    EXPECT_EQ(groups[0x0B], 1);
    EXPECT_EQ(groups[0x08], 1);
  }

  /// Statistics agree with what was written; chunk indexes point at chunks and message
  /// indexes whose offsets land on messages with the indexed times.
  void check_statistics_and_indexes() {
    std::map<uint16_t, std::vector<uint64_t>> indexed_times;
    for (const Record& r :
         split(p_ + summary_start_, summary_offset_start_ - summary_start_, summary_start_)) {
      if (r.op == 0x0B) check_statistics(r);
      if (r.op == 0x08) check_chunk_index(r, indexed_times);
    }
    EXPECT_EQ(indexed_times[a_], times_[a_]);
    EXPECT_EQ(indexed_times[b_], times_[b_]);
  }

  void check_statistics(const Record& r) {
    Reader s2{r.content.data(), r.content.size()};
    EXPECT_EQ(s2.le(8), 60u);
    EXPECT_EQ(s2.le(2), 1u);  // schemas
    EXPECT_EQ(s2.le(4), 2u);  // channels
    s2.le(4);
    s2.le(4);
    EXPECT_EQ(s2.le(4), chunks_);
    EXPECT_EQ(s2.le(8), times_[b_].front());
    EXPECT_EQ(s2.le(8), times_[a_].back());
  }

  void check_chunk_index(const Record& r, std::map<uint16_t, std::vector<uint64_t>>& indexed) {
    Reader ci{r.content.data(), r.content.size()};
    ci.le(8);
    ci.le(8);
    const uint64_t chunk_start = ci.le(8), chunk_len = ci.le(8);
    EXPECT_EQ(p_[chunk_start], 0x06);
    Reader len_of{p_ + chunk_start + 1, 8};
    EXPECT_EQ(len_of.le(8) + 9, chunk_len);
    const uint64_t map_len = ci.le(4);
    for (uint64_t k = 0; k < map_len / 10; ++k) {
      const auto ch = static_cast<uint16_t>(ci.le(2));
      const uint64_t off = ci.le(8);
      ASSERT_EQ(p_[off], 0x07);  // a Message Index record
      Reader mi{p_ + off + 9, file_.size() - off - 9};
      EXPECT_EQ(mi.le(2), ch);
      const uint64_t entries = mi.le(4) / 16;
      const Bytes& plain = plain_of_chunk_[chunk_start];
      for (uint64_t e = 0; e < entries; ++e) {
        const uint64_t t = mi.le(8), at = mi.le(8);
        indexed[ch].push_back(t);
        ASSERT_LT(at + 1 + 8 + 2 + 4 + 8, plain.size());
        EXPECT_EQ(plain[at], 0x05);  // the offset lands on a Message record of that time
        Reader m{plain.data() + at + 1 + 8, 14};
        EXPECT_EQ(m.le(2), ch);
        m.le(4);
        EXPECT_EQ(m.le(8), t);
      }
    }
  }

  uint16_t a_ = 0, b_ = 0;
  std::map<uint16_t, std::vector<uint64_t>> times_;  ///< log times written, by channel
  McapStats stats_;
  std::string file_;
  const uint8_t* p_ = nullptr;
  std::vector<Record> recs_;
  uint64_t summary_start_ = 0, summary_offset_start_ = 0, chunks_ = 0;
  std::map<uint64_t, Bytes> plain_of_chunk_;  ///< decompressed chunk records by file offset
};

TEST_P(McapFraming, RecordsCrcsAndIndexesFollowTheSpec) {
  write_file();
  ASSERT_NO_FATAL_FAILURE(check_framing_and_footer());
  ASSERT_NO_FATAL_FAILURE(check_data_section());
  ASSERT_NO_FATAL_FAILURE(check_summary_offsets());
  check_statistics_and_indexes();
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapFraming,
                         ::testing::Values(ChunkCompression::kZstd, ChunkCompression::kLz4,
                                           ChunkCompression::kNone));

TEST(McapWriter, RejectsUnknownIdsAndUseAfterFinish) {
  std::ostringstream os;
  McapWriter w(os);
  EXPECT_THROW(w.add_channel(3, "X", "json"), std::invalid_argument);
  const uint16_t c = w.add_channel(0, "X", "json");
  EXPECT_THROW(w.write_message(9, 0, 0, {}), std::invalid_argument);
  w.finish();
  EXPECT_THROW(w.write_message(c, 0, 0, {}), std::logic_error);
}

}  // namespace
}  // namespace orchard::foxglove
