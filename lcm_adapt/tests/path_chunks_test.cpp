#include "lcm_adapt/path_chunks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string_view>

#include "wire_bytes.hpp"

namespace orchard::lcm_adapt {
namespace {

common::Path lane_path(int n) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(0.05 * i, 0.3 * std::sin(0.001 * i));
  return common::Path::from_points(pts, 1.0);
}

TEST(Crc32, PathChecksumSeesOneBitAnywhere) {
  common::Path p = lane_path(300);
  const uint32_t a = path_crc32(p.samples());
  p.mutable_samples()[217].speed_mps = std::nextafter(p[217].speed_mps, 2.0);
  EXPECT_NE(path_crc32(p.samples()), a);
}

TEST(MakeChunks, SplitsAndEachChunkIsUnder64KB) {
  const common::Path p = lane_path(2500);
  const auto chunks = make_chunks(p, 4, 10, 1000);
  ASSERT_EQ(chunks.size(), 3u);
  EXPECT_EQ(chunks[0].num_samples, 1000);
  EXPECT_EQ(chunks[2].num_samples, 500);
  for (const auto& c : chunks) {
    EXPECT_EQ(c.chunk_count, 3);
    EXPECT_EQ(c.total_samples, 2500);
    EXPECT_LT(c.getEncodedSize(), 60'000);
  }
  EXPECT_EQ(chunks[1].x_m[0], p[1000].x_m);
}

TEST(PathAssembler, AnyOrderWithDuplicatesGivesTheSamePath) {
  const common::Path p = lane_path(5321);
  auto chunks = make_chunks(p, 9, 0, 500);
  std::mt19937 rng(12);
  std::shuffle(chunks.begin(), chunks.end(), rng);
  chunks.push_back(chunks[3]);  // a duplicate in the middle of the stream
  std::swap(chunks.back(), chunks[5]);
  PathAssembler a({});
  int completed = 0, dup = 0;
  for (const auto& c : chunks) {
    const auto r = a.add(c, 1);
    ASSERT_NE(r.outcome, PathAssembler::Outcome::kInvalid) << r.error;
    completed += r.outcome == PathAssembler::Outcome::kCompleted;
    dup += r.outcome == PathAssembler::Outcome::kDuplicate;
  }
  EXPECT_EQ(completed, 1);
  EXPECT_EQ(dup, 1);
  EXPECT_TRUE(a.state().complete);
  const auto got = a.take();
  ASSERT_TRUE(got);
  ASSERT_EQ(got->size(), p.size());
  EXPECT_EQ(path_crc32(got->samples()), path_crc32(p.samples()));
  EXPECT_DOUBLE_EQ(a.state().length_m, p.length_m());
}

TEST(PathAssembler, LostChunkIsReportedAndRequested) {
  const auto chunks = make_chunks(lane_path(4000), 3, 0, 1000);
  PathAssembler a({});
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    if (i != 2) a.add(chunks[i], 100);
  }
  EXPECT_TRUE(a.assembling());
  EXPECT_EQ(a.state().missing(), 1);
  const orchard::path_request_t req = a.request(5);
  EXPECT_EQ(req.path_id, 3);
  ASSERT_EQ(req.num_missing, 1);
  EXPECT_EQ(req.missing[0], 2);
  EXPECT_FALSE(a.take());
  EXPECT_EQ(a.add(chunks[2], 200).outcome, PathAssembler::Outcome::kCompleted);
}

TEST(PathAssembler, ForeignChunkIsIgnoredAndCounted) {
  const auto first = make_chunks(lane_path(3000), 1, 0, 1000);
  const auto other = make_chunks(lane_path(2000), 2, 0, 1000);
  PathAssembler a({});
  a.add(first[0], 0);
  const auto r = a.add(other[1], 0);
  EXPECT_EQ(r.outcome, PathAssembler::Outcome::kForeign);
  EXPECT_EQ(a.foreign_chunks(), 1);
  EXPECT_EQ(a.state().path_id, 1);
  a.add(first[1], 0);
  EXPECT_EQ(a.add(first[2], 0).outcome, PathAssembler::Outcome::kCompleted);
  // Once complete, a new path id starts a new assembly.
  EXPECT_EQ(a.add(other[0], 0).outcome, PathAssembler::Outcome::kAccepted);
  EXPECT_EQ(a.state().path_id, 2);
}

TEST(PathAssembler, StallDropsTheAssembly) {
  const auto chunks = make_chunks(lane_path(3000), 1, 0, 1000);
  AssemblerConfig cfg;
  cfg.stall_timeout_s = 1.0;
  PathAssembler a(cfg);
  a.add(chunks[0], 0);
  EXPECT_FALSE(a.stalled(900'000'000));
  EXPECT_TRUE(a.stalled(1'100'000'000));
  a.drop();
  EXPECT_FALSE(a.assembling());
  const auto other = make_chunks(lane_path(2000), 2, 0, 1000);
  EXPECT_EQ(a.add(other[0], 0).outcome, PathAssembler::Outcome::kAccepted);
}

TEST(PathAssembler, BadChecksumOrHeaderNeverInstallsAPath) {
  auto chunks = make_chunks(lane_path(2000), 5, 0, 1000);
  chunks[1].x_m[10] += 0.01;  // the payload no longer matches the announced checksum
  PathAssembler a({});
  a.add(chunks[0], 0);
  const auto r = a.add(chunks[1], 0);
  EXPECT_EQ(r.outcome, PathAssembler::Outcome::kCorrupt);
  EXPECT_NE(r.error.find("checksum"), std::string::npos);
  EXPECT_FALSE(a.take());
  auto bad = make_chunks(lane_path(2000), 6, 0, 1000);
  bad[0].chunk_count = 7;
  EXPECT_EQ(a.add(bad[0], 0).outcome, PathAssembler::Outcome::kInvalid);
  bad = make_chunks(lane_path(2000), 6, 0, 1000);
  bad[0].total_samples = 2'000'000;  // over the limit: refused before any storage is taken
  bad[0].chunk_count = 2000;
  EXPECT_EQ(a.add(bad[0], 0).outcome, PathAssembler::Outcome::kInvalid);
}

TEST(PathChunkWire, HostileChunkCountIsRefused) {
  auto b = test::encode(make_chunks(lane_path(10), 1, 0, 1000)[0]);
  // num_samples after fingerprint, utime, path_id, frame "map", datum, sig, 4 int32, the crc.
  test::put_be_int32(b, 8 + 16 + 8 + 24 + 41 + 16 + 8, 100'000'000);
  const auto d = decode_path_chunk(b.data(), b.size(), Limits{});
  ASSERT_FALSE(d);
  EXPECT_NE(d.error.find("num_samples"), std::string::npos) << d.error;
}

}  // namespace
}  // namespace orchard::lcm_adapt
