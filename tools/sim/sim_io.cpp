#include "tools/sim/sim_io.hpp"

#include <fcntl.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace orchard::sim {
namespace {

std::runtime_error sys_error(const std::string& what) {
  return std::runtime_error(what + ": " + std::strerror(errno));
}

}  // namespace

PtyPort::PtyPort(std::size_t max_backlog_bytes) : max_backlog_(max_backlog_bytes) {
  termios tio{};
  cfmakeraw(&tio);
  cfsetispeed(&tio, B115200);
  cfsetospeed(&tio, B115200);
  if (openpty(&master_fd_, &slave_fd_, nullptr, &tio, nullptr) != 0) {
    throw sys_error("openpty");
  }
  fcntl(master_fd_, F_SETFL, fcntl(master_fd_, F_GETFL) | O_NONBLOCK);
  fcntl(master_fd_, F_SETFD, FD_CLOEXEC);
  fcntl(slave_fd_, F_SETFD, FD_CLOEXEC);
  const char* name = ttyname(slave_fd_);
  if (name == nullptr) throw sys_error("ttyname of the pty slave");
  slave_path_ = name;
}

PtyPort::~PtyPort() {
  if (master_fd_ >= 0) close(master_fd_);
  if (slave_fd_ >= 0) close(slave_fd_);
}

std::size_t PtyPort::write(const std::string& bytes) {
  if (bytes.empty()) return 0;
  int waiting = 0;
  if (ioctl(slave_fd_, FIONREAD, &waiting) == 0 && static_cast<std::size_t>(waiting) > max_backlog_) {
    tcflush(slave_fd_, TCIFLUSH);
    ++flushes_;
    bytes_flushed_ += waiting;
  }
  const ssize_t n = ::write(master_fd_, bytes.data(), bytes.size());
  const std::size_t written = n > 0 ? static_cast<std::size_t>(n) : 0;
  bytes_dropped_ += static_cast<int64_t>(bytes.size() - written);
  bytes_written_ += static_cast<int64_t>(written);
  return written;
}

CanBusServer::CanBusServer(const std::string& endpoint) {
  if (endpoint.rfind("unix:", 0) != 0 || endpoint.size() <= 5) {
    throw std::runtime_error("CAN endpoint '" + endpoint + "': expected unix:PATH");
  }
  path_ = endpoint.substr(5);
  sockaddr_un addr{};
  if (path_.size() >= sizeof(addr.sun_path)) {
    throw std::runtime_error("CAN endpoint path too long: " + path_);
  }
  listen_fd_ = socket(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw sys_error("socket(AF_UNIX, SOCK_SEQPACKET)");
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, path_.c_str(), path_.size() + 1);
  ::unlink(path_.c_str());
  if (bind(listen_fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0 ||
      listen(listen_fd_, 4) != 0) {
    const auto err = sys_error("bind/listen " + path_);
    close(listen_fd_);
    throw err;
  }
}

CanBusServer::~CanBusServer() {
  drop_client();
  if (listen_fd_ >= 0) close(listen_fd_);
  ::unlink(path_.c_str());
}

void CanBusServer::drop_client() {
  if (client_fd_ >= 0) close(client_fd_);
  client_fd_ = -1;
}

void CanBusServer::poll(const std::function<void(const can_frame&)>& on_frame) {
  const int fd = accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
  if (fd >= 0) {
    drop_client();  // the newest controller wins, as after a reconnect
    client_fd_ = fd;
    ++accepts_;
  }
  while (client_fd_ >= 0) {
    can_frame frame{};
    char buf[sizeof(can_frame) + 1];
    const ssize_t n = recv(client_fd_, buf, sizeof(buf), MSG_DONTWAIT);
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    if (n <= 0) {  // orderly close or error: wait for the next connection
      drop_client();
      break;
    }
    if (static_cast<std::size_t>(n) != sizeof(can_frame)) {
      ++rejected_;
      continue;
    }
    std::memcpy(&frame, buf, sizeof(frame));
    if (frame.can_dlc > 8) {
      ++rejected_;
      continue;
    }
    ++frames_rx_;
    on_frame(frame);
  }
}

bool CanBusServer::send(const can_frame& frame) {
  if (client_fd_ < 0) return false;
  const ssize_t n = ::send(client_fd_, &frame, sizeof(frame), MSG_DONTWAIT | MSG_NOSIGNAL);
  if (n == static_cast<ssize_t>(sizeof(frame))) {
    ++frames_tx_;
    return true;
  }
  if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) drop_client();
  ++tx_dropped_;
  return false;
}

}  // namespace orchard::sim
