#include "tools/foxglove_bridge/ws_protocol.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace orchard::foxglove_bridge {
namespace {

using nlohmann::json;

std::string dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

bool known_channel(const std::vector<WsChannel>& channels, uint32_t id) {
  return std::any_of(channels.begin(), channels.end(),
                     [id](const WsChannel& c) { return c.id == id; });
}

}  // namespace

std::string server_info_json(const std::string& name, const std::string& session_id) {
  return dump({{"op", "serverInfo"},
               {"name", name},
               {"capabilities", json::array()},
               {"supportedEncodings", json::array()},
               {"metadata", json::object()},
               {"sessionId", session_id}});
}

std::string advertise_json(const std::vector<WsChannel>& channels) {
  json list = json::array();
  for (const WsChannel& c : channels) {
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", c.schema_encoding}});
  }
  return dump({{"op", "advertise"}, {"channels", list}});
}

std::string status_json(int level, const std::string& message) {
  return dump({{"op", "status"}, {"level", level}, {"message", message}});
}

std::string message_data_frame(uint32_t subscription_id, uint64_t timestamp_ns,
                               const std::string& payload) {
  std::string f;
  f.reserve(13 + payload.size());
  f.push_back(static_cast<char>(kOpMessageData));
  for (int i = 0; i < 4; ++i) f.push_back(static_cast<char>((subscription_id >> (8 * i)) & 0xFF));
  for (int i = 0; i < 8; ++i) f.push_back(static_cast<char>((timestamp_ns >> (8 * i)) & 0xFF));
  f += payload;
  return f;
}

ClientRequestResult apply_client_request(const std::string& text,
                                         const std::vector<WsChannel>& channels,
                                         ClientSubscriptions& subs) {
  ClientRequestResult r;
  auto fail = [&r](std::string why) {
    r.ok = false;
    r.error = std::move(why);
    return r;
  };
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return fail("request is not a JSON object");
  const auto op_it = j.find("op");
  if (op_it == j.end() || !op_it->is_string()) return fail("request has no \"op\" string");
  const std::string op = *op_it;
  if (op == "subscribe") {
    const auto s = j.find("subscriptions");
    if (s == j.end() || !s->is_array()) return fail("subscribe: no \"subscriptions\" array");
    for (const json& e : *s) {
      if (!e.is_object() || !e.contains("id") || !e.contains("channelId") ||
          !e["id"].is_number_unsigned() || !e["channelId"].is_number_unsigned()) {
        return fail("subscribe: each subscription needs unsigned \"id\" and \"channelId\"");
      }
      const auto id = e["id"].get<uint32_t>();
      const auto channel = e["channelId"].get<uint32_t>();
      if (!known_channel(channels, channel)) {
        return fail("subscribe: unknown channel id " + std::to_string(channel));
      }
      if (subs.channel_of_subscription.count(id)) {
        return fail("subscribe: subscription id " + std::to_string(id) + " already in use");
      }
      subs.channel_of_subscription[id] = channel;
      r.new_subscriptions.push_back(id);
    }
    return r;
  }
  if (op == "unsubscribe") {
    const auto s = j.find("subscriptionIds");
    if (s == j.end() || !s->is_array()) return fail("unsubscribe: no \"subscriptionIds\" array");
    for (const json& e : *s) {
      if (e.is_number_unsigned()) subs.channel_of_subscription.erase(e.get<uint32_t>());
    }
    return r;
  }
  return fail("operation \"" + op + "\" is not supported: this bridge is subscribe-only");
}

}  // namespace orchard::foxglove_bridge
