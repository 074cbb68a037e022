#include "mapping/io/pcd_io.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/datum.hpp"
#include "mapping/io/kitti_source.hpp"
#include "mapping/io/pcd_header.hpp"

namespace orchard::mapping::io {
namespace {

namespace fs = std::filesystem;

bool has_field(const pcl::PCLPointCloud2& c, const std::string& name) {
  return std::any_of(c.fields.begin(), c.fields.end(),
                     [&](const pcl::PCLPointField& f) { return f.name == name; });
}

/// PCL's reader accepts a header whose sizes do not add up (a field of SIZE 0, offsets past the
/// point, fewer data bytes than width x height points) and fromPCLPointCloud2 then reads past
/// the buffer (found by tests/fuzz/fuzz_pcd). Why the blob is unusable, or "" when it is fine.
std::string layout_problem(const pcl::PCLPointCloud2& c) {
  for (const pcl::PCLPointField& f : c.fields) {
    if (f.name != "x" && f.name != "y" && f.name != "z" && f.name != "intensity") continue;
    if (f.datatype != pcl::PCLPointField::FLOAT32 || f.count != 1) {
      return "field '" + f.name + "' is not one float32";
    }
    if (static_cast<std::uint64_t>(f.offset) + 4 > c.point_step) {
      return "field '" + f.name + "' lies outside the " + std::to_string(c.point_step) + "-byte point";
    }
  }
  const std::uint64_t need = static_cast<std::uint64_t>(c.row_step) * c.height;
  if (static_cast<std::uint64_t>(c.point_step) * c.width > c.row_step || c.data.size() < need) {
    return "data holds " + std::to_string(c.data.size()) + " bytes for " + std::to_string(c.width) +
           "x" + std::to_string(c.height) + " points of " + std::to_string(c.point_step) + " bytes";
  }
  return {};
}

/// The file's header, checked by check_pcd_header before PCL reads any of it.
PcdHeader checked_header(const std::string& path) {
  std::error_code ec;
  const std::uint64_t file_bytes = fs::file_size(path, ec);
  if (ec) throw std::runtime_error(path + ": cannot read: " + ec.message());
  const PcdHeaderLimits limits;
  std::string head(static_cast<std::size_t>(
                       std::min<std::uint64_t>(file_bytes, limits.max_header_bytes + 8)),
                   '\0');
  std::ifstream in(path, std::ios::binary);
  if (!in || !in.read(head.data(), static_cast<std::streamsize>(head.size()))) {
    throw std::runtime_error(path + ": cannot read its first " + std::to_string(head.size()) + " bytes");
  }
  PcdHeaderCheck c = check_pcd_header(head, file_bytes, limits);
  if (!c) throw std::runtime_error(path + ": not a readable PCD file: " + c.error);
  return std::move(*c.header);
}

bool declares(const PcdHeader& h, const std::string& name) {
  return std::any_of(h.fields.begin(), h.fields.end(),
                     [&](const PcdField& f) { return f.name == name; });
}

/// Puts "# <comment>" after the first header line of the PCD file `tmp` (written for `path`).
void insert_header_comment(const std::string& tmp, const std::string& path,
                           const std::string& comment) {
  std::ifstream in(tmp, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t eol = bytes.find('\n');
  if (!in.eof() && !in.good()) throw std::runtime_error(path + ": cannot read back the PCD file");
  if (eol == std::string::npos) throw std::runtime_error(path + ": PCL wrote no header");
  bytes.insert(eol + 1, "# " + comment + "\n");
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error(path + ": cannot write the PCD file");
}

}  // namespace

LidarFrame read_pcd(const std::string& path) {
  // PCL's readHeader corrupts the heap on a hostile header: it sees only headers we accepted.
  const PcdHeader header = checked_header(path);
  if (!declares(header, "x") || !declares(header, "y") || !declares(header, "z")) {
    throw std::runtime_error(path + ": PCD has no x, y, z fields");
  }
  LidarFrame f;
  f.sensor = "pcd";
  if (header.points == 0) return f;  // empty scan
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  if (reader.read(path, blob) < 0) throw std::runtime_error(path + ": not a readable PCD file");
  if (const std::string why = layout_problem(blob); !why.empty()) {
    throw std::runtime_error(path + ": inconsistent PCD layout: " + why);
  }
  if (has_field(blob, "intensity")) {
    pcl::PointCloud<pcl::PointXYZI> cloud;
    pcl::fromPCLPointCloud2(blob, cloud);
    for (const auto& p : cloud.points) {
      f.points_m.emplace_back(p.x, p.y, p.z);
      f.intensity.push_back(p.intensity);
    }
  } else {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    pcl::fromPCLPointCloud2(blob, cloud);
    for (const auto& p : cloud.points) f.points_m.emplace_back(p.x, p.y, p.z);
  }
  return f;
}

void write_pcd(const std::string& path, const std::vector<Eigen::Vector3f>& points_m,
               const std::vector<float>& intensity, const std::optional<common::Datum>& datum) {
  pcl::PointCloud<pcl::PointXYZI> cloud;
  cloud.points.resize(points_m.size());
  const bool with_i = intensity.size() == points_m.size();
  for (std::size_t i = 0; i < points_m.size(); ++i) {
    auto& p = cloud.points[i];
    p.x = points_m[i].x();
    p.y = points_m[i].y();
    p.z = points_m[i].z();
    p.intensity = with_i ? intensity[i] : 0.0f;
  }
  cloud.width = static_cast<std::uint32_t>(cloud.points.size());
  cloud.height = 1;
  cloud.is_dense = true;
  common::write_file_atomically_via(path, [&](const std::string& tmp) {
    if (pcl::io::savePCDFileBinary(tmp, cloud) != 0) {
      throw std::runtime_error(path + ": PCL could not write the PCD file");
    }
    if (datum) insert_header_comment(tmp, path, common::datum_line(*datum));
  });
}

std::optional<common::Datum> read_pcd_datum(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string line;
  // The header ends at DATA; only comment lines can name the datum.
  while (std::getline(in, line) && line.rfind("DATA", 0) != 0) {
    if (line.rfind('#', 0) == 0) {
      if (auto d = common::parse_datum_line(line)) return d;
    }
  }
  return std::nullopt;
}

PcdSource::PcdSource(const std::string& dir, PcdConfig cfg) : FrameFilesSource("PCD", dir), cfg_(cfg) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file() && e.path().extension() == ".pcd") files_.push_back(e.path().string());
  }
  if (ec) throw std::runtime_error(dir + ": cannot list: " + ec.message());
  std::sort(files_.begin(), files_.end());
  if (files_.empty()) throw std::runtime_error(dir + ": no .pcd files");
  const fs::path times = fs::path(dir) / "times.txt";
  if (fs::exists(times)) times_s_ = read_times(times.string());
}

std::optional<LidarFrame> PcdSource::next() {
  while (cursor_ < files_.size()) {
    const std::size_t i = cursor_++;
    LidarFrame f;
    try {
      f = read_pcd(files_[i]);
    } catch (const std::runtime_error& e) {
      skip("unreadable_frame", e.what());
      continue;
    }
    if (f.empty()) {
      skip("empty_scan", files_[i] + ": no points");
      continue;
    }
    f.index = static_cast<std::int64_t>(i);
    f.utime_us = static_cast<std::int64_t>(std::llround(frame_time_s(i, cfg_.frame_period_s) * 1e6));
    ++stats_.frames;
    return f;
  }
  return std::nullopt;
}

}  // namespace orchard::mapping::io
