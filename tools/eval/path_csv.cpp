#include "tools/eval/path_csv.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/atomic_file.hpp"

namespace orchard::eval {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) {
    while (!f.empty() && (f.back() == '\r' || f.back() == ' ')) f.pop_back();
    while (!f.empty() && f.front() == ' ') f.erase(f.begin());
    out.push_back(f);
  }
  return out;
}

}  // namespace

common::Path read_path_csv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot open");
  const char* names[] = {"s", "x", "y", "yaw", "kappa", "v", "segment"};
  // The planner writes the same columns with their units: s_m, x_m, ... curvature_radpm.
  const char* aliases[] = {"s_m", "x_m", "y_m", "yaw_rad", "curvature_radpm", "speed_mps", "segment_kind"};
  std::string line;
  int line_no = 0;
  std::vector<int> col(7, -1);
  std::vector<common::PathSample> samples;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    const auto f = split(line);
    if (col[0] < 0) {  // header
      for (std::size_t i = 0; i < f.size(); ++i) {
        for (int k = 0; k < 7; ++k) {
          if (f[i] == names[k] || f[i] == aliases[k]) col[k] = static_cast<int>(i);
        }
      }
      for (int k = 0; k < 7; ++k) {
        if (col[k] < 0) {
          throw std::runtime_error(file + ":" + std::to_string(line_no) + ": header lacks column '" +
                                   names[k] + "' (expected s,x,y,yaw,kappa,v,segment)");
        }
      }
      continue;
    }
    double v[6];
    for (int k = 0; k < 6; ++k) {
      const std::string& text = static_cast<std::size_t>(col[k]) < f.size() ? f[col[k]] : "";
      char* end = nullptr;
      v[k] = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0') {
        throw std::runtime_error(file + ":" + std::to_string(line_no) + ": column '" + names[k] +
                                 "': '" + text + "' is not a number");
      }
    }
    const std::string& seg = static_cast<std::size_t>(col[6]) < f.size() ? f[col[6]] : "";
    auto kind = common::segment_kind_from_string(seg);
    if (!kind && (seg == "0" || seg == "1" || seg == "2")) kind = static_cast<common::SegmentKind>(seg[0] - '0');
    if (!kind) {
      throw std::runtime_error(file + ":" + std::to_string(line_no) + ": column 'segment': '" +
                               seg + "' (expected row, headland_turn, transit or 0..2)");
    }
    samples.push_back({v[1], v[2], v[3], v[4], v[5], v[0], *kind});
  }
  if (samples.size() < 2) throw std::runtime_error(file + ": fewer than 2 samples");
  common::Path p(std::move(samples));
  if (const auto why = common::validate_path(p)) throw std::runtime_error(file + ": " + *why);
  return p;
}

void write_path_csv(const std::string& file, const common::Path& p) {
  std::ostringstream out;
  {
    out << "s,x,y,yaw,kappa,v,segment\n";
    char buf[256];
    for (const auto& s : p.samples()) {
      std::snprintf(buf, sizeof(buf), "%.4f,%.4f,%.4f,%.6f,%.6f,%.3f,%s\n", s.s_m, s.x_m, s.y_m,
                    s.yaw_rad, s.curvature_radpm, s.speed_mps, common::to_string(s.kind));
      out << buf;
    }
  }
  common::write_file_atomically(file, out.str());
}

}  // namespace orchard::eval
