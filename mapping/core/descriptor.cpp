#include "mapping/core/descriptor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orchard::mapping {

PlaceDescriptor make_descriptor(const PointCloud& points, const DescriptorConfig& cfg) {
  if (cfg.rings < 1 || cfg.sectors < 1 || !(cfg.max_radius_m > 0))
    throw std::invalid_argument("DescriptorConfig: rings, sectors, max_radius_m must be > 0");
  PlaceDescriptor d;
  d.rings = cfg.rings;
  d.sectors = cfg.sectors;
  d.cells.assign(static_cast<size_t>(cfg.rings * cfg.sectors), 0.f);
  const double ring_scale = cfg.rings / cfg.max_radius_m;
  const double sector_scale = cfg.sectors / (2.0 * M_PI);
  for (const auto& p : points) {
    const double r = std::hypot(p.x(), p.y());
    if (!(r < cfg.max_radius_m) || r < 1e-3) continue;
    const int ring = std::min(cfg.rings - 1, static_cast<int>(r * ring_scale));
    const int sector = std::min(cfg.sectors - 1,
                                static_cast<int>((std::atan2(p.y(), p.x()) + M_PI) * sector_scale));
    const float h = std::max(0.f, p.z() + static_cast<float>(cfg.ground_offset_m));
    float& cell = d.cells[static_cast<size_t>(ring * cfg.sectors + sector)];
    cell = std::max(cell, h);
  }
  d.ring_key.assign(static_cast<size_t>(cfg.rings), 0.f);
  for (int r = 0; r < cfg.rings; ++r) {
    double sum = 0.0;
    for (int s = 0; s < cfg.sectors; ++s) sum += d.cells[static_cast<size_t>(r * cfg.sectors + s)];
    d.ring_key[static_cast<size_t>(r)] = static_cast<float>(sum / cfg.sectors);
  }
  return d;
}

double cosine_similarity(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("cosine_similarity: sizes differ");
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    ab += static_cast<double>(a[i]) * b[i];
    aa += static_cast<double>(a[i]) * a[i];
    bb += static_cast<double>(b[i]) * b[i];
  }
  if (aa <= 0.0 || bb <= 0.0) return 0.0;
  return ab / std::sqrt(aa * bb);  // Eq. (4)
}

DescriptorMatch compare_descriptors(const PlaceDescriptor& a, const PlaceDescriptor& b) {
  if (a.rings != b.rings || a.sectors != b.sectors)
    throw std::invalid_argument("compare_descriptors: descriptor shapes differ");
  DescriptorMatch best;
  best.similarity = -2.0;
  double aa = 0.0, bb = 0.0;
  for (size_t i = 0; i < a.cells.size(); ++i) {
    aa += static_cast<double>(a.cells[i]) * a.cells[i];
    bb += static_cast<double>(b.cells[i]) * b.cells[i];
  }
  if (aa <= 0.0 || bb <= 0.0) return DescriptorMatch{};
  const int S = a.sectors;
  for (int shift = 0; shift < S; ++shift) {
    double ab = 0.0;
    for (int r = 0; r < a.rings; ++r) {
      const float* ra = &a.cells[static_cast<size_t>(r * S)];
      const float* rb = &b.cells[static_cast<size_t>(r * S)];
      for (int s = 0; s < S; ++s) ab += static_cast<double>(ra[s]) * rb[(s + shift) % S];
    }
    const double sim = ab / std::sqrt(aa * bb);
    if (sim > best.similarity) {
      best.similarity = sim;
      best.sector_shift = shift;
    }
  }
  best.yaw_rad = best.sector_shift * 2.0 * M_PI / S;
  if (best.yaw_rad > M_PI) best.yaw_rad -= 2.0 * M_PI;
  return best;
}

}  // namespace orchard::mapping
