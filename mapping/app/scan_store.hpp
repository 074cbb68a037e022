#pragma once
/// The keyframes' full scans, held for the grid (which wants every return, where the core keeps
/// its keyframe clouds filtered for matching), within a memory budget: over it, every held
/// scan is re-voxelised at twice the voxel side and the store says so.

#include <map>
#include <string>

#include "mapping/core/types.hpp"

namespace orchard::mapping::app {

class ScanStore {
 public:
  /// `voxel_m`: the first voxel side [m]; `budget_mb` 0: unbounded; at most `max_coarsenings`.
  ScanStore(double voxel_m, double budget_mb, int max_coarsenings = 3);
  /// Holds `points` (voxelised) under `stamp_s`; returns a notice when the budget forced a
  /// coarser voxel (else empty).
  std::string add(double stamp_s, const PointCloud& points);
  const std::map<double, PointCloud>& scans() const { return scans_; }
  double megabytes() const { return bytes_ / (1024.0 * 1024.0); }
  double peak_megabytes() const { return peak_bytes_ / (1024.0 * 1024.0); }
  double voxel_m() const { return voxel_m_; }
  int coarsenings() const { return coarsenings_; }

 private:
  double voxel_m_, budget_mb_;
  int max_coarsenings_, coarsenings_ = 0;
  double bytes_ = 0.0, peak_bytes_ = 0.0;
  bool said_full_ = false;
  std::map<double, PointCloud> scans_;
};

}  // namespace orchard::mapping::app
