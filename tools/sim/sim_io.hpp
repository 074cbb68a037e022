#pragma once
/// The simulator's edges: the receiver's serial port (a pseudo-terminal) and the CAN bus
/// (a SOCK_SEQPACKET unix socket the simulator listens on; contract in
/// firmware_host/drivers/can_transport.hpp).

#include <linux/can.h>

#include <cstdint>
#include <functional>
#include <string>

namespace orchard::sim {

/// A pseudo-terminal standing in for the receiver's USB serial port. Raw mode, so bytes pass
/// unchanged. Like a real port that nobody has open, data nobody reads is dropped rather
/// than queued for minutes (a backlog beyond `max_backlog_bytes` is flushed).
class PtyPort {
 public:
  explicit PtyPort(std::size_t max_backlog_bytes = 4096);
  ~PtyPort();
  PtyPort(const PtyPort&) = delete;
  PtyPort& operator=(const PtyPort&) = delete;

  /// The slave device path the controller opens, e.g. "/dev/pts/3".
  const std::string& slave_path() const { return slave_path_; }
  /// Writes without blocking; returns the bytes accepted.
  std::size_t write(const std::string& bytes);
  int64_t bytes_dropped() const { return bytes_dropped_; }
  int64_t flushes() const { return flushes_; }
  /// Bytes accepted so far, and of those the ones flushed unread: the reader can have read at
  /// most bytes_written() - bytes_flushed().
  int64_t bytes_written() const { return bytes_written_; }
  int64_t bytes_flushed() const { return bytes_flushed_; }

 private:
  int master_fd_ = -1;
  int slave_fd_ = -1;
  std::string slave_path_;
  std::size_t max_backlog_;
  int64_t bytes_dropped_ = 0;
  int64_t flushes_ = 0;
  int64_t bytes_written_ = 0;
  int64_t bytes_flushed_ = 0;
};

/// The CAN bus end of the simulator: binds and listens at PATH, accepts one controller at a
/// time (a new connection replaces the old one), never blocks.
class CanBusServer {
 public:
  /// Binds "unix:PATH" (an existing socket file there is replaced); throws
  /// std::runtime_error naming the path.
  explicit CanBusServer(const std::string& endpoint);
  ~CanBusServer();
  CanBusServer(const CanBusServer&) = delete;
  CanBusServer& operator=(const CanBusServer&) = delete;

  /// Accepts a pending connection and reads every frame waiting; calls on_frame for each.
  void poll(const std::function<void(const can_frame&)>& on_frame);
  /// Sends one frame to the connected controller (dropped when none or when it would block).
  bool send(const can_frame& frame);
  /// Closes the current connection (a chassis link fault); the controller may reconnect.
  void drop_client();

  bool connected() const { return client_fd_ >= 0; }
  const std::string& path() const { return path_; }
  int64_t accepts() const { return accepts_; }
  int64_t frames_rx() const { return frames_rx_; }
  int64_t frames_tx() const { return frames_tx_; }
  int64_t rejected() const { return rejected_; }
  int64_t tx_dropped() const { return tx_dropped_; }

 private:
  std::string path_;
  int listen_fd_ = -1;
  int client_fd_ = -1;
  int64_t accepts_ = 0, frames_rx_ = 0, frames_tx_ = 0, rejected_ = 0, tx_dropped_ = 0;
};

}  // namespace orchard::sim
