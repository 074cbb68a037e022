#include "tools/vineyard/lidar.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>

namespace orchard::vineyard {
namespace {

/// Counter-based randomness: the noise of a pixel depends on (seed, scan, pixel) only, so the
/// output is the same whatever the thread count.
inline uint64_t splitmix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
inline double unit(uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

struct PixelNoise {
  double u_drop, n_range, n_intensity;
};
inline PixelNoise pixel_noise(uint64_t seed, int64_t scan, uint32_t pixel) {
  uint64_t h = splitmix(seed ^ splitmix(static_cast<uint64_t>(scan) * 0x100000001b3ULL + pixel));
  const double u0 = unit(h);
  h = splitmix(h);
  const double u1 = std::max(unit(h), 1e-300);
  h = splitmix(h);
  const double u2 = unit(h);
  // Box-Muller: two independent normals from u1, u2.
  const double rad = std::sqrt(-2.0 * std::log(u1));
  return {u0, rad * std::cos(2 * std::numbers::pi * u2), rad * std::sin(2 * std::numbers::pi * u2)};
}

Eigen::Isometry3d mount(const LidarConfig& c) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = c.mount_xyz_m;
  T.linear() = (Eigen::AngleAxisd(c.mount_rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(c.mount_rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(c.mount_rpy_rad.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

}  // namespace

common::OusterMetadata nominal_os1_64_metadata() {
  common::OusterMetadata m;
  m.source = "nominal OS1-64";
  m.prod_line = "OS-1-64";
  const double stagger[4] = {3.1, 1.0, -1.1, -3.2};
  for (int i = 0; i < 64; ++i) {
    m.beam_altitude_deg.push_back(16.6 - i * (33.2 / 63.0));
    m.beam_azimuth_deg.push_back(stagger[i % 4]);
    m.pixel_shift_by_row.push_back(6 * (3 - i % 4));  // Ouster's default at 1024 columns
  }
  m.pixels_per_column = 64;
  return m;
}

std::vector<double> sweep_start_times_s(double duration_s, double sweep_period_s,
                                        double interval_s, int64_t max_sweeps) {
  if (!(sweep_period_s > 0.0) || !(interval_s > 0.0)) {
    throw std::invalid_argument("sweep_start_times_s: the sweep period and interval must be positive");
  }
  std::vector<double> t;
  // Sweep i starts at i * interval and must end by the end of the drive; with interval ==
  // period this is floor(duration / period) sweeps, as the generator always made.
  for (int64_t i = 0; max_sweeps <= 0 || i < max_sweeps; ++i) {
    const double start = static_cast<double>(i) * interval_s;
    if (start + sweep_period_s > duration_s + 1e-9) break;
    t.push_back(start);
  }
  return t;
}

std::size_t Scan::returns() const {
  return static_cast<std::size_t>(
      std::count_if(range_m.begin(), range_m.end(), [](float r) { return r > 0.0f; }));
}

OusterLidar::OusterLidar(const common::OusterMetadata& meta, const LidarConfig& config)
    : meta_(meta), config_(config), T_base_sensor_(mount(config)) {
  rows_ = static_cast<int>(meta.beam_altitude_deg.size());
  cols_ = meta.columns_per_frame;
  frequency_hz_ = meta.frequency_hz;
  if (rows_ == 0 || cols_ <= 0 || frequency_hz_ <= 0) {
    throw std::invalid_argument("OusterLidar: metadata " + meta.source + " has no beams");
  }
  if (config.threads < 1) throw std::invalid_argument("lidar threads must be >= 1");
  if (!(config.record_rate_hz >= 0.0) || config.record_rate_hz > frequency_hz_ * (1.0 + 1e-9)) {
    throw std::invalid_argument("lidar.record_rate_hz must be 0 (every sweep) or in (0, " +
                                std::to_string(frequency_hz_) + "] Hz (the sensor's rate in " +
                                meta.source + "), got " + std::to_string(config.record_rate_hz));
  }
  if (!(config.max_range_m > config.min_range_m) || config.min_range_m < 0) {
    throw std::invalid_argument("lidar: need 0 <= min_range_m < max_range_m");
  }
  shift_ = meta.pixel_shift_by_row;
  const Eigen::Isometry3d T_sensor_lidar = meta.T_sensor_lidar();
  const double n = meta.lidar_origin_to_beam_origin_mm * 1e-3;
  origin_.resize(static_cast<std::size_t>(rows_) * cols_ * 3);
  dir_.resize(origin_.size());
  for (int c = 0; c < cols_; ++c) {
    // Ouster SDK: encoder angle 2 pi (1 - m / W), beam azimuth subtracted.
    const double enc = 2.0 * std::numbers::pi * (1.0 - static_cast<double>(c) / cols_);
    for (int r = 0; r < rows_; ++r) {
      const double az = enc - meta.azimuth_rad(r), alt = meta.altitude_rad(r);
      const Eigen::Vector3d d_lidar(std::cos(az) * std::cos(alt), std::sin(az) * std::cos(alt),
                                    std::sin(alt));
      const Eigen::Vector3d o_lidar(n * std::cos(enc), n * std::sin(enc), 0.0);
      const Eigen::Vector3f o = (T_sensor_lidar * o_lidar).cast<float>();
      const Eigen::Vector3f d = (T_sensor_lidar.linear() * d_lidar).normalized().cast<float>();
      const std::size_t k = (static_cast<std::size_t>(c) * rows_ + r) * 3;
      for (int i = 0; i < 3; ++i) {
        origin_[k + i] = o[i];
        dir_[k + i] = d[i];
      }
    }
  }
}

Eigen::Vector3f OusterLidar::beam_origin(int row, int col) const {
  const std::size_t k = (static_cast<std::size_t>(col) * rows_ + row) * 3;
  return {origin_[k], origin_[k + 1], origin_[k + 2]};
}
Eigen::Vector3f OusterLidar::beam_direction(int row, int col) const {
  const std::size_t k = (static_cast<std::size_t>(col) * rows_ + row) * 3;
  return {dir_[k], dir_[k + 1], dir_[k + 2]};
}
int OusterLidar::destaggered_column(int row, int col) const {
  return ((col + shift_[static_cast<std::size_t>(row)]) % cols_ + cols_) % cols_;
}

void OusterLidar::scan_columns(const Scene& scene, const std::vector<Eigen::Isometry3f>& poses,
                               int c0, int c1, Scan& out) const {
  const double n = meta_.lidar_origin_to_beam_origin_mm * 1e-3;
  const float max_range = static_cast<float>(config_.max_range_m);
  for (int c = c0; c < c1; ++c) {
    const Eigen::Matrix3f R = poses[static_cast<std::size_t>(c)].linear();
    const Eigen::Vector3f p = poses[static_cast<std::size_t>(c)].translation();
    for (int r = 0; r < rows_; ++r) {
      const std::size_t idx = static_cast<std::size_t>(r) * cols_ + destaggered_column(r, c);
      const Eigen::Vector3f o_s = beam_origin(r, c), d_s = beam_direction(r, c);
      const RayHit hit = scene.cast(R * o_s + p, R * d_s, max_range);
      out.measurement_id[idx] = static_cast<uint16_t>(c);
      out.time_s[idx] = static_cast<float>(c * column_period_s());
      if (!hit.hit) continue;
      const PixelNoise z = pixel_noise(config_.seed, out.index, static_cast<uint32_t>(idx));
      const double signal = reflectivity(hit.material) * std::max(0.05f, hit.cos_incidence);
      // Range limit scales with the square root of the returned signal (120 m at 80 %).
      const double reach = config_.max_range_m * std::min(1.0, std::sqrt(signal / 0.8));
      if (hit.range_m > reach || z.u_drop < config_.dropout_probability) continue;
      const double dist = hit.range_m + config_.range_noise_sigma_m * z.n_range;
      if (dist + n < config_.min_range_m) continue;
      const Eigen::Vector3f pt = o_s + static_cast<float>(dist) * d_s;
      for (int i = 0; i < 3; ++i) out.xyz[idx * 3 + i] = pt[i];
      out.range_m[idx] = static_cast<float>(dist + n);
      const double inten = 255.0 * signal * (1.0 + config_.intensity_noise * z.n_intensity);
      out.intensity[idx] = static_cast<float>(std::clamp(inten, 0.0, 255.0));
      out.material[idx] = static_cast<uint8_t>(hit.material);
    }
  }
}

Scan OusterLidar::scan(const Scene& scene, int64_t index, double t_start_s,
                       const SensorPoseFn& T_map_sensor) const {
  Scan out;
  out.index = index;
  out.t_start_s = t_start_s;
  out.t_end_s = t_start_s + sweep_period_s();
  out.rows = rows_;
  out.cols = cols_;
  const std::size_t n = static_cast<std::size_t>(rows_) * cols_;
  out.xyz.assign(3 * n, 0.0f);
  out.range_m.assign(n, 0.0f);
  out.intensity.assign(n, 0.0f);
  out.time_s.assign(n, 0.0f);
  out.measurement_id.assign(n, 0);
  out.material.assign(n, 0);
  std::vector<Eigen::Isometry3f> poses(static_cast<std::size_t>(cols_));
  for (int c = 0; c < cols_; ++c) {
    const Eigen::Isometry3d T = T_map_sensor(t_start_s + c * column_period_s());
    if (c == 0) out.T_map_sensor_start = T;
    poses[static_cast<std::size_t>(c)] = T.cast<float>();
  }
  const int threads = std::min(config_.threads, cols_);
  if (threads == 1) {
    scan_columns(scene, poses, 0, cols_, out);
    return out;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    // Interleaved blocks of 32 columns balance rows of vines against open headland.
    pool.emplace_back([&, t] {
      for (int c0 = t * 32; c0 < cols_; c0 += threads * 32) {
        scan_columns(scene, poses, c0, std::min(cols_, c0 + 32), out);
      }
    });
  }
  for (std::thread& th : pool) th.join();
  return out;
}

}  // namespace orchard::vineyard
