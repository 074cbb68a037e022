#pragma once
/// The non-real-time I/O threads feeding the loop: the GNSS reader (serial -> NMEA -> fix)
/// and the chassis receiver (CAN frames -> feedback, command-mode enabling).

#include <atomic>
#include <optional>
#include <cstdint>

#include "common/geodesy.hpp"
#include "firmware_host/drivers/can_transport.hpp"
#include "firmware_host/drivers/chassis.hpp"
#include "firmware_host/drivers/gnss_fix.hpp"
#include "firmware_host/drivers/serial_port.hpp"
#include "firmware_host/rt/handoff.hpp"
#include "firmware_host/rt/loop_clock.hpp"

namespace orchard::firmware {

class GnssReader {
 public:
  /// `clock` stamps the fixes (nullptr: CLOCK_MONOTONIC) and, in lockstep, is told what was read.
  /// `site_geoid_separation_m`: site.yaml's separation for receivers that leave it empty.
  GnssReader(const SerialConfig& serial, const common::Datum& datum, Seqlock<GnssFix>& out,
             LoopClock* clock = nullptr,
             std::optional<double> site_geoid_separation_m = std::nullopt);
  /// Thread body: reads until `stop`; reopens the device when it disappears.
  void run(const std::atomic<bool>& stop);
  int64_t sentences_ok() const { return ok_.load(std::memory_order_relaxed); }
  int64_t sentences_bad() const { return bad_.load(std::memory_order_relaxed); }
  const SerialPort& port() const { return port_; }

 private:
  SerialPort port_;
  GnssFixBuilder builder_;
  NmeaStreamParser parser_;
  Seqlock<GnssFix>& out_;
  MonotonicLoopClock monotonic_;
  LoopClock& clock_;
  std::atomic<int64_t> ok_{0}, bad_{0};
};

class ChassisReceiver {
 public:
  ChassisReceiver(CanTransport& can, const ChassisProtocol& protocol, Seqlock<ChassisFeedback>& out,
                  LoopClock* clock = nullptr);
  /// Thread body: receives until `stop`; sends the enable frames on (re)connect and, at 1 Hz,
  /// while the chassis reports a control mode other than CAN command mode.
  void run(const std::atomic<bool>& stop);

 private:
  void maybe_enable(int64_t now_ns);
  CanTransport& can_;
  const ChassisProtocol& protocol_;
  Seqlock<ChassisFeedback>& out_;
  MonotonicLoopClock monotonic_;
  LoopClock& clock_;
  ChassisFeedback fb_;
  int64_t last_enable_ns_ = 0;
  int64_t seen_reconnects_ = -1;
};

}  // namespace orchard::firmware
