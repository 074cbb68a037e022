#include "mapping/core/features.hpp"

#include "mapping/core/voxel.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace orchard::mapping {
namespace {

enum : std::uint8_t { kFree = 0, kPicked = 1 };

/// Marks occluded points (the far side of a range jump) and points on surfaces nearly parallel
/// to the beam (range changes a lot on both sides) so they never become features.
void reject_unreliable(const OrderedCloud& cl, const FeatureConfig& cfg,
                       std::vector<std::uint8_t>& picked) {
  const int n = cfg.neighbours;
  const auto size = static_cast<int>(cl.points.size());
  auto sz = [](int i) { return static_cast<size_t>(i); };
  for (int i = 1; i + 1 < size; ++i) {
    if (cl.row[sz(i)] != cl.row[sz(i + 1)]) continue;
    const float d1 = cl.range_m[sz(i)];
    const float d2 = cl.range_m[sz(i + 1)];
    if (std::abs(cl.col[sz(i + 1)] - cl.col[sz(i)]) < cfg.max_column_gap) {
      if (d1 - d2 > cfg.occlusion_gap_m) {
        for (int l = std::max(0, i - n); l <= i; ++l) picked[sz(l)] = kPicked;
      } else if (d2 - d1 > cfg.occlusion_gap_m) {
        for (int l = i + 1; l <= std::min(size - 1, i + 1 + n); ++l) picked[sz(l)] = kPicked;
      }
    }
    if (cl.row[sz(i - 1)] != cl.row[sz(i)]) continue;
    const float d0 = cl.range_m[sz(i - 1)];
    if (std::abs(d2 - d1) > cfg.parallel_ratio * d1 && std::abs(d0 - d1) > cfg.parallel_ratio * d1)
      picked[sz(i)] = kPicked;
  }
}

/// After taking a feature, its close neighbours on the row are not taken again.
void mark_neighbours(const OrderedCloud& cl, int i, const FeatureConfig& cfg,
                     std::vector<std::uint8_t>& picked) {
  picked[static_cast<size_t>(i)] = kPicked;
  const auto size = static_cast<int>(cl.points.size());
  for (int dir : {-1, 1}) {
    for (int l = 1; l <= cfg.neighbours; ++l) {
      const int j = i + dir * l;
      const int prev = i + dir * (l - 1);
      if (j < 0 || j >= size || cl.row[static_cast<size_t>(j)] != cl.row[static_cast<size_t>(i)])
        break;
      if (std::abs(cl.col[static_cast<size_t>(j)] - cl.col[static_cast<size_t>(prev)]) >
          cfg.max_column_gap)
        break;
      picked[static_cast<size_t>(j)] = kPicked;
    }
  }
}

}  // namespace

OrderedCloud make_ordered_cloud(const RangeImage& img, const Segmentation& seg) {
  OrderedCloud cl;
  cl.row_start.assign(static_cast<size_t>(img.rows), 0);
  cl.row_end.assign(static_cast<size_t>(img.rows), 0);
  for (int r = 0; r < img.rows; ++r) {
    cl.row_start[static_cast<size_t>(r)] = static_cast<int>(cl.points.size());
    for (int c = 0; c < img.cols; ++c) {
      const auto k = static_cast<size_t>(img.index(r, c));
      const PixelLabel lab = seg.label[k];
      if (lab != PixelLabel::kGround && lab != PixelLabel::kCluster) continue;
      cl.points.push_back(img.points[k]);
      cl.row.push_back(r);
      cl.col.push_back(c);
      cl.range_m.push_back(img.range_m[k]);
      cl.ground.push_back(lab == PixelLabel::kGround ? 1 : 0);
      if (!img.time_s.empty()) cl.time_s.push_back(img.time_s[k]);
    }
    cl.row_end[static_cast<size_t>(r)] = static_cast<int>(cl.points.size());
  }
  return cl;
}

std::vector<float> smoothness(const OrderedCloud& cl, int neighbours) {
  std::vector<float> c(cl.points.size(), -1.f);
  for (size_t r = 0; r < cl.row_start.size(); ++r) {
    for (int i = cl.row_start[r] + neighbours; i < cl.row_end[r] - neighbours; ++i) {
      const Eigen::Vector3f& pi = cl.points[static_cast<size_t>(i)];
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (int j = i - neighbours; j <= i + neighbours; ++j)
        if (j != i) sum += cl.points[static_cast<size_t>(j)] - pi;
      // Eq. (1): c = ||sum (r_j - r_i)|| / (|S| * ||r_i||).
      c[static_cast<size_t>(i)] = sum.norm() / (2.f * neighbours * pi.norm());
    }
  }
  return c;
}

FeatureSet extract_features(const OrderedCloud& cl, const FeatureConfig& cfg) {
  FeatureSet fs;
  const std::vector<float> c = smoothness(cl, cfg.neighbours);
  std::vector<std::uint8_t> picked(cl.points.size(), kFree);
  for (size_t i = 0; i < c.size(); ++i)
    if (c[i] < 0.f) picked[i] = kPicked;
  reject_unreliable(cl, cfg, picked);
  std::vector<std::uint8_t> is_edge(cl.points.size(), 0);
  std::vector<int> idx;
  for (size_t r = 0; r < cl.row_start.size(); ++r) {
    const int s0 = cl.row_start[r] + cfg.neighbours;
    const int e0 = cl.row_end[r] - cfg.neighbours;
    if (e0 - s0 < cfg.sectors) continue;
    for (int sec = 0; sec < cfg.sectors; ++sec) {
      const int sp = s0 + (e0 - s0) * sec / cfg.sectors;
      const int ep = s0 + (e0 - s0) * (sec + 1) / cfg.sectors;
      idx.resize(static_cast<size_t>(ep - sp));
      std::iota(idx.begin(), idx.end(), sp);
      std::sort(idx.begin(), idx.end(), [&](int a, int b) {
        return c[static_cast<size_t>(a)] < c[static_cast<size_t>(b)];
      });
      int edges = 0;
      for (auto it = idx.rbegin(); it != idx.rend(); ++it) {
        const auto i = static_cast<size_t>(*it);
        if (c[i] <= cfg.edge_threshold) break;
        if (picked[i] || cl.ground[i]) continue;
        ++edges;
        if (edges <= cfg.sharp_per_sector) fs.sharp.push_back(cl.points[i]);
        if (edges > cfg.less_sharp_per_sector) break;
        fs.less_sharp.push_back(cl.points[i]);
        is_edge[i] = 1;
        mark_neighbours(cl, *it, cfg, picked);
      }
      int flats = 0;
      for (int k : idx) {
        const auto i = static_cast<size_t>(k);
        if (c[i] >= cfg.planar_threshold || flats >= cfg.flat_per_sector) break;
        if (picked[i]) continue;
        ++flats;
        fs.flat.push_back(cl.points[i]);
        mark_neighbours(cl, k, cfg, picked);
      }
    }
  }
  PointCloud rest;
  rest.reserve(cl.points.size());
  for (size_t i = 0; i < cl.points.size(); ++i)
    if (!is_edge[i]) rest.push_back(cl.points[i]);
  fs.less_flat = voxel_downsample(rest, cfg.less_flat_voxel_m);
  return fs;
}

}  // namespace orchard::mapping
