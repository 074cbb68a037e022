#include "tools/vineyard/outputs.hpp"

#include <yaml-cpp/yaml.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.hpp"

namespace orchard::vineyard {
namespace {

namespace fs = std::filesystem;

std::FILE* open_or_throw(const std::string& path, const char* mode) {
  std::FILE* f = std::fopen(path.c_str(), mode);
  if (!f) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
  return f;
}

std::string frame_name(int64_t index) {
  std::ostringstream os;
  os << std::setw(6) << std::setfill('0') << index;
  return os.str();
}

void write_file(const std::string& path, const char* data, std::size_t size) {
  std::FILE* f = open_or_throw(path, "wb");
  const bool ok = std::fwrite(data, 1, size, f) == size;
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error(path + ": write failed");
}

}  // namespace

KittiWriter::KittiWriter(const std::string& dir) : dir_(dir) {
  fs::create_directories(fs::path(dir) / "velodyne");
  fs::create_directories(fs::path(dir) / "point_info");
  times_ = open_or_throw(dir + "/times.txt", "w");
  poses_ = open_or_throw(dir + "/poses.txt", "w");
}

KittiWriter::~KittiWriter() {
  if (times_) std::fclose(times_);
  if (poses_) std::fclose(poses_);
}

void KittiWriter::write(const Scan& scan) {
  const std::string name = frame_name(scan.index);
  std::vector<float> xyzi;
  xyzi.reserve(scan.size() * 4);
  buffer_.clear();
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (scan.range_m[i] <= 0.0f) continue;
    xyzi.insert(xyzi.end(), {scan.xyz[3 * i], scan.xyz[3 * i + 1], scan.xyz[3 * i + 2],
                             scan.intensity[i]});
    char rec[12] = {};
    const float t = scan.time_s[i];
    const uint16_t ring = static_cast<uint16_t>(i / static_cast<std::size_t>(scan.cols));
    const uint16_t col = static_cast<uint16_t>(i % static_cast<std::size_t>(scan.cols));
    std::memcpy(rec, &t, 4);
    std::memcpy(rec + 4, &ring, 2);
    std::memcpy(rec + 6, &col, 2);
    rec[8] = static_cast<char>(scan.material[i]);
    buffer_.insert(buffer_.end(), rec, rec + 12);
  }
  write_file(dir_ + "/velodyne/" + name + ".bin", reinterpret_cast<const char*>(xyzi.data()),
             xyzi.size() * sizeof(float));
  write_file(dir_ + "/point_info/" + name + ".bin", buffer_.data(), buffer_.size());
  std::fprintf(times_, "%.6e\n", scan.t_start_s);
  const Eigen::Matrix<double, 3, 4> T = scan.T_map_sensor_start.matrix().topRows<3>();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) std::fprintf(poses_, "%s%.9e", r + c ? " " : "", T(r, c));
  }
  std::fprintf(poses_, "\n");
}

void KittiWriter::close() {
  for (std::FILE** f : {&times_, &poses_}) {
    if (*f && std::fclose(*f) != 0) throw std::runtime_error(dir_ + ": closing failed");
    *f = nullptr;
  }
}

std::vector<float> read_kitti_bin(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error(path + ": cannot open");
  const auto size = static_cast<std::size_t>(in.tellg());
  if (size % 16 != 0) throw std::runtime_error(path + ": size is not a multiple of 16 bytes");
  std::vector<float> out(size / 4);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(size));
  return out;
}

void write_field_yaml(const std::string& path, const World& w) {
  YAML::Emitter e;
  e << YAML::Comment("Vineyard field: rows as centreline polylines in the map frame (ENU at "
                     "the datum, metres); written by orchard-vineyard");
  e << YAML::BeginMap;
  e << YAML::Key << "datum" << YAML::Value << YAML::Flow << YAML::BeginMap
    << YAML::Key << "latitude_deg" << YAML::Value << w.config.datum.latitude_deg
    << YAML::Key << "longitude_deg" << YAML::Value << w.config.datum.longitude_deg
    << YAML::Key << "height_m" << YAML::Value << w.config.datum.height_m << YAML::EndMap;
  e << YAML::Key << "frame" << YAML::Value << "enu";
  e << YAML::Key << "row_spacing_m" << YAML::Value << w.config.field.row_spacing_m;
  e << YAML::Key << "headland_m" << YAML::Value << w.config.field.headland_m;
  e << YAML::Key << "canopy_width_m" << YAML::Value << w.config.field.canopy_width_m;
  const double fw = w.config.field.width_m, fl = w.config.field.length_m;
  auto point = [&e](double x, double y) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "x" << YAML::Value << x << YAML::Key << "y"
      << YAML::Value << y << YAML::EndMap;
  };
  e << YAML::Key << "boundary" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, {fw, 0.0}, {fw, fl}, {0.0, fl}}) point(x, y);
  e << YAML::EndSeq;
  e << YAML::Key << "rows" << YAML::Value << YAML::BeginSeq;
  for (const Row& r : w.rows) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value
      << "r" + std::to_string(r.id) << YAML::Key << "id" << YAML::Value << r.id << YAML::Key
      << "points" << YAML::Value << YAML::BeginSeq;
    point(r.start_m.x(), r.start_m.y());
    point(r.end_m.x(), r.end_m.y());
    e << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  common::write_file_atomically(path, std::string(e.c_str()) + "\n");
}

void write_route_csv(const std::string& path, const common::Path& route) {
  std::ostringstream os;
  os << "s_m,x_m,y_m,yaw_rad,curvature_radpm,kind\n" << std::setprecision(9);
  for (const common::PathSample& s : route.samples()) {
    os << s.s_m << ',' << s.x_m << ',' << s.y_m << ',' << s.yaw_rad << ',' << s.curvature_radpm
       << ',' << common::to_string(s.kind) << '\n';
  }
  common::write_file_atomically(path, os.str());
}

void write_trajectory_tum(const std::string& path, const Trajectory& trajectory, double rate_hz) {
  std::ostringstream os;
  os << "# t_s x_m y_m z_m qx qy qz qw (base in the map frame, ENU)\n" << std::fixed
     << std::setprecision(6);
  const int n = static_cast<int>(trajectory.duration_s() * rate_hz + 1e-9) + 1;
  for (int i = 0; i < n; ++i) {
    const double t = i / rate_hz;
    const Eigen::Isometry3d T = trajectory.T_map_base(t);
    const Eigen::Quaterniond q(T.linear());
    const Eigen::Vector3d p = T.translation();
    os << t << ' ' << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << q.x() << ' ' << q.y()
       << ' ' << q.z() << ' ' << q.w() << '\n';
  }
  common::write_file_atomically(path, os.str());
}

}  // namespace orchard::vineyard
