#include "lcm_adapt/grid_chunks.hpp"

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <orchard_lcm/channels.hpp>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <atomic>
#include <chrono>
#include <cstring>
#include <random>
#include <thread>

#include "wire_bytes.hpp"

namespace orchard::lcm_adapt {
namespace {

// A plot-like grid: free ground, occupied rows every 60 cells, an unknown margin.
common::OccupancyGrid field_grid(int w, int h) {
  common::OccupancyGrid g(w, h, 0.05, -3.25, 12.5, common::OccupancyGrid::kFree);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (x < 5 || y < 5) g.at(x, y) = common::OccupancyGrid::kUnknown;
      else if (x % 60 < 3) g.at(x, y) = static_cast<int8_t>(50 + (x * 7 + y) % 51);
    }
  }
  return g;
}

orchard::datum_t datum() {
  orchard::datum_t d{};
  d.latitude_deg = 41.7;
  d.longitude_deg = -86.2;
  d.height_m = 210.5;
  return d;
}

void expect_same(const common::OccupancyGrid& a, const common::OccupancyGrid& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.resolution_m, b.resolution_m);
  EXPECT_EQ(a.origin_x_m, b.origin_x_m);
  EXPECT_EQ(a.origin_y_m, b.origin_y_m);
  EXPECT_TRUE(a.cells == b.cells);
}

TEST(GridCrc32, IsZlibCrcOverTheDocumentedLayout) {
  const common::OccupancyGrid g = field_grid(70, 40);
  const orchard::datum_t d = datum();
  // The layout of grid_chunks.hpp, written out independently: six LE doubles, two LE int32, cells.
  std::vector<unsigned char> bytes;
  for (double v : {g.resolution_m, g.origin_x_m, g.origin_y_m, d.latitude_deg, d.longitude_deg,
                   d.height_m}) {
    unsigned char b[8];
    std::memcpy(b, &v, 8);  // the build machine is little-endian (x86-64, aarch64)
    bytes.insert(bytes.end(), b, b + 8);
  }
  for (int32_t v : {g.width, g.height}) {
    unsigned char b[4];
    std::memcpy(b, &v, 4);
    bytes.insert(bytes.end(), b, b + 4);
  }
  for (int8_t c : g.cells) bytes.push_back(static_cast<unsigned char>(c));
  const auto ref = static_cast<uint32_t>(::crc32(0L, bytes.data(), static_cast<uInt>(bytes.size())));
  EXPECT_EQ(grid_crc32(g, d), ref);
  orchard::datum_t other = d;
  other.height_m += 0.001;
  EXPECT_NE(grid_crc32(g, other), ref);
}

TEST(MakeGridChunks, SplitsAndEachChunkIsUnder64KB) {
  const common::OccupancyGrid g = field_grid(500, 201);  // 100,500 cells
  const auto chunks = make_grid_chunks(g, 5, 10, datum(), 32'768);
  ASSERT_EQ(chunks.size(), 4u);  // ceil(100500 / 32768)
  EXPECT_EQ(chunks[3].num_cells, 100'500 - 3 * 32'768);
  for (const auto& c : chunks) {
    EXPECT_EQ(c.chunk_count, 4);
    EXPECT_EQ(c.total_cells, 100'500);
    EXPECT_LT(c.getEncodedSize(), 60'000);
    EXPECT_EQ(c.datum.height_m, 210.5);
  }
  EXPECT_EQ(chunks[1].cells[7], g.cells[32'768 + 7]);
}

TEST(GridAssembler, AnyOrderWithDuplicatesGivesTheSameGrid) {
  const common::OccupancyGrid g = field_grid(613, 307);
  auto chunks = make_grid_chunks(g, 9, 42, datum(), 10'000);
  std::mt19937 rng(3);
  std::shuffle(chunks.begin(), chunks.end(), rng);
  chunks.insert(chunks.begin() + 4, chunks[2]);  // a duplicate in the middle of the stream
  GridAssembler a({});
  int completed = 0, dup = 0;
  for (const auto& c : chunks) {
    const auto r = a.add(c);
    ASSERT_NE(r.outcome, GridAssembler::Outcome::kInvalid) << r.error;
    ASSERT_NE(r.outcome, GridAssembler::Outcome::kCorrupt) << r.error;
    completed += r.outcome == GridAssembler::Outcome::kCompleted;
    dup += r.outcome == GridAssembler::Outcome::kDuplicate;
  }
  EXPECT_EQ(completed, 1);
  EXPECT_EQ(dup, 1);
  const auto got = a.take();
  ASSERT_TRUE(got);
  EXPECT_EQ(got->grid_id, 9);
  EXPECT_EQ(got->utime_us, 42);
  EXPECT_EQ(got->datum.latitude_deg, 41.7);
  expect_same(got->grid, g);
  EXPECT_FALSE(a.take());
}

TEST(GridAssembler, AFlippedCellIsCorruptNotDelivered) {
  const common::OccupancyGrid g = field_grid(300, 100);
  auto chunks = make_grid_chunks(g, 2, 0, {}, 8'000);
  chunks[2].cells[123] = static_cast<int8_t>(chunks[2].cells[123] == 0 ? 100 : 0);
  GridAssembler a({});
  GridAssembler::Result last;
  for (const auto& c : chunks) last = a.add(c);
  EXPECT_EQ(last.outcome, GridAssembler::Outcome::kCorrupt);
  EXPECT_NE(last.error.find("checksum"), std::string::npos) << last.error;
  EXPECT_FALSE(a.take());
  EXPECT_FALSE(a.assembling());
}

TEST(GridAssembler, ANewerGridAbandonsAnIncompleteOne) {
  const common::OccupancyGrid old_grid = field_grid(300, 100);
  const common::OccupancyGrid new_grid = field_grid(320, 110);
  const auto a_chunks = make_grid_chunks(old_grid, 100, 0, {}, 8'000);
  const auto b_chunks = make_grid_chunks(new_grid, 101, 0, {}, 8'000);
  GridAssembler a({});
  a.add(a_chunks[0]);
  a.add(a_chunks[1]);  // chunk 2.. of the old grid are lost
  EXPECT_TRUE(a.assembling());
  GridAssembler::Result last;
  for (const auto& c : b_chunks) last = a.add(c);
  EXPECT_EQ(last.outcome, GridAssembler::Outcome::kCompleted);
  EXPECT_EQ(a.abandoned(), 1);
  const auto got = a.take();
  ASSERT_TRUE(got);
  expect_same(got->grid, new_grid);
}

TEST(GridAssembler, InconsistentChunksAreRefusedAndTheAssemblyKept) {
  const common::OccupancyGrid g = field_grid(300, 100);
  auto chunks = make_grid_chunks(g, 7, 0, {}, 8'000);
  GridAssembler a({});
  ASSERT_EQ(a.add(chunks[0]).outcome, GridAssembler::Outcome::kAccepted);
  orchard::grid_chunk_t short_chunk = chunks[1];
  short_chunk.cells.pop_back();
  short_chunk.num_cells -= 1;
  auto r = a.add(short_chunk);
  EXPECT_EQ(r.outcome, GridAssembler::Outcome::kInvalid);
  EXPECT_NE(r.error.find("holds 7999 cells, expected 8000"), std::string::npos) << r.error;
  orchard::grid_chunk_t moved = chunks[1];
  moved.origin_x_m += 1.0;  // same id, another header
  r = a.add(moved);
  EXPECT_EQ(r.outcome, GridAssembler::Outcome::kInvalid);
  EXPECT_NE(r.error.find("header differs"), std::string::npos) << r.error;
  orchard::grid_chunk_t huge = chunks[1];
  huge.width = 5000;
  huge.height = 5000;
  huge.total_cells = 25'000'000;
  r = a.add(huge);
  EXPECT_EQ(r.outcome, GridAssembler::Outcome::kInvalid);
  EXPECT_NE(r.error.find("more than the limit"), std::string::npos) << r.error;
  EXPECT_EQ(a.chunks_received(), 1);
  for (std::size_t i = 1; i < chunks.size(); ++i) r = a.add(chunks[i]);
  EXPECT_EQ(r.outcome, GridAssembler::Outcome::kCompleted);
}

TEST(DecodeGridChunk, RoundTripsAndRefusesHostileCounts) {
  const auto chunks = make_grid_chunks(field_grid(200, 100), 3, 99, datum(), 6'000);
  auto bytes = test::encode(chunks[1]);
  const auto ok = decode_grid_chunk(bytes.data(), bytes.size(), {});
  ASSERT_TRUE(ok) << ok.error;
  EXPECT_TRUE(ok.value->cells == chunks[1].cells);
  EXPECT_EQ(ok.value->datum.longitude_deg, -86.2);
  const auto cut = decode_grid_chunk(bytes.data(), bytes.size() - 10, {});
  EXPECT_FALSE(cut);
  // num_cells sits just before the cells: claim more than the per-chunk limit.
  const std::size_t at = bytes.size() - chunks[1].cells.size() - 4;
  test::put_be_int32(bytes, at, 1'000'000);
  const auto big = decode_grid_chunk(bytes.data(), bytes.size(), {});
  ASSERT_FALSE(big);
  EXPECT_NE(big.error.find("num_cells"), std::string::npos) << big.error;
}

// The paper's plot at 5 cm (2640 x 2880 cells, 7.6 MB) through two LCM sockets on this test's
// own port. As one grid_map_t it is about 120 LCM fragments that would all have to wait in a
// receive buffer of about 208 KB (the kernel default): lost. As paced chunks it arrives.
TEST(GridSender, APlotSizedGridArrivesWholeOverLcm) {
  const std::string url = "udpm://239.255.76.67:" + std::to_string(20000 + getpid() % 20000) + "?ttl=0";
  lcm::LCM tx(url), rx(url);
  ASSERT_TRUE(tx.good() && rx.good());
  const common::OccupancyGrid g = field_grid(2640, 2880);
  struct Sink {
    GridAssembler assembler{Limits{}};
    std::optional<AssembledGrid> got;
    std::atomic<bool> done{false};  // set by the LCM thread once `got` holds the grid
    void on(const lcm::ReceiveBuffer* rb, const std::string&) {
      const auto c = decode_grid_chunk(rb->data, rb->data_size, {});
      if (c && !done && assembler.add(*c.value).outcome == GridAssembler::Outcome::kCompleted) {
        got = assembler.take();
        done = true;
      }
    }
  } sink;
  rx.subscribe(channels::kGridChunk, &Sink::on, &sink);
  std::atomic<bool> stop{false};
  std::thread spin([&] {
    while (!stop) rx.handleTimeout(5);
  });
  GridSender sender(tx, {});
  // As the mapper does, the unchanged grid is published again each period (same grid id): a
  // chunk lost from one publication is filled from the next.
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t bytes = sender.send(g, 1000, datum());
  int publications = 1;
  double arrived_s = 0.0;
  for (; publications <= 5; ++publications) {
    if (publications > 1) sender.republish();
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (!stop && std::chrono::steady_clock::now() < until) {
      if (sink.done && !stop) {
        stop = true;
        arrived_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (stop) break;
  }
  stop = true;
  spin.join();
  ASSERT_TRUE(sink.got) << "no whole grid in 5 publications: " << sink.assembler.chunks_received()
                        << " of " << sink.assembler.chunk_count() << " chunks";
  std::printf("plot grid %d x %d: %zu bytes in %zu chunks, whole after %d publication(s), "
              "%.3f s from the first chunk sent (20 ms polling)\n",
              g.width, g.height, bytes, sender.chunk_count(), publications, arrived_s);
  EXPECT_EQ(sink.assembler.abandoned(), 0);
  expect_same(sink.got->grid, g);
  EXPECT_EQ(sender.chunk_count(), 233u);  // ceil(7,603,200 / 32,768)
  EXPECT_GT(bytes, g.cells.size());
  EXPECT_LT(bytes, g.cells.size() + 233 * 300);  // header overhead under 300 B a chunk
}

}  // namespace
}  // namespace orchard::lcm_adapt
