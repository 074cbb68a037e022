#include "mapping/core/segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace orchard::mapping {
namespace {

/// LeGO-LOAM's angle beta between the beam to the nearer return and the line joining the two
/// returns, beta = atan2(d2 sin(alpha), d1 - d2 cos(alpha)): large beta means the two returns
/// lie on one surface. Tested per neighbour of every pixel, so without the trigonometry: the
/// beams' angle's sine and cosine come precomputed, and as d2 sin(alpha) > 0, beta > min_beta
/// (< 90 deg) is x <= 0 or y > x tan(min_beta).
struct SurfaceTest {
  double min_beta_rad, tan_min_beta;
  bool operator()(float ra, float rb, double sin_alpha, double cos_alpha) const {
    const double d1 = std::max(ra, rb);
    const double d2 = std::min(ra, rb);
    const double y = d2 * sin_alpha, x = d1 - d2 * cos_alpha;
    if (min_beta_rad >= 0.5 * M_PI) return std::atan2(y, x) > min_beta_rad;
    return x <= 0.0 || y > x * tan_min_beta;
  }
};

}  // namespace

std::vector<std::uint8_t> segment_ground(const RangeImage& img, const SegmentationConfig& cfg) {
  std::vector<std::uint8_t> ground(img.range_m.size(), 0);
  int top = 0;  // highest row index that may pair as the upper pixel of a ground pair
  while (top + 1 < img.rows &&
         img.row_altitude_rad[static_cast<size_t>(top + 1)] <= cfg.ground_max_beam_altitude_rad)
    ++top;
  for (int c = 0; c < img.cols; ++c) {
    for (int r = 0; r < top; ++r) {
      if (!img.valid(r, c)) continue;
      // The next valid pixel above, at most two rows up (a missed return on the beam between).
      int up = r + 1;
      while (up <= top && up <= r + 2 && !img.valid(up, c)) ++up;
      if (up > top || up > r + 2) continue;
      const Eigen::Vector3f d = img.points[static_cast<size_t>(img.index(up, c))] -
                                img.points[static_cast<size_t>(img.index(r, c))];
      const double inclination =
          std::atan2(d.z(), std::hypot(d.x(), d.y())) - cfg.sensor_mount_angle_rad;
      if (std::abs(inclination) <= cfg.max_ground_slope_rad) {
        ground[static_cast<size_t>(img.index(r, c))] = 1;
        ground[static_cast<size_t>(img.index(up, c))] = 1;
      }
    }
  }
  return ground;
}

Segmentation segment(const RangeImage& img, const SegmentationConfig& cfg) {
  Segmentation seg;
  const size_t pixels = img.range_m.size();
  seg.label.assign(pixels, PixelLabel::kEmpty);
  seg.cluster_id.assign(pixels, -1);
  const auto ground = segment_ground(img, cfg);
  for (size_t k = 0; k < pixels; ++k) {
    if (ground[k]) {
      seg.label[k] = PixelLabel::kGround;
      ++seg.ground_pixels;
    }
  }
  const double alpha_h = img.column_step_rad();
  const double sin_h = std::sin(alpha_h), cos_h = std::cos(alpha_h);
  // The angle between rows r and r + 1, as its sine and cosine.
  std::vector<double> sin_v(static_cast<size_t>(std::max(0, img.rows - 1)));
  std::vector<double> cos_v(sin_v.size());
  for (size_t r = 0; r < sin_v.size(); ++r) {
    const double a = std::abs(img.row_altitude_rad[r + 1] - img.row_altitude_rad[r]);
    sin_v[r] = std::sin(a);
    cos_v[r] = std::cos(a);
  }
  const SurfaceTest same_surface{cfg.segment_angle_rad, std::tan(cfg.segment_angle_rad)};
  std::vector<int> queue;
  queue.reserve(pixels);
  std::vector<std::uint8_t> row_hit(static_cast<size_t>(img.rows), 0);
  int next_id = 0;
  for (int r0 = 0; r0 < img.rows; ++r0) {
    for (int c0 = 0; c0 < img.cols; ++c0) {
      const auto k0 = static_cast<size_t>(img.index(r0, c0));
      if (!img.valid(r0, c0) || ground[k0] || seg.cluster_id[k0] >= 0) continue;
      const int id = next_id++;
      queue.clear();
      queue.push_back(static_cast<int>(k0));
      seg.cluster_id[k0] = id;
      std::fill(row_hit.begin(), row_hit.end(), 0);
      for (size_t head = 0; head < queue.size(); ++head) {
        const int k = queue[head];
        const int r = k / img.cols;
        const int c = k % img.cols;
        row_hit[static_cast<size_t>(r)] = 1;
        const int nbr[4][2] = {{r - 1, c}, {r + 1, c}, {r, (c + 1) % img.cols},
                               {r, (c + img.cols - 1) % img.cols}};
        for (const auto& rc : nbr) {
          if (rc[0] < 0 || rc[0] >= img.rows) continue;
          const auto kn = static_cast<size_t>(img.index(rc[0], rc[1]));
          if (!img.valid(rc[0], rc[1]) || ground[kn] || seg.cluster_id[kn] >= 0) continue;
          const auto pair = static_cast<size_t>(std::min(rc[0], r));  // rows pair, pair + 1
          const bool along_row = rc[0] == r;
          if (!same_surface(img.range_m[static_cast<size_t>(k)], img.range_m[kn],
                            along_row ? sin_h : sin_v[pair], along_row ? cos_h : cos_v[pair]))
            continue;
          seg.cluster_id[kn] = id;
          queue.push_back(static_cast<int>(kn));
        }
      }
      const int rows_spanned =
          static_cast<int>(std::count(row_hit.begin(), row_hit.end(), std::uint8_t{1}));
      const auto size = static_cast<int>(queue.size());
      const bool keep = size >= cfg.min_cluster_points ||
                        (size >= cfg.min_cluster_points_multi_row &&
                         rows_spanned >= cfg.min_cluster_rows);
      for (int k : queue)
        seg.label[static_cast<size_t>(k)] = keep ? PixelLabel::kCluster : PixelLabel::kDropped;
      if (keep) {
        ++seg.clusters_kept;
      } else {
        ++seg.clusters_dropped;
        seg.dropped_pixels += size;
      }
    }
  }
  return seg;
}

}  // namespace orchard::mapping
