#include "tools/sim/nmea_capture.hpp"

#include <algorithm>
#include <cctype>

namespace orchard::sim {
namespace {

/// Field `index` (0 = the address) of a sentence, up to '*' or the line end.
std::string_view field(std::string_view line, int index) {
  const std::size_t end = line.find_first_of("*\r\n");
  line = line.substr(0, end);
  for (int i = 0; i < index; ++i) {
    const std::size_t comma = line.find(',');
    if (comma == std::string_view::npos) return {};
    line = line.substr(comma + 1);
  }
  return line.substr(0, line.find(','));
}

}  // namespace

double nmea_utc_seconds(std::string_view line) {
  const std::size_t dollar = line.find('$');
  if (dollar == std::string_view::npos) return -1.0;
  line = line.substr(dollar);
  const std::string_view address = field(line, 0);
  if (address.size() < 6) return -1.0;
  const std::string_view type = address.substr(address.size() - 3);
  int index = 0;
  if (type == "GGA" || type == "GNS" || type == "RMC" || type == "GST" || type == "ZDA") index = 1;
  else if (type == "GLL") index = 5;
  else return -1.0;
  const std::string_view t = field(line, index);
  if (t.size() < 6) return -1.0;
  for (std::size_t i = 0; i < 6; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(t[i]))) return -1.0;
  }
  const int hh = (t[0] - '0') * 10 + (t[1] - '0');
  const int mm = (t[2] - '0') * 10 + (t[3] - '0');
  double ss = (t[4] - '0') * 10 + (t[5] - '0');
  if (t.size() > 7 && t[6] == '.') {
    double scale = 0.1;
    for (std::size_t i = 7; i < t.size() && std::isdigit(static_cast<unsigned char>(t[i])); ++i) {
      ss += (t[i] - '0') * scale;
      scale *= 0.1;
    }
  }
  if (hh > 23 || mm > 59 || ss >= 61.0) return -1.0;
  return hh * 3600.0 + mm * 60.0 + ss;
}

std::vector<CaptureLine> pace_capture(std::string_view bytes) {
  std::vector<CaptureLine> out;
  double first = -1.0, last_utc = -1.0, day_offset = 0.0, due = 0.0;
  for (std::size_t at = 0; at < bytes.size();) {
    std::size_t end = bytes.find('\n', at);
    end = end == std::string_view::npos ? bytes.size() : end + 1;
    const std::string_view line = bytes.substr(at, end - at);
    at = end;
    const double utc = nmea_utc_seconds(line);
    if (utc >= 0.0) {
      double t = utc + day_offset;
      if (last_utc >= 0.0 && t < last_utc - 43200.0) {  // past midnight
        day_offset += 86400.0;
        t += 86400.0;
      } else if (last_utc >= 0.0 && t > last_utc + 43200.0) {  // a late line of the day before
        t -= 86400.0;
      }
      if (first < 0.0) first = t;
      // Receivers repeat or reorder a little within an epoch: never go back in time.
      due = std::max(due, t - first);
      last_utc = t;
    }
    out.push_back({std::string(line), due});
  }
  return out;
}

}  // namespace orchard::sim
