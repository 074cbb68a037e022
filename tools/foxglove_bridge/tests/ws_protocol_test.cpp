// Foxglove WebSocket protocol, server side: frames as the spec lays them out, and a client
// can subscribe/unsubscribe but nothing else.
#include "tools/foxglove_bridge/ws_protocol.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace orchard::foxglove_bridge {
namespace {

using nlohmann::json;

const std::vector<WsChannel> kChannels{{1, "TRACKING", "json", "orchard.tracking_t", "{}"},
                                       {2, "GRID_MAP", "json", "foxglove.Grid", "{}"}};

TEST(WsProtocol, ServerInfoOffersNoCapabilities) {
  const json j = json::parse(server_info_json("bridge", "s1"));
  EXPECT_EQ(j["op"], "serverInfo");
  EXPECT_EQ(j["name"], "bridge");
  EXPECT_TRUE(j["capabilities"].empty());  // no clientPublish, parameters, services
}

TEST(WsProtocol, AdvertiseListsEveryChannelWithSchema) {
  const json j = json::parse(advertise_json(kChannels));
  EXPECT_EQ(j["op"], "advertise");
  ASSERT_EQ(j["channels"].size(), 2u);
  EXPECT_EQ(j["channels"][1]["id"], 2);
  EXPECT_EQ(j["channels"][1]["topic"], "GRID_MAP");
  EXPECT_EQ(j["channels"][1]["schemaName"], "foxglove.Grid");
  EXPECT_EQ(j["channels"][1]["encoding"], "json");
  EXPECT_EQ(j["channels"][1]["schemaEncoding"], "jsonschema");
}

TEST(WsProtocol, MessageDataFrameIsOpcodeSubscriptionTimestampPayload) {
  const std::string f = message_data_frame(0x01020304u, 0x1122334455667788ull, "{}");
  ASSERT_EQ(f.size(), 1u + 4u + 8u + 2u);
  const auto* p = reinterpret_cast<const uint8_t*>(f.data());
  EXPECT_EQ(p[0], 0x01);
  EXPECT_EQ(p[1], 0x04);  // little-endian subscription id
  EXPECT_EQ(p[4], 0x01);
  EXPECT_EQ(p[5], 0x88);  // little-endian timestamp
  EXPECT_EQ(p[12], 0x11);
  EXPECT_EQ(f.substr(13), "{}");
}

TEST(WsProtocol, SubscribeAndUnsubscribe) {
  ClientSubscriptions s;
  auto r = apply_client_request(
      R"({"op":"subscribe","subscriptions":[{"id":7,"channelId":2},{"id":8,"channelId":1}]})",
      kChannels, s);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.new_subscriptions, (std::vector<uint32_t>{7, 8}));
  EXPECT_EQ(s.channel_of_subscription.at(7), 2u);
  r = apply_client_request(R"({"op":"unsubscribe","subscriptionIds":[7]})", kChannels, s);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(s.channel_of_subscription.size(), 1u);
}

TEST(WsProtocol, RefusesPublishingParametersServicesAndGarbage) {
  ClientSubscriptions s;
  for (const char* bad :
       {R"({"op":"advertise","channels":[{"id":1,"topic":"DRIVE_CMD","encoding":"json"}]})",
        R"({"op":"setParameters","parameters":[]})", R"({"op":"subscribe"})",
        R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":99}]})",
        R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})", "not json", "[]",
        R"({"nop":1})"}) {
    const ClientRequestResult r = apply_client_request(bad, kChannels, s);
    EXPECT_FALSE(r.ok) << bad;
    EXPECT_FALSE(r.error.empty());
  }
  EXPECT_TRUE(s.channel_of_subscription.empty());
  // a subscription id may not be reused while active
  const std::string first = R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})";
  const std::string again = R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":2}]})";
  ASSERT_TRUE(apply_client_request(first, kChannels, s).ok);
  EXPECT_FALSE(apply_client_request(again, kChannels, s).ok);
}

}  // namespace
}  // namespace orchard::foxglove_bridge
