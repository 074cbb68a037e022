#include "firmware_host/drivers/can_transport.hpp"

#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace orchard::firmware {

FdCanTransport::FdCanTransport(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}

FdCanTransport::~FdCanTransport() {
  const int fd = fd_.exchange(-1);
  if (fd >= 0) ::close(fd);
}

CanWriteStatus FdCanTransport::try_write(const can_frame& frame) noexcept {
  const int fd = fd_.load(std::memory_order_acquire);
  if (fd < 0) {
    tx_errors_.fetch_add(1, std::memory_order_relaxed);
    return CanWriteStatus::kNotConnected;
  }
  const ssize_t n = ::send(fd, &frame, sizeof(frame), MSG_DONTWAIT | MSG_NOSIGNAL);
  if (n == static_cast<ssize_t>(sizeof(frame))) {
    frames_tx_.fetch_add(1, std::memory_order_relaxed);
    return CanWriteStatus::kOk;
  }
  tx_errors_.fetch_add(1, std::memory_order_relaxed);
  if (n < 0 && (errno == EAGAIN || errno == ENOBUFS)) return CanWriteStatus::kWouldBlock;
  if (n < 0 && (errno == EPIPE || errno == ECONNRESET || errno == ENOTCONN)) {
    return CanWriteStatus::kNotConnected;
  }
  return CanWriteStatus::kError;
}

void FdCanTransport::when_disconnected(int timeout_ms) {
  std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
}

void FdCanTransport::replace_fd(int new_fd) {
  const int old = fd_.exchange(new_fd, std::memory_order_acq_rel);
  if (old >= 0) {
    // The RT writer may have loaded `old` just before the exchange; a send() takes
    // microseconds, so a short grace period keeps the number from being reused under it.
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ::close(old);
  }
}

void FdCanTransport::on_error_frame(const can_frame& frame) {
  error_frames_.fetch_add(1, std::memory_order_relaxed);
  if ((frame.can_id & CAN_ERR_BUSOFF) != 0) bus_off_.fetch_add(1, std::memory_order_relaxed);
}

std::optional<can_frame> FdCanTransport::read(int timeout_ms) {
  const int fd = fd_.load(std::memory_order_acquire);
  if (fd < 0) {
    when_disconnected(timeout_ms);
    return std::nullopt;
  }
  pollfd pfd{fd, POLLIN, 0};
  const int pr = ::poll(&pfd, 1, timeout_ms);
  if (pr <= 0) return std::nullopt;
  // Read into a larger buffer so a CAN FD frame or a wrong-size packet is seen for what it is.
  uint8_t buf[sizeof(canfd_frame) + 16];
  const ssize_t n = ::recv(fd, buf, sizeof(buf), MSG_DONTWAIT);
  if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
    if (n == 0 || errno == ECONNRESET || errno == ENOTCONN || errno == EBADF) on_disconnect();
    return std::nullopt;
  }
  if (n < 0) return std::nullopt;
  if (n != static_cast<ssize_t>(sizeof(can_frame))) {
    rx_rejected_.fetch_add(1, std::memory_order_relaxed);
    return std::nullopt;
  }
  can_frame frame{};
  std::memcpy(&frame, buf, sizeof(frame));
  if ((frame.can_id & CAN_ERR_FLAG) != 0) {
    on_error_frame(frame);
    return std::nullopt;
  }
  if (frame.can_dlc > CAN_MAX_DLEN) {
    rx_rejected_.fetch_add(1, std::memory_order_relaxed);
    return std::nullopt;
  }
  frames_rx_.fetch_add(1, std::memory_order_relaxed);
  return frame;
}

CanCounters FdCanTransport::counters() const noexcept {
  CanCounters c;
  c.frames_tx = frames_tx_.load(std::memory_order_relaxed);
  c.tx_errors = tx_errors_.load(std::memory_order_relaxed);
  c.frames_rx = frames_rx_.load(std::memory_order_relaxed);
  c.rx_rejected = rx_rejected_.load(std::memory_order_relaxed);
  c.error_frames = error_frames_.load(std::memory_order_relaxed);
  c.bus_off = bus_off_.load(std::memory_order_relaxed);
  c.reconnects = reconnects_.load(std::memory_order_relaxed);
  return c;
}

// --- unix:PATH client ------------------------------------------------------------------------

UnixCanClient::UnixCanClient(std::string path, int retry_ms)
    : FdCanTransport(-1, "unix:" + path), path_(std::move(path)), retry_ms_(retry_ms) {
  sockaddr_un addr{};
  if (path_.empty() || path_.size() >= sizeof(addr.sun_path)) {
    throw std::invalid_argument("CAN endpoint unix:" + path_ + ": path empty or too long");
  }
  try_connect();
}

bool UnixCanClient::try_connect() {
  const int fd = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, path_.c_str(), path_.size() + 1);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
    ::close(fd);
    return false;
  }
  reconnects_.fetch_add(1, std::memory_order_relaxed);
  replace_fd(fd);
  return true;
}

void UnixCanClient::on_disconnect() { replace_fd(-1); }

void UnixCanClient::when_disconnected(int timeout_ms) {
  if (try_connect()) return;
  std::this_thread::sleep_for(std::chrono::milliseconds(std::min(timeout_ms, retry_ms_)));
}

// --- SocketCAN ---------------------------------------------------------------------------------

int open_socketcan(const std::string& interface_name) {
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    throw std::runtime_error("CAN " + interface_name + ": socket(PF_CAN): " +
                             std::strerror(errno));
  }
  const unsigned index = ::if_nametoindex(interface_name.c_str());
  if (index == 0) {
    ::close(fd);
    throw std::runtime_error("CAN interface '" + interface_name + "' not found");
  }
  const can_err_mask_t err_mask = CAN_ERR_TX_TIMEOUT | CAN_ERR_BUSOFF | CAN_ERR_CRTL |
                                  CAN_ERR_RESTARTED | CAN_ERR_BUSERROR;
  ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof(err_mask));
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    throw std::runtime_error("CAN " + interface_name + ": bind: " + why);
  }
  return fd;
}

SocketCanTransport::SocketCanTransport(std::string interface_name)
    : FdCanTransport(open_socketcan(interface_name), interface_name),
      interface_(std::move(interface_name)) {}

void SocketCanTransport::on_error_frame(const can_frame& frame) {
  FdCanTransport::on_error_frame(frame);
  if ((frame.can_id & CAN_ERR_BUSOFF) == 0) return;
  // Bus-off: the kernel restarts the controller when the interface has `restart-ms` set;
  // a fresh socket drops the frames queued against the dead bus.
  try {
    replace_fd(open_socketcan(interface_));
    reconnects_.fetch_add(1, std::memory_order_relaxed);
  } catch (const std::exception&) {
    // Keep the old socket; the next error frame tries again.
  }
}

std::unique_ptr<CanTransport> open_can_endpoint(const std::string& endpoint) {
  constexpr std::string_view kUnix = "unix:";
  if (endpoint.rfind(kUnix, 0) == 0) {
    return std::make_unique<UnixCanClient>(endpoint.substr(kUnix.size()));
  }
  if (endpoint.empty()) throw std::invalid_argument("CAN endpoint is empty");
  return std::make_unique<SocketCanTransport>(endpoint);
}

}  // namespace orchard::firmware
