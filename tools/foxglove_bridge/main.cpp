// orchard-foxglove-bridge: the robot's LCM traffic live in Foxglove over the Foxglove
// WebSocket protocol. Subscribe-only: it listens to LCM and never publishes on it; clients
// can subscribe to topics but cannot send messages, parameters or service calls.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "common/config.hpp"
#include "common/logging.hpp"
#include "common/stop_signals.hpp"
#include "description/cli.hpp"
#include "tools/foxglove_bridge/bridge.hpp"
#include "tools/foxglove_bridge/ws_server.hpp"

namespace {
std::atomic<bool> g_stop{false};  // set by SIGINT/SIGTERM; signal handlers need a global
void on_signal(int) { g_stop.store(true); }

int run(const orchard::foxglove_bridge::BridgeConfig& cfg) {
  using namespace orchard::foxglove_bridge;
  lcm::LCM lcm(cfg.lcm_url);
  if (!lcm.good()) throw std::runtime_error("LCM: cannot open '" + cfg.lcm_url + "'");
  WsServerConfig ws;
  ws.address = cfg.address;
  ws.port = static_cast<uint16_t>(cfg.port);
  ws.max_buffered_bytes = static_cast<std::size_t>(cfg.max_buffered_mb * 1024 * 1024);
  std::unique_ptr<FoxgloveWsServer> server;
  Bridge bridge(
      cfg,
      [&server](uint32_t id, uint64_t t_ns, std::string json, bool latch) {
        server->publish(id, t_ns, std::move(json), latch);
      },
      [&server](uint32_t id) { return server->wanted(id); });
  server = std::make_unique<FoxgloveWsServer>(
      ws, bridge.channels(), [](int level, const std::string& m) {
        if (level >= 2) spdlog::error("{}", m);
        else if (level == 1) spdlog::warn("{}", m);
        else spdlog::info("{}", m);
      });
  server->start();
  spdlog::info("listening on ws://{}:{} (subprotocol {}), {} topics, LCM '{}'", cfg.address,
               server->port(), kSubprotocol, bridge.channels().size(), cfg.lcm_url);
  lcm.subscribeFunction(
      ".*",
      +[](const lcm::ReceiveBuffer* rbuf, const std::string& channel, Bridge* b) {
        b->on_lcm(channel, {static_cast<const uint8_t*>(rbuf->data), rbuf->data_size},
                  rbuf->recv_utime);
      },
      &bridge);
  auto last_report = std::chrono::steady_clock::now();
  while (!g_stop.load()) {
    if (lcm.handleTimeout(200) < 0) {
      if (g_stop.load() || errno == EINTR) continue;  // a signal, e.g. the SIGTERM to stop
      throw std::runtime_error(std::string("LCM: receive failed: ") + std::strerror(errno));
    }
    if (std::chrono::steady_clock::now() - last_report > std::chrono::seconds(30)) {
      last_report = std::chrono::steady_clock::now();
      const WsServerStats s = server->stats();
      const BridgeStats& b = bridge.stats();
      spdlog::info("clients {}, LCM messages {}, forwarded {}, sent {}, dropped {} (slow "
                   "clients), LiDAR rate-limited {}, undecodable {}{}",
                   s.clients, b.received, b.forwarded, s.messages_sent, s.messages_dropped,
                   b.rate_limited, b.undecodable,
                   b.last_error.empty() ? "" : " (last: " + b.last_error + ")");
    }
  }
  spdlog::info("stopping");
  server->stop();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "orchard-foxglove-bridge: the robot's LCM channels live in Foxglove (Open connection -> "
      "Foxglove WebSocket -> ws://ADDRESS:PORT). Same topics and schemas as `orchard-replay "
      "export-mcap`. Subscribe-only: never publishes on LCM, accepts no client messages."};
  std::string config_path;
  std::vector<std::string> overrides;
  cli.add_option("-c,--config", config_path, "YAML config (see config/foxglove_bridge.yaml)")
      ->check(CLI::ExistingFile);
  using orchard::description::add_set_alias;
  orchard::description::add_set_option(cli, overrides,
                                       "--set bind.port=9000, --set limits.lidar_max_rate_hz=5");
  add_set_alias(cli, overrides, "--address", "bind.address",
                "interface address to bind (default 127.0.0.1, 0.0.0.0 = every interface)");
  add_set_alias(cli, overrides, "--port", "bind.port", "TCP port (default 8765)");
  add_set_alias(cli, overrides, "--lcm-url", "lcm.url", "LCM URL");
  add_set_alias(cli, overrides, "--log-level", "log_level", "trace, debug, info, warn, error");
  CLI11_PARSE(cli, argc, argv);
  orchard::foxglove_bridge::BridgeConfig cfg;
  try {
    cfg = orchard::foxglove_bridge::load_bridge_config(config_path, overrides);
    orchard::common::setup_logging("orchard-foxglove-bridge", cfg.log_level);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orchard-foxglove-bridge: configuration error: %s\n", e.what());
    return 2;
  }
  orchard::common::install_stop_signals(on_signal);
  try {
    return run(cfg);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
