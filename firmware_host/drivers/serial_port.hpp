#pragma once
/// A serial port in raw mode (termios) for the RTK receiver. When the device disappears (a USB
/// receiver unplugged, a pseudo-terminal closed) read() closes it and keeps trying to reopen
/// the same path, so the process never needs a restart.

#include <cstddef>
#include <cstdint>
#include <string>

namespace orchard::firmware {

struct SerialConfig {
  std::string device;         ///< e.g. /dev/ttyUSB0 or a pty slave path
  int baud = 115200;          ///< one of the standard rates 4800..921600
  int reopen_interval_ms = 500;
};

/// The termios speed constant for a baud rate; throws std::invalid_argument for others.
unsigned baud_to_speed(int baud);

class SerialPort {
 public:
  /// Validates the config (baud) and tries to open; not being able to open yet is not an error.
  explicit SerialPort(SerialConfig config);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  /// Waits up to `timeout_ms` for bytes; returns the count read into `buf` (0 on timeout or
  /// while the device is absent).
  std::size_t read(char* buf, std::size_t size, int timeout_ms);

  bool is_open() const { return fd_ >= 0; }
  int64_t opens() const { return opens_; }
  /// Last open/read error text ("" when none).
  const std::string& last_error() const { return last_error_; }
  const SerialConfig& config() const { return config_; }

 private:
  bool try_open();
  void close_port(const std::string& why);

  SerialConfig config_;
  unsigned speed_;
  int fd_ = -1;
  int64_t opens_ = 0;
  int64_t last_attempt_ns_ = 0;
  std::string last_error_;
};

}  // namespace orchard::firmware
