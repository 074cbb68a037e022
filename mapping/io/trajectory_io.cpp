#include "mapping/io/trajectory_io.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/datum.hpp"

namespace orchard::mapping::io {

void write_kitti_trajectory(const std::string& path, const std::vector<StampedPose>& poses,
                            const std::optional<common::Datum>& datum) {
  if (datum) common::write_file_atomically(path + ".datum", common::datum_line(*datum) + "\n");
  common::write_file_atomically(path, [&](std::ostream& out) {
    out << std::setprecision(9);
    for (const StampedPose& p : poses) {
      const Eigen::Matrix4d m = p.T.matrix();
      for (int i = 0; i < 12; ++i) out << (i ? " " : "") << m(i / 4, i % 4);
      out << '\n';
    }
  });
}

void write_tum_trajectory(const std::string& path, const std::vector<StampedPose>& poses,
                          const std::optional<common::Datum>& datum) {
  common::write_file_atomically(path, [&](std::ostream& out) {
    if (datum) out << "# " << common::datum_line(*datum) << "\n";
    out << "# timestamp tx ty tz qx qy qz qw\n" << std::fixed;
    for (const StampedPose& p : poses) {
      const Eigen::Quaterniond q(p.T.linear());
      const Eigen::Vector3d t = p.T.translation();
      out << std::setprecision(6) << p.stamp_s << std::setprecision(6) << ' ' << t.x() << ' '
          << t.y() << ' ' << t.z() << std::setprecision(9) << ' ' << q.x() << ' ' << q.y() << ' '
          << q.z() << ' ' << q.w() << '\n';
    }
  });
}

std::vector<std::vector<double>> read_number_rows(const std::string& path, int columns,
                                                  const std::string& what) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<std::vector<double>> rows;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream is(line);
    std::vector<double>& row = rows.emplace_back(static_cast<std::size_t>(columns));
    for (double& x : row) {
      if (!(is >> x) || !std::isfinite(x)) {
        throw std::runtime_error(path + ":" + std::to_string(lineno) + ": expected " + what);
      }
    }
  }
  return rows;
}

std::vector<StampedPose> read_tum_trajectory(const std::string& path) {
  std::vector<StampedPose> out;
  for (const std::vector<double>& v : read_number_rows(path, 8, "8 numbers (t tx ty tz qx qy qz qw)")) {
    StampedPose p;
    p.stamp_s = v[0];
    p.T.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    p.T.linear() = Eigen::Quaterniond(v[7], v[4], v[5], v[6]).normalized().toRotationMatrix();
    out.push_back(p);
  }
  return out;
}

std::optional<common::Datum> read_trajectory_datum(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string line;
  while (std::getline(in, line) && (line.empty() || line[0] == '#')) {
    if (auto d = common::parse_datum_line(line)) return d;
  }
  std::ifstream side(path + ".datum");
  if (side && std::getline(side, line)) return common::parse_datum_line(line);
  return std::nullopt;
}

}  // namespace orchard::mapping::io
