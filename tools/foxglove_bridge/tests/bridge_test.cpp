// The bridge core: converts only what someone watches (plus the latched map/path), rate-limits
// LiDAR, counts bad bytes.
#include "tools/foxglove_bridge/bridge.hpp"
#include "lcm_adapt/encode.hpp"
#include "lcm_adapt/grid_chunks.hpp"

#include <gtest/gtest.h>
#include <orchard/grid_map_t.hpp>
#include <orchard/point_cloud_t.hpp>
#include <orchard/robot_pose_t.hpp>

#include <set>

#include "common/config.hpp"

namespace orchard::foxglove_bridge {
namespace {

struct Sent {
  uint32_t id;
  bool latch;
};

uint32_t id_of(const std::vector<WsChannel>& channels, const std::string& topic) {
  for (const WsChannel& c : channels) {
    if (c.topic == topic) return c.id;
  }
  ADD_FAILURE() << "no topic " << topic;
  return 0;
}

TEST(Bridge, ForwardsWatchedTopicsAndLatchesTheMap) {
  std::vector<Sent> sent;
  std::set<uint32_t> watched;
  Bridge b({}, [&](uint32_t id, uint64_t, std::string, bool l) { sent.push_back({id, l}); },
           [&](uint32_t id) { return watched.count(id) > 0; });
  const auto ch = b.channels();
  orchard::robot_pose_t pose{};
  pose.utime = 1;
  b.on_lcm("ROBOT_POSE", lcm_adapt::encode_message(pose), 1'000'000);
  EXPECT_TRUE(sent.empty());  // nobody watches
  watched.insert(id_of(ch, "/tf"));
  b.on_lcm("ROBOT_POSE", lcm_adapt::encode_message(pose), 1'100'000);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].id, id_of(ch, "/tf"));

  orchard::grid_map_t g;
  g.frame = "map";
  g.resolution_m = 0.1;
  g.width = 2;
  g.height = 1;
  g.num_cells = 2;
  g.cells = {0, 100};
  b.on_lcm("GRID_MAP", lcm_adapt::encode_message(g), 1'200'000);
  ASSERT_EQ(sent.size(), 2u);  // latched even when nobody watches yet
  EXPECT_TRUE(sent[1].latch);
}

TEST(Bridge, RateLimitsLidarAndCountsBadBytes) {
  int n = 0;
  Bridge b({}, [&](uint32_t, uint64_t, std::string, bool) { ++n; }, [](uint32_t) { return true; });
  orchard::point_cloud_t c{};
  c.sensor = "os1";
  for (int i = 0; i < 10; ++i) b.on_lcm("LIDAR_POINTS", lcm_adapt::encode_message(c), 1'000'000 + i * 100'000);
  EXPECT_EQ(n, 2);  // 1 s of 10 Hz sweeps at 2 Hz
  EXPECT_EQ(b.stats().rate_limited, 8u);
  const std::vector<uint8_t> junk{1, 2, 3};
  b.on_lcm("TRACKING", junk, 5);
  b.on_lcm("NOT_OURS", junk, 5);
  EXPECT_EQ(b.stats().undecodable, 1u);
  EXPECT_EQ(b.stats().unknown_channel, 1u);
  EXPECT_NE(b.stats().last_error.find("TRACKING"), std::string::npos);
}

// The online mapper publishes GRID_CHUNK: the bridge assembles it and latches the whole grid on
// the GRID_MAP topic, once, whether or not anyone watches yet.
TEST(Bridge, AssemblesGridChunksIntoTheLatchedMap) {
  std::vector<Sent> sent;
  std::vector<std::string> payloads;
  Bridge b({}, [&](uint32_t id, uint64_t, std::string json, bool l) {
             sent.push_back({id, l});
             payloads.push_back(std::move(json));
           },
           [](uint32_t) { return false; });
  common::OccupancyGrid g(64, 40, 0.05, 1.0, 2.0, 0);
  g.at(5, 7) = 100;
  const auto chunks = lcm_adapt::make_grid_chunks(g, 3, 1'000'000, {}, 512);
  ASSERT_EQ(chunks.size(), 5u);
  for (int pass = 0; pass < 2; ++pass) {  // published, then re-published unchanged
    for (const auto& c : chunks) b.on_lcm("GRID_CHUNK", lcm_adapt::encode_message(c), 2'000'000);
  }
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].id, id_of(b.channels(), "GRID_MAP"));
  EXPECT_TRUE(sent[0].latch);
  EXPECT_NE(payloads[0].find("\"column_count\":64"), std::string::npos);
  EXPECT_EQ(b.stats().unknown_channel, 0u);
  EXPECT_EQ(b.stats().undecodable, 0u);
}

/// The front door: built-in defaults equal the shipped file, --set overrides one key and leaves
/// the rest, an unknown key (file or --set) is an error naming it.
TEST(BridgeConfig, DefaultsEqualTheShippedFile) {
  const BridgeConfig a = load_bridge_config("");
  const BridgeConfig b =
      load_bridge_config(std::string(ORCHARD_SOURCE_DIR) + "/config/foxglove_bridge.yaml");
  EXPECT_TRUE(a == b);  // every field (a defaulted operator==: a new field is covered too)
  EXPECT_EQ(a.port, 8765);
}

TEST(BridgeConfig, SetOverridesAKeyOverTheFile) {
  const std::string shipped = std::string(ORCHARD_SOURCE_DIR) + "/config/foxglove_bridge.yaml";
  const BridgeConfig c = load_bridge_config(
      shipped, {"bind.port=9001", "limits.lidar_max_rate_hz=5", "lcm.url=memq://"});
  EXPECT_EQ(c.port, 9001);
  EXPECT_DOUBLE_EQ(c.lidar_max_rate_hz, 5.0);
  EXPECT_EQ(c.lcm_url, "memq://");
  EXPECT_EQ(c.address, load_bridge_config(shipped).address);  // untouched
}

TEST(BridgeConfig, UnknownOrOutOfRangeKeyIsAnErrorNamingIt) {
  const auto error_of = [](const std::vector<std::string>& overrides) -> std::string {
    try {
      load_bridge_config("", overrides);
    } catch (const common::ConfigError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  std::string what = error_of({"bind.prot=9001"});
  EXPECT_NE(what.find("bind.prot"), std::string::npos) << what;
  EXPECT_NE(what.find("--set"), std::string::npos) << what;
  what = error_of({"bind.port=70000"});
  EXPECT_NE(what.find("bind.port"), std::string::npos) << what;
  EXPECT_EQ(error_of({"bind.port=70"}), "(accepted)");
}

}  // namespace
}  // namespace orchard::foxglove_bridge
