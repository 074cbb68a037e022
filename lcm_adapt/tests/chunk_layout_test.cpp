#include "lcm_adapt/chunk_layout.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace orchard::lcm_adapt {
namespace {

// Every item lies in exactly one chunk, in order, and only the last chunk may be short.
TEST(ChunkLayout, CoversEveryItemOnceInOrder) {
  for (const int32_t total : {0, 1, 7, 999, 1000, 1001, 32768 * 3 + 5}) {
    for (const int per : {1, 3, 1000, 32768}) {
      const ChunkLayout l = ChunkLayout::of(total, per);
      ASSERT_GE(l.count, 1);
      std::vector<int> seen(static_cast<std::size_t>(total), 0);
      int32_t next = 0;
      for (int32_t i = 0; i < l.count; ++i) {
        EXPECT_EQ(l.first(i), next);
        if (i + 1 < l.count) {
          EXPECT_EQ(l.size(i), per);
        }
        for (int32_t j = 0; j < l.size(i); ++j) ++seen[static_cast<std::size_t>(l.first(i) + j)];
        next += l.size(i);
      }
      EXPECT_EQ(next, total) << total << " / " << per;
      for (const int s : seen) EXPECT_EQ(s, 1);
      // ceil(total / per), at least one.
      EXPECT_EQ(l.count, total == 0 ? 1 : (total + per - 1) / per);
    }
  }
}

TEST(ChunkLayout, ClampsPerChunkToOne) {
  const ChunkLayout l = ChunkLayout::of(5, 0);
  EXPECT_EQ(l.per_chunk, 1);
  EXPECT_EQ(l.count, 5);
}

// The receiver's check accepts exactly what the sender's layout produces.
TEST(ChunkPosition, AcceptsEveryChunkOfALayout) {
  const ChunkLayout l = ChunkLayout::of(2503, 1000);
  for (int32_t i = 0; i < l.count; ++i) {
    const ChunkPosition at{l.total, l.per_chunk, l.count, i};
    EXPECT_FALSE(check_chunk_position(at, "chunk_samples", 1000)) << i;
    EXPECT_EQ(at.expected_items(), l.size(i));
    const auto n = static_cast<std::size_t>(l.size(i));
    EXPECT_FALSE(check_chunk_items(at, l.size(i), {n, n}, "samples")) << i;
  }
}

TEST(ChunkPosition, NamesWhatIsWrong) {
  const auto why = [](ChunkPosition c, std::size_t max_per = 100) {
    return check_chunk_position(c, "chunk_cells", max_per).value_or("");
  };
  EXPECT_EQ(why({10, 0, 1, 0}), "chunk_cells 0 outside [1, 100]");
  EXPECT_EQ(why({10, 101, 1, 0}), "chunk_cells 101 outside [1, 100]");
  EXPECT_EQ(why({10, 4, 2, 0}), "chunk_count 2 should be 3");
  EXPECT_EQ(why({10, 4, 3, 3}), "chunk_index 3 outside [0, 3)");
  EXPECT_EQ(why({10, 4, 3, -1}), "chunk_index -1 outside [0, 3)");
  EXPECT_EQ(why({10, 4, 3, 2}), "");
}

TEST(ChunkPosition, ItemsMustMatchInCountAndInEveryArray) {
  const ChunkPosition last{10, 4, 3, 2};  // the last chunk carries 10 - 8 = 2 items
  EXPECT_EQ(last.expected_items(), 2);
  EXPECT_FALSE(check_chunk_items(last, 2, {2, 2, 2}, "samples"));
  EXPECT_EQ(check_chunk_items(last, 3, {2, 2, 2}, "samples").value_or(""),
            "chunk 2 holds 3 samples, expected 2");
  EXPECT_EQ(check_chunk_items(last, 2, {2, 1, 2}, "samples").value_or(""),
            "chunk 2 holds 2 samples, expected 2");
}

// The CRC records' bytes by hand: IEEE-754 1.0 = 0x3FF0000000000000, -2.5 = 0xC004000000000000,
// least significant byte first.
TEST(CrcRecordBytes, LittleEndianByHand) {
  std::array<unsigned char, 20> b{};
  put_le_doubles(&b[0], {1.0, -2.5});
  put_le(0x01020304u, 4, &b[16]);
  EXPECT_EQ(b, (std::array<unsigned char, 20>{0, 0, 0, 0, 0, 0, 0xF0, 0x3F,
                                              0, 0, 0, 0, 0, 0, 0x04, 0xC0,
                                              0x04, 0x03, 0x02, 0x01}));
}

}  // namespace
}  // namespace orchard::lcm_adapt
