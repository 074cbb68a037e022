#pragma once
/// The map frame: local ENU (x east, y north, z up) at a configured datum, over GeographicLib.

#include <Eigen/Core>
#include <memory>

namespace orchard::common {

struct Geodetic {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double height_m = 0.0;  ///< ellipsoidal (WGS84) [m]
};

/// The datum of the map frame; defaults to the paper's vineyard (Huantai County, Zibo).
struct Datum {
  double latitude_deg = 37.07420;
  double longitude_deg = 117.91777;
  double height_m = 0.0;
};

/// Validates a datum (finite, |lat| <= 90, |lon| <= 180); throws std::invalid_argument.
void validate_datum(const Datum& datum);

/// Geodetic <-> local ENU conversion (GeographicLib::LocalCartesian, WGS84).
class LocalEnu {
 public:
  explicit LocalEnu(const Datum& datum = {});
  ~LocalEnu();
  LocalEnu(const LocalEnu&);
  LocalEnu& operator=(const LocalEnu&);

  /// Geodetic position to ENU [m].
  Eigen::Vector3d to_enu(const Geodetic& g) const;
  /// ENU [m] to geodetic position.
  Geodetic to_geodetic(const Eigen::Vector3d& enu_m) const;
  const Datum& datum() const { return datum_; }

 private:
  struct Impl;
  Datum datum_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orchard::common
