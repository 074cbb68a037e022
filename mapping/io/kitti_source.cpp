#include "mapping/io/kitti_source.hpp"

#include <algorithm>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "common/config.hpp"
#include "mapping/io/trajectory_io.hpp"

namespace orchard::mapping::io {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> list_bins(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file() && e.path().extension() == ".bin") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<float> read_floats(const std::string& path, std::size_t per_record) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error(path + ": cannot open");
  const auto bytes = static_cast<std::size_t>(in.tellg());
  if (bytes % (4 * per_record) != 0) {
    throw std::runtime_error(path + ": " + std::to_string(bytes) + " bytes is not a whole number of " +
                             std::to_string(4 * per_record) + "-byte records");
  }
  std::vector<float> v(bytes / 4);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(bytes));
  if (!in) throw std::runtime_error(path + ": read failed");
  return v;
}

}  // namespace

std::vector<Eigen::Vector4f> read_kitti_bin(const std::string& path) {
  const std::vector<float> f = read_floats(path, 4);
  std::vector<Eigen::Vector4f> pts(f.size() / 4);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    pts[i] = Eigen::Vector4f(f[4 * i], f[4 * i + 1], f[4 * i + 2], f[4 * i + 3]);
  }
  return pts;
}

std::vector<Eigen::Isometry3d> read_kitti_poses(const std::string& path) {
  std::vector<Eigen::Isometry3d> poses;
  for (const std::vector<double>& v : read_number_rows(path, 12, "12 numbers (a 3x4 row-major pose)")) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 12; ++i) T.matrix()(i / 4, i % 4) = v[static_cast<std::size_t>(i)];
    poses.push_back(T);
  }
  return poses;
}

std::vector<double> read_times(const std::string& path) {
  std::vector<double> t;
  for (const std::vector<double>& v : read_number_rows(path, 1, "a time [s]")) t.push_back(v[0]);
  return t;
}

KittiSource::KittiSource(const std::string& dir, KittiConfig cfg)
    : FrameFilesSource("KITTI", dir), cfg_(cfg) {
  const fs::path root(dir);
  if (!fs::is_directory(root)) throw std::runtime_error(dir + ": not a directory");
  files_ = list_bins(root / "velodyne");
  if (files_.empty()) files_ = list_bins(root);
  if (files_.empty()) {
    throw std::runtime_error(dir + ": no KITTI .bin frames (looked in velodyne/ and the folder)");
  }
  if (fs::exists(root / "times.txt")) times_s_ = read_times((root / "times.txt").string());
  if (cfg_.use_poses && fs::exists(root / "poses.txt")) {
    poses_ = read_kitti_poses((root / "poses.txt").string());
    if (poses_.size() < files_.size()) {
      warn(dir + "/poses.txt: " + std::to_string(poses_.size()) + " poses for " +
           std::to_string(files_.size()) + " frames; later frames carry none");
    }
  }
  if (!times_s_.empty() && times_s_.size() < files_.size()) {
    warn(dir + "/times.txt: " + std::to_string(times_s_.size()) + " times for " +
         std::to_string(files_.size()) + " frames; later frames are spaced by the frame period");
  }
  if (fs::is_directory(root / "point_times")) point_times_dir_ = (root / "point_times").string();
  if (fs::is_directory(root / "point_info")) point_info_dir_ = (root / "point_info").string();
  if (fs::exists(root / "sequence.yaml")) sequence_ = read_sequence_yaml((root / "sequence.yaml").string());
}

KittiSequenceInfo read_sequence_yaml(const std::string& path) {
  KittiSequenceInfo info;
  try {
    const common::ConfigReader r = common::ConfigReader::from_file(path);
    r.read("metadata", info.metadata_path);
    r.read("rows", info.rows, 0, 4096);
    r.read("cols", info.cols, 0, 65536);
    std::vector<double> m;
    r.read_list("T_base_sensor", m);
    if (!m.empty()) {
      if (m.size() != 12) r.fail("T_base_sensor", "expected 12 numbers (3x4 row-major)");
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      for (int i = 0; i < 12; ++i) T.matrix()(i / 4, i % 4) = m[static_cast<std::size_t>(i)];
      info.T_base_sensor = T;
    }
  } catch (const common::ConfigError& e) {
    throw std::runtime_error(e.what());
  }
  return info;
}

namespace {

/// orchard-vineyard's per-point record: time, ring, column (and material, ignored).
void read_point_info(const std::string& path, LidarFrame& f) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error(path + ": cannot open");
  const auto bytes = static_cast<std::size_t>(in.tellg());
  if (bytes != 12 * f.size()) {
    throw std::runtime_error(path + ": " + std::to_string(bytes) + " bytes for " +
                             std::to_string(f.size()) + " points (12 bytes each expected)");
  }
  std::vector<char> buf(bytes);
  in.seekg(0);
  in.read(buf.data(), static_cast<std::streamsize>(bytes));
  f.time_offset_s.resize(f.size());
  f.ring.resize(f.size());
  f.col.resize(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    const char* rec = buf.data() + 12 * i;
    std::uint16_t ring = 0, col = 0;
    std::memcpy(&f.time_offset_s[i], rec, 4);
    std::memcpy(&ring, rec + 4, 2);
    std::memcpy(&col, rec + 6, 2);
    f.ring[i] = static_cast<std::int16_t>(ring);
    f.col[i] = col;
  }
}

}  // namespace

std::optional<LidarFrame> KittiSource::next() {
  while (cursor_ < files_.size()) {
    const std::size_t i = cursor_++;
    LidarFrame f;
    f.index = static_cast<std::int64_t>(i);
    f.sensor = "kitti";
    f.utime_us = static_cast<std::int64_t>(std::llround(frame_time_s(i, cfg_.frame_period_s) * 1e6));
    try {
      const std::vector<Eigen::Vector4f> pts = read_kitti_bin(files_[i]);
      f.points_m.reserve(pts.size());
      f.intensity.reserve(pts.size());
      for (const Eigen::Vector4f& p : pts) {
        f.points_m.emplace_back(p.head<3>());
        f.intensity.push_back(p.w());
      }
      const std::string info = point_info_dir_ + "/" + fs::path(files_[i]).filename().string();
      if (!point_info_dir_.empty() && fs::exists(info)) {
        try {
          read_point_info(info, f);
          f.rows = sequence_.rows;
          f.cols = sequence_.cols;
        } catch (const std::runtime_error& e) {
          warn(std::string(e.what()) + "; per-point data ignored");
          f.time_offset_s.clear();
          f.ring.clear();
          f.col.clear();
        }
      } else if (!point_times_dir_.empty()) {
        const std::string tp = point_times_dir_ + "/" + fs::path(files_[i]).filename().string();
        if (fs::exists(tp)) f.time_offset_s = read_floats(tp, 1);
        if (!f.time_offset_s.empty() && f.time_offset_s.size() != f.points_m.size()) {
          warn(tp + ": " + std::to_string(f.time_offset_s.size()) + " times for " +
               std::to_string(f.points_m.size()) + " points; ignored");
          f.time_offset_s.clear();
        }
      }
    } catch (const std::runtime_error& e) {
      skip("unreadable_frame", e.what());
      continue;
    }
    if (f.points_m.empty()) {
      skip("empty_scan", files_[i] + ": no points");
      continue;
    }
    if (i < poses_.size()) f.T_map_sensor = poses_[i];
    ++stats_.frames;
    return f;
  }
  return std::nullopt;
}

}  // namespace orchard::mapping::io
