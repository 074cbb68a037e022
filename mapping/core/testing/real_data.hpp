#pragma once
// Readers for the shared real recordings used by the tests and benchmarks (binary PLY with
// float x, y, z[, more floats]; KITTI .bin float32 x, y, z, reflectance).

#include "mapping/core/types.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace orchard::mapping::testdata {

inline std::string data_dir() { return ORCHARD_TEST_DATA_DIR; }

inline bool exists(const std::string& path) { return std::ifstream(path).good(); }

/// Binary little-endian PLY whose vertex properties are all float (x, y, z first).
inline PointCloud read_ply(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  size_t vertices = 0, floats = 0;
  bool binary_le = false;
  while (std::getline(in, line)) {
    if (line.rfind("format binary_little_endian", 0) == 0) binary_le = true;
    if (line.rfind("element vertex ", 0) == 0) vertices = std::stoul(line.substr(15));
    if (line.rfind("property float ", 0) == 0) ++floats;
    else if (line.rfind("property ", 0) == 0)
      throw std::runtime_error(path + ": only float vertex properties supported");
    if (line == "end_header") break;
  }
  if (!binary_le || floats < 3) throw std::runtime_error(path + ": unsupported PLY header");
  PointCloud pts(vertices);
  std::vector<float> rec(floats);
  for (size_t i = 0; i < vertices; ++i) {
    if (!in.read(reinterpret_cast<char*>(rec.data()),
                 static_cast<std::streamsize>(floats * sizeof(float))))
      throw std::runtime_error(path + ": truncated at vertex " + std::to_string(i));
    pts[i] = Eigen::Vector3f(rec[0], rec[1], rec[2]);
  }
  return pts;
}

inline Eigen::Isometry3d read_matrix4(const std::string& path) {
  std::ifstream in(path);
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      if (!(in >> m(r, c))) throw std::runtime_error(path + ": expected 16 numbers");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix() = m;
  return T;
}

/// A KITTI velodyne .bin scan; stamp = index * 0.1 s.
inline Scan read_kitti_bin(const std::string& path, double stamp_s) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error("cannot open " + path);
  const auto bytes = static_cast<size_t>(in.tellg());
  in.seekg(0);
  std::vector<float> buf(bytes / sizeof(float));
  in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(bytes));
  Scan s;
  s.stamp_s = stamp_s;
  for (size_t i = 0; i + 3 < buf.size(); i += 4) {
    s.points_lidar.emplace_back(buf[i], buf[i + 1], buf[i + 2]);
    s.intensity.push_back(buf[i + 3]);
  }
  return s;
}

inline std::string kitti_frame(int i) {
  char name[64];
  std::snprintf(name, sizeof(name), "/lidar/kitti00/%06d.bin", i);
  return data_dir() + name;
}

}  // namespace orchard::mapping::testdata
