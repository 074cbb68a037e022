#pragma once
/// The controller's state estimator: an extended Kalman filter on the base pose that fuses
/// RTK position (weighted by the receiver's GST sigma), the dual-antenna heading, the chassis
/// odometry (speed and yaw rate from the track speeds) or, without it, the commanded motion.
///
/// State (9): x, y [m], yaw [rad] of the base in the map; the observable track slip of the
/// ICR model of a tracked vehicle (Martinez et al. 2005): kv, the ratio of true to track speed
/// (1 - longitudinal slip); a0, a1, the ICR expansion alpha = a0 + a1 |w_t| that slows the
/// turn (true yaw rate = track yaw rate / alpha); ks, the outward sideslip v_y = -ks v w;
/// bx, by [m]: the time-correlated (Gauss-Markov) part of the RTK position error, so the
/// filter knows that consecutive fixes share their error.
///
/// Receiver latency: a measurement is applied at its epoch time, not its receive time. The
/// filter keeps a short fixed-size history of its states and inputs, corrects the state at the
/// epoch and re-propagates it to now with the stored inputs. The epoch time comes from the
/// receiver's UTC time stamp, mapped onto the monotonic clock by the smallest observed
/// receive-minus-epoch offset (plus the configured minimum latency).
///
/// Allocation-free after construction, never throws in its per-cycle calls.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>

#include "common/se2.hpp"
#include "firmware_host/core/antenna.hpp"

namespace orchard::firmware {

struct StateEstimatorConfig {
  /// Process noise of the heading per metre driven: the terrain's yaw-rate roughness, as a
  /// random walk (grass: 2 * (0.01 rad/s)^2 * 0.3 s per m at 1 m/s) [rad^2/m].
  double yaw_noise_rad2pm = 6e-5;
  /// Process noise across the track per metre driven (lateral roughness, sideslip) [m^2/m].
  double lateral_noise_m2pm = 1.5e-5;
  /// Process noise along the track per metre driven (speed error beyond kv) [m^2/m].
  double longitudinal_noise_m2pm = 1e-5;
  /// Heading random walk when standing still (turning on the spot, vibration) [rad^2/s].
  double yaw_noise_still_rad2ps = 1e-6;
  /// Random walk of the slip parameters kv, a0, a1, ks (the ground changes) [1/s].
  double slip_noise_per_s = 1e-4;
  /// Commanded motion instead of odometry: extra variance per second, speed [m^2/s], yaw
  /// [rad^2/s].
  double command_noise_m2ps = 4e-3;
  double command_yaw_noise_rad2ps = 4e-3;
  /// Odometry older than this is not used; the last command drives the prediction [s].
  double odometry_timeout_s = 0.1;
  /// Share of the receiver's reported (GST) horizontal sigma that is time-correlated [-].
  double rtk_correlated_fraction = 0.91;
  /// Correlation time of that part (Gauss-Markov) [s].
  double rtk_correlation_s = 2.0;
  /// Horizontal sigma when the receiver sends no GST, by quality: RTK fixed, float, other [m].
  double rtk_sigma_fixed_m = 0.01;
  double rtk_sigma_float_m = 0.27;
  double rtk_sigma_other_m = 1.0;
  /// Lower bound of the sigma used, whatever GST says [m].
  double rtk_sigma_min_m = 0.003;
  /// Dual-antenna heading sigma (a 1 m baseline: about 0.2 deg) [rad].
  double heading_sigma_rad = 0.0035;
  /// Measurements whose normalised innovation squared exceeds this are rejected (chi-square,
  /// 2 dof for position, 1 for heading; <= 0 accepts all) [-].
  double position_gate = 30.0;
  double heading_gate = 30.0;
  /// Time from the receiver's epoch to the first byte of its output that is never seen
  /// (the smallest latency; the variable part is measured) [s].
  double gnss_min_latency_s = 0.02;
  /// Prior of the slip parameters: kv = 1 +- sigma; a0 = prior +- sigma; a1 = 0 +- sigma [s];
  /// ks = 0 +- sigma [s]. Wide enough for loose soil (a0 1.15, a1 0.6 s, ks 0.05 s).
  double speed_ratio_initial_sigma = 0.05;
  double icr_expansion_prior = 1.05;
  double icr_expansion_initial_sigma = 0.15;
  double icr_growth_initial_sigma_s = 0.5;
  double sideslip_initial_sigma_s = 0.05;
};

/// The filtered state at one instant, with the figures the safety checks and LCM use.
struct StateEstimate {
  bool valid = false;            ///< initialised from a position and a heading
  int64_t time_ns = 0;           ///< monotonic time of the estimate [ns]
  common::Se2 T_map_base{};
  double v_mps = 0.0;            ///< estimated true forward speed [m/s]
  double omega_radps = 0.0;      ///< estimated true yaw rate [rad/s]
  double speed_ratio = 1.0;      ///< kv: true / track speed (1 - slip) [-]
  double icr_expansion = 1.0;    ///< a0: ICR expansion at zero turn rate [-]
  double icr_expansion_per_radps = 0.0;  ///< a1 [s]
  double sideslip_gain_s = 0.0;  ///< ks: v_y = -ks v w [s]
  double rtk_bias_x_m = 0.0;     ///< correlated RTK error estimate [m]
  double rtk_bias_y_m = 0.0;
  Eigen::Matrix3d cov_pose = Eigen::Matrix3d::Zero();  ///< (x, y, yaw) covariance [m, rad]
  double position_sigma_m = 0.0;   ///< sqrt of the largest eigenvalue of the xy block [m]
  double heading_sigma_rad = 0.0;  ///< [rad]
  double latency_s = 0.0;          ///< receive minus epoch of the last position applied [s]
};

struct EstimatorCounters {
  int64_t position_updates = 0;
  int64_t heading_updates = 0;
  int64_t position_rejected = 0;  ///< gated out (innovation too large)
  int64_t heading_rejected = 0;
  int64_t stale_measurements = 0; ///< epoch older than the history or the last one applied
  int64_t bad_inputs = 0;         ///< non-finite values ignored
  int64_t command_predictions = 0;  ///< cycles predicted on the command (no odometry)
};

/// One RTK position fix of the primary antenna, map frame.
struct PositionMeasurement {
  int64_t receive_time_ns = 0;   ///< monotonic [ns]
  int64_t epoch_utime_us = 0;    ///< receiver epoch UTC [us]; 0 unknown
  double east_m = 0.0, north_m = 0.0;
  int quality = 0;               ///< GGA quality
  bool gst_valid = false;
  double std_east_m = 0.0, std_north_m = 0.0;
};

/// One dual-antenna heading (true, clockwise from north) [deg].
struct HeadingMeasurement {
  int64_t receive_time_ns = 0;
  int64_t epoch_utime_us = 0;
  double heading_true_deg = 0.0;
};

/// What moves the robot over the next interval: odometry if fresh, else the command.
struct MotionInput {
  double v_mps = 0.0;
  double omega_radps = 0.0;
  bool odometry = true;  ///< false: this is the commanded motion
};

class StateEstimator {
 public:
  static constexpr int kStates = 9;
  static constexpr int kHistory = 64;  ///< stored cycles (>= latency x rate, e.g. 0.3 s at 200 Hz)
  using Vec = Eigen::Matrix<double, kStates, 1>;
  using Mat = Eigen::Matrix<double, kStates, kStates>;

  explicit StateEstimator(const StateEstimatorConfig& config = {},
                          const AntennaConfig& antenna = {});

  /// Forget everything (the next position + heading initialise it again).
  void reset();
  /// Propagates to `now_ns` with `input`, the motion measured (odometry) or commanded over the
  /// interval since the previous call.
  void predict(int64_t now_ns, const MotionInput& input);
  /// Applies a position at its epoch (re-propagating to the current time). Returns false if
  /// rejected (stale, gated or not finite).
  bool update_position(const PositionMeasurement& m);
  bool update_heading(const HeadingMeasurement& m);

  StateEstimate estimate() const;
  const EstimatorCounters& counters() const { return counters_; }
  const StateEstimatorConfig& config() const { return config_; }
  const Vec& state() const { return x_; }
  const Mat& covariance() const { return P_; }

 private:
  struct Node {
    int64_t t_ns = 0;  ///< the state at this time, before `u` acts
    Vec x = Vec::Zero();
    Mat P = Mat::Zero();
    MotionInput u{};  ///< the motion from t_ns to the next node
  };
  void propagate(Vec& x, Mat& P, const MotionInput& u, double dt_s) const;
  int64_t epoch_mono_ns(int64_t receive_ns, int64_t epoch_utime_us);
  /// Rewinds to time t (restores the state there); returns the history index used or -1.
  int rewind_to(int64_t t_ns, Vec& x, Mat& P);
  /// The state (x, P) at a measurement's epoch, restored from history node `index`.
  struct Rewound {
    int index = 0;
    Vec x = Vec::Zero();
    Mat P = Mat::Zero();
  };
  /// The state at a measurement's epoch t_ns for its update, or nullopt (counted stale) when
  /// t_ns is not newer than the last such measurement's or older than the history.
  std::optional<Rewound> rewind_for_update(int64_t t_ns, int64_t last_epoch_ns);
  /// Before initialisation: keeps a measurement's epoch t_ns as the last of its kind and
  /// initialises once a position and a heading have both come. Returns true (accepted).
  bool keep_for_initialisation(int64_t t_ns, int64_t& last_epoch_ns);
  /// Re-propagates from history node `index` (whose state was just corrected at t_ns).
  void replay_from(int index, int64_t t_ns, const Vec& x, const Mat& P);
  double rtk_sigma_m(const PositionMeasurement& m) const;
  void set_rtk_sigma(Vec& x, Mat& P, double sigma_total_m);
  void initialise(int64_t t_ns);
  Node& node(int k) { return history_[static_cast<std::size_t>((head_ + k) % kHistory)]; }

  StateEstimatorConfig config_;
  AntennaConfig antenna_;
  Vec x_ = Vec::Zero();
  Mat P_ = Mat::Zero();
  int64_t t_ns_ = 0;
  MotionInput u_{0.0, 0.0, false};
  bool valid_ = false;
  bool have_time_ = false;
  // Initialisation waits for one position and one heading.
  bool have_init_position_ = false, have_init_heading_ = false;
  double init_east_m_ = 0.0, init_north_m_ = 0.0, init_yaw_rad_ = 0.0, init_sigma_m_ = 0.0;
  double bias_sigma_m_ = 0.0;  ///< steady-state sigma of the correlated RTK error now [m]
  int64_t last_position_epoch_ns_ = 0, last_heading_epoch_ns_ = 0;
  bool have_clock_offset_ = false;
  int64_t clock_offset_ns_ = 0;   ///< epoch UTC - monotonic receive, the largest seen [ns]
  int64_t clock_offset_seen_ns_ = 0;
  int clock_jumps_ = 0;           ///< consecutive epochs disagreeing with the offset
  double last_latency_s_ = 0.0;
  int consecutive_rejects_ = 0;
  int consecutive_heading_rejects_ = 0;
  std::array<Node, kHistory> history_{};
  int head_ = 0, count_ = 0;  ///< oldest node and number of nodes
  EstimatorCounters counters_;
};

}  // namespace orchard::firmware
