#include "tools/sim/nmea_writer.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>

namespace orchard::sim {
namespace {

std::string fmt(const char* f, auto... args) {
  char buf[160];
  const int n = std::snprintf(buf, sizeof(buf), f, args...);
  return std::string(buf, static_cast<std::size_t>(std::max(0, std::min(n, 159))));
}

struct Utc {
  std::string hhmmss;  // hhmmss.ss
  std::string ddmmyy;
};

Utc utc_fields(int64_t utc_us) {
  const int64_t secs = utc_us >= 0 ? utc_us / 1'000'000 : (utc_us - 999'999) / 1'000'000;
  const int64_t centis = (utc_us - secs * 1'000'000) / 10'000;
  const std::time_t t = static_cast<std::time_t>(secs);
  std::tm tm{};
  gmtime_r(&t, &tm);
  return {fmt("%02d%02d%02d.%02d", tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(centis)),
          fmt("%02d%02d%02d", tm.tm_mday, tm.tm_mon + 1, tm.tm_year % 100)};
}

// Degrees and minutes with 7 decimals of a minute (0.2 mm) and the hemisphere letter; a minute
// that would print as 60.0000000 carries into the degrees; `deg_digits` 2 (latitude) or 3.
std::string degrees_minutes(double deg, int deg_digits, char positive, char negative) {
  const double a = std::abs(deg);
  int d = static_cast<int>(a);
  double m = (a - d) * 60.0;
  if (m >= 59.99999995) { m = 0.0; ++d; }
  return fmt("%0*d%010.7f,%c", deg_digits, d, m, deg >= 0 ? positive : negative);
}
// ddmm.mmmmmmm,N / dddmm.mmmmmmm,E
std::string lat_field(double deg) { return degrees_minutes(deg, 2, 'N', 'S'); }
std::string lon_field(double deg) { return degrees_minutes(deg, 3, 'E', 'W'); }

// NMEA 2.3+ mode indicator: R RTK fixed, F RTK float, N not valid.
char mode_char(int quality) { return quality == 4 ? 'R' : quality == 5 ? 'F' : 'N'; }

}  // namespace

uint8_t nmea_checksum(const std::string& body) {
  uint8_t cs = 0;
  for (char c : body) cs ^= static_cast<uint8_t>(c);
  return cs;
}

std::string nmea_frame(const std::string& body) {
  return "$" + body + fmt("*%02X\r\n", nmea_checksum(body));
}

std::vector<std::string> nmea_sentences(const RtkEpoch& e, int64_t utc_us,
                                        const NmeaOptions& o) {
  const Utc utc = utc_fields(utc_us);
  const bool valid = e.quality != 0;
  const std::string& tk = o.talker;
  std::vector<std::string> out;
  if (valid) {
    const double alt = e.position.height_m - o.geoid_separation_m;  // orthometric
    out.push_back(nmea_frame(tk + "GGA," + utc.hhmmss + "," + lat_field(e.position.latitude_deg) +
                             "," + lon_field(e.position.longitude_deg) +
                             fmt(",%d,%02d,%.1f,%.4f,M,%.4f,M,%.1f,%04d", e.quality,
                                 e.satellites, e.hdop, alt, o.geoid_separation_m, e.age_s,
                                 o.station_id)));
  } else {
    out.push_back(nmea_frame(tk + "GGA," + utc.hhmmss + ",,,,,0," + fmt("%02d", e.satellites) +
                             ",99.9,,M,,M,,"));
  }
  const double knots = e.speed_mps * 3600.0 / 1852.0;
  const char m = mode_char(e.quality);
  if (valid) {
    out.push_back(nmea_frame(tk + "RMC," + utc.hhmmss + ",A," + lat_field(e.position.latitude_deg) +
                             "," + lon_field(e.position.longitude_deg) +
                             fmt(",%.3f,%.2f,", knots, e.course_deg) + utc.ddmmyy + ",,," + m +
                             ",V"));
    out.push_back(nmea_frame(tk + fmt("VTG,%.2f,T,,M,%.3f,N,%.3f,K,%c", e.course_deg, knots,
                                      e.speed_mps * 3.6, m)));
    const double rms = std::hypot(e.std_east_m, e.std_north_m);
    out.push_back(nmea_frame(tk + "GST," + utc.hhmmss +
                             fmt(",%.3f,%.3f,%.3f,0.0,%.3f,%.3f,%.3f", rms, e.std_north_m,
                                 e.std_east_m, e.std_north_m, e.std_east_m, e.std_up_m)));
  } else {
    out.push_back(nmea_frame(tk + "RMC," + utc.hhmmss + ",V,,,,,,," + utc.ddmmyy + ",,,N,V"));
    out.push_back(nmea_frame(tk + "VTG,,T,,M,,N,,K,N"));
  }
  out.push_back(nmea_frame(tk + (e.heading_valid ? fmt("HDT,%.3f,T", e.heading_deg)
                                                  : std::string("HDT,,T"))));
  return out;
}

std::string garbage_burst(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> len(8, 80), byte(0, 255), pick(0, 2);
  std::string out;
  const int n = len(rng);
  for (int i = 0; i < n; ++i) {
    char c = static_cast<char>(byte(rng));
    if (c == '$') c = '#';  // a '$' could start something that happens to parse
    out.push_back(c);
  }
  switch (pick(rng)) {
    case 0: out += "\r\n$GNGGA,1234"; break;  // torn sentence, ends without CRLF
    case 1: out += "\r\n$GNHDT,123.456,T*00\r\n"; break;  // wrong checksum
    default: out += "\r\n"; break;
  }
  return out;
}

}  // namespace orchard::sim
