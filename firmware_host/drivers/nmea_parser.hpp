#pragma once
/// NMEA 0183 parser for an RTK receiver: GGA, RMC, VTG, GST, HDT, THS, GNS from any talker.
/// Checksums are verified (a sentence without one is rejected); garbage bytes, partial lines
/// and overlong lines are dropped and counted. Allocation-free: a fixed line buffer and
/// string_view fields.
///
/// Dialects (tolerant where the data is sound, strict where it is not): a GGA/GNS/RMC needs
/// only its fields up to the position and the quality (GGA quality, GNS mode, RMC status);
/// every later field may be empty or absent (u-blox F9R stops after the age, SAAB R4 leaves
/// satellites..separation empty, Unicore leaves the separation empty, Septentrio PolaRx2 the
/// altitude). A field that is present but not a number is still an error (kMalformed).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <variant>

namespace orchard::firmware {

/// Time of day from the receiver (UTC).
struct NmeaTime {
  bool valid = false;
  double seconds_of_day = 0.0;  ///< [s]
};

struct GgaSentence {
  NmeaTime time;
  bool position_valid = false;   ///< lat/lon fields present
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  int quality = 0;               ///< 0 none, 1 GPS, 2 DGPS, 3 PPS, 4 RTK fixed, 5 RTK float, 6 DR
  int satellites = 0;             ///< 0 when the field is empty
  double hdop = 0.0;             ///< 0 when the field is empty
  bool altitude_valid = false;   ///< the altitude field is present
  double altitude_msl_m = 0.0;   ///< orthometric (above the geoid) [m]
  bool geoid_separation_valid = false;  ///< the geoid separation field is present
  double geoid_separation_m = 0.0;      ///< ellipsoid to geoid [m]; meaningless when absent
  double age_of_corrections_s = -1.0;  ///< -1 when absent
  /// Ellipsoidal height [m]: only when altitude_valid && geoid_separation_valid.
  double height_m() const { return altitude_msl_m + geoid_separation_m; }
};

/// GNS carries the same position data with a per-constellation mode string.
struct GnsSentence : GgaSentence {};

struct RmcSentence {
  NmeaTime time;
  bool valid = false;            ///< status 'A'
  bool position_valid = false;
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  bool speed_valid = false;
  double speed_mps = 0.0;
  bool course_valid = false;
  double course_true_deg = 0.0;
  bool date_valid = false;
  int day = 0, month = 0, year = 0;  ///< year in full (2000 + yy)
};

struct VtgSentence {
  bool course_valid = false;
  double course_true_deg = 0.0;
  bool speed_valid = false;
  double speed_mps = 0.0;
};

struct GstSentence {
  NmeaTime time;
  double rms = 0.0;
  bool std_valid = false;
  double std_latitude_m = 0.0;   ///< 1-sigma error north [m]
  double std_longitude_m = 0.0;  ///< 1-sigma error east [m]
  double std_altitude_m = 0.0;
};

/// HDT and THS: true heading of the dual-antenna baseline.
struct HeadingSentence {
  bool valid = false;            ///< HDT with a value; THS with mode A/D/E (not V)
  double heading_true_deg = 0.0; ///< clockwise from north [deg]
  bool from_ths = false;
};

using NmeaSentence =
    std::variant<GgaSentence, GnsSentence, RmcSentence, VtgSentence, GstSentence, HeadingSentence>;

enum class NmeaType : uint8_t { kGga, kGns, kRmc, kVtg, kGst, kHdt, kThs, kCount };

/// Why a line was not turned into a sentence.
enum class NmeaError : uint8_t {
  kNone,
  kNoChecksum,
  kBadChecksum,
  kMalformed,    ///< bad characters, bad number, missing fields
  kUnsupported,  ///< valid checksum, a sentence type we do not decode (GSV, GSA, $P...)
  kOverlong,
  kTruncated,    ///< a new '$' before the end of the previous line
  kCount
};

struct NmeaCounters {
  std::array<int64_t, static_cast<std::size_t>(NmeaType::kCount)> ok{};
  std::array<int64_t, static_cast<std::size_t>(NmeaError::kCount)> errors{};
  int64_t garbage_bytes = 0;  ///< bytes outside any sentence
  int64_t total_ok() const;
  /// Errors except kUnsupported (those are well-formed).
  int64_t total_bad() const;
};

struct ParseResult {
  std::optional<NmeaSentence> sentence;
  NmeaError error = NmeaError::kNone;
};

/// Parses one complete line ("$GNGGA,...*hh", without CR/LF). Pure; never throws.
ParseResult parse_nmea_line(std::string_view line);

/// Type of a decoded sentence.
NmeaType type_of(const NmeaSentence& s);

/// Byte-stream framing over parse_nmea_line with counters.
class NmeaStreamParser {
 public:
  static constexpr std::size_t kMaxLine = 128;  ///< NMEA says 82; receivers exceed it a little

  /// Feeds bytes; calls `on_sentence(const NmeaSentence&)` for each decoded sentence.
  template <class OnSentence>
  void feed(std::string_view bytes, OnSentence&& on_sentence) {
    for (const char c : bytes) {
      if (auto s = push(c)) on_sentence(*s);
    }
  }
  /// Feeds one byte; returns a sentence when that byte completed one.
  std::optional<NmeaSentence> push(char c);

  const NmeaCounters& counters() const { return counters_; }

 private:
  std::optional<NmeaSentence> finish_line();
  void count(NmeaError e) { ++counters_.errors[static_cast<std::size_t>(e)]; }

  std::array<char, kMaxLine> line_{};
  std::size_t length_ = 0;
  bool in_sentence_ = false;
  bool overlong_ = false;
  NmeaCounters counters_;
};

}  // namespace orchard::firmware
