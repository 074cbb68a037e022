#pragma once
/// A dual-antenna RTK-GNSS receiver model: samples the true pose at its output rate and adds
/// the noise of a real receiver (time-correlated plus white position noise, heading noise of a
/// short baseline), switching between fixed, float and no fix as the scenario says. Pure and
/// seeded; NMEA formatting is separate (nmea_writer.hpp).

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "common/geodesy.hpp"
#include "common/se2.hpp"

namespace orchard::sim {

struct RtkNoiseConfig {
  double sigma_h_correlated_m = 0.009;  ///< Gauss-Markov part of the horizontal error [m]
  double sigma_h_white_m = 0.004;       ///< white part of the horizontal error [m]
  double sigma_v_m = 0.02;              ///< vertical error [m]
  double correlation_s = 2.0;           ///< correlation time of the slow part [s]
  double heading_sigma_deg = 0.2;       ///< dual-antenna heading error, 1 m baseline [deg]
};

struct RtkReceiverConfig {
  double rate_hz = 10.0;              ///< output rate, 1..20 [Hz]
  double latency_s = 0.02;            ///< from epoch time to the first byte on the wire [s]
  Eigen::Vector3d primary_antenna_base_m{-0.5, 0.0, 0.8};   ///< position antenna in base [m]
  Eigen::Vector3d secondary_antenna_base_m{0.5, 0.0, 0.8};  ///< heading antenna in base [m]
  RtkNoiseConfig fixed{};
  RtkNoiseConfig floating{0.25, 0.1, 0.4, 8.0, 0.8};  ///< RTK float noise
  double speed_sigma_mps = 0.01;      ///< Doppler speed noise [m/s]
  int satellites = 24;
  double hdop = 0.7;
  double age_of_corrections_s = 1.0;
  double ground_height_m = 0.0;       ///< ellipsoidal height of the ground at the datum [m]
  uint64_t seed = 2;
};

/// Checks ranges; throws std::invalid_argument naming the field.
void validate(const RtkReceiverConfig& config);

enum class FixMode { kFixed, kFloat, kNone };

/// The true motion the receiver observes.
struct RtkTruth {
  common::Se2 pose{};          ///< T_map_base
  double v_mps = 0.0;          ///< forward speed in base [m/s]
  double v_lateral_mps = 0.0;  ///< sideways speed in base [m/s]
  double omega_radps = 0.0;    ///< yaw rate [rad/s]
};

/// One receiver epoch, as the NMEA writer needs it.
struct RtkEpoch {
  double t_s = 0.0;             ///< simulated time of the epoch [s]
  int quality = 4;              ///< GGA quality: 0 none, 4 RTK fixed, 5 RTK float
  common::Geodetic position{};  ///< primary antenna, measured (ellipsoidal height)
  Eigen::Vector3d enu_m{0.0, 0.0, 0.0};  ///< the same position in the map frame [m]
  double std_east_m = 0.0, std_north_m = 0.0, std_up_m = 0.0;  ///< reported 1-sigma [m]
  bool heading_valid = true;
  double heading_deg = 0.0;     ///< true heading of the baseline, clockwise from north [deg]
  double speed_mps = 0.0;       ///< speed over ground of the primary antenna [m/s]
  double course_deg = 0.0;      ///< course over ground [deg]
  int satellites = 0;
  double hdop = 0.0;
  double age_s = 0.0;
};

class RtkReceiver {
 public:
  RtkReceiver(const RtkReceiverConfig& config, const common::Datum& datum);

  /// The epoch at time t for the true motion, in the given fix mode. Noise states advance by
  /// the time since the previous call, so call it once per epoch in time order.
  RtkEpoch sample(double t_s, const RtkTruth& truth, FixMode mode);
  /// The true position of the primary antenna in the map frame [m].
  Eigen::Vector3d primary_antenna_enu(const common::Se2& pose) const;
  const RtkReceiverConfig& config() const { return config_; }

 private:
  double gauss() { return normal_(rng_); }

  RtkReceiverConfig config_;
  common::LocalEnu enu_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::Vector3d slow_error_m_{0.0, 0.0, 0.0};  ///< Gauss-Markov state, normalised units
  double last_t_s_ = -1.0;
};

}  // namespace orchard::sim
