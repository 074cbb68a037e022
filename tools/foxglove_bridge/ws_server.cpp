#include "tools/foxglove_bridge/ws_server.hpp"

#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <atomic>
#include <map>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>

namespace orchard::foxglove_bridge {
namespace {

using Server = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;

struct Latched {
  uint64_t timestamp_ns = 0;
  std::string payload;
};

}  // namespace

struct FoxgloveWsServer::Impl {
  WsServerConfig config;
  std::vector<WsChannel> channels;
  WsLog log;
  Server server;
  std::thread io;
  std::atomic<bool> running{false};
  // Owned by the I/O thread only.
  std::map<Hdl, ClientSubscriptions, std::owner_less<Hdl>> clients;
  std::map<uint32_t, Latched> latched;
  // Read by stats() from other threads.
  std::atomic<uint64_t> connections{0}, open_clients{0}, rejected{0}, sent{0}, dropped{0},
      bad{0};
  std::string session_id;
  uint16_t bound_port = 0;
  std::map<uint32_t, std::atomic<int>> subscribers;  ///< keys fixed at construction

  void recount() {  // I/O thread: subscriptions per channel, for wanted()
    std::map<uint32_t, int> n;
    for (const auto& [h, subs] : clients) {
      for (const auto& [sub, ch] : subs.channel_of_subscription) ++n[ch];
    }
    for (auto& [ch, count] : subscribers) count = n[ch];
  }

  void say(int level, const std::string& m) const {
    if (log) log(level, m);
  }

  void send_text(Hdl h, const std::string& text) {
    websocketpp::lib::error_code ec;
    server.send(h, text, websocketpp::frame::opcode::text, ec);
  }

  void send_binary(Hdl h, const std::string& frame) {
    websocketpp::lib::error_code ec;
    Server::connection_ptr con = server.get_con_from_hdl(h, ec);
    if (ec) return;
    if (con->get_buffered_amount() > config.max_buffered_bytes) {
      ++dropped;
      return;
    }
    con->send(frame, websocketpp::frame::opcode::binary);
    ++sent;
  }

  bool on_validate(Hdl h) {
    Server::connection_ptr con = server.get_con_from_hdl(h);
    for (const std::string& p : con->get_requested_subprotocols()) {
      if (p == kSubprotocol) {
        con->select_subprotocol(kSubprotocol);
        return true;
      }
    }
    ++rejected;
    say(1, "refused a connection from " + con->get_remote_endpoint() +
               ": it did not ask for subprotocol " + kSubprotocol);
    return false;
  }

  void on_open(Hdl h) {
    clients[h] = {};
    ++connections;
    open_clients = clients.size();
    say(0, "client connected: " + server.get_con_from_hdl(h)->get_remote_endpoint());
    send_text(h, server_info_json(config.name, session_id));
    send_text(h, advertise_json(channels));
  }

  void on_close(Hdl h) {
    clients.erase(h);
    open_clients = clients.size();
    recount();
    say(0, "client disconnected");
  }

  void on_message(Hdl h, Server::message_ptr msg) {
    auto it = clients.find(h);
    if (it == clients.end()) return;
    if (msg->get_opcode() != websocketpp::frame::opcode::text) {
      ++bad;
      send_text(h, status_json(2, "binary client messages (publish, service calls) are not "
                                  "accepted: this bridge is subscribe-only"));
      return;
    }
    const ClientRequestResult r = apply_client_request(msg->get_payload(), channels, it->second);
    recount();
    if (!r.ok) {
      ++bad;
      say(1, "client request refused: " + r.error);
      send_text(h, status_json(2, r.error));
      return;
    }
    for (uint32_t sub : r.new_subscriptions) {
      const auto l = latched.find(it->second.channel_of_subscription[sub]);
      if (l != latched.end()) {
        send_binary(h, message_data_frame(sub, l->second.timestamp_ns, l->second.payload));
      }
    }
  }

  void deliver(uint32_t channel, uint64_t t_ns, const std::string& payload, bool latch) {
    if (latch) latched[channel] = {t_ns, payload};
    for (auto& [h, subs] : clients) {
      for (const auto& [sub, ch] : subs.channel_of_subscription) {
        if (ch == channel) send_binary(h, message_data_frame(sub, t_ns, payload));
      }
    }
  }
};

FoxgloveWsServer::FoxgloveWsServer(WsServerConfig config, std::vector<WsChannel> channels,
                                   WsLog log)
    : impl_(std::make_unique<Impl>()) {
  impl_->config = std::move(config);
  impl_->channels = std::move(channels);
  impl_->log = std::move(log);
  for (const WsChannel& c : impl_->channels) impl_->subscribers[c.id] = 0;
  std::random_device rd;
  impl_->session_id = std::to_string(rd()) + std::to_string(rd());
}

FoxgloveWsServer::~FoxgloveWsServer() { stop(); }

void FoxgloveWsServer::start() {
  Impl& m = *impl_;
  Server& s = m.server;
  s.clear_access_channels(websocketpp::log::alevel::all);
  s.clear_error_channels(websocketpp::log::elevel::all);
  s.init_asio();
  s.set_reuse_addr(true);
  s.set_validate_handler([&m](Hdl h) { return m.on_validate(h); });
  s.set_open_handler([&m](Hdl h) { m.on_open(h); });
  s.set_close_handler([&m](Hdl h) { m.on_close(h); });
  s.set_message_handler([&m](Hdl h, Server::message_ptr msg) { m.on_message(h, msg); });
  boost::system::error_code aec;
  const auto addr = boost::asio::ip::make_address(m.config.address, aec);
  if (aec) {
    throw std::runtime_error("foxglove bridge: '" + m.config.address +
                             "' is not an IP address: " + aec.message());
  }
  websocketpp::lib::error_code ec;
  s.listen(boost::asio::ip::tcp::endpoint(addr, m.config.port), ec);
  if (ec) {
    throw std::runtime_error("foxglove bridge: cannot listen on " + m.config.address + ":" +
                             std::to_string(m.config.port) + ": " + ec.message());
  }
  boost::system::error_code bec;
  m.bound_port = s.get_local_endpoint(bec).port();
  s.start_accept(ec);
  if (ec) throw std::runtime_error("foxglove bridge: cannot accept: " + ec.message());
  m.running = true;
  m.io = std::thread([&s] { s.run(); });
}

void FoxgloveWsServer::stop() {
  Impl& m = *impl_;
  if (!m.running.exchange(false)) return;
  boost::asio::post(m.server.get_io_service(), [&m] {
    websocketpp::lib::error_code ec;
    m.server.stop_listening(ec);
    for (auto& [h, subs] : m.clients) {
      m.server.close(h, websocketpp::close::status::going_away, "bridge stopping", ec);
    }
  });
  // Give the close handshakes a moment, then stop the loop.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  m.server.stop();
  if (m.io.joinable()) m.io.join();
}

uint16_t FoxgloveWsServer::port() const { return impl_->bound_port; }

bool FoxgloveWsServer::wanted(uint32_t channel_id) const {
  const auto it = impl_->subscribers.find(channel_id);
  return it != impl_->subscribers.end() && it->second > 0;
}

void FoxgloveWsServer::publish(uint32_t channel_id, uint64_t timestamp_ns, std::string payload,
                               bool latch) {
  Impl& m = *impl_;
  if (!m.running) return;
  boost::asio::post(m.server.get_io_service(),
                    [&m, channel_id, timestamp_ns, latch, p = std::move(payload)] {
                      m.deliver(channel_id, timestamp_ns, p, latch);
                    });
}

WsServerStats FoxgloveWsServer::stats() const {
  const Impl& m = *impl_;
  return {m.connections, m.open_clients, m.rejected, m.sent, m.dropped, m.bad};
}

}  // namespace orchard::foxglove_bridge
