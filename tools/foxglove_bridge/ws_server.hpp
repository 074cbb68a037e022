#pragma once
/// Transport: the Foxglove WebSocket server on websocketpp (Boost.Asio, no TLS). One I/O
/// thread owns every connection and its subscriptions; publish() may be called from any
/// thread and only posts work to it. A client whose send buffer is over the limit has
/// messages dropped (counted) rather than stalling the robot's data for others.
/// The interface is C++17 and hides websocketpp (not C++20-clean) behind a pimpl.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tools/foxglove_bridge/ws_protocol.hpp"

namespace orchard::foxglove_bridge {

struct WsServerConfig {
  std::string address = "127.0.0.1";  ///< interface address to bind (IPv4 or IPv6 literal)
  uint16_t port = 8765;               ///< TCP port (0: any free port; see port())
  std::string name = "orchard-foxglove-bridge";
  std::size_t max_buffered_bytes = 16u << 20;  ///< per client, before dropping [bytes]
};

struct WsServerStats {
  uint64_t connections = 0;        ///< accepted so far
  uint64_t clients = 0;            ///< open now
  uint64_t rejected_handshakes = 0;///< without the foxglove.websocket.v1 subprotocol
  uint64_t messages_sent = 0;
  uint64_t messages_dropped = 0;   ///< client over max_buffered_bytes
  uint64_t bad_requests = 0;       ///< malformed or refused client frames
};

/// Log sink: level 0 info, 1 warning, 2 error.
using WsLog = std::function<void(int level, const std::string& message)>;

class FoxgloveWsServer {
 public:
  FoxgloveWsServer(WsServerConfig config, std::vector<WsChannel> channels, WsLog log);
  ~FoxgloveWsServer();
  FoxgloveWsServer(const FoxgloveWsServer&) = delete;
  FoxgloveWsServer& operator=(const FoxgloveWsServer&) = delete;

  /// Binds and starts the I/O thread; throws std::runtime_error naming the address and port
  /// when it cannot listen (address not on this host, port in use, no permission).
  void start();
  /// Closes every connection and joins the I/O thread (also done by the destructor).
  void stop();
  /// The bound port (differs from the config when it asked for 0).
  uint16_t port() const;

  /// Sends `payload` to every client subscribed to `channel_id`. `latch`: also keep it and
  /// send it to clients that subscribe later (the map, the path). Thread-safe.
  void publish(uint32_t channel_id, uint64_t timestamp_ns, std::string payload, bool latch);

  /// True when some client subscribes to `channel_id` (lets the caller skip converting
  /// data nobody watches). Thread-safe.
  bool wanted(uint32_t channel_id) const;

  WsServerStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orchard::foxglove_bridge
