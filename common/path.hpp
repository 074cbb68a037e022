#pragma once
/// The route the controller follows: a densely sampled planar curve in the map frame with
/// arc length, yaw, curvature, target speed and a segment kind per sample.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace orchard::common {

/// What a stretch of path is for; values equal path_t SEGMENT_* on the wire.
enum class SegmentKind : int8_t { kRow = 0, kHeadlandTurn = 1, kTransit = 2 };

/// Human-readable name of a segment kind ("row", "headland_turn", "transit").
const char* to_string(SegmentKind kind);
/// Parses the names produced by to_string; nullopt for anything else.
std::optional<SegmentKind> segment_kind_from_string(const std::string& name);

struct PathSample {
  double x_m = 0.0;             ///< map frame (ENU) [m]
  double y_m = 0.0;             ///< [m]
  double yaw_rad = 0.0;         ///< tangent direction, counter-clockwise from east [rad]
  double curvature_radpm = 0.0; ///< signed, left turn positive [1/m]
  double speed_mps = 0.0;       ///< target speed [m/s]
  double s_m = 0.0;             ///< arc length from the first sample [m]
  SegmentKind kind = SegmentKind::kRow;
};

/// Where a point lies relative to the path.
struct PathProjection {
  std::size_t segment_index = 0;  ///< the point projects onto samples [i, i+1]
  double t = 0.0;                 ///< position within that segment, 0..1
  double s_m = 0.0;               ///< arc length of the closest point [m]
  double lateral_error_m = 0.0;   ///< signed distance, left of the path positive [m]
  double path_yaw_rad = 0.0;      ///< path tangent at the closest point [rad]
  double curvature_radpm = 0.0;   ///< path curvature at the closest point [1/m]
  Eigen::Vector2d closest_m{0.0, 0.0};
  SegmentKind kind = SegmentKind::kRow;

  /// Robot yaw minus path yaw, wrapped to (-pi, pi] [rad].
  double heading_error_rad(double robot_yaw_rad) const;
};

/// A maximal run of samples with one segment kind, [first, last] inclusive.
struct SegmentSpan {
  SegmentKind kind = SegmentKind::kRow;
  std::size_t first = 0;
  std::size_t last = 0;
  double s_begin_m = 0.0;
  double s_end_m = 0.0;
};

/// Limits a path must respect to be accepted by the controller.
struct PathLimits {
  std::size_t max_samples = 200'000;  ///< longest path accepted
  double max_step_m = 1.0;            ///< largest distance between consecutive samples [m]
  double max_speed_mps = 5.0;         ///< largest target speed [m/s]
};

class Path {
 public:
  Path() = default;
  /// Takes samples as given (s, yaw, curvature already filled in, e.g. by the planner).
  explicit Path(std::vector<PathSample> samples);

  /// Builds a path through points: arc length, yaw by central differences, curvature by the
  /// circle through three consecutive points; every sample gets `speed_mps` and `kind`.
  static Path from_points(std::span<const Eigen::Vector2d> points_m, double speed_mps,
                          SegmentKind kind = SegmentKind::kRow);

  std::size_t size() const { return samples_.size(); }
  bool empty() const { return samples_.empty(); }
  const std::vector<PathSample>& samples() const { return samples_; }
  std::vector<PathSample>& mutable_samples() { return samples_; }
  const PathSample& operator[](std::size_t i) const { return samples_[i]; }
  /// Total arc length [m] (0 for fewer than two samples).
  double length_m() const { return samples_.empty() ? 0.0 : samples_.back().s_m; }

  /// Preallocates storage so that later copy-assignment of shorter paths does not allocate.
  void reserve(std::size_t n) { samples_.reserve(n); }
  std::size_t capacity() const { return samples_.capacity(); }

  /// Closest point over the whole path. Requires size() >= 2.
  PathProjection project(const Eigen::Vector2d& p_m) const;
  /// Closest point among segments overlapping [s_hint - back, s_hint + ahead]; keeps the
  /// projection from jumping to a neighbouring lane or the other leg of a U-turn.
  PathProjection project_near(const Eigen::Vector2d& p_m, double s_hint_m, double back_m,
                              double ahead_m) const;

  /// The sample interpolated at arc length s, clamped to [0, length] (binary search).
  PathSample at(double s_m) const;
  /// Index i such that s_i <= s < s_{i+1} (clamped).
  std::size_t index_at(double s_m) const;

  /// The runs of equal segment kind, in order.
  std::vector<SegmentSpan> segments() const;

 private:
  PathProjection project_range(const Eigen::Vector2d& p_m, std::size_t first,
                               std::size_t last) const;
  std::vector<PathSample> samples_;
};

/// Why a path is not acceptable (NaN, empty, too long, jumps, s not increasing), or nullopt.
std::optional<std::string> validate_path(const Path& path, const PathLimits& limits = {});

}  // namespace orchard::common
