#include "mapping/app/scan_store.hpp"

#include <cstdio>
#include <stdexcept>

#include "mapping/core/voxel.hpp"

namespace orchard::mapping::app {
namespace {

double bytes_of(const PointCloud& c) {
  return static_cast<double>(c.capacity() * sizeof(PointCloud::value_type));
}

}  // namespace

ScanStore::ScanStore(double voxel_m, double budget_mb, int max_coarsenings)
    : voxel_m_(voxel_m), budget_mb_(budget_mb), max_coarsenings_(max_coarsenings) {
  if (!(voxel_m > 0)) throw std::invalid_argument("ScanStore: voxel_m must be > 0");
  if (!(budget_mb >= 0)) throw std::invalid_argument("ScanStore: budget_mb must be >= 0");
}

std::string ScanStore::add(double stamp_s, const PointCloud& points) {
  PointCloud v = voxel_downsample(points, voxel_m_);
  v.shrink_to_fit();
  bytes_ += bytes_of(v);
  auto [it, inserted] = scans_.insert_or_assign(stamp_s, std::move(v));
  (void)it;
  (void)inserted;
  std::string notice;
  while (budget_mb_ > 0 && megabytes() > budget_mb_ && coarsenings_ < max_coarsenings_) {
    const double before = megabytes(), from = voxel_m_;
    voxel_m_ *= 2.0;
    bytes_ = 0.0;
    for (auto& [t, c] : scans_) {
      c = voxel_downsample(c, voxel_m_);
      c.shrink_to_fit();
      bytes_ += bytes_of(c);
    }
    ++coarsenings_;
    char buf[200];
    std::snprintf(buf, sizeof(buf),
                  "grid scans %.1f MB over their budget of %.1f MB at %zu scans: re-voxelised "
                  "%.2f -> %.2f m (%.1f MB)",
                  before, budget_mb_, scans_.size(), from, voxel_m_, megabytes());
    notice += (notice.empty() ? "" : "; ") + std::string(buf);
  }
  if (budget_mb_ > 0 && megabytes() > budget_mb_ && coarsenings_ == max_coarsenings_ &&
      !said_full_) {
    said_full_ = true;
    char buf[200];
    std::snprintf(buf, sizeof(buf),
                  "grid scans at their coarsest (%.2f m voxels) and over their budget of %.1f MB",
                  voxel_m_, budget_mb_);
    notice += (notice.empty() ? "" : "; ") + std::string(buf);
  }
  peak_bytes_ = std::max(peak_bytes_, bytes_);
  return notice;
}

}  // namespace orchard::mapping::app
