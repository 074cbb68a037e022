#include "common/path_csv.hpp"

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/atomic_file.hpp"

namespace orchard::common {
namespace {

constexpr int kColumns = 7;
/// The column names as written, and the short names the reader also takes.
constexpr const char* kNames[kColumns] = {"s_m", "x_m", "y_m", "yaw_rad", "curvature_radpm",
                                          "speed_mps", "segment"};
constexpr const char* kShortNames[kColumns] = {"s", "x", "y", "yaw", "kappa", "v", "segment_kind"};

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

void write_path_csv(const std::string& path, const Path& p) {
  std::ostringstream os;
  for (int k = 0; k < kColumns; ++k) os << (k ? "," : "") << kNames[k];
  os << '\n' << std::setprecision(10);
  for (const auto& s : p.samples()) {
    os << s.s_m << ',' << s.x_m << ',' << s.y_m << ',' << s.yaw_rad << ',' << s.curvature_radpm
       << ',' << s.speed_mps << ',' << to_string(s.kind) << '\n';
  }
  write_file_atomically(path, os.str());
}

Path read_path_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open path CSV");
  const auto where = [&](int line_no) { return path + ":" + std::to_string(line_no) + ": "; };
  std::string line;
  int line_no = 0;
  std::vector<int> col(kColumns, -1);
  std::vector<std::string> header;  // errors name a column as the file spells it
  std::vector<PathSample> samples;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#' || line == "\r") continue;
    const auto f = split(line);
    if (col[0] < 0) {  // the header
      header = f;
      for (std::size_t i = 0; i < f.size(); ++i) {
        for (int k = 0; k < kColumns; ++k) {
          if (f[i] == kNames[k] || f[i] == kShortNames[k]) col[k] = static_cast<int>(i);
        }
      }
      for (int k = 0; k < kColumns; ++k) {
        if (col[k] < 0) {
          throw std::runtime_error(where(line_no) + "header lacks column '" + kNames[k] +
                                   "' (expected s_m,x_m,y_m,yaw_rad,curvature_radpm,speed_mps,"
                                   "segment or s,x,y,yaw,kappa,v,segment)");
        }
      }
      continue;
    }
    double v[kColumns - 1];
    for (int k = 0; k < kColumns - 1; ++k) {
      const std::string& text = static_cast<std::size_t>(col[k]) < f.size() ? f[col[k]] : "";
      char* end = nullptr;
      v[k] = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0') {
        throw std::runtime_error(where(line_no) + "column '" + header[col[k]] + "': '" + text +
                                 "' is not a number");
      }
    }
    const std::string& seg = static_cast<std::size_t>(col[6]) < f.size() ? f[col[6]] : "";
    auto kind = segment_kind_from_string(seg);
    if (!kind && (seg == "0" || seg == "1" || seg == "2")) kind = static_cast<SegmentKind>(seg[0] - '0');
    if (!kind) {
      throw std::runtime_error(where(line_no) + "column '" + header[col[6]] + "': '" + seg +
                               "' (expected row, headland_turn, transit or 0..2)");
    }
    samples.push_back({v[1], v[2], v[3], v[4], v[5], v[0], *kind});
  }
  if (col[0] < 0) throw std::runtime_error(path + ": empty, no path CSV header");
  Path p(std::move(samples));
  if (const auto why = validate_path(p)) throw std::runtime_error(path + ": " + *why);
  return p;
}

}  // namespace orchard::common
