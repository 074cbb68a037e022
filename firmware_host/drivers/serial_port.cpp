#include "firmware_host/drivers/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "common/clock.hpp"

namespace orchard::firmware {

unsigned baud_to_speed(int baud) {
  switch (baud) {
    case 4800: return B4800;
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 921600: return B921600;
    default:
      throw std::invalid_argument("serial baud " + std::to_string(baud) +
                                  " is not one of 4800 9600 19200 38400 57600 115200 230400 "
                                  "460800 921600");
  }
}

SerialPort::SerialPort(SerialConfig config)
    : config_(std::move(config)), speed_(baud_to_speed(config_.baud)) {
  if (config_.device.empty()) throw std::invalid_argument("serial device path is empty");
  try_open();
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

bool SerialPort::try_open() {
  last_attempt_ns_ = common::SteadyClock().now_ns();
  const int fd = ::open(config_.device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    last_error_ = config_.device + ": " + std::strerror(errno);
    return false;
  }
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    last_error_ = config_.device + ": not a terminal: " + std::strerror(errno);
    ::close(fd);
    return false;
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed_);
  ::cfsetospeed(&tio, speed_);
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
    last_error_ = config_.device + ": tcsetattr: " + std::strerror(errno);
    ::close(fd);
    return false;
  }
  fd_ = fd;
  ++opens_;
  last_error_.clear();
  return true;
}

void SerialPort::close_port(const std::string& why) {
  ::close(fd_);
  fd_ = -1;
  last_error_ = config_.device + ": " + why;
}

std::size_t SerialPort::read(char* buf, std::size_t size, int timeout_ms) {
  if (fd_ < 0) {
    const int64_t since_ms = (common::SteadyClock().now_ns() - last_attempt_ns_) / 1'000'000;
    if (since_ms < config_.reopen_interval_ms || !try_open()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(
          std::min<int64_t>(timeout_ms, std::max<int64_t>(1, config_.reopen_interval_ms - since_ms))));
      return 0;
    }
  }
  pollfd pfd{fd_, POLLIN, 0};
  const int pr = ::poll(&pfd, 1, timeout_ms);
  if (pr < 0) return 0;
  if (pr == 0) return 0;
  if ((pfd.revents & (POLLERR | POLLNVAL)) != 0 ||
      ((pfd.revents & POLLHUP) != 0 && (pfd.revents & POLLIN) == 0)) {
    close_port("device hung up");
    return 0;
  }
  const ssize_t n = ::read(fd_, buf, size);
  if (n > 0) return static_cast<std::size_t>(n);
  if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
    close_port(n == 0 ? "end of file" : std::strerror(errno));
  }
  return 0;
}

}  // namespace orchard::firmware
