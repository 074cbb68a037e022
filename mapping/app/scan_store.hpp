#pragma once
/// The keyframes' full scans, held for the grid (which wants every return, where the core keeps
/// its keyframe clouds filtered for matching), within a memory budget: over it, every held
/// scan is re-voxelised at twice the voxel side and the store says so.
///
/// A held scan is packed: each point is three int16 in the LiDAR frame at a 5 mm quantum
/// (6 bytes a point where Eigen::Vector3f takes 12), so the paper plot's ~2,000 full scans at
/// 5 cm fit the default budget without a coarsening. The packing moves a point by at most
/// half the quantum (2.5 mm) on each axis, well inside a 0.1 m grid cell; a point beyond the
/// packed range (|x|, |y| or |z| over 163 m, past any sensor's max_range here) is not held
/// and is counted.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "mapping/core/types.hpp"

namespace orchard::mapping::app {

class ScanStore {
 public:
  static constexpr double kQuantum_m = 0.005;  ///< packing step [m]
  /// Largest |coordinate| held [m]: int16 steps of kQuantum_m.
  static constexpr double kMaxAbs_m = 32767 * kQuantum_m;

  /// `voxel_m`: the first voxel side [m]; `budget_mb` 0: unbounded; at most `max_coarsenings`.
  ScanStore(double voxel_m, double budget_mb, int max_coarsenings = 3);
  /// Holds `points` (voxelised, packed) under `stamp_s`; returns a notice when the budget
  /// forced a coarser voxel (else empty).
  std::string add(double stamp_s, const PointCloud& points);
  /// The scan held under a stamp within `tolerance_s` of `stamp_s`, unpacked into `out`
  /// (LiDAR frame [m]); false (out untouched) when none is held.
  bool find(double stamp_s, double tolerance_s, PointCloud* out) const;
  std::size_t size() const { return scans_.size(); }
  /// Frees every scan held (the counters stay): once the grid is built.
  void release() {
    scans_.clear();
    bytes_ = 0.0;
  }
  double megabytes() const { return bytes_ / (1024.0 * 1024.0); }
  double peak_megabytes() const { return peak_bytes_ / (1024.0 * 1024.0); }
  double voxel_m() const { return voxel_m_; }
  int coarsenings() const { return coarsenings_; }
  /// Points not held: beyond kMaxAbs_m on an axis, or not finite.
  std::int64_t dropped_out_of_range() const { return dropped_; }

 private:
  using Packed = std::vector<std::array<std::int16_t, 3>>;
  Packed pack(const PointCloud& points);
  static PointCloud unpack(const Packed& packed);
  static double bytes_of(const Packed& p);

  double voxel_m_, budget_mb_;
  int max_coarsenings_, coarsenings_ = 0;
  double bytes_ = 0.0, peak_bytes_ = 0.0;
  std::int64_t dropped_ = 0;
  bool said_full_ = false;
  std::map<double, Packed> scans_;
};

}  // namespace orchard::mapping::app
