#pragma once
/// The server side of the Foxglove WebSocket protocol, subprotocol "foxglove.websocket.v1"
/// (https://github.com/foxglove/ws-protocol/blob/main/docs/spec.md), subscribe-only: the
/// server sends serverInfo and advertise (JSON text frames) and Message Data binary frames;
/// it accepts subscribe and unsubscribe and refuses everything else (no clientPublish,
/// parameters or services capability is offered, so a client cannot send commands).
/// No sockets here (the transport is ws_server.*), so it is tested without a network.
/// Written in C++17 so that the websocketpp translation unit (not C++20-clean) can use it.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace orchard::foxglove_bridge {

inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";
inline constexpr uint8_t kOpMessageData = 0x01;

struct WsChannel {
  uint32_t id = 0;
  std::string topic;
  std::string encoding = "json";
  std::string schema_name;
  std::string schema;                     ///< JSON Schema text
  std::string schema_encoding = "jsonschema";
};

/// {"op":"serverInfo",...}: no capabilities (subscribe-only).
std::string server_info_json(const std::string& name, const std::string& session_id);
/// {"op":"advertise","channels":[...]}.
std::string advertise_json(const std::vector<WsChannel>& channels);
/// {"op":"status","level":L,"message":...}; level 0 info, 1 warning, 2 error.
std::string status_json(int level, const std::string& message);

/// Binary Message Data frame: opcode 0x01, uint32 subscription id, uint64 timestamp [ns]
/// (both little-endian), payload.
std::string message_data_frame(uint32_t subscription_id, uint64_t timestamp_ns,
                               const std::string& payload);

/// One client's subscriptions: subscription id -> channel id.
struct ClientSubscriptions {
  std::map<uint32_t, uint32_t> channel_of_subscription;
};

/// What a client text frame asked for, after applying it to `subs`.
struct ClientRequestResult {
  bool ok = true;
  std::string error;                       ///< for a status message back to the client
  std::vector<uint32_t> new_subscriptions; ///< subscription ids added (for latched data)
};

/// Applies a client text frame (subscribe / unsubscribe) to `subs`, checking channel ids
/// against `channels`. Malformed JSON, unknown ops (advertise, publish, setParameters,
/// callService...) and unknown channel ids give ok = false with the reason; never throws.
ClientRequestResult apply_client_request(const std::string& text,
                                         const std::vector<WsChannel>& channels,
                                         ClientSubscriptions& subs);

}  // namespace orchard::foxglove_bridge
