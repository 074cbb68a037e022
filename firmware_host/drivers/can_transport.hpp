#pragma once
/// CAN transports carrying `struct can_frame` (16 bytes, classic CAN).
///
/// Endpoints (open_can_endpoint):
///   "can0" (any interface name)  SocketCAN raw socket bound to that interface; error frames
///                                enabled; bus-off is counted and the socket reopened.
///   "unix:PATH"                  CONTRACT with tools/sim: the SIMULATOR (the "bus") binds and
///                                listens on a SOCK_SEQPACKET unix socket at PATH; the
///                                controller CONNECTS to PATH, retrying until it exists and
///                                reconnecting whenever it drops. Each packet is exactly one
///                                `struct can_frame` (16 bytes, sizeof(can_frame)); packets of
///                                any other size are rejected and counted.
///   FdCanTransport(fd)           any already-open datagram fd (a socketpair end in tests).
///
/// try_write() never blocks (MSG_DONTWAIT) and is safe to call from the real-time thread while
/// another thread calls read(); counters are atomics.

#include <linux/can.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace orchard::firmware {

enum class CanWriteStatus : uint8_t { kOk, kWouldBlock, kNotConnected, kError };

struct CanCounters {
  int64_t frames_tx = 0;
  int64_t tx_errors = 0;
  int64_t frames_rx = 0;
  int64_t rx_rejected = 0;   ///< wrong size, wrong DLC (> 8), CAN FD
  int64_t error_frames = 0;  ///< CAN_ERR_FLAG frames from the controller
  int64_t bus_off = 0;
  int64_t reconnects = 0;
};

class CanTransport {
 public:
  virtual ~CanTransport() = default;
  /// Writes one frame without blocking. Real-time safe.
  virtual CanWriteStatus try_write(const can_frame& frame) noexcept = 0;
  /// Waits up to `timeout_ms` for one valid data frame (non-RT receiver thread). Handles
  /// reconnection for endpoints that support it. nullopt on timeout or a rejected packet.
  virtual std::optional<can_frame> read(int timeout_ms) = 0;
  /// True while frames can be written.
  virtual bool connected() const noexcept = 0;
  virtual CanCounters counters() const noexcept = 0;
  virtual std::string describe() const = 0;
};

/// Shared counters and frame validation for fd-based transports.
class FdCanTransport : public CanTransport {
 public:
  /// Takes ownership of `fd` (closed in the destructor); -1 means not connected yet.
  explicit FdCanTransport(int fd, std::string name = "fd");
  ~FdCanTransport() override;
  FdCanTransport(const FdCanTransport&) = delete;
  FdCanTransport& operator=(const FdCanTransport&) = delete;

  CanWriteStatus try_write(const can_frame& frame) noexcept override;
  std::optional<can_frame> read(int timeout_ms) override;
  bool connected() const noexcept override { return fd_.load(std::memory_order_acquire) >= 0; }
  CanCounters counters() const noexcept override;
  std::string describe() const override { return name_; }

 protected:
  /// Called by read() when the peer is gone (EOF, ECONNRESET); default: stay disconnected.
  virtual void on_disconnect() {}
  /// Called by read() when there is no fd; default: sleeps `timeout_ms`.
  virtual void when_disconnected(int timeout_ms);
  /// Replaces the fd (closing the old one after the RT writer can no longer be using it).
  void replace_fd(int new_fd);
  /// Handles a CAN_ERR_FLAG frame (counts; bus-off recorded).
  virtual void on_error_frame(const can_frame& frame);

  std::atomic<int64_t> frames_tx_{0}, tx_errors_{0}, frames_rx_{0}, rx_rejected_{0},
      error_frames_{0}, bus_off_{0}, reconnects_{0};

 private:
  std::atomic<int> fd_;
  std::string name_;
};

/// Client of the simulator's SOCK_SEQPACKET bus at `path` (see the contract above).
class UnixCanClient final : public FdCanTransport {
 public:
  /// Does not block: connects now if the socket exists, else later from read().
  explicit UnixCanClient(std::string path, int retry_ms = 100);

 protected:
  void on_disconnect() override;
  void when_disconnected(int timeout_ms) override;

 private:
  bool try_connect();
  std::string path_;
  int retry_ms_;
};

/// SocketCAN raw socket on a network interface ("can0", "vcan0").
class SocketCanTransport final : public FdCanTransport {
 public:
  /// Opens and binds; throws std::runtime_error naming the interface on failure.
  explicit SocketCanTransport(std::string interface_name);

 protected:
  void on_error_frame(const can_frame& frame) override;

 private:
  std::string interface_;
};

/// Opens a raw CAN socket bound to `interface_name`; returns the fd or throws.
int open_socketcan(const std::string& interface_name);

/// "unix:PATH" -> UnixCanClient, anything else -> SocketCanTransport.
std::unique_ptr<CanTransport> open_can_endpoint(const std::string& endpoint);

}  // namespace orchard::firmware
