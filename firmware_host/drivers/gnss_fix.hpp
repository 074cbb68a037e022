#pragma once
/// Merges decoded NMEA sentences into one GNSS state (position, quality, errors, heading,
/// velocity), with the primary antenna also expressed in the map frame (local ENU).

#include <cstdint>
#include <optional>

#include "common/geodesy.hpp"
#include "firmware_host/drivers/nmea_parser.hpp"

namespace orchard::firmware {

/// What `GnssFix::height_m` is. A receiver that leaves the geoid separation empty gives an
/// orthometric altitude only; the site's separation (constant over a field to centimetres)
/// makes it ellipsoidal, and without one the height says it is orthometric, never a silent 0.
enum class HeightSource : int8_t {
  kNone = 0,                ///< no altitude in the sentence: height_m is meaningless
  kEllipsoidal = 1,         ///< altitude + the receiver's geoid separation
  kEllipsoidalSite = 2,     ///< altitude + the site's geoid separation (site.yaml)
  kOrthometric = 3,         ///< altitude above the geoid (no separation known)
};

/// The latest receiver state; plain data, copied into the real-time hand-off.
struct GnssFix {
  int64_t seq = 0;                 ///< increments with every update
  int64_t position_time_ns = 0;    ///< monotonic receive time of the last GGA/GNS [ns]; 0 never
  int64_t heading_time_ns = 0;     ///< monotonic receive time of the last valid HDT/THS [ns]
  int64_t gnss_utime_us = 0;       ///< receiver epoch (UTC) [us since 1970]; 0 unknown
  bool position_valid = false;
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double height_m = 0.0;           ///< [m], of the kind height_source says
  HeightSource height_source = HeightSource::kNone;
  double east_m = 0.0;             ///< primary antenna in the map frame [m]
  double north_m = 0.0;
  double up_m = 0.0;
  int quality = 0;                 ///< GGA quality (4 RTK fixed, 5 RTK float)
  int satellites = 0;
  double hdop = 0.0;
  double age_of_corrections_s = -1.0;
  bool gst_valid = false;
  double std_east_m = 0.0;
  double std_north_m = 0.0;
  double std_up_m = 0.0;
  bool heading_valid = false;      ///< a valid heading has been received (see heading_time_ns)
  double heading_true_deg = 0.0;   ///< clockwise from north [deg]
  bool velocity_valid = false;
  double speed_mps = 0.0;
  double course_true_deg = 0.0;
};

/// Sentence-by-sentence accumulator. Not thread-safe; lives in the GNSS reader thread.
class GnssFixBuilder {
 public:
  /// `site_geoid_separation_m`: the site's ellipsoid-to-geoid separation [m], used when a
  /// sentence has an altitude but no separation (nullopt: such heights stay orthometric).
  explicit GnssFixBuilder(const common::Datum& datum = {},
                          std::optional<double> site_geoid_separation_m = std::nullopt);

  /// Applies one sentence received at monotonic time `now_ns`. Returns true when the fix
  /// changed in a way the controller uses (position or heading), i.e. it should be published.
  bool apply(const NmeaSentence& sentence, int64_t now_ns);

  const GnssFix& fix() const { return fix_; }

 private:
  void apply_position(const GgaSentence& g, int64_t now_ns);
  common::LocalEnu enu_;
  double datum_height_m_ = 0.0;
  std::optional<double> site_geoid_separation_m_;
  GnssFix fix_;
  bool have_date_ = false;
  int64_t day_utime_us_ = 0;  ///< midnight UTC of the last RMC date [us]
};

/// Days since 1970-01-01 of a civil date (proleptic Gregorian).
int64_t days_from_civil(int year, int month, int day);

}  // namespace orchard::firmware
