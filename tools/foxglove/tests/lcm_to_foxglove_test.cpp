// LCM -> Foxglove converters: field values survive, packed bytes decode to the inputs,
// bad bytes are reported and never throw.
#include "tools/foxglove/lcm_to_foxglove.hpp"
#include "lcm_adapt/encode.hpp"
#include "lcm_adapt/grid_chunks.hpp"
#include "lcm_adapt/path_chunks.hpp"

#include <gtest/gtest.h>
#include <orchard/grid_map_t.hpp>
#include <orchard/point_cloud_t.hpp>
#include <orchard/robot_pose_t.hpp>
#include <orchard/tracking_t.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <nlohmann/json.hpp>

namespace orchard::foxglove {
namespace {

using nlohmann::json;

std::vector<uint8_t> unbase64(const std::string& s) {  // independent decoder for the test
  auto val = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : 63;
  };
  std::vector<uint8_t> out;
  for (std::size_t i = 0; i + 3 < s.size(); i += 4) {
    const int v = (val(s[i]) << 18) | (val(s[i + 1]) << 12) |
                  (s[i + 2] == '=' ? 0 : val(s[i + 2]) << 6) |
                  (s[i + 3] == '=' ? 0 : val(s[i + 3]));
    out.push_back(static_cast<uint8_t>(v >> 16));
    if (s[i + 2] != '=') out.push_back(static_cast<uint8_t>(v >> 8));
    if (s[i + 3] != '=') out.push_back(static_cast<uint8_t>(v));
  }
  return out;
}

TEST(Base64, MatchesRfc4648Vectors) {
  auto b = [](const std::string& s) {
    return base64(reinterpret_cast<const uint8_t*>(s.data()), s.size());
  };
  EXPECT_EQ(b(""), "");
  EXPECT_EQ(b("f"), "Zg==");
  EXPECT_EQ(b("fo"), "Zm8=");
  EXPECT_EQ(b("foo"), "Zm9v");
  EXPECT_EQ(b("foobar"), "Zm9vYmFy");
}

TEST(LcmToFoxglove, GridCellsSurviveAsInt8Field) {
  orchard::grid_map_t m;
  m.utime = 1'700'000'000'000'000;
  m.frame = "map";
  m.resolution_m = 0.1;
  m.origin_x_m = -2.0;
  m.origin_y_m = 3.0;
  m.width = 3;
  m.height = 2;
  m.num_cells = 6;
  m.cells = {-1, 0, 100, 50, 0, -1};
  LcmToFoxglove c;
  const ConvertResult r = c.convert("GRID_MAP", lcm_adapt::encode_message(m), m.utime);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_EQ(c.topics()[r.messages[0].topic_index].schema.name, "foxglove.Grid");
  const json j = json::parse(r.messages[0].json);
  EXPECT_EQ(j["column_count"], 3);
  EXPECT_DOUBLE_EQ(j["cell_size"]["x"], 0.1);
  EXPECT_DOUBLE_EQ(j["pose"]["position"]["x"], -2.0);
  EXPECT_EQ(j["fields"][0]["type"], 2);  // INT8
  const std::vector<uint8_t> cells = unbase64(j["data"]);
  ASSERT_EQ(cells.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(static_cast<int8_t>(cells[i]), m.cells[i]);
  EXPECT_EQ(j["timestamp"]["sec"], 1'700'000'000);
}

TEST(LcmToFoxglove, PointCloudBytesDecodeToThePoints) {
  orchard::point_cloud_t m{};
  m.utime = 5'000'000;
  m.sensor = "os1-64";
  m.num_points = 2;
  m.x = {1.5f, -2.0f};
  m.y = {0.25f, 4.0f};
  m.z = {-0.5f, 1.0f};
  m.intensity = {10.0f, 20.0f};
  m.ring = {3, 60};
  m.time_offset_s = {0.0f, 0.05f};
  m.pose_valid = 0;
  LcmToFoxglove c;
  const ConvertResult r = c.convert("LIDAR_POINTS", lcm_adapt::encode_message(m), m.utime);
  ASSERT_TRUE(r.ok) << r.error;
  const json j = json::parse(r.messages.at(0).json);
  EXPECT_EQ(j["frame_id"], "os1-64");
  const uint32_t stride = j["point_stride"];
  const std::vector<uint8_t> d = unbase64(j["data"]);
  ASSERT_EQ(d.size(), 2 * stride);
  for (std::size_t i = 0; i < 2; ++i) {
    float x, z;
    uint16_t ring;
    std::memcpy(&x, d.data() + i * stride + static_cast<uint32_t>(j["fields"][0]["offset"]), 4);
    std::memcpy(&z, d.data() + i * stride + static_cast<uint32_t>(j["fields"][2]["offset"]), 4);
    std::memcpy(&ring, d.data() + i * stride + static_cast<uint32_t>(j["fields"][4]["offset"]), 2);
    EXPECT_EQ(x, m.x[i]);
    EXPECT_EQ(z, m.z[i]);
    EXPECT_EQ(ring, m.ring[i]);
  }
}

TEST(LcmToFoxglove, PoseGivesPoseInFrameAndTransformWithTheYaw) {
  orchard::robot_pose_t m{};
  m.utime = 7'000'000;
  m.x_m = 1.0;
  m.y_m = 2.0;
  m.yaw_rad = 1.2;
  LcmToFoxglove c;
  const ConvertResult r = c.convert("SIM_TRUTH", lcm_adapt::encode_message(m), m.utime);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.messages.size(), 2u);
  const json pose = json::parse(r.messages[0].json);
  const json tf = json::parse(r.messages[1].json);
  EXPECT_EQ(c.topics()[r.messages[1].topic_index].topic, "/tf");
  EXPECT_EQ(tf["child_frame_id"], "base_truth");
  const double qz = pose["pose"]["orientation"]["z"], qw = pose["pose"]["orientation"]["w"];
  EXPECT_NEAR(2.0 * std::atan2(qz, qw), 1.2, 1e-12);
  EXPECT_DOUBLE_EQ(tf["translation"]["y"], 2.0);
}

TEST(LcmToFoxglove, TrackingFieldsForPlotsAndTrackMarkersEverySegment) {
  LcmToFoxglove c;  // 1 s segments
  int markers = 0;
  for (int i = 0; i < 25; ++i) {  // 2.4 s at 10 Hz
    orchard::tracking_t m{};
    m.utime = 1'000'000 + i * 100'000;
    m.lateral_error_m = 0.01 * i;
    m.x_m = 0.1 * i;
    const ConvertResult r = c.convert("TRACKING", lcm_adapt::encode_message(m), m.utime);
    ASSERT_TRUE(r.ok) << r.error;
    const json j = json::parse(r.messages.at(0).json);
    EXPECT_DOUBLE_EQ(j["lateral_error_m"], m.lateral_error_m);
    if (r.messages.size() == 2) {
      ++markers;
      const json s = json::parse(r.messages[1].json);
      EXPECT_EQ(s["entities"][0]["lines"][0]["points"].size(),
                s["entities"][0]["lines"][0]["colors"].size());
    }
  }
  EXPECT_EQ(markers, 2);
  // The generated schema types the fields the Plot panel graphs.
  const auto idx = c.primary_topic("TRACKING");
  ASSERT_TRUE(idx);
  const json schema = json::parse(c.topics()[*idx].schema.data);
  EXPECT_EQ(schema["properties"]["lateral_error_m"]["type"], "number");
  EXPECT_EQ(schema["properties"]["cycle"]["type"], "integer");
}

TEST(LcmToFoxglove, BadBytesAreReportedNotThrown) {
  LcmToFoxglove c;
  const std::vector<uint8_t> junk{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  for (const char* ch : {"GRID_MAP", "TRACKING", "PATH", "LIDAR_POINTS", "CONTROLLER_STATUS"}) {
    const ConvertResult r = c.convert(ch, junk, 1);
    EXPECT_TRUE(r.known_channel);
    EXPECT_FALSE(r.ok) << ch;
    EXPECT_NE(r.error.find("does not decode"), std::string::npos) << r.error;
    EXPECT_TRUE(r.messages.empty());
  }
  EXPECT_FALSE(c.convert("SOMEONE_ELSES", junk, 1).known_channel);
}

// The online mapper's grid arrives as GRID_CHUNK: the converter assembles the chunks (in any
// order) and shows the grid once, cell for cell; re-publications of it add nothing.
TEST(LcmToFoxglove, GridChunksAssembleIntoOneGridMessage) {
  common::OccupancyGrid g(37, 23, 0.05, -1.5, 2.25);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> value(-1, 100);
  for (int8_t& cell : g.cells) cell = static_cast<int8_t>(value(rng));
  auto chunks = lcm_adapt::make_grid_chunks(g, 42, 1'700'000'000'000'000, {}, 100);
  ASSERT_EQ(chunks.size(), 9u);  // ceil(851 / 100)
  std::shuffle(chunks.begin(), chunks.end(), rng);
  LcmToFoxglove c;
  std::vector<FoxgloveMessage> out;
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    const ConvertResult r = c.convert("GRID_CHUNK", lcm_adapt::encode_message(chunks[i]), 1'700'000'000'000'000);
    ASSERT_TRUE(r.known_channel);
    ASSERT_TRUE(r.ok) << r.error;
    if (i + 1 < chunks.size()) {
      EXPECT_TRUE(r.messages.empty()) << "grid shown before chunk " << i;
    }
    out.insert(out.end(), r.messages.begin(), r.messages.end());
  }
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(c.topics()[out[0].topic_index].topic, "GRID_MAP");
  EXPECT_EQ(c.topics()[out[0].topic_index].schema.name, "foxglove.Grid");
  const json j = json::parse(out[0].json);
  EXPECT_EQ(j["column_count"], 37);
  EXPECT_DOUBLE_EQ(j["cell_size"]["x"], 0.05);
  EXPECT_DOUBLE_EQ(j["pose"]["position"]["x"], -1.5);
  EXPECT_DOUBLE_EQ(j["pose"]["position"]["y"], 2.25);
  const std::vector<uint8_t> cells = unbase64(j["data"]);
  ASSERT_EQ(cells.size(), g.cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) ASSERT_EQ(static_cast<int8_t>(cells[i]), g.cells[i]) << i;
  // The mapper re-publishes an unchanged grid under the same id: nothing new to show.
  for (const auto& chunk : chunks) {
    EXPECT_TRUE(c.convert("GRID_CHUNK", lcm_adapt::encode_message(chunk), 1).messages.empty());
  }
  EXPECT_EQ(c.chunk_stats().grid_chunks, 18u);
  EXPECT_EQ(c.chunk_stats().grids_assembled, 1u);
  EXPECT_EQ(c.chunk_stats().duplicates, 9u);
}

TEST(LcmToFoxglove, CorruptOrMissingGridChunksShowNoGrid) {
  common::OccupancyGrid g(20, 10, 0.1, 0.0, 0.0, 0);
  auto chunks = lcm_adapt::make_grid_chunks(g, 7, 1, {}, 50);
  ASSERT_EQ(chunks.size(), 4u);
  chunks[2].cells[3] = 100;  // a flipped cell: the whole-grid CRC must catch it
  LcmToFoxglove c;
  std::size_t shown = 0;
  std::string error;
  for (const auto& chunk : chunks) {
    const ConvertResult r = c.convert("GRID_CHUNK", lcm_adapt::encode_message(chunk), 1);
    shown += r.messages.size();
    if (!r.ok) error = r.error;
  }
  EXPECT_EQ(shown, 0u);
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(c.chunk_stats().refused, 1u);
  // A grid missing its last chunk is never shown either.
  const auto good = lcm_adapt::make_grid_chunks(g, 8, 1, {}, 50);
  for (std::size_t i = 0; i + 1 < good.size(); ++i) {
    EXPECT_TRUE(c.convert("GRID_CHUNK", lcm_adapt::encode_message(good[i]), 1).messages.empty());
  }
  EXPECT_EQ(c.chunk_stats().grids_assembled, 0u);
  const std::vector<uint8_t> junk{1, 2, 3};
  const ConvertResult bad = c.convert("GRID_CHUNK", junk, 1);
  EXPECT_TRUE(bad.known_channel);
  EXPECT_FALSE(bad.ok);
}

// The planner's path arrives as PATH_CHUNK: shown once as the PATH scene, every sample a point.
TEST(LcmToFoxglove, PathChunksAssembleIntoOnePathScene) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 2500; ++i) pts.emplace_back(0.05 * i, std::sin(0.002 * i));
  const common::Path p = common::Path::from_points(pts, 1.0);
  auto chunks = lcm_adapt::make_chunks(p, 11, 1'700'000'000'000'000, 1000);
  ASSERT_EQ(chunks.size(), 3u);
  std::swap(chunks[0], chunks[2]);
  LcmToFoxglove c;
  std::vector<FoxgloveMessage> out;
  for (const auto& chunk : chunks) {
    const ConvertResult r = c.convert("PATH_CHUNK", lcm_adapt::encode_message(chunk), 1'700'000'000'000'000);
    ASSERT_TRUE(r.ok) << r.error;
    out.insert(out.end(), r.messages.begin(), r.messages.end());
  }
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(c.topics()[out[0].topic_index].topic, "PATH");
  const json j = json::parse(out[0].json);
  const json& line = j["entities"][0]["lines"][0];
  ASSERT_EQ(line["points"].size(), p.size());
  for (std::size_t i : {std::size_t{0}, std::size_t{1234}, p.size() - 1}) {
    EXPECT_DOUBLE_EQ(line["points"][i]["x"], p[i].x_m);
    EXPECT_DOUBLE_EQ(line["points"][i]["y"], p[i].y_m);
  }
  EXPECT_EQ(j["entities"][0]["metadata"][0]["value"], "11");
  for (const auto& chunk : chunks) {  // the planner re-publishes until the controller holds it
    EXPECT_TRUE(c.convert("PATH_CHUNK", lcm_adapt::encode_message(chunk), 1).messages.empty());
  }
  EXPECT_EQ(c.chunk_stats().paths_assembled, 1u);
}

// A chunk of another path while one is half assembled is counted as foreign (not an error, not
// shown), a chunk already held as a duplicate; the path being assembled still completes.
TEST(LcmToFoxglove, PathChunksOfAnotherPathWhileAssemblingAreCountedForeign) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 30; ++i) pts.emplace_back(0.1 * i, 0.0);
  const common::Path p = common::Path::from_points(pts, 1.0);
  const auto first = lcm_adapt::make_chunks(p, 5, 1, 10);
  const auto other = lcm_adapt::make_chunks(p, 6, 1, 10);
  ASSERT_EQ(first.size(), 3u);
  LcmToFoxglove c;
  std::size_t shown = 0;
  for (const auto* chunk : {&first[0], &first[0], &other[0], &first[1], &first[2]}) {
    const ConvertResult r = c.convert("PATH_CHUNK", lcm_adapt::encode_message(*chunk), 1);
    EXPECT_TRUE(r.ok) << r.error;
    shown += r.messages.size();
  }
  EXPECT_EQ(shown, 1u);
  const ChunkStats& st = c.chunk_stats();
  EXPECT_EQ(st.path_chunks, 5u);
  EXPECT_EQ(st.duplicates, 1u);
  EXPECT_EQ(st.foreign, 1u);
  EXPECT_EQ(st.paths_assembled, 1u);
  EXPECT_EQ(st.refused, 0u);
}

}  // namespace
}  // namespace orchard::foxglove
