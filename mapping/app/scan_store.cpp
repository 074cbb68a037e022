#include "mapping/app/scan_store.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "mapping/core/voxel.hpp"

namespace orchard::mapping::app {

ScanStore::ScanStore(double voxel_m, double budget_mb, int max_coarsenings)
    : voxel_m_(voxel_m), budget_mb_(budget_mb), max_coarsenings_(max_coarsenings) {
  if (!(voxel_m > 0)) throw std::invalid_argument("ScanStore: voxel_m must be > 0");
  if (!(budget_mb >= 0)) throw std::invalid_argument("ScanStore: budget_mb must be >= 0");
}

double ScanStore::bytes_of(const Packed& p) {
  return static_cast<double>(p.capacity() * sizeof(Packed::value_type));
}

ScanStore::Packed ScanStore::pack(const PointCloud& points) {
  Packed out;
  out.reserve(points.size());
  for (const auto& p : points) {
    std::array<std::int16_t, 3> q{};
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
      const double v = static_cast<double>(p[i]);
      if (!std::isfinite(v) || std::abs(v) > kMaxAbs_m) {
        ok = false;
        break;
      }
      q[static_cast<std::size_t>(i)] = static_cast<std::int16_t>(std::lround(v / kQuantum_m));
    }
    if (ok) out.push_back(q);
    else ++dropped_;
  }
  out.shrink_to_fit();
  return out;
}

PointCloud ScanStore::unpack(const Packed& packed) {
  PointCloud out;
  out.reserve(packed.size());
  for (const auto& q : packed)
    out.emplace_back(static_cast<float>(q[0] * kQuantum_m), static_cast<float>(q[1] * kQuantum_m),
                     static_cast<float>(q[2] * kQuantum_m));
  return out;
}

std::string ScanStore::add(double stamp_s, const PointCloud& points) {
  Packed v = pack(voxel_downsample(points, voxel_m_));
  const auto old = scans_.find(stamp_s);
  if (old != scans_.end()) bytes_ -= bytes_of(old->second);
  bytes_ += bytes_of(v);
  scans_.insert_or_assign(stamp_s, std::move(v));
  std::string notice;
  while (budget_mb_ > 0 && megabytes() > budget_mb_ && coarsenings_ < max_coarsenings_) {
    const double before = megabytes(), from = voxel_m_;
    voxel_m_ *= 2.0;
    bytes_ = 0.0;
    for (auto& [t, c] : scans_) {
      c = pack(voxel_downsample(unpack(c), voxel_m_));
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

bool ScanStore::find(double stamp_s, double tolerance_s, PointCloud* out) const {
  auto it = scans_.lower_bound(stamp_s - tolerance_s);
  if (it == scans_.end() || it->first > stamp_s + tolerance_s) return false;
  // Of the stamps within the tolerance, the nearest.
  for (auto next = std::next(it); next != scans_.end() && next->first <= stamp_s + tolerance_s;
       ++next)
    if (std::abs(next->first - stamp_s) < std::abs(it->first - stamp_s)) it = next;
  *out = unpack(it->second);
  return true;
}

}  // namespace orchard::mapping::app
