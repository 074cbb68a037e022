#pragma once
/// The statistics behind the bring-up checks (orchard-controller check-gnss / check-can /
/// check-estop): pure, fed with bytes, frames or line samples and their monotonic times [s];
/// the verdict applies the controller's own safety limits (SafetyConfig).

#include <linux/can.h>

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_host/core/safety.hpp"
#include "firmware_host/drivers/nmea_parser.hpp"

namespace orchard::firmware {

/// Arrivals of one kind: count, first/last time, the longest gap [s].
struct Arrivals {
  int64_t count = 0;
  double first_s = 0.0, last_s = 0.0, max_gap_s = 0.0;
  void add(double t_s);
  /// count / observed duration (0 with fewer than two) [Hz].
  double rate_hz(double duration_s) const { return duration_s > 0.0 ? count / duration_s : 0.0; }
};

struct ErrorExample {
  int64_t count = 0;
  std::string example;  ///< the first offending line (printable, at most 100 characters)
};

struct GnssReport {
  double duration_s = 0.0;                         ///< observed [s]
  std::map<std::string, Arrivals> sentences;       ///< decoded, by type ("GGA", "HDT", ...)
  std::map<std::string, int64_t> not_decoded;      ///< well-formed but not used ("GSV", "PUBX")
  std::map<std::string, ErrorExample> errors;      ///< by NmeaError name ("bad checksum")
  int64_t garbage_bytes = 0;                       ///< bytes outside any sentence
  std::map<int, int64_t> quality_histogram;        ///< GGA/GNS fix quality -> epochs
  int last_quality = -1;                           ///< -1: no position sentence
  Arrivals position;                               ///< GGA/GNS with a valid position
  Arrivals heading;                                ///< HDT/THS with a valid heading
  double position_age_s = -1.0;                    ///< since the last position at the end
  double heading_age_s = -1.0;
  bool would_run = false;                          ///< the controller would accept this input
  std::vector<std::string> problems;               ///< why not (empty when would_run)
  /// NmeaStreamParser-equivalent counters (same framing), to compare with a direct parse.
  NmeaCounters counters;
};

/// Frames NMEA exactly as NmeaStreamParser does and keeps the check-gnss statistics.
class GnssCheck {
 public:
  explicit GnssCheck(const SafetyConfig& safety) : safety_(safety) {}
  /// Bytes received at monotonic time t_s.
  void feed(std::string_view bytes, double t_s);
  /// The report for an observation from start_s to end_s.
  GnssReport report(double start_s, double end_s) const;

 private:
  void finish_line(double t_s);
  void error(NmeaError e, std::string_view line);

  SafetyConfig safety_;
  std::string line_;
  bool in_sentence_ = false, overlong_ = false;
  GnssReport r_;
};

/// Human text of a report (what check-gnss prints).
std::string format_gnss_report(const GnssReport& r);
/// "bad checksum", "malformed", ... for a parser error.
std::string nmea_error_name(NmeaError e);

struct CanReport {
  double duration_s = 0.0;
  std::map<canid_t, Arrivals> frames;         ///< decoded feedback frames by ID
  std::map<std::string, ErrorExample> errors; ///< undecodable frames by reason, one example
  int64_t system_state_frames = 0;
  int last_vehicle_state = -1;                ///< 0x211: 0 normal, 1 e-stop, 2 exception
  int last_control_mode = -1;
  uint16_t error_bits_seen = 0;               ///< OR of 0x211 error bits
  double battery_v = 0.0;
  bool feedback_ok = false;                   ///< system and motion state within the timeout
  std::vector<std::string> problems;
};

/// Statistics of the chassis feedback frames (AgileX V2 decode), check-can's core.
class CanCheck {
 public:
  explicit CanCheck(const SafetyConfig& safety) : safety_(safety) {}
  void add(const can_frame& frame, double t_s);
  CanReport report(double start_s, double end_s) const;

 private:
  SafetyConfig safety_;
  CanReport r_;
};

std::string format_can_report(const CanReport& r);

/// The e-stop line sampled over a period: state, changes, share of time pressed.
struct EstopReport {
  int64_t samples = 0;
  int64_t pressed_samples = 0;
  int64_t changes = 0;
  bool first_pressed = false, last_pressed = false;
};
class EstopCheck {
 public:
  void add(bool pressed);
  const EstopReport& report() const { return r_; }

 private:
  EstopReport r_;
};

std::string format_estop_report(const EstopReport& r, const std::string& line_name);

}  // namespace orchard::firmware
